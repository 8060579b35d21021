#include "runtime/mechanics/model_loading.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "derivation.hpp"
#include "description.hpp"
#include "emit_cpp.hpp"
#include "runtime/support/parameters.hpp"
#include "runtime/support/resumable_results.hpp"

namespace fs = std::filesystem;
using gait_generated::ModelDescriptor;

namespace gait {

namespace {

// The toolchain and flags of the built-in kernels (runtime/CMakeLists.txt passes them).
constexpr const char* kCompiler = GAIT_KERNEL_CXX;
constexpr const char* kKernelFlags = GAIT_KERNEL_CXXFLAGS;

std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}
std::map<std::string, const ModelDescriptor*>& registry() {  // by canonical path; objects stay loaded
  static std::map<std::string, const ModelDescriptor*> r;
  return r;
}
std::string& cache_override() {
  static std::string dir;
  return dir;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The compiler to run: the build's, or a c++ on PATH when that one is not on this machine.
std::string compiler() {
  const auto missing = [](const std::string& which) {
    return ParameterError("no C++ compiler on this machine (" + which +
                          "): a model description is compiled into a shared object at run time; install one "
                          "(Debian: apt-get install g++), or set GAIT_MODEL_CXX to a compiler");
  };
  if (const char* env = std::getenv("GAIT_MODEL_CXX"); env && *env) {
    if (::access(env, X_OK) != 0) throw missing(std::string("GAIT_MODEL_CXX = ") + env + " is not an executable");
    return env;
  }
  std::error_code ec;
  if (fs::exists(kCompiler, ec)) return kCompiler;
  if (const char* path = std::getenv("PATH")) {
    std::stringstream dirs(path);
    for (std::string dir; std::getline(dirs, dir, ':');)
      for (const char* name : {"c++", "g++"})
        if (!dir.empty() && ::access((fs::path(dir) / name).c_str(), X_OK) == 0) return (fs::path(dir) / name).string();
  }
  throw missing(std::string("the build's was ") + kCompiler + ", and PATH has no c++ or g++");
}

// Runs the generator on `path` into `dir`: the model's sources, the shared headers and the entry
// points of the loaded object. Returns the model's name.
std::string generate(const std::string& path, const fs::path& dir) {
  gaitgen::Derived derived = [&] {
    try {
      return gaitgen::derive(gaitgen::load_description(path));
    } catch (const gaitgen::DescriptionError& e) {
      throw ParameterError(std::string("--model ") + path + ": " + e.what());
    }
  }();
  const gaitgen::ModelReport report = gaitgen::emit_model(derived, dir.string(), gaitgen::EmitOptions{});
  gaitgen::emit_shared({report.model}, dir.string());
  std::ofstream entry(dir / "gaitgen_entry.cpp");
  entry << "// The entry points of a model loaded at run time (runtime/mechanics/model_loading.hpp).\n"
        << "#include \"" << report.model << ".hpp\"\n"
        << "extern \"C\" __attribute__((visibility(\"default\"))) int gaitgen_descriptor_abi() {\n"
        << "  return gait_generated::kDescriptorAbi;\n}\n"
        << "extern \"C\" __attribute__((visibility(\"default\"))) const gait_generated::ModelDescriptor* gaitgen_model() {\n"
        << "  return &gait_generated::" << report.model << "::descriptor;\n}\n";
  if (!entry) throw ParameterError("cannot write " + (dir / "gaitgen_entry.cpp").string());
  return report.model;
}

std::string compile_line(const std::string& cxx, const fs::path& dir, const std::string& model, const fs::path& object) {
  return quoted(cxx) + " " + kKernelFlags + " -fPIC -shared -fvisibility=hidden -Wl,-Bsymbolic -I" + quoted(dir.string()) +
         " -o " + quoted(object.string()) + " " + quoted((dir / (model + ".cpp")).string()) + " " +
         quoted((dir / "gaitgen_entry.cpp").string());
}

// The first line of the compiler's output that reports an error (else its first line).
std::string first_error(const std::string& log) {
  std::stringstream lines(log);
  std::string first, line;
  while (std::getline(lines, line)) {
    if (first.empty()) first = line;
    if (line.find("error") != std::string::npos) return line;
  }
  return first;
}

// An exclusive lock on <cache>/<key>.lock for the life of this object.
class CacheLock {
 public:
  explicit CacheLock(const fs::path& file) : fd_(::open(file.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644)) {
    if (fd_ < 0 || ::flock(fd_, LOCK_EX) != 0) throw ParameterError("cannot lock " + file.string() + " (the model cache)");
  }
  ~CacheLock() { ::close(fd_); }  // closing releases the lock
  CacheLock(const CacheLock&) = delete;
  CacheLock& operator=(const CacheLock&) = delete;

 private:
  int fd_;
};

const ModelDescriptor* open_object(const fs::path& object) {
  void* handle = ::dlopen(object.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw ParameterError("cannot load the compiled model " + object.string() + ": " + ::dlerror());
  using AbiFn = int (*)();
  using ModelFn = const ModelDescriptor* (*)();
  const auto abi = reinterpret_cast<AbiFn>(::dlsym(handle, "gaitgen_descriptor_abi"));
  const auto model = reinterpret_cast<ModelFn>(::dlsym(handle, "gaitgen_model"));
  if (!abi || !model)
    throw ParameterError(object.string() + " is not a compiled gaitgen model: it lacks " +
                         (!abi ? "gaitgen_descriptor_abi" : "gaitgen_model"));
  if (abi() != gait_generated::kDescriptorAbi)
    throw ParameterError(object.string() + " was compiled for descriptor layout " + std::to_string(abi()) +
                         ", this program reads layout " + std::to_string(gait_generated::kDescriptorAbi) +
                         ": delete it (it is in the model cache) and rerun");
  return model();
}

const ModelDescriptor* build_or_reuse(const std::string& path) {
  const fs::path cache = model_cache_dir();
  std::error_code ec;
  fs::create_directories(cache, ec);
  if (ec) throw ParameterError("cannot create the model cache " + cache.string() + ": " + ec.message());
  static std::atomic<int> counter{0};
  const fs::path scratch = cache / ("tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++));
  fs::remove_all(scratch, ec);
  fs::create_directories(scratch);
  struct Cleanup {
    fs::path dir;
    ~Cleanup() {
      std::error_code e;
      fs::remove_all(dir, e);
    }
  } cleanup{scratch};

  const std::string model = generate(path, scratch);
  const std::string cxx = compiler();
  std::string key_text = std::string(kKernelFlags) + "\n" + cxx + "\n" + read_text(path);
  for (const char* file : {"model_descriptor.hpp", "trig_batch.hpp", "gaitgen_entry.cpp"}) key_text += read_text(scratch / file);
  key_text += read_text(scratch / (model + ".hpp")) + read_text(scratch / (model + ".cpp"));
  const std::string key = model + "-" + fingerprint_hash(key_text);
  const fs::path entry = cache / key, object = entry / "model.so";

  const CacheLock lock(cache / (key + ".lock"));
  if (!fs::exists(object)) {
    std::fprintf(stderr, "gaitgen: compiling %s (model %s) into %s\n", path.c_str(), model.c_str(), entry.c_str());
    const fs::path built = scratch / "model.so";
    const std::string command = compile_line(cxx, scratch, model, built) + " > " + quoted((scratch / "compile.log").string()) + " 2>&1";
    const int status = std::system(command.c_str());
    if (status != 0 || !fs::exists(built)) {
      const fs::path kept = cache / (key + ".failed");
      fs::remove_all(kept, ec);
      fs::rename(scratch, kept, ec);
      const fs::path sources = ec ? scratch : kept;
      throw ParameterError("--model " + path + ": the compiler failed: " + first_error(read_text(sources / "compile.log")) +
                           " (sources and log kept in " + sources.string() + ")");
    }
    fs::rename(scratch, entry);  // the complete folder appears at once
  }
  return open_object(object);
}

}  // namespace

bool is_description_path(const std::string& model) {
  const std::string ext = fs::path(model).extension().string();
  return ext == ".yaml" || ext == ".yml";
}

void set_model_cache_dir(const std::string& dir) { cache_override() = dir; }

std::string model_cache_dir() {
  if (!cache_override().empty()) return cache_override();
  if (const char* env = std::getenv("GAIT_MODEL_CACHE"); env && *env) return env;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return (fs::path(xdg) / "gaitgen").string();
  if (const char* home = std::getenv("HOME"); home && *home) return (fs::path(home) / ".cache" / "gaitgen").string();
  return (fs::temp_directory_path() / "gaitgen-cache").string();
}

std::string model_compile_command() { return std::string(kCompiler) + " " + kKernelFlags; }

const ModelDescriptor& load_model_description(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw ParameterError("--model " + path + ": no such description file");
  const std::string canonical = fs::canonical(path).string();
  const std::lock_guard<std::mutex> guard(registry_mutex());
  const ModelDescriptor*& d = registry()[canonical];
  if (!d) d = build_or_reuse(path);
  return *d;
}

}  // namespace gait
