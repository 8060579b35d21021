# The Python module gaitgen (pybind11 from Debian's pybind11-dev, numpy), built into
# ${CMAKE_BINARY_DIR}/python: `PYTHONPATH=build/python python3 -c "import gaitgen"`. Its tests
# (python/tests, pytest) and the example (examples/knee_fit.py) run under ctest.
# (The target is gaitgen_python: `gaitgen` is the generator's executable; the module file is gaitgen.*.so.)
pybind11_add_module(gaitgen_python MODULE NO_EXTRAS gaitgen_module.cpp)
target_link_libraries(gaitgen_python PRIVATE gait_runtime)
target_include_directories(gaitgen_python PRIVATE ${CMAKE_SOURCE_DIR})
set_target_properties(gaitgen_python PROPERTIES OUTPUT_NAME gaitgen LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
# The static runtime libraries are linked into a shared object, so they are compiled as position-
# independent code; -fno-semantic-interposition keeps GCC inlining their global functions as it
# does in the (PIE) executables.
foreach(layer ${GAIT_RUNTIME_LAYERS})
  set_property(TARGET gait_${layer} PROPERTY POSITION_INDEPENDENT_CODE ON)
  target_compile_options(gait_${layer} PRIVATE -fno-semantic-interposition)
endforeach()
set_property(TARGET gait_generated gaitgen_core PROPERTY POSITION_INDEPENDENT_CODE ON)  # gaitgen_core: model loading
target_compile_options(gait_generated PRIVATE -fno-semantic-interposition)

set(gaitgen_python_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "GAIT_BINARY_DIR=${CMAKE_BINARY_DIR}"
                       "GAIT_SOURCE_DIR=${CMAKE_SOURCE_DIR}" "MPLBACKEND=Agg")
add_test(NAME Python.Tests COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
add_test(NAME Python.KneeFitExample
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/examples/knee_fit.py --out ${CMAKE_BINARY_DIR}/examples_out/knee_fit.png)
set_tests_properties(Python.Tests Python.KneeFitExample PROPERTIES ENVIRONMENT "${gaitgen_python_env}" TIMEOUT 900)
