#include "runtime/presentation/motion_files.hpp"

#include "runtime/presentation/animation_page.hpp"
#include "runtime/presentation/opensim_files.hpp"

namespace gait {

void write_motion_files(const MultibodySystem& system, const Trajectory& trajectory, const std::string& out,
                        const std::string& title, const std::string& note, bool opensim) {
  const AnimationPage page = trajectory_animation(system, trajectory, title, note);
  if (page.t.empty()) return;  // the run ended before its first finite output
  write_animation_page(page, out + "/animation.html");
  if (opensim) write_opensim_files(system, trajectory, out);
}

}  // namespace gait
