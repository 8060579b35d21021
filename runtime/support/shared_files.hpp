// Where the project's shared files are found at run time: the parameter folder (params/), the
// bundled records (data/), the model descriptions (models/) and what the named gaits refer to.
// Nothing is compiled in: the folder is found from the program's own location, so a build tree
// and an installed (or moved) prefix both work.
//
// The shared folder is <prefix>/share/gaitgen, where <prefix> is the nearest ancestor of the
// binary holding this code (a program, or the Python module) that has share/gaitgen/params:
//   build tree        build/apps/walk, build/python/gaitgen*.so -> build/share/gaitgen, a link
//                     to the source tree that CMake makes at configure time;
//   installed         P/bin/walk, P/lib/python3.x/site-packages/gaitgen*.so -> P/share/gaitgen
//                     (cmake --install build --prefix P; the prefix may be moved afterwards).
// $GAIT_SHARE_DIR, when set, is used instead (for programs of one's own that link the runtime
// and live elsewhere).
#pragma once
#include <string>

namespace gait {

// The shared folder (absolute, links resolved: a build tree's is the source tree); ParameterError
// when it cannot be found, saying how to point to it.
const std::string& share_dir();
// `relative` (e.g. "data/gait_primary.csv") inside the shared folder.
std::string shared_file(const std::string& relative);
// How a file is named in reports, figures and fingerprints: relative to the shared folder when it
// lies inside it ("data/gait_primary.csv", the same on every machine), else as given.
std::string display_path(const std::string& path);

}  // namespace gait
