// A model description compiled and loaded at run time (--model PATH.yaml of the apps,
// model="PATH.yaml" in Python), as MuJoCo loads a model file and CasADi a generated library:
//   1. the generator runs in-process (generator/: parse, derive, emit) into a scratch folder;
//   2. the kernels are compiled into a shared object with the toolchain and optimisation flags
//      the project's built-in kernels were compiled with (so its results are bit-identical to the
//      same description built in);
//   3. the object is cached under <cache>/<key>/model.so, key = a hash of the description, the
//      emitted sources (which carry the generator's version), the compiler and the flags, and
//      loaded with dlopen. A second run with the same description compiles nothing.
// The cache folder is set_model_cache_dir's (the apps' --cache), else $GAIT_MODEL_CACHE, else
// $XDG_CACHE_HOME/gaitgen, else ~/.cache/gaitgen. A build is written to a scratch folder and
// renamed into place, under a lock (flock on <cache>/<key>.lock), so an interrupted compile leaves
// nothing half-written and two concurrent runs compile it once.
#pragma once
#include <string>

#include "model_descriptor.hpp"

namespace gait {

// True for a --model value that names a description file (ends in .yaml or .yml) rather than a
// built-in model.
bool is_description_path(const std::string& model);

// The descriptor of the description at `path`, generated, compiled (or taken from the cache) and
// loaded once per process; it stays loaded until the process ends. ParameterError on failure,
// naming the file and line of a description error, the compiler's first error and the kept
// sources, a missing compiler (and how to install one), or a loaded object of another
// descriptor layout (gait_generated::kDescriptorAbi) or without the expected symbols.
const gait_generated::ModelDescriptor& load_model_description(const std::string& path);

void set_model_cache_dir(const std::string& dir);  // empty: the default above
std::string model_cache_dir();

// The compile command a loaded model is built with (for reports and the benchmark's comparison).
std::string model_compile_command();

}  // namespace gait
