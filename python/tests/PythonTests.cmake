# The Python tests (included from python/CMakeLists.txt with GAITCYCLE_BUILD_TESTS).
#
# One ctest per python/tests/test_*.py, each `python3 -m pytest FILE` with the package of
# this build on PYTHONPATH and the CLI it is compared with in GAITCYCLE_CLI. Every file
# must run tests: pytest's exit code 5 ("no tests collected", e.g. a file whose tests all
# vanished or failed to be collected) is a failure like any non-zero exit, deliberately, so
# that a suite that silently runs nothing never passes. Nothing is written into the source
# tree (no .pytest_cache, no __pycache__).
file(GLOB _gaitcycle_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
# test_blas.py runs in the BLAS runs below only.
list(REMOVE_ITEM _gaitcycle_python_tests ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_blas.py)
set(_gaitcycle_python_env
  PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}
  PYTHONDONTWRITEBYTECODE=1
  MPLBACKEND=Agg
  GAITCYCLE_CLI=$<TARGET_FILE:gaitcycle_cli>
  GAITCYCLE_PROBLEMS=${PROJECT_SOURCE_DIR}/problems
  GAITCYCLE_TEST_OUTPUT=${CMAKE_CURRENT_BINARY_DIR}/test_output)
foreach(test_file IN LISTS _gaitcycle_python_tests)
  get_filename_component(test_name ${test_file} NAME_WE)
  add_test(NAME python.${test_name}
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
  set_tests_properties(python.${test_name} PROPERTIES
    LABELS python ENVIRONMENT "${_gaitcycle_python_env}" TIMEOUT 900)
endforeach()

# Python equals the CLI to the last bit whatever BLAS the machine selects: both load the
# machine's BLAS and LAPACK (cmake/GaitcycleStaticSolvers.cmake says why). test_blas.py
# checks that, and test_cli_equality.py runs again, with both forced by LD_LIBRARY_PATH to
# OpenBLAS (libopenblas0-pthread, installed by scripts/setup-deps without changing the
# machine's choice) and to the reference ones.
set(_gaitcycle_libdir /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE})
set(_gaitcycle_blas_openblas ${_gaitcycle_libdir}/openblas-pthread)
set(_gaitcycle_blas_reference ${_gaitcycle_libdir}/blas)
set(_gaitcycle_lapack_openblas ${_gaitcycle_libdir}/openblas-pthread)
set(_gaitcycle_lapack_reference ${_gaitcycle_libdir}/lapack)
foreach(blas openblas reference)
  add_test(NAME python.blas_${blas}
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
            ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_blas.py
            ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_cli_equality.py)
  set(_gaitcycle_dirs "${_gaitcycle_blas_${blas}}:${_gaitcycle_lapack_${blas}}")
  set_tests_properties(python.blas_${blas} PROPERTIES LABELS python TIMEOUT 900
    ENVIRONMENT "${_gaitcycle_python_env};LD_LIBRARY_PATH=${_gaitcycle_dirs};GAITCYCLE_EXPECT_BLAS=${_gaitcycle_blas_${blas}}")
endforeach()

# The example scripts draw their pictures (matplotlib, Agg) into the build tree.
add_test(NAME python.examples
  COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/simplest_walker_figures.py
          --problems ${PROJECT_SOURCE_DIR}/problems --out ${CMAKE_CURRENT_BINARY_DIR}/example_figures)
set_tests_properties(python.examples PROPERTIES
  LABELS python ENVIRONMENT "${_gaitcycle_python_env}" TIMEOUT 900)

# The installed package: `cmake --install` of the python component into a temporary
# prefix, then imported and used from there (another working directory, no build tree on
# PYTHONPATH).
if(GAITCYCLE_INSTALL)
  add_test(NAME python.install
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/install_test.sh
            ${PROJECT_BINARY_DIR} ${Python_EXECUTABLE} ${GAITCYCLE_PYTHON_INSTALL_DIR} $<CONFIG>)
  set_tests_properties(python.install PROPERTIES LABELS "python;install" TIMEOUT 600)
endif()

# `pip install .` into a new virtual environment, offline (python/tests/pip_install_test.sh),
# its CMake build kept in the build tree and compiled with this build's compiler launcher.
set(_gaitcycle_pip_cmake_args "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}")
if(CMAKE_CXX_COMPILER_LAUNCHER)
  string(APPEND _gaitcycle_pip_cmake_args " -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}")
endif()
# Its compile (the library and module once more) on every core: alone it is the suite's longest test.
cmake_host_system_information(RESULT _gaitcycle_cores QUERY NUMBER_OF_LOGICAL_CORES)
add_test(NAME python.pip_install
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/pip_install_test.sh ${PROJECT_SOURCE_DIR}
          ${Python_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/pip_build $<TARGET_FILE:gaitcycle_cli>)
set_tests_properties(python.pip_install PROPERTIES LABELS "python;install" TIMEOUT 3600
  SKIP_RETURN_CODE 77
  ENVIRONMENT "CMAKE_ARGS=${_gaitcycle_pip_cmake_args};CMAKE_BUILD_PARALLEL_LEVEL=${_gaitcycle_cores}")
