#include "runtime/support/shared_files.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "runtime/support/parameters.hpp"

namespace fs = std::filesystem;

namespace gait {

namespace {

// The files this code runs from: the shared object that holds it (the Python module) and the
// program. dladdr names the program as it was started (possibly relative), /proc/self/exe absolutely.
std::vector<fs::path> own_binaries() {
  std::vector<fs::path> out;
  std::error_code ec;
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&own_binaries), &info) && info.dli_fname && *info.dli_fname) {
    const fs::path p = fs::weakly_canonical(info.dli_fname, ec);
    if (!ec) out.push_back(p);
  }
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) out.push_back(exe);
  return out;
}

std::string find_share_dir() {
  if (const char* env = std::getenv("GAIT_SHARE_DIR"); env && *env) {
    std::error_code ec;
    if (!fs::is_directory(fs::path(env) / "params", ec))
      throw ParameterError(std::string("GAIT_SHARE_DIR = ") + env + ": no params/ folder there");
    return fs::weakly_canonical(env).string();
  }
  std::string searched;
  for (const fs::path& binary : own_binaries()) {
    for (fs::path dir = binary.parent_path(); !dir.empty(); dir = dir.parent_path()) {
      const fs::path candidate = dir / "share" / "gaitgen";
      std::error_code ec;
      if (fs::is_directory(candidate / "params", ec)) return fs::weakly_canonical(candidate).string();
      if (dir == dir.root_path()) break;
    }
    searched += (searched.empty() ? "" : ", ") + binary.parent_path().string();
  }
  throw ParameterError("cannot find the project's shared files (share/gaitgen/params) above " + searched +
                       ": run the programs from their build tree or install prefix (cmake --install build "
                       "--prefix P), or set GAIT_SHARE_DIR to a folder holding params/, data/ and models/");
}

}  // namespace

const std::string& share_dir() {
  static const std::string dir = find_share_dir();
  return dir;
}

std::string shared_file(const std::string& relative) { return (fs::path(share_dir()) / relative).string(); }

std::string display_path(const std::string& path) {
  if (path.empty()) return path;
  std::error_code ec;
  const fs::path file = fs::weakly_canonical(path, ec);
  if (ec) return path;
  std::string share;
  try {
    share = share_dir();
  } catch (const ParameterError&) {
    return path;  // no shared folder: nothing to be relative to
  }
  const fs::path relative = file.lexically_relative(share);
  if (relative.empty() || *relative.begin() == "..") return path;
  return relative.string();
}

}  // namespace gait
