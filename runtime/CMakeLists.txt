# The runtime in layers (README "Architecture"): each folder is one static library, and each layer
# links only the layers below it, so a dependency runs one way:
#
#   support       parameters and parameter folders, files, CSV metadata, interrupts, the parallel
#                 map, MPI distribution, resumable results and the evaluation journal
#   mechanics     the assembled multibody system (Eq. 15), force elements, the constrained
#                 dynamics, the assembly of a closed mechanism, kernel evaluation
#   integration   CVODE(S): the simulator, its linear solver and vector arithmetic
#   signals       measured gait records, periodic (Fourier) signals, period detection
#   control       the Matsuoka CPG and its joint drive
#   numerics      fixed points, particle swarm, CMA-ES, NSGA-II and Pareto utilities
#   prosthesis    the driven prosthesis (section 3.2): experiment, knee fit, period sweeps
#   walker        the coupled walker (section 3.3): Eq. (18), Poincare maps, stability, quality, search
#   design        design by simulation: the prosthesis settings that make a subject walk best
#   presentation  figures (gnuplot), stick figures, the animation page, OpenSim files
#   interface     the programs' command line (CLI11): its conventions, the options several apps
#                 share, exit statuses and error reporting
#
# tests/test_layers.cpp checks every runtime file's includes against this order, and that the apps
# and the Python module include runtime headers only.
# gait_runtime is all of them, for the apps, tests, benchmarks and the Python module.
set(GAIT_RUNTIME_LAYERS support mechanics integration signals control numerics prosthesis walker design presentation interface CACHE INTERNAL "")
set(gait_layer_deps_support)
set(gait_layer_deps_mechanics gait_support)
set(gait_layer_deps_integration gait_mechanics)
set(gait_layer_deps_signals gait_support)
set(gait_layer_deps_control gait_mechanics)
set(gait_layer_deps_numerics gait_support)
set(gait_layer_deps_prosthesis gait_integration gait_signals gait_numerics)
set(gait_layer_deps_walker gait_integration gait_signals gait_control gait_numerics)
set(gait_layer_deps_design gait_walker)
set(gait_layer_deps_presentation gait_design gait_prosthesis)
set(gait_layer_deps_interface gait_presentation CLI11::CLI11)
foreach(layer ${GAIT_RUNTIME_LAYERS})
  file(GLOB layer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  add_library(gait_${layer} STATIC ${layer_sources})
  target_include_directories(gait_${layer} PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}> $<INSTALL_INTERFACE:include/gaitgen>)
  target_link_libraries(gait_${layer} PUBLIC ${gait_layer_deps_${layer}})
endforeach()
target_link_libraries(gait_support PUBLIC gait_generated Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json Threads::Threads)
# No path is compiled in: the runtime finds params/, data/ and models/ from its program's location
# (runtime/support/shared_files.hpp), through the build tree's share/gaitgen link made here or an
# install prefix's share/gaitgen.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share)
file(CREATE_LINK ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/share/gaitgen SYMBOLIC)
if(MPI_CXX_FOUND)
  target_link_libraries(gait_support PUBLIC MPI::MPI_CXX)
  target_compile_definitions(gait_support PUBLIC GAIT_WITH_MPI)
endif()
# A description loaded at run time (mechanics/model_loading.cpp) runs the generator in-process and
# is compiled with this build's compiler and the built-in kernels' flags (generator/CMakeLists.txt),
# so that its results are those of the same description built in.
target_link_libraries(gait_mechanics PRIVATE gaitgen_core ${CMAKE_DL_LIBS})
string(TOUPPER "${CMAKE_BUILD_TYPE}" gait_build_type)
string(REPLACE ";" " " gait_kernel_flags "${GAIT_KERNEL_FLAGS}")
set(gait_loaded_kernel_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${gait_build_type}} ${gait_kernel_flags} -ffp-contract=off -std=gnu++17")
if(GAIT_SANITIZE)
  string(APPEND gait_loaded_kernel_flags " -DGAIT_NO_KERNEL_CLONES")
endif()
string(STRIP "${gait_loaded_kernel_flags}" gait_loaded_kernel_flags)
set_source_files_properties(mechanics/model_loading.cpp PROPERTIES COMPILE_DEFINITIONS
  "GAIT_KERNEL_CXX=\"${CMAKE_CXX_COMPILER}\";GAIT_KERNEL_CXXFLAGS=\"${gait_loaded_kernel_flags}\"")
target_include_directories(gait_integration SYSTEM PUBLIC $<BUILD_INTERFACE:${SUNDIALS_INCLUDE_DIR}>
                           $<INSTALL_INTERFACE:${GAIT_SUNDIALS_INSTALL_INCLUDE}>)
target_link_libraries(gait_integration PUBLIC "$<BUILD_INTERFACE:${SUNDIALS_LIBS}>" "$<INSTALL_INTERFACE:${GAIT_SUNDIALS_INSTALL_LIBS}>")
target_link_libraries(gait_numerics PUBLIC Ceres::ceres Pagmo::pagmo)
target_link_libraries(gait_prosthesis PUBLIC Ceres::ceres)
# pagmo's cmaes holds Eigen vectors that libpagmo allocates with plain malloc (Debian's build:
# glibc x86-64, EIGEN_MALLOC_ALREADY_ALIGNED = 1) and this file's inlined destructor frees. Eigen
# turns that setting off under AddressSanitizer (__SANITIZE_ADDRESS__), which would free them as
# "handmade aligned" blocks; the file that owns the cmaes object keeps libpagmo's setting.
set_source_files_properties(numerics/cmaes_search.cpp PROPERTIES COMPILE_DEFINITIONS EIGEN_MALLOC_ALREADY_ALIGNED=1)

# The files with GAIT_ISA_CLONES loops (runtime/support/isa_clones.hpp): no multiply-add contraction
# in their AVX2 and AVX-512 clones, so that they round as the baseline does.
set_source_files_properties(integration/fast_nvector.cpp integration/eigen_linear_solver.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

add_library(gait_runtime INTERFACE)
target_link_libraries(gait_runtime INTERFACE gait_interface)
