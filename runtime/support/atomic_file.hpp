// Atomic output: results are written to "<path>.tmp.<pid>" and renamed over <path> only when
// complete, so an interrupted or failed run never leaves a truncated file behind. Under MPI, the
// ranks other than 0 write nothing (runtime/support/distributed.hpp): every output of the project goes
// through this class or through the figures (runtime/presentation/plot.hpp), which do the same.
#pragma once
#include <fstream>
#include <string>

namespace gait {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();  // discards the temporary file unless commit() was called
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  // Flushes, checks the stream and renames onto the target. Throws std::runtime_error on failure.
  void commit();

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
  bool discard_ = false;  // not the output process: nothing is written
};

// Writes `content` to `path` atomically.
void write_file_atomic(const std::string& path, const std::string& content);

// Creates the directory (and parents) if needed; throws with the path on failure.
void ensure_directory(const std::string& dir);

}  // namespace gait
