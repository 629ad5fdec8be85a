# A downstream project that uses only samplemap::core: it must configure and build where MRPT
# cannot be found (the test passes CMAKE_DISABLE_FIND_PACKAGE_<mrpt package>=ON for each).
cmake_minimum_required(VERSION 3.25)
project(samplemap_core_consumer LANGUAGES CXX)
find_package(samplemap REQUIRED COMPONENTS core)
if(TARGET samplemap::samplemap OR TARGET samplemap::output)
  message(FATAL_ERROR "find_package(samplemap COMPONENTS core) loaded more than core")
endif()
add_executable(core_consumer main.cpp)
target_link_libraries(core_consumer PRIVATE samplemap::core)
