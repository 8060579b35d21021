// The command-line options that choose the measured record a gait is compared with (the
// gait-quality report, runtime/walker/gait_quality.hpp), shared by the apps that produce gaits.
#pragma once
#include <CLI/CLI.hpp>

#include "runtime/walker/gait_quality.hpp"

namespace gait {

inline void add_reference_options(CLI::App& app, MeasuredGaitSources& reference) {
  app.add_option("--data", reference.kinematics, "measured gait record the gait-quality report compares with (default: the bundled one)");
  app.add_option("--events", reference.events, "its gait events file");
  app.add_option("--forces", reference.forces, "its force-plate file with grf_y [N] (empty: no force comparison)");
  app.add_option("--subject", reference.subject, "its subject file (body_mass, belt_speed; default <data stem>.subject.yaml)");
  app.add_option("--event-method", reference.event_method, "events method that delimits the measured cycle");
  app.add_option("--cycle", reference.cycle, "measured cycle number (1-based)");
}

}  // namespace gait
