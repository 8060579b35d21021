# One executable per apps/*.cpp, named after the file. The external headers every app parses
# (CLI11, nlohmann::json, Eigen) are precompiled once, by the first app, and the others reuse that
# header: they were a third of each app's compile time, in both of CI's builds.
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(pch_owner "")
foreach(src ${app_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE gait_runtime CLI11::CLI11)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  if(NOT pch_owner)
    target_precompile_headers(${name} PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <Eigen/Dense> <string> <vector> <map>
                              <functional> <memory> <sstream> <fstream> <cmath>)
    set(pch_owner ${name})
  else()
    target_precompile_headers(${name} REUSE_FROM ${pch_owner})
  endif()
endforeach()
