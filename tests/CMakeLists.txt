# One GoogleTest executable per tests/test_*.cpp.
include(GoogleTest)
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# The fit's calibration (80 fits, 20 with profiles: about 75 s of CPU) runs in the main build
# only: it is statistics over the code paths the sanitizer build already runs in test_knee_fit,
# and three times slower there it would take a tenth of CI's time.
if(GAIT_SANITIZE)
  list(REMOVE_ITEM test_sources ${CMAKE_CURRENT_SOURCE_DIR}/test_knee_fit_calibration.cpp)
endif()
# GoogleTest, Eigen, nlohmann::json and the standard headers most tests use are precompiled once,
# by the first test, and reused by the others (as the apps do, apps/CMakeLists.txt).
set(pch_owner "")
foreach(src ${test_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  if(NOT pch_owner)
    target_precompile_headers(${name} PRIVATE <gtest/gtest.h> <Eigen/Dense> <nlohmann/json.hpp> <string> <vector> <map>
                              <functional> <memory> <sstream> <fstream> <filesystem> <random> <algorithm> <cmath>)
    set(pch_owner ${name})
  else()
    target_precompile_headers(${name} REUSE_FROM ${pch_owner})
  endif()
  target_link_libraries(${name} PRIVATE gait_runtime gaitgen_core GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    GAIT_SOURCE_DIR="${CMAKE_SOURCE_DIR}" GAIT_BINARY_DIR="${CMAKE_BINARY_DIR}" GAIT_GENERATED_DIR="${GAIT_GENERATED_DIR}")
  if(GAIT_SANITIZE)  # tests/sanitizer_build.hpp
    target_compile_definitions(${name} PRIVATE GAIT_SANITIZER_BUILD=1)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
if(TARGET test_generator_models)
  target_link_libraries(test_generator_models PRIVATE gait_generated_folded)
endif()

# The README's ten-minute tour, every command run against this build (scripts/check_tour.sh). The
# tour includes the Python module, which the sanitizer build does not make: there it is skipped.
if(NOT GAIT_SANITIZE)
  add_test(NAME Readme.TourCommandsRun COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/check_tour.sh ${CMAKE_BINARY_DIR})
  # `python3` in the tour is the interpreter the module was built for.
  get_filename_component(tour_python_dir "${Python3_EXECUTABLE}" DIRECTORY)
  set_tests_properties(Readme.TourCommandsRun PROPERTIES TIMEOUT 900 ENVIRONMENT "PATH=${tour_python_dir}:$ENV{PATH}")
else()
  add_test(NAME Readme.TourCommandsRun COMMAND sh -c "echo 'skipped in the sanitizer build (the tour uses the Python module)'; exit 77")
  set_tests_properties(Readme.TourCommandsRun PROPERTIES SKIP_RETURN_CODE 77)
endif()

# No committed file names a path of a machine (scripts/check_machine_paths.py; needs git).
find_program(GAIT_PYTHON3 NAMES python3 REQUIRED)
add_test(NAME Repository.NoMachinePathInCommittedFiles
         COMMAND ${GAIT_PYTHON3} ${CMAKE_SOURCE_DIR}/scripts/check_machine_paths.py ${CMAKE_SOURCE_DIR})

# scripts/harmonic_floor.py (docs/amputees.md section 3) on a record with a known answer.
add_test(NAME Scripts.HarmonicFloor COMMAND ${GAIT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_harmonic_floor.py)

# The installed tree: a moved prefix's programs, the CMake package from an external project, and
# the Python module from the prefix and from a virtual environment (tests/install/check_install.sh).
# The sanitizer build checks the code, not the packaging: there it is skipped.
if(NOT GAIT_SANITIZE)
  set(install_python ${GAIT_PYTHON3})
  if(Python3_EXECUTABLE)
    set(install_python ${Python3_EXECUTABLE})
  endif()
  add_test(NAME Install.RelocatablePrefixProgramsPackageAndModule
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${install_python})
  set_tests_properties(Install.RelocatablePrefixProgramsPackageAndModule PROPERTIES TIMEOUT 600)
else()
  add_test(NAME Install.RelocatablePrefixProgramsPackageAndModule
           COMMAND sh -c "echo 'skipped in the sanitizer build (it checks the packaging, which the main build installs)'; exit 77")
  set_tests_properties(Install.RelocatablePrefixProgramsPackageAndModule PROPERTIES SKIP_RETURN_CODE 77)
endif()

# The committed results recomputed and compared (scripts/reproduce_results.sh --check) for the fast
# ones: the driven prosthesis, the k/c fit and TF19's committed fixed point. Not in the sanitizer
# build: it checks results, which that build's programs compute the same way.
if(NOT GAIT_SANITIZE)
  add_test(NAME Results.FastOnesHoldAtTheirTolerances
           COMMAND ${CMAKE_SOURCE_DIR}/scripts/reproduce_results.sh --check driven_prosthesis knee_fit amputee_tf19_gait)
  set_tests_properties(Results.FastOnesHoldAtTheirTolerances PROPERTIES ENVIRONMENT "BUILD_DIR=${CMAKE_BINARY_DIR}" TIMEOUT 600)
endif()

# Under MPI (when CMake found it): the distribution contract on 3 ranks, and the apps' results under
# mpirun against their threaded runs, with a rank killed and the run resumed (tests/mpi/).
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  add_executable(mpi_distributed_check mpi/distributed_check.cpp)
  target_link_libraries(mpi_distributed_check PRIVATE gait_runtime)
  # Root may start ranks only with these set (CI runs as root); --oversubscribe: 3 ranks on 2 cores.
  set(gait_mpi_env "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1" "OMPI_MCA_rmaps_base_oversubscribe=1")
  add_test(NAME Mpi.DistributionContractOnThreeRanks
           COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe -np 3 $<TARGET_FILE:mpi_distributed_check>)
  add_test(NAME Mpi.AppsMatchTheirThreadedRuns
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/check_mpi_apps.sh ${CMAKE_BINARY_DIR} ${MPIEXEC_EXECUTABLE})
  set_tests_properties(Mpi.DistributionContractOnThreeRanks Mpi.AppsMatchTheirThreadedRuns
                       PROPERTIES ENVIRONMENT "${gait_mpi_env}" TIMEOUT 900 RUN_SERIAL TRUE)
else()
  # Without MPI the two tests above do not exist; this one says so, as a skip that .ci/run refuses
  # in the main build (.ci/skips_main.txt does not list it; the sanitizer build has no MPI by design).
  add_test(NAME Mpi.Available
           COMMAND sh -c "echo 'skipped: MPI not found or disabled (libopenmpi-dev, GAIT_MPI=ON, not the sanitizer build): the MPI tests are not built'; exit 77")
  set_tests_properties(Mpi.Available PROPERTIES SKIP_RETURN_CODE 77)
endif()
