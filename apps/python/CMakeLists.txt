# The Python module `serl` (pybind11): build/python/serl/, importable with
# PYTHONPATH=build/python. Debian's interpreter, as the tests run it.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module is built for")
find_package(Python3 COMPONENTS Interpreter Development)
find_package(pybind11 CONFIG)
if(SERL_SANITIZE)
  # An instrumented module cannot load into Debian's uninstrumented interpreter.
  message(STATUS "serl: sanitizer build: the Python module is not built")
  return()
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(WARNING "serl: no pybind11 or Python headers: the Python module is not built "
                  "(bash scripts/setup.sh installs pybind11-dev python3-dev)")
  return()
endif()
set(SERL_PYTHON_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "")
# NO_EXTRAS: no link-time optimization (its serial-LTRANS note would be a build warning).
pybind11_add_module(serl_python NO_EXTRAS serl_module.cc)
set_target_properties(serl_python PROPERTIES OUTPUT_NAME _serl
                      LIBRARY_OUTPUT_DIRECTORY ${SERL_PYTHON_DIR}/serl)
target_link_libraries(serl_python PRIVATE serl::evaluation serl::io serl_build_options)
# The Python side, beside the extension.
add_custom_command(TARGET serl_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/serl/__init__.py
          ${SERL_PYTHON_DIR}/serl/__init__.py)
