# The runtime library: every runtime/*.cpp is one stage of the pipeline (see README "Architecture").
file(GLOB runtime_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gait_runtime STATIC ${runtime_sources})
target_include_directories(gait_runtime PUBLIC ${CMAKE_SOURCE_DIR})
target_include_directories(gait_runtime SYSTEM PUBLIC ${SUNDIALS_INCLUDE_DIR})
target_link_libraries(gait_runtime PUBLIC gait_generated Eigen3::Eigen Ceres::ceres yaml-cpp
  nlohmann_json::nlohmann_json Threads::Threads Pagmo::pagmo ${SUNDIALS_LIBS})
target_compile_definitions(gait_runtime PUBLIC GAIT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
