# Installs the built project into a scratch prefix, builds tests/consumer against it, and runs
# one of its programs. Invoked by ctest with -DBUILD_DIR, -DSOURCE_DIR, -DWORK_DIR and either
# -DINPUT and -DEXPECTED (consumer reads the log INPUT and must print EXPECTED samples) or
# -DCHECK=ini (the .ini consumers: 1 map each, and 0 for the bare-library control).
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "install failed")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}/build"
                        "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" -DCMAKE_BUILD_TYPE=Release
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

if(CHECK STREQUAL "ini")
  run_consumer(ini_consumer_as-needed 1)
  run_consumer(ini_consumer_no-as-needed 1)
  run_consumer(ini_consumer_bare_library 0)
else()
  run_consumer(consumer "${EXPECTED}" "${INPUT}")
endif()
