# pytest tests of the Python package (python/, docs/python.md) and of examples/python/, registered with
# ctest when the package is built and python3 has pytest (scripts/bootstrap installs it with numpy, scipy
# and matplotlib, which the tests then need; without pytest: a configure warning).
if(NOT TARGET _helix OR NOT TARGET helix-analyze)
  return()
endif()
find_package(Python3 COMPONENTS Interpreter)
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE helix_pytest_missing
                OUTPUT_QUIET ERROR_QUIET)
if(helix_pytest_missing)
  message(WARNING "Python tests not registered: python3-pytest is missing (scripts/bootstrap installs it)")
  return()
endif()

set(helix_python_env PYTHONPATH=${CMAKE_BINARY_DIR}/python HELIX_ANALYZE=$<TARGET_FILE:helix-analyze>
    HELIX_SOURCE_DIR=${HELIX_SOURCE_DIR} HELIX_TEST_OUT=${CMAKE_CURRENT_BINARY_DIR} MPLBACKEND=Agg
    PYTHONDONTWRITEBYTECODE=1)
# The sanitizer tree (tests/run --sanitize): python3 is not built with ASan, so it preloads the runtime
# (HELIX_SANITIZER_PRELOAD, the top-level CMakeLists.txt). The interpreter keeps its objects until exit: leaks
# are checked by the C++ tests, not here.
if(HELIX_SANITIZE)
  list(APPEND helix_python_env "LD_PRELOAD=${HELIX_SANITIZER_PRELOAD}" ASAN_OPTIONS=detect_leaks=0:abort_on_error=1)
endif()
foreach(t test_api test_cli_equality test_csv test_examples)
  add_test(NAME python.${t} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                                    ${CMAKE_CURRENT_SOURCE_DIR}/${t}.py)
  set_tests_properties(python.${t} PROPERTIES ENVIRONMENT "${helix_python_env}")
endforeach()

# cmake --install of the package (component python) into a scratch prefix, imported from there.
add_test(NAME python.install
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install_check.sh ${Python3_EXECUTABLE} ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/install ${HELIX_PYTHON_INSTALL_DIR} ${HELIX_SOURCE_DIR}/config/puma.xml)
set_tests_properties(python.install PROPERTIES PASS_REGULAR_EXPRESSION "install_check: ok")
if(HELIX_SANITIZE)
  set_tests_properties(python.install PROPERTIES ENVIRONMENT "LD_PRELOAD=${HELIX_SANITIZER_PRELOAD};ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
