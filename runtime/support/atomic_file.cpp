#include "runtime/support/atomic_file.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "runtime/support/distributed.hpp"

namespace gait {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  if (!is_output_process()) {
    // Under MPI only rank 0 writes (runtime/support/distributed.hpp): this rank's stream stays closed and
    // swallows what is written to it.
    discard_ = true;
    return;
  }
  tmp_ = path_ + ".tmp." + std::to_string(::getpid());
  out_.open(tmp_, std::ios::out | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot open '" + tmp_ + "' for writing");
  out_.precision(17);
}

AtomicFile::~AtomicFile() {
  if (!committed_ && !discard_) {
    out_.close();
    std::remove(tmp_.c_str());
  }
}

void AtomicFile::commit() {
  if (discard_) return;
  out_.flush();
  if (!out_) throw std::runtime_error("write error on '" + tmp_ + "'");
  out_.close();
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0)
    throw std::runtime_error("cannot rename '" + tmp_ + "' to '" + path_ + "'");
  committed_ = true;
}

void write_file_atomic(const std::string& path, const std::string& content) {
  AtomicFile f(path);
  f.stream() << content;
  f.commit();
}

void ensure_directory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create directory '" + dir + "': " + ec.message());
}

}  // namespace gait
