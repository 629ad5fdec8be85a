# Installs the built project into a scratch prefix, builds a project against it, and runs one of
# its programs. Invoked by ctest with -DBUILD_DIR, -DSOURCE_DIR, -DWORK_DIR and one of
#   -DINPUT and -DEXPECTED: tests/mrpt_apps/consumer's consumer reads the log INPUT and must print
#     EXPECTED samples;
#   -DCHECK=ini: tests/mrpt_apps/consumer's .ini consumers get 1 map each, the bare-library control 0;
#   -DCHECK=core and -DINPUT: tests/mrpt_apps/core_consumer, configured where no MRPT package can be
#     found, learns from the CARMEN log INPUT, writes and reads back its map, and links no MRPT
#     library;
#   -DCHECK=headers: tests/mrpt_apps/installed_headers, whose configuring and building are the check.
file(REMOVE_RECURSE "${WORK_DIR}")
set(configure_options)
if(CHECK STREQUAL "core")
  if(NOT EXISTS "${INPUT}")
    message(FATAL_ERROR "the CARMEN log ${INPUT} is missing")
  endif()
  # Every MRPT package a find_package of samplemap could reach, directly or through MRPT's own
  # configs: finding any of them fails the configuration.
  set(mrpt_modules apps bayes comms config containers core detectors expr graphs graphslam gui
      hmtslam hwdrivers img io kinematics maps math nanogui nav obs opengl poses random
      ros1bridge rtti serialization slam system tfest topography vision vision-lgpl)
  list(APPEND configure_options -DCMAKE_DISABLE_FIND_PACKAGE_MRPT=ON)
  foreach(module IN LISTS mrpt_modules)
    list(APPEND configure_options -DCMAKE_DISABLE_FIND_PACKAGE_mrpt-${module}=ON)
  endforeach()
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "install failed")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}/build"
                        "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" -DCMAKE_BUILD_TYPE=Release
                        ${configure_options}
                RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "configuring the consumer failed")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${WORK_DIR}/build" RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "building the consumer failed")
endif()

function(run_consumer program expected)
  execute_process(COMMAND "${WORK_DIR}/build/${program}" ${ARGN} RESULT_VARIABLE rc
                  OUTPUT_VARIABLE printed OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(rc OR NOT printed STREQUAL "${expected}")
    message(FATAL_ERROR "${program} printed '${printed}' (exit ${rc}), expected ${expected}")
  endif()
  message(STATUS "${program} printed ${printed}, as expected")
endfunction()

if(CHECK STREQUAL "core")
  set(program "${WORK_DIR}/build/core_consumer")
  set(map "${WORK_DIR}/core_consumer.samplemap")
  execute_process(COMMAND "${program}" "${INPUT}" "${map}" RESULT_VARIABLE rc
                  OUTPUT_VARIABLE printed OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(rc OR NOT printed MATCHES "^[1-9][0-9]* points equal$")
    message(FATAL_ERROR "core_consumer printed '${printed}' (exit ${rc})")
  endif()
  message(STATUS "core_consumer printed ${printed}")
  # Every shared library the program loads, transitively: samplemap's core, and no MRPT.
  execute_process(COMMAND ldd "${program}" RESULT_VARIABLE rc OUTPUT_VARIABLE libraries)
  if(rc OR NOT libraries MATCHES "libsamplemap-core")
    message(FATAL_ERROR "ldd ${program} failed or lists no libsamplemap-core:\n${libraries}")
  endif()
  if(libraries MATCHES "libmrpt")  # MRPT 2.5 installs libmrpt-<module>.so
    message(FATAL_ERROR "core_consumer loads an MRPT library:\n${libraries}")
  endif()
  # The file the core wrote is the one the MRPT side reads.
  execute_process(COMMAND "${WORK_DIR}/prefix/bin/rawlog-reducer" info "${map}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE info ERROR_VARIABLE info)
  if(rc)
    message(FATAL_ERROR "rawlog-reducer info cannot read the core's map file:\n${info}")
  endif()
elseif(CHECK STREQUAL "ini")
  run_consumer(ini_consumer_as-needed 1)
  run_consumer(ini_consumer_no-as-needed 1)
  run_consumer(ini_consumer_bare_library 0)
elseif(CHECK STREQUAL "headers")
  message(STATUS "every installed header is public and compiles alone")
else()
  run_consumer(consumer "${EXPECTED}" "${INPUT}")
endif()
