# A minimal downstream project: proves an installed samplemap is usable via find_package.
cmake_minimum_required(VERSION 3.25)
project(samplemap_consumer LANGUAGES CXX)
find_package(samplemap REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE samplemap::samplemap)

# Programs that only use MRPT's .ini API, linked as Ubuntu's toolchain links by default
# (--as-needed, which drops a library no object uses) and as Debian's does (--no-as-needed).
foreach(mode as-needed no-as-needed)
  add_executable(ini_consumer_${mode} ini_consumer.cpp)
  target_link_libraries(ini_consumer_${mode} PRIVATE samplemap::samplemap)
  target_link_options(ini_consumer_${mode} PRIVATE "LINKER:--${mode}")
endforeach()
# The control: libsamplemap named by its file, without the target's usage requirements, under
# --as-needed. The linker drops it, so this one gets no map; it shows that the check of
# ini_consumer_as-needed can fail on this toolchain.
add_executable(ini_consumer_bare_library ini_consumer.cpp)
target_link_libraries(ini_consumer_bare_library PRIVATE $<TARGET_FILE:samplemap::samplemap>
  mrpt::maps)
target_link_options(ini_consumer_bare_library PRIVATE "LINKER:--as-needed")
