#include "runtime/walker/gait_quality.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "runtime/signals/knee_features.hpp"
#include "runtime/support/atomic_file.hpp"
#include "runtime/support/shared_files.hpp"

namespace gait {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDeg = 180.0 / M_PI;

// Linear interpolation of v(t) at s (t increasing; clamped at the ends).
double interpolate_at(const std::vector<double>& t, const std::vector<double>& v, double s) {
  if (s <= t.front()) return v.front();
  if (s >= t.back()) return v.back();
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), s) - t.begin());
  const double w = (s - t[i - 1]) / (t[i] - t[i - 1]);
  return v[i - 1] + w * (v[i] - v[i - 1]);
}

std::vector<double> phase_grid(int phases) {
  if (phases < 3) throw ParameterError("gait quality: the phase grid needs at least 3 points, got " + std::to_string(phases));
  std::vector<double> p(phases);
  for (int i = 0; i < phases; ++i) p[i] = 100.0 * i / (phases - 1);
  return p;
}

double rms_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  int n = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
    if (std::isfinite(a[i]) && std::isfinite(b[i])) s += (a[i] - b[i]) * (a[i] - b[i]), ++n;
  return n ? std::sqrt(s / n) : kNaN;
}

// Rows of the trajectory with t in [t0, t1].
struct Window {
  std::vector<double> t;
  std::vector<std::vector<double>> columns;
};
Window window(const Trajectory& tr, double t0, double t1, const std::vector<int>& columns) {
  Window w;
  w.columns.resize(columns.size());
  for (const auto& r : tr.rows) {
    if (r[0] < t0 || r[0] > t1) continue;
    if (!w.t.empty() && !(r[0] > w.t.back())) continue;  // rows at an event may repeat a time
    w.t.push_back(r[0]);
    for (std::size_t c = 0; c < columns.size(); ++c) w.columns[c].push_back(r[columns[c]]);
  }
  return w;
}

// Contact intervals of a force series over one cycle, counted around the cycle: the number of
// rising crossings of the threshold in the cyclic sequence (1 when always loaded, 0 when never).
int contact_phases(const std::vector<double>& force, double threshold) {
  const std::size_t n = force.size();
  if (n == 0) return 0;
  int rising = 0;
  bool any = false, all = true;
  for (std::size_t i = 0; i < n; ++i) {
    const bool on = force[i] > threshold, before = force[(i + n - 1) % n] > threshold;
    any = any || on;
    all = all && on;
    if (on && !before) ++rising;
  }
  if (all) return 1;
  return any ? rising : 0;
}

double symmetry_index(double a, double b) { return 200.0 * std::abs(a - b) / (a + b); }

// % of a phase grid's intervals whose mid-point force (the mean of its ends) is above `threshold`.
double stance_share(const std::vector<double>& force, double threshold) {
  if (force.size() < 2) return kNaN;
  int on = 0;
  for (std::size_t i = 1; i < force.size(); ++i) on += 0.5 * (force[i - 1] + force[i]) > threshold;
  return 100.0 * on / (force.size() - 1);
}

constexpr double kPlateContactThreshold = 20;  // N, the grf_20N events of the bundled record

}  // namespace

namespace {

// One side's cycle on the phase grid: the fields of MeasuredGait without forces; the subject file
// and the cycle for the caller.
MeasuredGait load_side(const MeasuredGaitSources& s, ParameterSet& subject, GaitCycle& cycle) {
  const GaitRecord record = load_gait_csv(s.kinematics);
  std::string subject_file = s.subject;
  if (subject_file.empty()) {
    const std::string& k = s.kinematics;
    subject_file = (k.size() > 4 && k.substr(k.size() - 4) == ".csv" ? k.substr(0, k.size() - 4) : k) + ".subject.yaml";
  }
  subject = ParameterSet::load(subject_file);
  const CycleOptions co = cycle_options_for(record, subject);
  cycle = extract_cycle(record, load_gait_events(s.events, s.event_method), s.cycle, co);
  MeasuredGait m;
  m.period = cycle.period();
  // On a treadmill the belt's speed; overground (or with hip_x_ground) the hip's progression.
  m.speed = record.has("hip_x_ground") || co.belt_speed == 0 ? walking_speed(cycle) : co.belt_speed;
  m.body_mass = subject.get_positive("body_mass", "kg");
  m.description = cycle.describe() + " (" + cycle.event_method + " heel strikes)";
  m.phase = phase_grid(s.phases);
  const std::vector<double>& t = record.t();
  for (double p : m.phase) {
    const double at = cycle.t_start + p / 100.0 * cycle.period();
    m.thigh.push_back(interpolate_at(t, record.column("thigh_angle"), at));
    m.knee.push_back(interpolate_at(t, record.column("knee_angle"), at));
    m.ankle.push_back(interpolate_at(t, record.column("ankle_angle"), at));
  }
  m.vertical_force.assign(m.phase.size(), kNaN);
  m.stance_share = kNaN;
  return m;
}

}  // namespace

MeasuredGaitSources record_pair_side(const MeasuredGaitSources& pair, const std::string& side) {
  MeasuredGaitSources s = pair;
  s.pair.clear();
  s.kinematics = pair.pair + side + ".csv";
  s.events = pair.pair + side + "_events.csv";
  s.subject = pair.pair + side + ".subject.yaml";
  s.forces.clear();
  return s;
}

MeasuredGait load_measured_gait(const MeasuredGaitSources& s) {
  ParameterSet subject;
  GaitCycle cycle;
  if (!s.pair.empty()) {
    // The sound side in the fields the healthy leg is compared with, the prosthetic side beside it.
    ParameterSet prosthetic_subject;
    GaitCycle sound_cycle;
    MeasuredGait m = load_side(record_pair_side(s, "_sound"), subject, sound_cycle);
    const MeasuredGait p = load_side(record_pair_side(s, ""), prosthetic_subject, cycle);
    m.amputee_pair = true;
    m.description = "sound side " + m.description;
    m.prosthetic_description = "prosthetic side " + p.description;
    m.prosthetic_period = p.period;
    m.prosthetic_thigh = p.thigh, m.prosthetic_knee = p.knee, m.prosthetic_ankle = p.ankle;
    m.body_mass = p.body_mass;
    m.belt_speed = prosthetic_subject.get_positive("belt_speed", "m/s");
    const double c = prosthetic_subject.get("contralateral_heel_strike", "%");
    if (!(c > 0 && c < 100))
      throw ParameterError(prosthetic_subject.where("contralateral_heel_strike") +
                           ": contralateral_heel_strike must lie between 0 and 100 % of the cycle");
    m.contralateral_heel_strike = c;
    // Without a force plate, each side's stance share is its events' toe-off (the importer's
    // kinematic one) over its cycle, the closest a record pair comes to it.
    const auto share = [](const GaitCycle& side) { return side.toe_off > 0 ? 100 * side.toe_off / side.period() : kNaN; };
    m.stance_share = share(sound_cycle);
    m.prosthetic_stance_share = share(cycle);
    return m;
  }
  MeasuredGait m = load_side(s, subject, cycle);
  if (!s.forces.empty()) {
    const GaitRecord plate = load_record_csv(s.forces, {"grf_y"});
    if (plate.t().front() > cycle.t_start || plate.t().back() < cycle.t_end)
      throw DataError("'" + s.forces + "' does not cover the cycle " + cycle.describe());
    const double weight = m.body_mass * 9.81;
    for (std::size_t i = 0; i < m.phase.size(); ++i)
      m.vertical_force[i] = interpolate_at(plate.t(), plate.column("grf_y"), cycle.t_start + m.phase[i] / 100.0 * cycle.period()) / weight;
    m.stance_share = stance_share(m.vertical_force, kPlateContactThreshold / weight);
    char mass[32];
    std::snprintf(mass, sizeof mass, "%.1f", m.body_mass);
    m.description += "; vertical force " + display_path(s.forces) + " (grf_y / " + mass + " kg g)";
  }
  return m;
}

GaitQualitySettings GaitQualitySettings::from(const ParameterSet& p) {
  GaitQualitySettings s;
  s.phases = static_cast<int>(p.get_positive("phase_points", "1"));
  s.contact_threshold = p.get_positive("contact_threshold", "N");
  s.thigh_rms_max = p.get_positive("target_thigh_rms", "deg");
  s.knee_rms_max = p.get_positive("target_knee_rms", "deg");
  s.ankle_rms_max = p.get_positive("target_ankle_rms", "deg");
  s.healthy_knee_min = p.get("target_healthy_knee_min", "deg");
  s.prosthetic_knee_peak_min = p.get("target_prosthetic_knee_peak_min", "deg");
  s.grf_peak_max = p.get_positive("target_grf_peak", "body weights");
  s.grf_rms_max = p.get_positive("target_grf_rms", "body weights");
  s.contact_phases = static_cast<int>(p.get_positive("target_contact_phases", "1"));
  s.stance_share_tolerance = p.get_positive("target_stance_share_tolerance", "%");
  s.speed_min = p.get_positive("target_speed_min", "m/s");
  s.speed_max = p.get_positive("target_speed_max", "m/s");
  if (!(s.speed_min < s.speed_max)) throw ParameterError(p.source() + ": target_speed_min must be below target_speed_max");
  return s;
}

GaitQualitySettings::Amputee GaitQualitySettings::Amputee::from(const ParameterSet& p) {
  Amputee a;
  a.thigh_rms_max = p.get_positive("target_sound_thigh_rms", "deg");
  a.knee_rms_max = p.get_positive("target_sound_knee_rms", "deg");
  a.ankle_rms_max = p.get_positive("target_sound_ankle_rms", "deg");
  a.prosthetic_thigh_rms_max = p.get_positive("target_prosthetic_thigh_rms", "deg");
  a.prosthetic_knee_rms_max = p.get_positive("target_prosthetic_knee_rms", "deg");
  a.prosthetic_knee_stance_max = p.get("target_prosthetic_knee_stance_max", "deg");
  a.stance_window = p.get_positive("prosthetic_stance_window", "%");
  if (!(a.stance_window < 100)) throw ParameterError(p.where("prosthetic_stance_window") + ": must be below 100 %");
  a.speed_tolerance = p.get_positive("target_speed_tolerance", "m/s");
  a.grf_peak_max = p.get_positive("target_grf_peak", "body weights");
  a.contact_phases = static_cast<int>(p.get_positive("target_contact_phases", "1"));
  return a;
}

GaitQualitySettings gait_quality_settings(const std::string& params_dir, bool amputee_pair) {
  const std::string dir = params_dir.empty() ? default_params_dir() : params_dir;
  GaitQualitySettings s = GaitQualitySettings::from(load_params(dir, "gait_quality.yaml"));
  if (amputee_pair) s.amputee = GaitQualitySettings::Amputee::from(load_params(dir, "gait_quality_amputee.yaml"));
  return s;
}

namespace {

// The record's side of an amputee comparison, from the phase grid (the record's samples).
void measured_amputee_features(const MeasuredGait& measured, const GaitQualitySettings& settings,
                               GaitQuality::Amputee& a) {
  const KneeFeatures knee = knee_features(measured.phase, measured.prosthetic_knee, settings.amputee.stance_window);
  a.knee_stance_max_measured = knee.stance_max_deg;
  a.knee_swing_peak_measured = knee.swing_peak_deg, a.knee_swing_peak_phase_measured = knee.swing_peak_phase;
  a.sound_thigh_min_measured = *std::min_element(measured.thigh.begin(), measured.thigh.end()) * kDeg;
  // The record's steps from the sound heel strike at c % of the prosthetic cycle: the step that
  // ends with the sound foot's strike lasts c % of it, the one ending with the prosthetic foot's
  // the rest.
  const double c = measured.contralateral_heel_strike / 100.0;
  a.step_time_healthy_measured = c * measured.prosthetic_period;
  a.step_time_prosthetic_measured = (1 - c) * measured.prosthetic_period;
  a.step_time_asymmetry_measured = symmetry_index(a.step_time_healthy_measured, a.step_time_prosthetic_measured);
  a.belt_speed = measured.belt_speed;
}

// The strikes that bound the model's two cycles (h0 null: no complete healthy cycle; p_prev null:
// no complete prosthetic cycle).
struct CycleStrikes {
  const GaitStep *h0 = nullptr, *h1 = nullptr;  // the healthy cycle
  const GaitStep* p_mid = nullptr;              // the prosthetic strike inside it
  const GaitStep *p_prev = nullptr, *p_last = nullptr;  // the prosthetic cycle
};

// The healthy cycle: the last two healthy strikes inside the trajectory that each come first
// after a prosthetic strike, with a prosthetic strike between them, so that the cycle is a whole
// stride even when the healthy foot touches down twice in it (the second touch is then a second
// contact phase of the cycle, not the start of a short one); and the last two prosthetic strikes
// (the prosthetic cycle).
CycleStrikes cycle_strikes(const Trajectory& tr, const GaitSteps& steps) {
  const double t_last = tr.rows.empty() ? -1 : tr.rows.back()[0];
  std::vector<const GaitStep*> healthy, prosthetic;
  bool after_prosthetic = false;
  for (const auto& s : steps.steps) {
    if (s.t > t_last) continue;
    if (s.foot == 1) prosthetic.push_back(&s), after_prosthetic = true;
    else if (after_prosthetic || healthy.empty()) healthy.push_back(&s), after_prosthetic = false;
  }
  CycleStrikes c;
  for (std::size_t i = healthy.size(); i-- > 1 && !c.h0;)
    for (const GaitStep* p : prosthetic)
      if (p->t > healthy[i - 1]->t && p->t < healthy[i]->t) c.h0 = healthy[i - 1], c.h1 = healthy[i], c.p_mid = p;
  c.p_prev = prosthetic.size() >= 2 ? prosthetic[prosthetic.size() - 2] : nullptr;
  c.p_last = prosthetic.size() >= 2 ? prosthetic.back() : nullptr;
  return c;
}

// The columns of a cycle's Window, in this order.
enum CycleColumn {
  thigh_column, knee_column, ankle_column, knee_prosthetic_column, heel_healthy_column, toe_healthy_column,
  heel_prosthetic_column, toe_prosthetic_column, thigh_prosthetic_column, ankle_prosthetic_column
};

// Resamples the model's cycles from the trajectory's rows onto the phase grid.
class CycleSampler {
 public:
  // The prosthetic thigh and ankle (columns hip2, ankle2) only against a record pair.
  CycleSampler(const Trajectory& tr, int phases, double body_weight, bool pair)
      : tr_(tr), phases_(phases), bw_(body_weight), pair_(pair) {
    const int c_thigh = tr.column("hip1"), c_knee = tr.column("knee1"), c_ankle = tr.column("ankle1"),
              c_knee2 = tr.column("knee2"), ch1 = tr.column("heel1_normal"), ct1 = tr.column("toe1_normal"),
              ch2 = tr.column("heel2_normal"), ct2 = tr.column("toe2_normal");
    const int c_thigh2 = pair ? tr.column("hip2") : c_thigh, c_ankle2 = pair ? tr.column("ankle2") : c_ankle;
    columns_ = {c_thigh, c_knee, c_ankle, c_knee2, ch1, ct1, ch2, ct2, c_thigh2, c_ankle2};
  }
  // The cycle from t0 to t1 into m (angles, and each foot's force in body weights); its rows.
  Window resample(ModelCycle& m, double t0, double t1) const {
    const Window w = window(tr_, t0, t1, columns_);
    const auto at_grid = [&](int column, double at) { return interpolate_at(w.t, w.columns[column], at); };
    m.t_start = t0, m.t_end = t1;
    m.phase = phase_grid(phases_);
    for (double p : m.phase) {
      const double at = t0 + p / 100.0 * (t1 - t0);
      m.thigh.push_back(at_grid(thigh_column, at));
      m.knee.push_back(at_grid(knee_column, at));
      m.ankle.push_back(at_grid(ankle_column, at));
      m.knee_prosthetic.push_back(at_grid(knee_prosthetic_column, at));
      m.force_healthy.push_back((at_grid(heel_healthy_column, at) + at_grid(toe_healthy_column, at)) / bw_);
      m.force_prosthetic.push_back((at_grid(heel_prosthetic_column, at) + at_grid(toe_prosthetic_column, at)) / bw_);
      if (pair_) {
        m.thigh_prosthetic.push_back(at_grid(thigh_prosthetic_column, at));
        m.ankle_prosthetic.push_back(at_grid(ankle_prosthetic_column, at));
      }
    }
    return w;
  }

 private:
  const Trajectory& tr_;
  int phases_;
  double bw_;
  bool pair_;
  std::vector<int> columns_;
};

// A foot's vertical force (heel + toe normal forces) at every row of a cycle.
std::vector<double> foot_force(const Window& w, CycleColumn heel, CycleColumn toe) {
  std::vector<double> f;
  for (std::size_t i = 0; i < w.t.size(); ++i) f.push_back(w.columns[heel][i] + w.columns[toe][i]);
  return f;
}

// Extremes, peaks and contact phases of the healthy cycle from every row (the grid could miss a
// short bounce).
void healthy_cycle_extremes(const Window& wh, const GaitQualitySettings& settings, GaitQuality& q) {
  const std::vector<double> fh = foot_force(wh, heel_healthy_column, toe_healthy_column);
  const std::vector<double>& thigh = wh.columns[thigh_column];
  const std::vector<double>& knee = wh.columns[knee_column];
  q.thigh_min = *std::min_element(thigh.begin(), thigh.end()) * kDeg;
  q.thigh_max = *std::max_element(thigh.begin(), thigh.end()) * kDeg;
  q.healthy_knee_min = *std::min_element(knee.begin(), knee.end()) * kDeg;
  q.force_peak_healthy = *std::max_element(fh.begin(), fh.end()) / settings.body_weight;
  q.contact_phases_healthy = contact_phases(fh, settings.contact_threshold);
}

// The prosthetic cycle's knee peak, force peak and contact phases from every row, its knee against
// the record's; against a record pair also the knee's stance maximum and swing peak and the thigh
// and ankle against the prosthetic side's.
void prosthetic_cycle_features(const Window& wp, const CycleStrikes& s, const MeasuredGait& measured,
                               const GaitQualitySettings& settings, GaitQuality& q) {
  const bool pair = measured.amputee_pair;
  const std::vector<double> fp = foot_force(wp, heel_prosthetic_column, toe_prosthetic_column);
  const std::vector<double>& knee = wp.columns[knee_prosthetic_column];
  q.prosthetic_knee_peak = *std::max_element(knee.begin(), knee.end()) * kDeg;
  q.force_peak_prosthetic = *std::max_element(fp.begin(), fp.end()) / settings.body_weight;
  q.contact_phases_prosthetic = contact_phases(fp, settings.contact_threshold);
  q.prosthetic_knee_rms = rms_difference(q.prosthetic_cycle.knee_prosthetic, pair ? measured.prosthetic_knee : measured.knee) * kDeg;
  if (!pair) return;
  GaitQuality::Amputee& a = q.amputee;
  const double t0 = s.p_prev->t, period = s.p_last->t - s.p_prev->t;
  std::vector<double> phase;
  for (double t : wp.t) phase.push_back(100.0 * (t - t0) / period);
  const KneeFeatures features = knee_features(phase, knee, settings.amputee.stance_window);
  a.knee_stance_max_model = features.stance_max_deg;
  a.knee_swing_peak_model = features.swing_peak_deg, a.knee_swing_peak_phase_model = features.swing_peak_phase;
  a.prosthetic_thigh_rms = rms_difference(q.prosthetic_cycle.thigh_prosthetic, measured.prosthetic_thigh) * kDeg;
  a.prosthetic_ankle_rms = rms_difference(q.prosthetic_cycle.ankle_prosthetic, measured.prosthetic_ankle) * kDeg;
}

// The healthy cycle's angles and force against the record, both feet's stance shares.
void compare_with_record(const MeasuredGait& measured, const GaitQualitySettings& settings, GaitQuality& q) {
  const double bw = settings.body_weight;
  q.thigh_rms = rms_difference(q.healthy_cycle.thigh, measured.thigh) * kDeg;
  q.knee_rms = rms_difference(q.healthy_cycle.knee, measured.knee) * kDeg;
  q.ankle_rms = rms_difference(q.healthy_cycle.ankle, measured.ankle) * kDeg;
  q.force_rms = rms_difference(q.healthy_cycle.force_healthy, measured.vertical_force);
  q.stance_share_healthy = stance_share(q.healthy_cycle.force_healthy, settings.contact_threshold / bw);
  q.stance_share_prosthetic = stance_share(q.prosthetic_cycle.force_prosthetic, settings.contact_threshold / bw);
  q.stance_share_measured = measured.stance_share;
  q.stance_share_measured_prosthetic = measured.amputee_pair ? measured.prosthetic_stance_share : measured.stance_share;
}

// Stride and step times and lengths (the hip's progression, column `cx`) of the healthy cycle,
// with the prosthetic strike inside it, and their symmetry.
void stride_and_steps(const Trajectory& tr, int cx, const CycleStrikes& s, GaitQuality& q) {
  auto hip_x = [&](double t) { return tr.interpolate(cx, t); };
  q.stride_time = s.h1->t - s.h0->t;
  q.stride_length = hip_x(s.h1->t) - hip_x(s.h0->t);
  q.speed = q.stride_length / q.stride_time;
  q.step_time_prosthetic = s.p_mid->t - s.h0->t;
  q.step_time_healthy = s.h1->t - s.p_mid->t;
  q.step_length_prosthetic = hip_x(s.p_mid->t) - hip_x(s.h0->t);
  q.step_length_healthy = hip_x(s.h1->t) - hip_x(s.p_mid->t);
  q.step_time_symmetry = symmetry_index(q.step_time_healthy, q.step_time_prosthetic);
  q.step_length_symmetry = symmetry_index(q.step_length_healthy, q.step_length_prosthetic);
}

}  // namespace

GaitQuality assess_gait(const Trajectory& tr, const GaitSteps& steps, const MeasuredGait& measured,
                        const GaitQualitySettings& settings) {
  GaitQuality q;
  q.settings = settings;
  q.amputee.present = measured.amputee_pair;  // judged by the amputee targets, also when no cycle is complete
  if (measured.amputee_pair) measured_amputee_features(measured, settings, q.amputee);
  if (!(settings.body_weight > 0)) throw ParameterError("gait quality: body weight must be positive");
  const CycleStrikes strikes = cycle_strikes(tr, steps);
  if (!strikes.h0) {
    q.message = "no complete healthy gait cycle (healthy strike, prosthetic strike, healthy strike) in the walk";
    return q;
  }
  const int cx = tr.column("x");
  const CycleSampler sampler(tr, settings.phases, settings.body_weight, measured.amputee_pair);
  healthy_cycle_extremes(sampler.resample(q.healthy_cycle, strikes.h0->t, strikes.h1->t), settings, q);
  // Prosthetic cycle: the last complete one (prosthetic strike to prosthetic strike).
  if (!strikes.p_prev) {
    q.message = "no complete prosthetic cycle in the walk";
    return q;
  }
  const Window wp = sampler.resample(q.prosthetic_cycle, strikes.p_prev->t, strikes.p_last->t);
  prosthetic_cycle_features(wp, strikes, measured, settings, q);
  compare_with_record(measured, settings, q);
  stride_and_steps(tr, cx, strikes, q);
  q.ok = true;
  return q;
}

nlohmann::json GaitQuality::targets() const {
  const GaitQualitySettings& s = settings;
  nlohmann::json t;
  auto upper = [&](const char* name, double value, double bound) {
    t[name] = {{"value", value}, {"at_most", bound}, {"met", ok && value <= bound}};
  };
  auto lower = [&](const char* name, double value, double bound) {
    t[name] = {{"value", value}, {"at_least", bound}, {"met", ok && value >= bound}};
  };
  auto phases = [&](const char* name, int value, int target) {
    t[name] = {{"value", value}, {"equal_to", target}, {"met", ok && value == target}};
  };
  if (amputee.present) {
    // Against an amputee's record pair (params/gait_quality_amputee.yaml).
    const GaitQualitySettings::Amputee& a = s.amputee;
    upper("sound_thigh_rms_deg", thigh_rms, a.thigh_rms_max);
    upper("sound_knee_rms_deg", knee_rms, a.knee_rms_max);
    upper("sound_ankle_rms_deg", ankle_rms, a.ankle_rms_max);
    upper("prosthetic_thigh_rms_deg", amputee.prosthetic_thigh_rms, a.prosthetic_thigh_rms_max);
    upper("prosthetic_knee_rms_deg", prosthetic_knee_rms, a.prosthetic_knee_rms_max);
    upper("prosthetic_knee_stance_max_deg", amputee.knee_stance_max_model, a.prosthetic_knee_stance_max);
    upper("grf_peak_healthy_bw", force_peak_healthy, a.grf_peak_max);
    upper("grf_peak_prosthetic_bw", force_peak_prosthetic, a.grf_peak_max);
    phases("contact_phases_healthy", contact_phases_healthy, a.contact_phases);
    phases("contact_phases_prosthetic", contact_phases_prosthetic, a.contact_phases);
    const double lo = amputee.belt_speed - a.speed_tolerance, hi = amputee.belt_speed + a.speed_tolerance;
    t["speed_m_s"] = {{"value", speed}, {"between", {lo, hi}}, {"met", ok && speed >= lo && speed <= hi}};
    stance_share_targets(t, ok, s.stance_share_tolerance);
    return t;
  }
  upper("thigh_rms_deg", thigh_rms, s.thigh_rms_max);
  upper("knee_rms_deg", knee_rms, s.knee_rms_max);
  upper("ankle_rms_deg", ankle_rms, s.ankle_rms_max);
  lower("healthy_knee_min_deg", healthy_knee_min, s.healthy_knee_min);
  lower("prosthetic_knee_swing_peak_deg", prosthetic_knee_peak, s.prosthetic_knee_peak_min);
  upper("grf_peak_healthy_bw", force_peak_healthy, s.grf_peak_max);
  upper("grf_peak_prosthetic_bw", force_peak_prosthetic, s.grf_peak_max);
  if (std::isfinite(force_rms)) upper("grf_rms_healthy_vs_plate_bw", force_rms, s.grf_rms_max);
  phases("contact_phases_healthy", contact_phases_healthy, s.contact_phases);
  phases("contact_phases_prosthetic", contact_phases_prosthetic, s.contact_phases);
  stance_share_targets(t, ok, s.stance_share_tolerance);
  t["speed_m_s"] = {{"value", speed}, {"between", {s.speed_min, s.speed_max}},
                    {"met", ok && speed >= s.speed_min && speed <= s.speed_max}};
  return t;
}

void GaitQuality::stance_share_targets(nlohmann::json& t, bool cycle_ok, double tol) const {
  // Each foot's stance share against its measured one (no foot dragging through swing).
  const auto within = [&](const char* name, double value, double measured) {
    if (!std::isfinite(measured)) return;
    t[name] = {{"value", value}, {"within", {measured - tol, measured + tol}}, {"met", cycle_ok && std::abs(value - measured) <= tol}};
  };
  within("stance_share_healthy_percent", stance_share_healthy, stance_share_measured);
  within("stance_share_prosthetic_percent", stance_share_prosthetic, stance_share_measured_prosthetic);
}

bool GaitQuality::all_targets_met() const {
  const nlohmann::json t = targets();
  for (const auto& item : t.items())
    if (!item.value()["met"].get<bool>()) return false;
  return ok;
}

nlohmann::json gait_quality_json(const GaitQuality& q, const MeasuredGait& m) {
  nlohmann::json j;
  j["ok"] = q.ok;
  if (!q.message.empty()) j["message"] = q.message;
  j["reference"] = {{"description", m.description}, {"period_s", m.period}, {"speed_m_s", m.speed},
                    {"body_mass_kg", m.body_mass}};
  j["healthy_cycle_s"] = {q.healthy_cycle.t_start, q.healthy_cycle.t_end};
  j["prosthetic_cycle_s"] = {q.prosthetic_cycle.t_start, q.prosthetic_cycle.t_end};
  j["angles_deg"] = {{"thigh_rms", q.thigh_rms}, {"knee_rms", q.knee_rms}, {"ankle_rms", q.ankle_rms},
                     {"prosthetic_knee_rms_vs_measured_knee", q.prosthetic_knee_rms},
                     {"thigh_range", {q.thigh_min, q.thigh_max}}, {"healthy_knee_min", q.healthy_knee_min},
                     {"prosthetic_knee_swing_peak", q.prosthetic_knee_peak}};
  j["vertical_force_bw"] = {{"peak_healthy", q.force_peak_healthy}, {"peak_prosthetic", q.force_peak_prosthetic},
                            {"rms_healthy_vs_plate", std::isfinite(q.force_rms) ? nlohmann::json(q.force_rms) : nlohmann::json()},
                            {"body_weight_N", q.settings.body_weight}};
  j["contact_phases_per_cycle"] = {{"healthy", q.contact_phases_healthy}, {"prosthetic", q.contact_phases_prosthetic},
                                   {"threshold_N", q.settings.contact_threshold}};
  auto finite = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  j["stance_share_percent"] = {{"healthy", finite(q.stance_share_healthy)}, {"prosthetic", finite(q.stance_share_prosthetic)},
                               {"measured", finite(q.stance_share_measured)},
                               {"measured_prosthetic", finite(q.stance_share_measured_prosthetic)}};
  j["steps"] = {{"healthy", {{"time_s", q.step_time_healthy}, {"length_m", q.step_length_healthy}}},
                {"prosthetic", {{"time_s", q.step_time_prosthetic}, {"length_m", q.step_length_prosthetic}}},
                {"symmetry_index_time_percent", q.step_time_symmetry},
                {"symmetry_index_length_percent", q.step_length_symmetry}};
  j["speed_m_s"] = q.speed;
  j["stride_time_s"] = q.stride_time;
  j["stride_length_m"] = q.stride_length;
  if (q.amputee.present) {
    const GaitQuality::Amputee& a = q.amputee;
    j["reference"]["prosthetic_side"] = {{"description", m.prosthetic_description}, {"period_s", m.prosthetic_period},
                                         {"belt_speed_m_s", m.belt_speed},
                                         {"contralateral_heel_strike_percent", m.contralateral_heel_strike}};
    j["amputee"] = {
        {"note", "healthy leg from its heel strike vs the sound side, prosthetic leg from its heel strike vs the prosthetic "
                 "side; angles_deg.thigh_rms, knee_rms, ankle_rms are the healthy leg's vs the sound side"},
        {"sound_rms_deg", {{"thigh", q.thigh_rms}, {"knee", q.knee_rms}, {"ankle", q.ankle_rms}}},
        {"prosthetic_rms_deg", {{"thigh", a.prosthetic_thigh_rms}, {"knee", q.prosthetic_knee_rms}, {"ankle", a.prosthetic_ankle_rms}}},
        {"prosthetic_knee_stance_max_deg", {{"model", a.knee_stance_max_model}, {"measured", a.knee_stance_max_measured},
                                            {"window_percent", {0.0, q.settings.amputee.stance_window}}}},
        {"prosthetic_knee_swing_peak", {{"model_deg", a.knee_swing_peak_model}, {"model_phase_percent", a.knee_swing_peak_phase_model},
                                        {"measured_deg", a.knee_swing_peak_measured},
                                        {"measured_phase_percent", a.knee_swing_peak_phase_measured}}},
        {"sound_thigh_most_extended_deg", {{"model", q.thigh_min}, {"measured", a.sound_thigh_min_measured}}},
        {"step_time_asymmetry_percent",
         {{"model", q.step_time_symmetry}, {"measured", a.step_time_asymmetry_measured},
          {"definition", "200 |t_sound - t_prosthetic| / (t_sound + t_prosthetic), the step ending with each foot's strike; "
                         "measured from contralateral_heel_strike"}}},
        {"step_times_s", {{"model_healthy", q.step_time_healthy}, {"model_prosthetic", q.step_time_prosthetic},
                          {"measured_sound", a.step_time_healthy_measured}, {"measured_prosthetic", a.step_time_prosthetic_measured}}}};
  }
  j["targets"] = q.targets();
  j["all_targets_met"] = q.all_targets_met();
  auto deg = [](const std::vector<double>& v) {
    std::vector<double> d;
    for (double x : v) d.push_back(x * kDeg);
    return d;
  };
  j["curves"] = {{"phase_percent", q.healthy_cycle.phase},
                 {"model_thigh_deg", deg(q.healthy_cycle.thigh)}, {"model_knee_deg", deg(q.healthy_cycle.knee)},
                 {"model_ankle_deg", deg(q.healthy_cycle.ankle)},
                 {"model_prosthetic_knee_deg", deg(q.prosthetic_cycle.knee_prosthetic)},
                 {"model_force_healthy_bw", q.healthy_cycle.force_healthy},
                 {"model_force_prosthetic_bw", q.prosthetic_cycle.force_prosthetic},
                 {"measured_thigh_deg", deg(m.thigh)}, {"measured_knee_deg", deg(m.knee)},
                 {"measured_ankle_deg", deg(m.ankle)}, {"measured_force_bw", m.vertical_force}};
  if (q.amputee.present) {
    j["curves"]["prosthetic_phase_percent"] = q.prosthetic_cycle.phase;
    j["curves"]["model_prosthetic_thigh_deg"] = deg(q.prosthetic_cycle.thigh_prosthetic);
    j["curves"]["model_prosthetic_ankle_deg"] = deg(q.prosthetic_cycle.ankle_prosthetic);
    j["curves"]["measured_prosthetic_thigh_deg"] = deg(m.prosthetic_thigh);
    j["curves"]["measured_prosthetic_knee_deg"] = deg(m.prosthetic_knee);
    j["curves"]["measured_prosthetic_ankle_deg"] = deg(m.prosthetic_ankle);
  }
  return j;
}

}  // namespace gait
