#include "runtime/prosthesis/prosthesis_experiment.hpp"

#include "runtime/mechanics/assembly.hpp"
#include "runtime/mechanics/leg_length.hpp"
#include "runtime/mechanics/model_loading.hpp"
#include "runtime/support/resumable_results.hpp"
#include "runtime/support/shared_files.hpp"

#include <cmath>
#include <optional>
#include <sstream>

namespace gait {


ProsthesisExperiment::ProsthesisExperiment(const ProsthesisExperimentOptions& options) : options_(options) {
  if (options_.params_dir.empty()) options_.params_dir = default_params_dir();
  if (options_.gait_csv.empty()) options_.gait_csv = default_gait_csv_path();
  if (options_.events_csv.empty()) options_.events_csv = default_gait_events_path();
  if (options_.subject_file.empty()) options_.subject_file = shared_file("data/gait_primary.subject.yaml");
  kDriveScaleRange.check("--hip-y-scale", options_.drive.hip_y_scale);
  kDriveScaleRange.check("--thigh-scale", options_.drive.thigh_scale);
  check_range("--harmonics", options_.harmonics, 1, 40);
  const ParameterSet subject = ParameterSet::load(options_.subject_file);
  const ModelDescriptor* description = &prosthesis_model(options_.model);
  prosthesis_params_ = prosthesis_constants(options_.params_dir, options_.model);
  contact_params_ = load_params(options_.params_dir, "contact.yaml");
  solver_params_ = load_params(options_.params_dir, "solver.yaml");

  const GaitRecord record = load_gait_csv(options_.gait_csv);
  const GaitEvents events = load_gait_events(options_.events_csv, options_.events_method);
  cycle_ = extract_cycle(record, events, options_.cycle, cycle_options_for(record, subject));

  // (a) leg length: one factor on socket and pylon so the straight leg matches thigh + shank.
  system_ = std::make_unique<MultibodySystem>(std::vector<const ModelDescriptor*>{description});
  if (std::isnan(options_.leg_length_scale)) {
    const double target = subject.get_positive("subject_thigh_length", "m") + subject.get_positive("subject_shank_length", "m");
    leg_scale_ = match_prosthetic_leg_length(*system_, target);
  } else {
    std::array<double, 4> base{};
    for (std::size_t i = 0; i < base.size(); ++i) base[i] = system_->parameter(prosthetic_leg_length_parameters()[i]);
    leg_scale_ = check_range("--leg-length-scale", options_.leg_length_scale, 0.5, 1.5);
    scale_prosthetic_leg(*system_, leg_scale_, base);
  }
  system_->apply_parameters(prosthesis_params_);

  // (b) hip offset: deepest straight-leg, flat-foot sole penetration over stance = target.
  HipDriveOptions drive_options;
  drive_options.harmonics = options_.harmonics;
  drive_options.drive = options_.drive;
  if (std::isnan(options_.drive.hip_y_offset)) {
    drive_options.drive.hip_y_offset = 0;
    const HipDrive unshifted(cycle_, drive_options);
    const double stance_end = cycle_.toe_off > 0 ? cycle_.toe_off : 0.6 * cycle_.period();
    const double penetration = subject.get_nonnegative("stance_penetration", "m");
    const double ankle_neutral = prosthesis_params_.get("ankle_neutral", "rad");
    double min_clearance = 1e9, max_clearance = -1e9;
    for (int i = 0; i <= 200; ++i) {
      const double t = stance_end * i / 200.0;
      double pos[3], vel[3], acc[3];
      unshifted.evaluate(t, pos, vel, acc);
      const double clearance = pos[1] - straight_leg_depth(*system_, pos[2], true, ankle_neutral);
      min_clearance = std::min(min_clearance, clearance);
      max_clearance = std::max(max_clearance, clearance);
    }
    // Centred: the straight leg's penetration swings equally above and below the target over
    // stance (the clearance of a straight leg varies by ~7 cm over the measured stance, which
    // the real knee absorbs by flexing); the deepest-point rule left early stance 5 cm in the air.
    stance_clearance_ = {min_clearance, max_clearance};
    hip_y_offset_ = 0.5 * (min_clearance + max_clearance) + penetration;
  } else {
    hip_y_offset_ = kHipHeightOffsetRange.check("--hip-y-offset [m]", options_.drive.hip_y_offset);
  }
  drive_options.drive.hip_y_offset = hip_y_offset_;
  drive_ = std::make_unique<HipDrive>(cycle_, drive_options);
}

std::string ProsthesisExperiment::describe() const {
  std::ostringstream os;
  os.precision(5);
  os << "cycle " << options_.cycle << " of " << cycle_.describe() << ", T = " << period() << " s, " << options_.harmonics
     << " harmonics, hip_y_scale " << options_.drive.hip_y_scale << ", thigh_scale " << options_.drive.thigh_scale
     << ", leg_length_scale " << leg_scale_ << ", hip_y_offset " << hip_y_offset_ * 1000 << " mm";
  if (stance_clearance_.second > stance_clearance_.first)
    os << " (straight-leg clearance over stance " << stance_clearance_.first * 1000 << " to "
       << stance_clearance_.second * 1000 << " mm)";
  if (cycle_.event_method != kDefaultEventMethod) os << ", heel strikes of the '" << cycle_.event_method << "' events";
  return os.str();
}

std::pair<double, double> ProsthesisExperiment::hydraulic(std::optional<double> k, std::optional<double> c) const {
  const std::string file = prosthesis_params_.source();
  const TunableParameter stiffness = tunable("k"), damping = tunable("c");
  return {checked_knee_stiffness(k ? "k [" + stiffness.unit + "]" : stiffness.where + ": " + stiffness.name + " [" + stiffness.unit + "]",
                                 k ? *k : stiffness.value),
          checked_knee_damping(c ? "c [" + damping.unit + "]" : damping.where + ": " + damping.name + " [" + damping.unit + "]",
                               c ? *c : damping.value)};
}

std::vector<double> ProsthesisExperiment::initial_state(const ConstrainedDynamics& dyn) const {
  // At the opening heel strike: the measured knee angle and rate, the measured foot angle (flat
  // if the record has none), the closure solved for thA, thB.
  const MultibodySystem& sys = dyn.system();
  const PeriodicSignal knee = fit_cycle_column(cycle_, "knee_angle", options_.harmonics);
  double pos[3], vel[3], acc[3];
  drive_->evaluate(0, pos, vel, acc);
  double foot = 0, foot_rate = 0;
  if (cycle_.values.count("foot_angle")) {
    const PeriodicSignal f = fit_cycle_column(cycle_, "foot_angle", options_.harmonics);
    foot = f.value(0);
    foot_rate = f.rate(0);
  }
  std::vector<double> y(dyn.state_size(), 0.0);
  const int nf = dyn.n_free();
  auto slot = [&](const std::string& name) {
    const int z = sys.coord(name);
    for (int a = 0; a < nf; ++a)
      if (dyn.free_coords()[a] == z) return a;
    throw std::logic_error(name + " is not free");
  };
  const double a22 = pos[2] - knee.value(0);
  y[slot("a22")] = a22;
  y[slot("b2")] = foot;
  y[nf + slot("a22")] = vel[2] - knee.rate(0);
  y[nf + slot("b2")] = foot_rate;
  if (!assemble(dyn, 0, y.data(), 1e-12))
    throw std::runtime_error("the knee mechanism does not assemble at the initial knee angle");
  return y;
}

TunableParameter ProsthesisExperiment::tunable(const std::string& alias) const {
  const ModelDescriptor& knee = knee_model(*system_);
  const std::string name = alias == "k" ? knee.knee_stiffness : alias == "c" ? knee.knee_damping : alias;
  TunableParameter t;
  t.name = name;
  if (system_->has_parameter(name)) {  // the description's, possibly overridden by prosthesis.yaml
    t.unit = system_->parameter_unit(name);
    t.value = system_->parameter(name);
    t.where = prosthesis_params_.has(name) ? prosthesis_params_.where(name) : knee.source;
  } else if (prosthesis_params_.has(name)) {
    t.unit = prosthesis_params_.unit(name);
    t.value = prosthesis_params_.get(name, t.unit);
    t.where = prosthesis_params_.where(name);
  } else {
    throw ParameterError("unknown parameter '" + alias + "': neither " + prosthesis_params_.source() +
                         " nor the prosthesis description (" + knee.source + ") has it");
  }
  t.fit_range = prosthesis_params_.fit_range(name);
  return t;
}

ProsthesisRun ProsthesisExperiment::simulate(double k, double c, int cycles, int output_per_cycle) const {
  kKneeStiffnessRange.check("hydraulic stiffness k [N/m]", k);
  kKneeDampingRange.check("hydraulic damping c [N s/m]", c);
  return simulate({{tunable("k").name, k}, {tunable("c").name, c}}, cycles, output_per_cycle);
}

struct ProsthesisExperiment::Model {
  std::unique_ptr<MultibodySystem> moved;  // a copy of the system when a description parameter moved
  std::unique_ptr<ConstrainedDynamics> dynamics;
};

ProsthesisExperiment::~ProsthesisExperiment() = default;
ProsthesisExperiment::ProsthesisExperiment(ProsthesisExperiment&&) noexcept = default;
ProsthesisExperiment& ProsthesisExperiment::operator=(ProsthesisExperiment&&) noexcept = default;

std::unique_ptr<ProsthesisExperiment::Model> ProsthesisExperiment::build(const ParameterValues& values) const {
  // The passive elements read their constants from a copy of the model's parameter file; a description
  // parameter goes into a copy of the system (the kernels take parameters at run time).
  auto model = std::make_unique<Model>();
  ParameterSet passive = prosthesis_params_;
  for (const ParameterValue& v : values) {
    // The fit_range bounds a fit (knee_fit keeps its search inside it), not what may be
    // simulated: a physical value outside it is refused by the force element that takes it.
    const TunableParameter t = tunable(v.name);
    if (system_->has_parameter(t.name)) {
      if (!model->moved) model->moved = std::make_unique<MultibodySystem>(*system_);
      model->moved->set_parameter(t.name, v.value, t.unit);
    } else {
      passive.set(t.name, v.value, t.unit);
    }
  }
  const MultibodySystem& sys = model->moved ? *model->moved : *system_;
  ForceList forces = ground_contacts(sys, foot_contact_points(sys), ContactParameters::from(contact_params_));
  for (auto& f : prosthesis_passive_elements(sys, passive)) forces.push_back(f);
  PrescribedMotion drive;
  drive.coords = {sys.coord("x"), sys.coord("y"), sys.coord("a2")};
  const HipDrive* hip = drive_.get();
  drive.motion = [hip](double t, double* q, double* qd, double* qdd) { hip->evaluate(t, q, qd, qdd); };
  model->dynamics = std::make_unique<ConstrainedDynamics>(sys, forces, drive, SolverOptions::from(solver_params_).stabilisation);
  return model;
}

ProsthesisRun ProsthesisExperiment::simulate(const ParameterValues& values, int cycles, int output_per_cycle) const {
  return run(values, {}, cycles, output_per_cycle, nullptr);
}

ProsthesisRun ProsthesisExperiment::simulate_with_derivatives(const ParameterValues& values, const ParameterValues& steps,
                                                              int cycles, int output_per_cycle,
                                                              std::vector<std::vector<double>>& knee_derivatives) const {
  return run(values, steps, cycles, output_per_cycle, &knee_derivatives);
}

ProsthesisRun ProsthesisExperiment::run(const ParameterValues& values, const ParameterValues& steps, int cycles,
                                        int output_per_cycle, std::vector<std::vector<double>>* knee_derivatives) const {
  check_range("cycles", cycles, 1, 100000);
  const std::unique_ptr<Model> model = build(values);
  const ConstrainedDynamics& dyn = *model->dynamics;
  const std::vector<double> y0 = initial_state(dyn);
  // One model per derivative, at its parameter moved by its step.
  std::vector<std::unique_ptr<Model>> perturbed;
  std::vector<SensitivitySpec> sensitivities;
  for (const ParameterValue& step : steps) {
    const std::string name = tunable(step.name).name;
    ParameterValues moved = values;
    bool found = false;
    for (ParameterValue& v : moved)
      if (tunable(v.name).name == name) v.value += step.value, found = true;
    if (!found) moved.push_back({name, tunable(name).value + step.value});
    perturbed.push_back(build(moved));
    const std::vector<double> y0_moved = initial_state(*perturbed.back()->dynamics);
    SensitivitySpec spec;
    spec.perturbed = perturbed.back()->dynamics.get();
    spec.h = step.value;
    for (std::size_t k = 0; k < y0.size(); ++k) spec.initial.push_back((y0_moved[k] - y0[k]) / step.value);
    sensitivities.push_back(std::move(spec));
  }
  Simulator sim(dyn, SolverOptions::from(solver_params_));
  const FootPoints prosthetic_foot = feet(sim.dynamics().system()).front();
  sim.add_contact_events({prosthetic_foot.heel}, {prosthetic_foot.toe});

  ProsthesisRun run;
  run.period = period();
  run.sim = sim.run(0, y0, cycles * period(), period() / output_per_cycle, sensitivities);
  const Trajectory& tr = run.sim.trajectory;
  const int knee = tr.column("knee2"), knee_rate = tr.column("knee2_rate"), foot = tr.column("b2");
  const double t_last = tr.rows.empty() ? 0 : tr.rows.back()[0];
  for (int j = 0; j <= cycles; ++j) {
    const double t = j * period();
    if (t > t_last + 1e-9) break;
    run.section.push_back({tr.interpolate(knee, t), tr.interpolate(knee_rate, t), tr.interpolate(foot, t)});
  }
  if (!run.sim.ok()) return run;
  const std::vector<double>& measured = cycle_.column("knee_angle");
  double sum = 0;
  if (knee_derivatives) knee_derivatives->assign(steps.size(), {});
  for (std::size_t i = 0; i < cycle_.t.size(); ++i) {
    const double at = (cycles - 1) * period() + cycle_.t[i];
    const double model_knee = tr.interpolate(knee, at);
    run.cycle_phase.push_back(cycle_.t[i] / period());
    run.knee_model.push_back(model_knee);
    run.knee_measured.push_back(measured[i]);
    sum += (model_knee - measured[i]) * (model_knee - measured[i]);
    // The knee curve is the trajectory interpolated linearly; so is its derivative.
    for (std::size_t p = 0; knee_derivatives && p < steps.size(); ++p)
      (*knee_derivatives)[p].push_back(run.sim.sensitivities[p].interpolate(knee, at));
  }
  run.rms_deg = std::sqrt(sum / cycle_.t.size()) * 180 / M_PI;
  return run;
}

std::string ProsthesisExperiment::fingerprint() const {
  const ProsthesisExperimentOptions& o = options_;
  std::vector<std::string> files = {o.gait_csv, o.events_csv, o.subject_file, prosthesis_constants_file(o.params_dir, o.model),
                                    o.params_dir + "/contact.yaml", o.params_dir + "/solver.yaml"};
  if (is_description_path(o.model)) files.push_back(o.model);  // a description loaded at run time
  const std::string inputs = inputs_fingerprint(files);
  const SolverOptions so = SolverOptions::from(load_params(o.params_dir, "solver.yaml"));
  const std::string solver = "rtol " + format_field(so.relative_tolerance) + ", atol " + format_field(so.absolute_tolerance) +
                             " (rates " + format_field(so.rate_absolute_tolerance) + ", internal states " +
                             format_field(so.internal_absolute_tolerance) + ")" +
                             ", max step " + format_field(so.max_step) + " s, max steps " + std::to_string(so.max_steps) +
                             ", projection " + (so.project_constraints ? "on " + format_field(so.projection_tolerance) : "off") +
                             ", Baumgarte " + format_field(so.stabilisation.alpha) + "/" + format_field(so.stabilisation.beta) +
                             ", Jacobian " + (so.analytic_jacobian ? "analytic" : "difference quotients");
  return "experiment: " + describe() + "; solver: " + solver + "; inputs " + inputs;
}

}  // namespace gait
