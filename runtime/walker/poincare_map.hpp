// The Poincare map of the coupled gait at prosthetic heel strike (paper Eqs. 16-17; MODEL.md
// "Analyses in the paper", item 3).
//
//   G = { state | heel2 height = 0, falling },   P: G -> G,   eta_{j+1} = P(eta_j)
//
// A point of G is parametrised by the paper's 10 numbers eta of Eq. (18) (complete_eq18 adds the
// ground constraints: healthy toe at the origin, prosthetic heel on the ground, four-bar closure).
// From it the coupled model is simulated to the next prosthetic heel strike and eta of the state
// there is returned. That strike is the downward crossing of heel2 through y = 0 (CVODE root
// finding) that ends the prosthetic foot's swing: after toe-off (toe2 rising with heel2 already
// in the air, after `min_time`) and at least params/walk.yaml min_swing_time in the swing, so a
// bounce of the heel that just struck or a scuff early in the swing does not end the stride. The CPG is RESET at each heel strike to the state complete_eq18 gives it
// (a fixed oscillator phase, params/walk.yaml cpg_phase), so eta determines the future and the
// map is a map of the 10 numbers; the mechanics carry everything else. A fall, a stall (no
// crossing within `max_time`), a completion failure or a solver failure is an outcome, and the
// cost is then a large finite number, never NaN.
//
// Cost (Eq. 17): f = |S (P(eta) - eta)|, S = diag(1 for the five angles [rad], velocity_scale for
// the five rates [rad/s]); velocity_scale = 0.1 s makes 1 rad/s weigh like 0.1 rad (a stride is
// ~1.2 s and joint rates of a few rad/s swing the angles by tenths of a radian).
#pragma once
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "runtime/walker/coupled_gait.hpp"
#include "runtime/walker/eq18_completion.hpp"
#include "runtime/walker/walk_driver.hpp"

namespace gait {

struct PoincareOptions {
  double min_time = 0.25;        // s, a toe-off before this is contact chatter of the start, ignored
  double max_time = 3.0;         // s, no crossing by then = stalled
  double velocity_scale = 0.1;   // s, weight of the rates in the cost
  double failure_cost = 1e3;     // cost of a failed map evaluation
  CoupledGaitOptions model;      // the model the map is built from (params folder, k, c, CPG)
};


struct MapResult {
  // completed: the section reached; fall, stalled, invalid_start or solver_failure otherwise.
  Outcome outcome = Outcome::invalid_start;
  Eq18Vector eta_next{};
  double stride_time = 0;   // s, from the start to the crossing
  double heel_height = 0;   // m, heel2 height at the returned state (|.| below 1e-9 on G)
  double hip_advance = 0;   // m, forward progress of the hip over the step
  std::string message;
  bool ok() const { return outcome == Outcome::completed; }
};

class PoincareMap {
 public:
  explicit PoincareMap(PoincareOptions options = {});
  // Thread-safe: the evaluations share one immutable model (each simulation has its own workspace).
  MapResult operator()(const Eq18Vector& eta) const;
  double cost(const Eq18Vector& eta) const;  // f of Eq. (17), scaled; failure_cost on failure
  Eigen::VectorXd scales() const;             // S's diagonal (10)
  const PoincareOptions& options() const { return options_; }
  // The model the map simulates (built from options().model), for walks with the same model.
  const std::shared_ptr<const CoupledGaitModel>& model() const { return model_; }

 private:
  PoincareOptions options_;
  // Built once from options_.model (copies of the map share it).
  std::shared_ptr<const CoupledGaitModel> model_;
};

// ---- the full-state stride map ---------------------------------------------------------------
// The 10 numbers of Eq. (18) do not determine this model's future. Their completion puts toe1
// and heel2 on the ground unloaded, stops heel2's fall, derives the prosthetic foot angle b2 from
// the ground and resets the CPG, while the state the walk reaches at heel strike has loaded,
// compliant contacts, a falling heel and an oscillator that was never reset. P of Eq. (18) is
// therefore a map of a hybrid system (flow + completion), not of the model, and the walk's own
// states are not its fixed points. StrideStateMap carries everything that determines the future,
// in the section's independent coordinates s (size() = 46 for the coupled model):
//   positions a1, a2, a11, b1, a22, b2 [rad]; x is dropped (the dynamics is invariant under a
//     horizontal shift: contact and friction depend on heights and velocities only) and y, thA,
//     thB follow from heel2 height = 0 and the four-bar closure;
//   rates of x, y, a1, a2, a11, b1, a22, b2 [m/s, rad/s]; thA', thB' follow from Phi qd = 0;
//   the force elements' internal states (the CPG's 32 oscillator states), NOT reset.
// Its fixed point is a periodic orbit of the continuous model; its Jacobian's eigenvalues are the
// orbit's Floquet multipliers (without the trivial one along the flow).
struct StateMapResult {
  // completed: the section reached; fall, stalled, invalid_start or solver_failure otherwise.
  Outcome outcome = Outcome::invalid_start;
  Eigen::VectorXd s_next;       // section coordinates at the next prosthetic heel strike
  std::vector<double> y_next;   // the state there (x as simulated from x = 0)
  double stride_time = 0;       // s
  double heel_height = 0;       // m, heel2 height at y_next
  double hip_advance = 0;       // m, stride length
  std::string message;
  bool ok() const { return outcome == Outcome::completed; }
};

// The Jacobian of the stride map at s from one stride with forward sensitivities (the monodromy
// matrix of the flow, through the section's saltation), and the map's value there.
struct StateMapJacobian {
  bool ok = false;
  Eigen::MatrixXd J;       // size() x size(), J(i, j) = d s_next_i / d s_j
  StateMapResult value;    // F(s)
  std::string message;     // why it failed
};

class StrideStateMap {
 public:
  explicit StrideStateMap(PoincareOptions options = {});
  int size() const { return static_cast<int>(names_.size()); }
  const std::vector<std::string>& names() const { return names_; }
  // Cost weights: 1 on angles and internal states, velocity_scale on rates (as Eq. 17's S).
  Eigen::VectorXd scales() const;
  // Finite-difference perturbations of Eq. (20): 1e-5 on positions and internal states, 1e-4 on rates.
  Eigen::VectorXd perturbations() const;
  // Section coordinates of a full state (x and the dependent coordinates dropped).
  Eigen::VectorXd coordinates(const std::vector<double>& y) const;
  // The state on G at x = 0 with coordinates s: y from heel2 height = 0, thA and thB from the
  // closure (working branch), their rates from Phi qd = 0. False (with *why) if that fails.
  bool state(const Eigen::VectorXd& s, std::vector<double>& y, std::string* why = nullptr) const;
  // The map: state(s), simulated to the next prosthetic heel strike. Thread-safe.
  StateMapResult operator()(const Eigen::VectorXd& s) const;
  // Onto G from an Eq. (18) start: complete_eq18 (CPG at the walk settings' phase), then
  // simulated to the first prosthetic heel strike; s_next is a point of G of the model.
  StateMapResult from_eq18(const Eq18Vector& eta) const;
  // dF/ds at s by CVODES forward sensitivities over one stride (46 start-state directions, the
  // analytic Jacobian in their right-hand side), with the saltation at the heel strike; the
  // alternative to differencing F (map_jacobian), at the walker's walking tolerances (solver.yaml
  // walker_*) whatever F's own. The directions go in kMonodromyGroups strides
  // on up to `threads` threads (0: all cores); the result does not depend on `threads`.
  static constexpr int kMonodromyGroups = 2;
  StateMapJacobian monodromy(const Eigen::VectorXd& s, unsigned threads = 0) const;
  // |S (P(s) - s)| (failure_cost on failure), as PoincareMap::cost.
  double cost(const Eigen::VectorXd& s) const;
  const PoincareOptions& options() const { return options_; }
  // The model the map simulates (built from options().model), e.g. to read a state file for it.
  const CoupledGaitModel& model() const { return *model_; }

 private:
  StateMapResult simulate(const std::vector<double>& y0) const;
  PoincareOptions options_;
  std::shared_ptr<const CoupledGaitModel> model_;  // as PoincareMap's
  std::vector<std::string> names_;
  std::vector<int> y_of_s_;   // y index of each section coordinate
  SolverOptions monodromy_solver_;  // the model's, at the walker's walking tolerances
  int n_positions_ = 0, n_rates_ = 0;
};

Eigen::VectorXd to_vector(const Eq18Vector& eta);
Eq18Vector to_eta(const Eigen::VectorXd& v);

// The paper's PSO search box for eta (section 3.3): lower and upper bounds (10 each).
void paper_search_box(Eigen::VectorXd& lo, Eigen::VectorXd& hi);

}  // namespace gait
