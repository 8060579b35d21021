# Google Benchmark binaries, one per bench/bench_*.cpp. Built by default, never run by ctest.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE gait_runtime gaitgen_core benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE GAIT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")  # committed states of docs/results
endforeach()
if(TARGET bench_kernels)
  target_link_libraries(bench_kernels PRIVATE gait_generated_folded)
endif()
