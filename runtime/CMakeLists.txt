# The runtime library: every runtime/*.cpp is one stage of the pipeline (see README "Architecture").
file(GLOB runtime_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gait_runtime STATIC ${runtime_sources})
target_include_directories(gait_runtime PUBLIC ${CMAKE_SOURCE_DIR})
target_include_directories(gait_runtime SYSTEM PUBLIC ${SUNDIALS_INCLUDE_DIR})
target_link_libraries(gait_runtime PUBLIC gait_generated Eigen3::Eigen Ceres::ceres yaml-cpp
  nlohmann_json::nlohmann_json Threads::Threads Pagmo::pagmo ${SUNDIALS_LIBS})
target_compile_definitions(gait_runtime PUBLIC GAIT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(MPI_CXX_FOUND)
  target_link_libraries(gait_runtime PUBLIC MPI::MPI_CXX)
  target_compile_definitions(gait_runtime PUBLIC GAIT_WITH_MPI)
endif()
# pagmo's cmaes holds Eigen vectors that libpagmo allocates with plain malloc (Debian's build:
# glibc x86-64, EIGEN_MALLOC_ALREADY_ALIGNED = 1) and this file's inlined destructor frees. Eigen
# turns that setting off under AddressSanitizer (__SANITIZE_ADDRESS__), which would free them as
# "handmade aligned" blocks; the file that owns the cmaes object keeps libpagmo's setting.
set_source_files_properties(cmaes_search.cpp PROPERTIES COMPILE_DEFINITIONS EIGEN_MALLOC_ALREADY_ALIGNED=1)
