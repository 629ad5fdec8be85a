# The installed headers against the rule that decides what is installed: a header is public when
# one of the umbrella headers (samplemap/samplemap.h, output.h, mrpt.h) reaches it through its
# "samplemap/..." includes, and the installed tree must hold exactly the public headers, so one
# that only the library's own sources include fails here (it belongs in libs/samplemap/src).
# Configuring checks that; building compiles every installed header alone, with only the usage
# requirements of its own library: self-contained, and the core's and output's without any
# MRPT or cairo include path.
cmake_minimum_required(VERSION 3.25)
project(samplemap_installed_headers LANGUAGES CXX)
find_package(samplemap REQUIRED)

get_target_property(include_dirs samplemap::core INTERFACE_INCLUDE_DIRECTORIES)
find_path(include_dir samplemap/samplemap.h PATHS ${include_dirs} NO_DEFAULT_PATH REQUIRED)

set(public_headers "")
set(pending samplemap/samplemap.h samplemap/output.h samplemap/mrpt.h)
while(pending)
  list(POP_FRONT pending header)
  if(header IN_LIST public_headers)
    continue()
  endif()
  if(NOT EXISTS "${include_dir}/${header}")
    message(FATAL_ERROR "${header}: reached from the umbrella headers but not installed")
  endif()
  list(APPEND public_headers ${header})
  file(STRINGS "${include_dir}/${header}" includes REGEX "^#include \"")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "^#include \"([^\"]*)\".*" "\\1" included "${line}")
    if(NOT included MATCHES "^samplemap/")
      message(FATAL_ERROR "${header}: includes \"${included}\", which is not a public header")
    endif()
    list(APPEND pending ${included})
  endforeach()
endwhile()

file(GLOB_RECURSE installed RELATIVE "${include_dir}" "${include_dir}/samplemap/*")
foreach(header IN LISTS installed)
  if(NOT header IN_LIST public_headers)
    message(FATAL_ERROR "${header}: installed, but no umbrella header reaches it")
  endif()
  string(MAKE_C_IDENTIFIER "${header}" name)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp)
  file(CONFIGURE OUTPUT ${source} CONTENT "#include \"${header}\"\n")
  if(header MATCHES "^samplemap/mrpt[./]")
    list(APPEND samplemap_sources ${source})
  elseif(header MATCHES "^samplemap/output[./]")
    list(APPEND output_sources ${source})
  else()
    list(APPEND core_sources ${source})
  endif()
endforeach()
list(LENGTH installed count)
message(STATUS "${count} installed headers, all public")

foreach(library core output samplemap)
  add_library(${library}_headers OBJECT ${${library}_sources})
  target_link_libraries(${library}_headers PRIVATE samplemap::${library})
endforeach()
