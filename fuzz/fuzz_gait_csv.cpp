// libFuzzer target for the gait CSV reader: the input bytes are written to a temporary
// file and read with gait::load_gait_csv; when the record loads, a cycle is cut out at fixed
// times (inside the record when possible) with gait::extract_cycle. Every rejection must be an
// exception derived from std::exception (DataError, ParameterError); crashes, sanitizer reports
// and hangs are findings.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "runtime/signals/gait_data.hpp"

namespace {

const std::string& temp_path() {
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir && *dir ? dir : "/tmp") + "/fuzz_gait_csv." + std::to_string(getpid()) + ".csv";
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 256 * 1024) return -1;
  const std::string& path = temp_path();
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    if (size) std::fwrite(data, 1, size, f);
    std::fclose(f);
  } else {
    std::abort();  // cannot write the temp file: not a finding in the reader, but stop loudly
  }
  try {
    const gait::GaitRecord record = gait::load_gait_csv(path);
    const std::vector<double>& t = record.t();
    // Fixed times: the README's cycle 2, then a cycle spanning the record's own samples.
    try {
      (void)gait::extract_cycle(record, 1.4036, 2.5917);
    } catch (const std::exception&) {
    }
    if (!t.empty()) (void)gait::extract_cycle(record, t.front(), t.back());
  } catch (const std::exception&) {
    // documented rejection: fine
  }
  std::remove(path.c_str());
  return 0;
}
