# gaitgen: symbolic-to-numeric code generation for the heterogeneous gait model
# (healthy leg + passive four-bar prosthesis). See README.md for the two commands.
cmake_minimum_required(VERSION 3.18)
project(gaitgen LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

# Warnings on for all code (-Wall -Wextra -Wpedantic -Wshadow); the build is warning-free, and
# GAIT_WERROR (CI, .ci/run) makes a new warning an error. The generated kernels are exempt from
# -Wunused-parameter only (generator/CMakeLists.txt): every kernel has the same signature, and a
# model without a loop closure or a force element leaves those arguments unused.
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow)
option(GAIT_WERROR "Turn compiler warnings into errors" OFF)
if(GAIT_WERROR)
  add_compile_options(-Werror)
endif()

option(GAIT_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
if(GAIT_SANITIZE)
  # -g1: line tables only (the sanitizers' stack traces keep file and line), which compiles the
  # instrumented sources 25-47 % faster than full -g (coupled.cpp 27.5 -> 14.6 s, coupled_gait.cpp
  # 44.4 -> 33.9 s, one run each).
  # -O1 (after the build type's -O2, so it wins): instrumented sources compile about a third
  # faster (knee_fit.cpp 34.9 -> 21.9 s, one run each), which outweighs the slower tests in CI's
  # time. The kernels keep their own -O3 (GAIT_KERNEL_FLAGS, later on their command line).
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all -g1 -O1)
  # GCC 12's maybe-uninitialized analysis at -O1 under the instrumentation flags libstdc++'s own
  # <regex> (std::function inside its automaton) in every file that builds a std::regex, a false
  # positive of that combination. The release build keeps the warning, as an error in CI, on the
  # same code, so the sanitizer build leaves this one class out and prints no warning.
  add_compile_options(-Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
  # The sanitizer build compiles the kernels once (baseline only; the clones compute the same
  # bits): instrumenting three clones of the coupled kernels took 130 s instead of 37 s per file.
  add_compile_definitions(GAIT_NO_KERNEL_CLONES)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
find_package(pagmo REQUIRED)  # CMA-ES of the human-like gait search (runtime/numerics/cmaes_search.hpp)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac>=1.8)

# MPI (Open MPI from Debian's libopenmpi-dev, optional): the apps' sweeps, swarms and Jacobians
# then also run over the ranks of mpirun/srun (runtime/support/distributed.hpp). Not in the sanitizer build.
option(GAIT_MPI "Use MPI when it is installed" ON)
if(GAIT_MPI AND NOT GAIT_SANITIZE)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only (mpi.h), not the deprecated C++ bindings
  find_package(MPI COMPONENTS CXX)
endif()

# SUNDIALS' CMake package drags optional back-ends in; the four libraries we use are plain. CVODES
# is CVODE with forward sensitivities (the knee fit's exact gradients): the same integrator, so the
# project links it instead of CVODE (both define the CVode* symbols; never link the two).
# scripts/install_deps.sh builds CVODES from Debian's source with optimisation into deps/sundials
# (Debian's build has none; same bits, a faster step logic): one static library that holds the
# serial vectors and the dense matrix and solver too. Without it, or with
# -DGAIT_SUNDIALS_ROOT=none (to compare the two), the installed libraries.
set(GAIT_SUNDIALS_ROOT "${CMAKE_SOURCE_DIR}/deps/sundials" CACHE PATH "CVODES built by scripts/install_deps.sh")
file(GLOB sundials_stamp "${GAIT_SUNDIALS_ROOT}/built-from-*")
if(sundials_stamp AND EXISTS "${GAIT_SUNDIALS_ROOT}/lib/libsundials_cvodes.a")
  set(SUNDIALS_INCLUDE_DIR "${GAIT_SUNDIALS_ROOT}/include")
  set(SUNDIALS_LIBS "${GAIT_SUNDIALS_ROOT}/lib/libsundials_cvodes.a")
  message(STATUS "SUNDIALS: the optimised CVODES in ${GAIT_SUNDIALS_ROOT}")
  # Installed with the runtime (cmake/install.cmake), and linked from there by its package.
  set(GAIT_SUNDIALS_INSTALL_INCLUDE include/gaitgen/sundials)
  set(GAIT_SUNDIALS_INSTALL_LIBS "\${_IMPORT_PREFIX}/lib/gaitgen/libsundials_cvodes.a")
else()
  find_path(SUNDIALS_INCLUDE_DIR cvodes/cvodes.h REQUIRED)
  foreach(lib cvodes nvecserial sunmatrixdense sunlinsoldense)
    find_library(SUNDIALS_${lib}_LIB sundials_${lib} REQUIRED)
    list(APPEND SUNDIALS_LIBS ${SUNDIALS_${lib}_LIB})
  endforeach()
  message(STATUS "SUNDIALS: the installed libraries (unoptimised; scripts/install_deps.sh builds a faster CVODES)")
  set(GAIT_SUNDIALS_INSTALL_INCLUDE ${SUNDIALS_INCLUDE_DIR})
  set(GAIT_SUNDIALS_INSTALL_LIBS ${SUNDIALS_LIBS})
endif()

add_subdirectory(generator)   # the code generator (GiNaC) and the model descriptions it reads
add_subdirectory(runtime)     # simulation library: coupling, constraints, forces, CVODE, analyses
add_subdirectory(apps)        # command-line programs users run
enable_testing()
# The Python module (python/): built when pybind11 and the Python headers are installed
# (scripts/install_deps.sh installs them); without them its tests report themselves skipped.
# Debian's interpreter, whose numpy, pytest and matplotlib the install script installs (not another
# python3 that may come first on PATH).
# -DPython_EXECUTABLE=v/bin/python (a virtual environment's, say) is taken as Python3_EXECUTABLE.
if(DEFINED Python_EXECUTABLE AND NOT DEFINED Python3_EXECUTABLE)
  set(Python3_EXECUTABLE ${Python_EXECUTABLE})
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development)
find_package(pybind11 CONFIG QUIET)
if(pybind11_FOUND AND Python3_Development_FOUND AND NOT GAIT_SANITIZE)
  add_subdirectory(python)
else()
  add_test(NAME Python.Tests COMMAND sh -c "echo 'skipped: the Python module is not built (needs pybind11-dev, python3-dev; not in the sanitizer build)'; exit 77")
  set_tests_properties(Python.Tests PROPERTIES SKIP_RETURN_CODE 77)
endif()
add_subdirectory(tests)
option(GAIT_BENCH "Build the Google Benchmark binaries in bench/" ON)
if(GAIT_BENCH)
  add_subdirectory(bench)
endif()

option(GAIT_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang; scripts/fuzz.sh)" OFF)
if(GAIT_FUZZ)
  add_subdirectory(fuzz)
endif()

# The MuJoCo comparison is built only when Debian's libmujoco-dev is installed (scripts/
# install_deps.sh installs it). Its agreement check (M, h + N and the points against MuJoCo on
# 1000 random states, read from the committed models/coupled.mjcf.xml) is a ctest test; without
# MuJoCo, or without the benchmarks (the sanitizer build), the test reports itself skipped.
find_library(MUJOCO_LIB mujoco)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
if(GAIT_BENCH AND MUJOCO_LIB AND MUJOCO_INCLUDE_DIR)
  add_subdirectory(bench/mujoco)
  add_test(NAME MuJoCo.AgreesWithTheGeneratedKernels COMMAND bench_mujoco --check)
else()
  add_test(NAME MuJoCo.AgreesWithTheGeneratedKernels
           COMMAND sh -c "echo 'skipped: bench_mujoco is not built (needs libmujoco-dev and GAIT_BENCH=ON)'; exit 77")
  set_tests_properties(MuJoCo.AgreesWithTheGeneratedKernels PROPERTIES SKIP_RETURN_CODE 77)
endif()

include(cmake/install.cmake)  # cmake --install build --prefix P (README "Installation")
