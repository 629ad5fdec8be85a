# Installs the built project into a scratch prefix, builds tests/consumer against it, and runs
# it on a real log. Invoked by ctest with -DBUILD_DIR, -DSOURCE_DIR, -DWORK_DIR, -DINPUT,
# -DEXPECTED.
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
execute_process(COMMAND "${WORK_DIR}/build/consumer" "${INPUT}" RESULT_VARIABLE rc
                OUTPUT_VARIABLE samples OUTPUT_STRIP_TRAILING_WHITESPACE)
if(rc OR NOT samples STREQUAL "${EXPECTED}")
  message(FATAL_ERROR "consumer printed '${samples}' (exit ${rc}), expected ${EXPECTED}")
endif()
message(STATUS "consumer read ${samples} samples through the installed samplemap")
