// libFuzzer target for the model-description parser: the input bytes are a
// models/*.yaml text. parse_description must either return a Description or throw an exception
// derived from std::exception (DescriptionError for every documented problem); when it parses,
// the derivation runs too (derive may throw DescriptionError for non-physical bodies). Crashes,
// sanitizer reports, leaks and hangs are findings. `compose` resolves against the bundled models/
// folder (GAIT_FUZZ_MODELS_DIR), so the coupled.yaml seed composes the real parts.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "generator/derivation.hpp"
#include "generator/description.hpp"

#ifndef GAIT_FUZZ_MODELS_DIR
#define GAIT_FUZZ_MODELS_DIR "models"
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 64 * 1024) return -1;  // descriptions are a few kB; keep executions fast
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const gaitgen::Description d = gaitgen::parse_description(text, "fuzz.yaml", GAIT_FUZZ_MODELS_DIR);
    (void)gaitgen::derive(d);
  } catch (const std::exception&) {
    // documented rejection: fine
  }
  return 0;
}
