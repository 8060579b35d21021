// A self-contained HTML animation of a simulated motion (animation.html): the stick figure moving
// over the ground at real speed, the ground reaction force at each contact point as an arrow,
// a time slider, play/pause, and curves (joint angles) with a cursor at the current time. One
// file, no network: the data, the canvas drawing and the script are inline.
//
// The page, for people and for headless browsers:
//   * it plays on load, looping; the slider, the play/pause button and the space bar control it;
//   * the URL fragment #t=SECONDS (e.g. animation.html#t=0.9) shows that instant, paused (also on
//     a later change of the fragment), so `chromium --headless --screenshot` captures a given time;
//   * <body data-ready="1"> once the first frame is drawn; every JavaScript error (window.onerror
//     and a try/catch around the drawing) increments <body data-errors="N"> and is appended to the
//     hidden element #errors.
#pragma once
#include <string>
#include <vector>

#include "runtime/mechanics/multibody.hpp"
#include "runtime/integration/simulator.hpp"

namespace gait {

// Segments drawn alike (a limb): one legend entry.
struct AnimationGroup {
  std::string name;    // e.g. "prosthesis"
  std::string colour;  // CSS colour, e.g. "#009e73"
};

struct AnimationSegment {
  int from = 0, to = 0;  // indices into AnimationPage::points
  int group = 0;         // index into AnimationPage::groups
};

// The force on a point at each frame, drawn as an arrow starting at the point.
struct AnimationForce {
  int point = 0;             // index into AnimationPage::points
  std::vector<double> x, y;  // (frames) N
};

// A curve over the frames' times, plotted under the figure.
struct AnimationCurve {
  std::string name;
  std::vector<double> value;  // (frames), in AnimationPage::curve_unit
};

struct AnimationPage {
  std::string title;                   // heading and <title>
  std::string note;                    // one line under the heading (run, outcome)
  std::vector<std::string> points;     // named 2-D points
  std::vector<AnimationGroup> groups;
  std::vector<AnimationSegment> segments;
  std::vector<double> t;               // (frames) s, increasing
  std::vector<std::vector<double>> xy; // (frames) x (2 * points): x, y per point [m]; the ground is y = 0
  std::vector<AnimationForce> forces;
  std::vector<AnimationCurve> curves;
  std::string curve_label = "joint angle [deg]";
};

// Frames per second of motion the page keeps from a trajectory: the eye needs no more, and the
// file stays small (about 40 kB per second of the coupled walker).
constexpr double kAnimationFrameRate = 100;

// The page of a simulated trajectory of `system` (rows: t, q, qd, ...; Simulator::run): the
// rows nearest to kAnimationFrameRate frames per second, the stick figure (stick_figure.hpp) at
// each, the ground reaction force (columns <point>_normal, <point>_friction) at every foot
// contact point the trajectory reports, and every joint angle of the system in degrees.
AnimationPage trajectory_animation(const MultibodySystem& system, const Trajectory& trajectory, const std::string& title,
                                   const std::string& note);

// Several pages' motions on one page, side by side as on treadmills: each figure in a frame
// moving at its own mean speed (so it walks in place), the figures `spacing` metres apart from
// left to right, their groups and curves named "<name>: ..." (the name of each page). The frames
// are the first page's; each other page contributes its frame of the same number (frames of the
// same rate from t = 0, so at most one output step apart), up to the shortest page.
AnimationPage side_by_side(const std::vector<std::pair<std::string, AnimationPage>>& pages, double spacing,
                           const std::string& title, const std::string& note);
// Writes the page to `path` atomically. Throws std::invalid_argument naming the path for
// inconsistent sizes or non-increasing times, std::runtime_error when the file cannot be written.
void write_animation_page(const AnimationPage& page, const std::string& path);

}  // namespace gait
