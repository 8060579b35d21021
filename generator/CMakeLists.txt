# The generator: reads a multibody description (models/*.yaml), derives the dynamics with GiNaC
# and emits flat C++ kernels. The build regenerates the kernels into ${CMAKE_BINARY_DIR}/generated
# and compiles those; the copies checked in under generated/ are for reading and diffing, and
# tests/test_generator_output.cpp fails when they are stale (`cmake --build build --target regen`
# refreshes them).
add_library(gaitgen_core STATIC description.cpp derivation.cpp cse.cpp emit_cpp.cpp)
target_include_directories(gaitgen_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(gaitgen_core PUBLIC PkgConfig::GINAC yaml-cpp)

add_executable(gaitgen main.cpp)
target_link_libraries(gaitgen PRIVATE gaitgen_core CLI11::CLI11)
target_include_directories(gaitgen PRIVATE ${CMAKE_SOURCE_DIR})  # runtime/interface/command_line.hpp (header-only)

set(GAIT_MODELS double_pendulum free_rod moving_pivot_pendulum moving_pivot_rod healthy prosthesis prosthesis_single_axis coupled CACHE INTERNAL "")
set(GAIT_MODEL_DIR ${CMAKE_SOURCE_DIR}/models CACHE INTERNAL "")
set(GAIT_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated CACHE INTERNAL "")
file(GLOB GAIT_MODEL_FILES ${GAIT_MODEL_DIR}/*.yaml)

set(generated_sources ${GAIT_GENERATED_DIR}/model_descriptor.hpp ${GAIT_GENERATED_DIR}/trig_batch.hpp
                      ${GAIT_GENERATED_DIR}/model_registry.cpp)
foreach(m ${GAIT_MODELS})
  list(APPEND generated_sources ${GAIT_GENERATED_DIR}/${m}.hpp ${GAIT_GENERATED_DIR}/${m}.cpp)
  list(APPEND model_args ${GAIT_MODEL_DIR}/${m}.yaml)
endforeach()
add_custom_command(
  OUTPUT ${generated_sources}
  COMMAND ${CMAKE_COMMAND} -E env LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/.ci/lsan.supp
          $<TARGET_FILE:gaitgen> --out ${GAIT_GENERATED_DIR} ${model_args}
  DEPENDS gaitgen ${GAIT_MODEL_FILES}
  COMMENT "Deriving the dynamics and emitting kernels into ${GAIT_GENERATED_DIR}")
add_library(gait_generated STATIC ${generated_sources})
target_include_directories(gait_generated PUBLIC $<BUILD_INTERFACE:${GAIT_GENERATED_DIR}> $<INSTALL_INTERFACE:include/gaitgen/generated>)
# Compiler flags of the generated kernels (README "Performance": the measured effect of -march).
set(GAIT_KERNEL_FLAGS "-O3" CACHE STRING "compile options of the generated kernels, e.g. -O3;-march=native")
target_compile_options(gait_generated PRIVATE ${GAIT_KERNEL_FLAGS})
# No fused multiply-adds in the kernels: their x86-64-v3 and baseline clones (trig_batch.hpp,
# GAIT_KERNEL) then compute the same bits, and so does every machine.
target_compile_options(gait_generated PRIVATE -ffp-contract=off)
# The one warning the kernels' form makes unavoidable (CMakeLists.txt): unused arguments of the
# common kernel signature.
target_compile_options(gait_generated PRIVATE -Wno-unused-parameter)

# Refresh the checked-in copies in the source tree.
add_custom_target(regen
  COMMAND gaitgen --out ${CMAKE_SOURCE_DIR}/generated ${model_args}
  DEPENDS gaitgen ${GAIT_MODEL_FILES}
  COMMENT "Refreshing generated/ in the source tree")

# The same models with every parameter folded to its default value (gaitgen --fold-parameters),
# namespaces gait_generated::<model>_folded. tests/test_generator_models.cpp checks that they agree
# with the parametrised kernels; bench/bench_kernels.cpp compares their speed. Only the model
# sources are compiled: the run's own model_descriptor.hpp and trig_batch.hpp (identical to the
# ones in ${GAIT_GENERATED_DIR}) and model_registry.cpp (which would define all_models a second time)
# are deleted, so the folded headers include the descriptor of gait_generated.
set(GAIT_FOLDED_MODELS prosthesis coupled CACHE INTERNAL "")
set(GAIT_GENERATED_FOLDED_DIR ${CMAKE_BINARY_DIR}/generated_folded CACHE INTERNAL "")
set(folded_sources)
set(folded_args)
foreach(m ${GAIT_FOLDED_MODELS})
  list(APPEND folded_sources ${GAIT_GENERATED_FOLDED_DIR}/${m}_folded.hpp ${GAIT_GENERATED_FOLDED_DIR}/${m}_folded.cpp)
  list(APPEND folded_args ${GAIT_MODEL_DIR}/${m}.yaml)
endforeach()
add_custom_command(
  OUTPUT ${folded_sources}
  COMMAND ${CMAKE_COMMAND} -E env LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/.ci/lsan.supp
          $<TARGET_FILE:gaitgen> -q --fold-parameters --name-suffix _folded --out ${GAIT_GENERATED_FOLDED_DIR} ${folded_args}
  COMMAND ${CMAKE_COMMAND} -E remove ${GAIT_GENERATED_FOLDED_DIR}/model_descriptor.hpp
          ${GAIT_GENERATED_FOLDED_DIR}/trig_batch.hpp ${GAIT_GENERATED_FOLDED_DIR}/model_registry.cpp
  DEPENDS gaitgen ${GAIT_MODEL_FILES}
  COMMENT "Emitting parameter-folded kernels into ${GAIT_GENERATED_FOLDED_DIR}")
add_library(gait_generated_folded STATIC ${folded_sources})
target_include_directories(gait_generated_folded PUBLIC ${GAIT_GENERATED_FOLDED_DIR})
target_link_libraries(gait_generated_folded PUBLIC gait_generated)
target_compile_options(gait_generated_folded PRIVATE ${GAIT_KERNEL_FLAGS} -ffp-contract=off -Wno-unused-parameter)
