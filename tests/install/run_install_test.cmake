# CTest's install test: installs the build into a temporary prefix, then configures, builds
# and runs tests/install/consumer against it. -DBUILD=... -DSOURCE=... -DWORK=... -DPOLICY=... -DROBOT=...
file(REMOVE_RECURSE ${WORK})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "failed (${code}): ${ARGN}\n${out}\n${err}")
  endif()
  message("${out}")
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix)
if(EXISTS ${WORK}/prefix/include/serl/dynamics OR EXISTS ${WORK}/prefix/include/serl/io/train_config.h)
  message(FATAL_ERROR "the install holds more than a robot needs")
endif()
run(${CMAKE_COMMAND} -S ${SOURCE}/tests/install/consumer -B ${WORK}/consumer
    -DCMAKE_PREFIX_PATH=${WORK}/prefix -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK}/consumer)
run(${WORK}/consumer/robot_app ${POLICY} ${ROBOT})
