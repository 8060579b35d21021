# One GoogleTest executable per tests/test_*.cpp.
include(GoogleTest)
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${test_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE gait_runtime gaitgen_core GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    GAIT_BINARY_DIR="${CMAKE_BINARY_DIR}" GAIT_GENERATED_DIR="${GAIT_GENERATED_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
if(TARGET test_generator_models)
  target_link_libraries(test_generator_models PRIVATE gait_generated_folded)
endif()

# The README's ten-minute tour, every command run against this build (scripts/check_tour.sh).
add_test(NAME Readme.TourCommandsRun COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/check_tour.sh ${CMAKE_BINARY_DIR})
set_tests_properties(Readme.TourCommandsRun PROPERTIES TIMEOUT 900)
