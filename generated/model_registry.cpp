// ===========================================================================================
// GENERATED FILE - DO NOT EDIT. Produced by gaitgen (generator/) from generator/emit_cpp.cpp (the list of models generated together).
// Regenerate with `cmake --build build --target regen`; tests/test_generator_output.cpp fails
// when this copy is stale.
// ===========================================================================================
#include <cstring>

#include "model_descriptor.hpp"
#include "double_pendulum.hpp"
#include "free_rod.hpp"
#include "moving_pivot_pendulum.hpp"
#include "moving_pivot_rod.hpp"
#include "healthy.hpp"
#include "prosthesis.hpp"
#include "prosthesis_single_axis.hpp"
#include "coupled.hpp"

namespace gait_generated {

const ModelDescriptor* const all_models[] = {&double_pendulum::descriptor, &free_rod::descriptor, &moving_pivot_pendulum::descriptor, &moving_pivot_rod::descriptor, &healthy::descriptor, &prosthesis::descriptor, &prosthesis_single_axis::descriptor, &coupled::descriptor};
const int n_models = 8;

const ModelDescriptor* find_model(const char* name) {
  for (const ModelDescriptor* m : all_models)
    if (std::strcmp(m->name, name) == 0) return m;
  return nullptr;
}

}  // namespace gait_generated
