#include "runtime/signals/stride_import.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>
#include <sstream>

#include "runtime/signals/csv_table.hpp"
#include "runtime/signals/periodic_signal.hpp"
#include "runtime/support/atomic_file.hpp"

namespace gait {

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr int kSamples = 100;        // a closed cycle: 0, 1, ..., 99 % (100 % is 0 % again)
constexpr int kSubsteps = 10;        // the reconstruction's grid: 0.1 % of the cycle

// The four Dim 2 (sagittal) variables a side needs.
const char* const kVariables[] = {"PelvisAngles", "HipAngles", "KneeAngles", "AnkleAngles"};

// The leg below the hip for one set of joint angles: the chain hip - knee - ankle and the sole's
// heel and toe, a line `ankle_height` below the ankle, perpendicular to the foot's axis, with the
// ankle `heel_share` of the foot length ahead of the heel (the model's foot: MODEL.md r_f).
struct LegGeometry {
  double thigh = 0, shank = 0, foot = 0, ankle_height = 0, heel_share = 0;
};
struct LegPose {
  double depth = 0;       // m, the sole's lowest point below the hip (the hip height if it stands)
  double x_heel = 0, x_toe = 0;  // m, ahead of the hip
  bool toe_lowest = false;
};

LegPose leg_pose(const LegGeometry& g, double thigh, double knee, double ankle) {
  const double shank = thigh - knee, foot = shank + ankle;  // data/README.md conventions
  const double ax = g.thigh * std::sin(thigh) + g.shank * std::sin(shank);
  const double ay = -(g.thigh * std::cos(thigh) + g.shank * std::cos(shank));
  const double sx = ax + g.ankle_height * std::sin(foot), sy = ay - g.ankle_height * std::cos(foot);
  const double heel_y = sy - g.heel_share * g.foot * std::sin(foot);
  const double toe_y = sy + (1 - g.heel_share) * g.foot * std::sin(foot);
  LegPose p;
  p.x_heel = sx - g.heel_share * g.foot * std::cos(foot);
  p.x_toe = sx + (1 - g.heel_share) * g.foot * std::cos(foot);
  p.toe_lowest = toe_y < heel_y;
  p.depth = -std::min(heel_y, toe_y);
  return p;
}

// A closed cycle's value at any phase [%] (periodic, linear between the 1 % samples).
double at_phase(const std::vector<double>& cycle, double phase) {
  double p = std::fmod(phase, kSamples);
  if (p < 0) p += kSamples;
  const int i = std::min(static_cast<int>(p), kSamples - 1);
  const double w = p - i;
  return (1 - w) * cycle[i] + w * cycle[(i + 1) % kSamples];
}

// The 101 samples 0..100 % of one stride made periodic: the end-minus-start drift is removed
// linearly (a stride is not exactly periodic), so sample 100 equals sample 0 and is dropped.
std::vector<double> closed_cycle(const std::vector<double>& v) {
  std::vector<double> c(kSamples);
  const double drift = v[kSamples] - v[0];
  for (int i = 0; i < kSamples; ++i) c[i] = v[i] - drift * i / kSamples;
  return c;
}

struct SideAngles {
  const std::vector<double>& thigh;
  const std::vector<double>& knee;
  const std::vector<double>& ankle;
  LegPose pose(const LegGeometry& g, double phase) const {
    return leg_pose(g, at_phase(thigh, phase), at_phase(knee, phase), at_phase(ankle, phase));
  }
};

// Toe-off by the kinematic rule of Zeni et al. (2008, Gait Posture 27:710): the toe at its most
// behind the hip, sought from 40 to 90 % of the cycle.
double kinematic_toe_off(const LegGeometry& g, const SideAngles& side) {
  double best = 40, lowest = 1e9;
  for (int j = 40 * kSubsteps; j <= 90 * kSubsteps; ++j) {
    const double phase = static_cast<double>(j) / kSubsteps;
    const double x = side.pose(g, phase).x_toe;
    if (x < lowest) lowest = x, best = phase;
  }
  return best;
}

std::string format(double v, int precision = 6) {
  std::ostringstream os;
  os.precision(precision);
  os << v;
  return os.str();
}

std::string yaml_quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) out += (ch == '"' || ch == '\\') ? std::string("\\") + ch : std::string(1, ch);
  return out + "\"";
}

// Whether the phase `phase` [%] lies in a side's stance, from its heel strike `start` to its
// toe-off `start + toe_off` (mod 100).
bool in_stance(double phase, double start, double toe_off) {
  double p = std::fmod(phase - start, kSamples);
  if (p < 0) p += kSamples;
  return p <= toe_off;
}

// Both feet stand on the ground in the two double supports: from the sound heel strike to the
// prosthetic toe-off and from the prosthetic heel strike to the sound toe-off. With the sound heel
// strike at `phase` % of the prosthetic cycle, the RMS over those intervals of the difference of
// the two chains' depths [m] (NaN when the stances leave no double support).
double contralateral_mismatch(const LegGeometry& g, const SideAngles& prosthetic, const SideAngles& sound,
                              double toe_off_prosthetic, double toe_off_sound, double phase) {
  double sum = 0;
  int count = 0;
  for (int j = 0; j < kSamples * kSubsteps; ++j) {
    const double a = static_cast<double>(j) / kSubsteps;
    if (!in_stance(a, 0, toe_off_prosthetic) || !in_stance(a, phase, toe_off_sound)) continue;
    const double d = prosthetic.pose(g, a).depth - sound.pose(g, a - phase).depth;
    sum += d * d, ++count;
  }
  return count ? std::sqrt(sum / count) : NAN;
}

// Missing samples of a stride (empty, NaN or NA fields) filled by linear interpolation between
// their neighbours, as a marker gap is; a gap longer than kMaxGap samples, or one at an end of the
// cycle, is a DataError naming the file and line (there is nothing to interpolate from).
constexpr int kMaxGap = 5;
void fill_gaps(std::vector<double>& v, const std::vector<int>& missing, const std::string& path, int line,
               std::vector<std::string>* notes) {
  if (missing.empty()) return;
  for (std::size_t a = 0; a < missing.size();) {
    std::size_t b = a;
    while (b + 1 < missing.size() && missing[b + 1] == missing[b] + 1) ++b;
    const int first = missing[a], last = missing[b];
    if (first == 0 || last == kSamples || last - first + 1 > kMaxGap)
      throw DataError(where(path, line) + ": " + std::to_string(last - first + 1) + " missing samples at GCpc_" +
                      std::to_string(first) + (first == 0 || last == kSamples ? " (at an end of the cycle)" : "") +
                      "; at most " + std::to_string(kMaxGap) + " inside the cycle are interpolated");
    for (int p = first; p <= last; ++p)
      v[p] = v[first - 1] + (v[last + 1] - v[first - 1]) * (p - first + 1) / (last - first + 2);
    a = b + 1;
  }
  if (notes)
    notes->push_back(where(path, line) + ": " + std::to_string(missing.size()) +
                     " missing samples filled by linear interpolation");
}

}  // namespace

double trial_speed(const std::string& trial, const std::string& where) {
  static const std::regex speed(R"((\d+)p(\d+))");
  std::smatch m;
  if (!std::regex_search(trial, m, speed))
    throw DataError(where + ": trial name '" + trial + "' holds no speed (expected e.g. 0p8 for 0.8 m/s); give --speed");
  return std::stod(m[1].str() + "." + m[2].str());
}

namespace {

// The columns of a table of time-normalised strides.
struct StrideColumns {
  std::size_t subject, trial, side, variable, dim, stride;
  std::vector<std::size_t> phase;  // GCpc_0 .. GCpc_100
};
StrideColumns stride_columns(const CsvTable& table, const std::string& path) {
  StrideColumns c{column_index(table, path, "subject"),      column_index(table, path, "TrialName"),
                  column_index(table, path, "Side"),         column_index(table, path, "VariableName"),
                  column_index(table, path, "Dim"),          column_index(table, path, "StrideID"),
                  {}};
  for (int p = 0; p <= kSamples; ++p) c.phase.push_back(column_index(table, path, "GCpc_" + std::to_string(p)));
  return c;
}

// The rows of one side's first stride.
struct SideRows {
  std::string trial, stride_id;
  std::map<std::string, std::vector<double>> degrees;  // variable -> 101 values
  std::vector<int> lines;
};

// A row's 101 samples [deg], the missing ones (empty, NaN or NA) filled by fill_gaps.
std::vector<double> row_samples(const std::vector<std::string>& row, const StrideColumns& c, const std::string& path,
                                int line, std::vector<std::string>* notes) {
  std::vector<double> v;
  std::vector<int> missing;
  for (int p = 0; p <= kSamples; ++p) {
    const std::string& field = row[c.phase[p]];
    if (field.empty() || field == "NaN" || field == "nan" || field == "NA") {
      missing.push_back(p);
      v.push_back(NAN);
    } else {
      v.push_back(parse_number(field, path, line, "GCpc_" + std::to_string(p)));
    }
  }
  fill_gaps(v, missing, path, line, notes);
  return v;
}

// The sagittal (Dim 2) rows of kVariables of subject `code`'s first stride on each side (L, R);
// every subject of the file, in order, into `subjects`.
std::map<std::string, SideRows> sagittal_rows(const CsvTable& table, const StrideColumns& c, const std::string& path,
                                              const std::string& code, std::vector<std::string>& subjects,
                                              std::vector<std::string>* notes) {
  std::map<std::string, SideRows> sides;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    const int line = table.lines[r];
    if (std::find(subjects.begin(), subjects.end(), row[c.subject]) == subjects.end()) subjects.push_back(row[c.subject]);
    if (row[c.subject] != code) continue;
    const std::string& side = row[c.side];
    if (side != "L" && side != "R") throw DataError(where(path, line, "Side") + ": '" + side + "' is neither L nor R");
    const std::string& variable = row[c.variable];
    if (std::find_if(std::begin(kVariables), std::end(kVariables), [&](const char* v) { return variable == v; }) ==
        std::end(kVariables))
      continue;
    if (parse_number(row[c.dim], path, line, "Dim") != 2) continue;  // Dim 2: the sagittal plane
    SideRows& rows = sides[side];
    if (rows.stride_id.empty()) rows.trial = row[c.trial], rows.stride_id = row[c.stride];
    if (row[c.stride] != rows.stride_id) {
      if (notes)
        notes->push_back(where(path, line) + ": " + code + " side " + side + " has another stride (StrideID " +
                         row[c.stride] + "); the first, " + rows.stride_id + ", is used");
      continue;
    }
    if (rows.degrees.count(variable))
      throw DataError(where(path, line) + ": " + variable + " Dim 2 of " + code + " side " + side + " stride " +
                      rows.stride_id + " appears twice");
    rows.degrees[variable] = row_samples(row, c, path, line, notes);
    rows.lines.push_back(line);
  }
  return sides;
}

// One side's stride in the model's angles [rad]; DataError when a variable is missing.
NormalisedStride side_stride(const std::string& path, const std::string& code, const std::string& side,
                             const SideRows& rows) {
  for (const char* variable : kVariables)
    if (!rows.degrees.count(variable))
      throw DataError("'" + path + "': " + code + " side " + side + " stride " + rows.stride_id + " has no " +
                      variable + " Dim 2 row");
  NormalisedStride s;
  s.subject = code, s.trial = rows.trial, s.side = side, s.stride_id = rows.stride_id;
  const auto& pelvis = rows.degrees.at("PelvisAngles");
  const auto& hip = rows.degrees.at("HipAngles");
  for (int p = 0; p <= kSamples; ++p) {
    // Plug-in Gait: hip flexion is the thigh against the pelvis, pelvic tilt positive anterior,
    // so the thigh from the vertical is hip flexion minus tilt (the data's README).
    s.thigh.push_back((hip[p] - pelvis[p]) * kDegToRad);
    s.knee.push_back(rows.degrees.at("KneeAngles")[p] * kDegToRad);
    s.ankle.push_back(rows.degrees.at("AnkleAngles")[p] * kDegToRad);
  }
  std::ostringstream src;
  src << path << " lines";
  for (int l : rows.lines) src << " " << l;
  s.source = src.str();
  return s;
}

}  // namespace

std::vector<NormalisedStride> read_normalised_strides(const std::string& path, const std::string& code,
                                                      std::vector<std::string>* notes) {
  const CsvTable table = read_csv_table(path);
  const StrideColumns columns = stride_columns(table, path);
  std::vector<std::string> subjects;
  const std::map<std::string, SideRows> sides = sagittal_rows(table, columns, path, code, subjects, notes);
  if (sides.empty()) {
    std::string known;
    for (const auto& s : subjects) known += (known.empty() ? "" : ", ") + s;
    throw DataError("'" + path + "' has no rows of subject '" + code + "' (subjects in the file: " + known + ")");
  }
  std::vector<NormalisedStride> out;
  for (const auto& [side, rows] : sides) out.push_back(side_stride(path, code, side, rows));
  return out;
}

StrideSubject read_stride_subject(const std::string& path, const std::string& code) {
  const CsvTable table = read_csv_table(path);
  const std::size_t i_code = column_index(table, path, "Subject Code"), i_mass = column_index(table, path, "Mass(kg)"),
                    i_height = column_index(table, path, "Height(m)"),
                    i_side = column_index(table, path, "Amputation side"),
                    i_knee = column_index(table, path, "Prescribed Prosthesis Knee");
  const auto optional_column = [&](const std::string& name) -> long {
    const auto it = std::find(table.header.begin(), table.header.end(), name);
    return it == table.header.end() ? -1 : static_cast<long>(it - table.header.begin());
  };
  const long i_foot = optional_column("Prescribed Prosthesis Ankle"), i_sex = optional_column("Gender");
  std::string known;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    known += (known.empty() ? "" : ", ") + row[i_code];
    if (row[i_code] != code) continue;
    const int line = table.lines[r];
    StrideSubject s;
    s.code = code;
    s.body_mass = parse_number(row[i_mass], path, line, "Mass(kg)");
    s.height = parse_number(row[i_height], path, line, "Height(m)");
    s.amputated_side = row[i_side];
    if (s.amputated_side == "L" || s.amputated_side == "left") s.amputated_side = "Left";
    if (s.amputated_side == "R" || s.amputated_side == "right") s.amputated_side = "Right";
    if (s.amputated_side != "Left" && s.amputated_side != "Right")
      throw DataError(where(path, line, "Amputation side") + ": '" + s.amputated_side + "' is neither Left nor Right");
    s.knee = row[i_knee];
    if (i_foot >= 0) s.foot = row[i_foot];
    if (i_sex >= 0) s.sex = row[i_sex];
    s.source = where(path, line);
    if (!(s.height > 0.5 && s.height < 2.5))
      throw DataError(where(path, line, "Height(m)") + ": " + format(s.height) + " m is not a human height (0.5-2.5 m)");
    if (!(s.body_mass > 15 && s.body_mass < 300))
      throw DataError(where(path, line, "Mass(kg)") + ": " + format(s.body_mass) + " kg is not a human mass (15-300 kg)");
    return s;
  }
  throw DataError("'" + path + "' has no subject '" + code + "' (subjects: " + known + ")");
}

StrideImportSettings StrideImportSettings::from(const ParameterSet& p, const ParameterSet& anthropometry) {
  StrideImportSettings s;
  s.thigh_per_height = anthropometry.get_positive("thigh_length_fraction", "1");
  s.shank_per_height = anthropometry.get_positive("shank_length_fraction", "1");
  s.foot_per_height = anthropometry.get_positive("foot_length_fraction", "1");
  s.ankle_height_per_height = p.get_nonnegative("ankle_height_per_height", "1");
  s.heel_share = check_range(p.where("heel_share") + ": heel_share", p.get("heel_share", "1"), 0.0, 1.0);
  s.hip_harmonics = static_cast<int>(check_range(p.where("hip_harmonics") + ": hip_harmonics",
                                                 p.get("hip_harmonics", "1"), 1, 40));
  s.contralateral_min = p.get("contralateral_search_min", "%");
  s.contralateral_max = p.get("contralateral_search_max", "%");
  if (!(s.contralateral_min > 0 && s.contralateral_min < s.contralateral_max && s.contralateral_max < 100))
    throw ParameterError(p.where("contralateral_search_min") + ": the search range of the contralateral heel strike must satisfy 0 < min < max < 100 %");
  s.stance_penetration = p.get_nonnegative("stance_penetration", "m");
  return s;
}

StrideImportSettings StrideImportSettings::load(const std::string& params_dir) {
  return from(load_params(params_dir, "stride_import.yaml"), load_params(params_dir, "anthropometry.yaml"));
}

namespace {

// The stride of each side, the prosthetic one by the subject's amputated side, each checked to be
// sagittal: Dim 2 is the sagittal plane if the knee flexes in swing (the README infers it from the
// ranges); a knee row of another plane has no such peak.
std::pair<const NormalisedStride*, const NormalisedStride*> prosthetic_and_sound(
    const std::vector<NormalisedStride>& strides, const StrideSubject& subject) {
  const std::string prosthetic_side = subject.amputated_side == "Left" ? "L" : "R";
  const NormalisedStride* prosthetic = nullptr;
  const NormalisedStride* sound = nullptr;
  for (const auto& s : strides) (s.side == prosthetic_side ? prosthetic : sound) = &s;
  if (!prosthetic || !sound)
    throw DataError(subject.code + ": needs a stride of each side (prosthetic side " + prosthetic_side + ", from " +
                    subject.source + ")");
  for (const NormalisedStride* s : {prosthetic, sound}) {
    const double peak = *std::max_element(s->knee.begin() + 50, s->knee.begin() + 91) / kDegToRad;
    if (peak < 20)
      throw DataError(s->source + ": KneeAngles Dim 2 of " + s->subject + " side " + s->side + " peaks at " +
                      format(peak, 3) + " deg in 50-90 % of the cycle; a sagittal knee flexes 20 deg or more in swing");
  }
  return {prosthetic, sound};
}

// The sound heel strike in the prosthetic cycle [%]: where the double supports have both feet on
// the ground, i.e. both chains equally deep (searched on a 0.05 % grid), unless given.
double contralateral_heel_strike(const LegGeometry& leg, const SideAngles& prosthetic, const SideAngles& sound,
                                 double to_p, double to_s, const StrideImportSettings& settings, double given,
                                 const std::string& code) {
  double phase = given;
  if (std::isnan(phase)) {
    double best = INFINITY;
    for (int j = static_cast<int>(std::ceil(settings.contralateral_min * 20));
         j <= static_cast<int>(std::floor(settings.contralateral_max * 20)); ++j) {
      const double m = contralateral_mismatch(leg, prosthetic, sound, to_p, to_s, j / 20.0);
      if (m < best) best = m, phase = j / 20.0;
    }
    if (!std::isfinite(best))
      throw DataError(code + ": no sound heel strike in " + format(settings.contralateral_min) + "-" +
                      format(settings.contralateral_max) + " % of the prosthetic cycle leaves a double support (toe-offs at " +
                      format(to_p, 3) + " and " + format(to_s, 3) + " %)");
  }
  check_range("contralateral heel strike [% of the prosthetic cycle]", phase, 1.0, 99.0);
  return phase;
}

// Over the prosthetic cycle on a 0.1 % grid: the hip is as high as the standing leg reaches and
// advances by as much as that foot's lowest point retreats in the hip's frame (in double support,
// both legs stand: the mean; a phase where neither stands, the leg nearer its stance). Fills the
// import's grid (phase, both chains' depths, the hip height) and returns the progress [m] at each
// grid point and the cycle's end.
std::vector<double> reconstruct_hip(const LegGeometry& leg, const SideAngles& prosthetic, const SideAngles& sound,
                                    double phase, StrideImport& im) {
  const double to_p = im.prosthetic.toe_off, to_s = im.sound.toe_off;
  const int n = kSamples * kSubsteps;
  std::vector<double> progress(n + 1, 0.0);
  const auto retreat = [&](const SideAngles& side, const LegPose& now, double next_phase) {
    const LegPose next = side.pose(leg, next_phase);
    return now.toe_lowest ? now.x_toe - next.x_toe : now.x_heel - next.x_heel;
  };
  for (int j = 0; j < n; ++j) {
    const double a = static_cast<double>(j) / kSubsteps, b = static_cast<double>(j + 1) / kSubsteps;
    const LegPose pp = prosthetic.pose(leg, a), sp = sound.pose(leg, a - phase);
    bool p_stands = in_stance(a, 0, to_p), s_stands = in_stance(a, phase, to_s);
    if (!p_stands && !s_stands) (pp.depth >= sp.depth ? p_stands : s_stands) = true;
    const double weight = p_stands && s_stands ? 0.5 : 1.0;
    im.grid_phase.push_back(a);
    im.hip_height_raw.push_back(weight * ((p_stands ? pp.depth : 0) + (s_stands ? sp.depth : 0)));
    progress[j + 1] = progress[j] + weight * ((p_stands ? retreat(prosthetic, pp, b) : 0) +
                                              (s_stands ? retreat(sound, sp, b - phase) : 0));
    im.depth_prosthetic.push_back(pp.depth);
    im.depth_sound.push_back(sp.depth);
  }
  return progress;
}

// Smooth, periodic hip motion on each side's 1 % samples: Fourier series over the stride. The
// forward position is the kinematic progress scaled to the belt's advance per stride (v T; the
// same when T is estimated), less the mean progression.
void smooth_hip(const std::vector<double>& progress, int harmonics, StrideImport& im) {
  const int n = kSamples * kSubsteps;
  const double T = im.stride_time, advance = im.speed * T;
  std::vector<double> t(n), ahead(n);
  for (int j = 0; j < n; ++j) {
    t[j] = im.grid_phase[j] / kSamples * T;
    ahead[j] = progress[j] * advance / im.stride_length - advance * im.grid_phase[j] / kSamples;
  }
  const PeriodicSignal y = PeriodicSignal::fit(t, im.hip_height_raw, T, harmonics, false, im.subject.code + " hip height");
  const PeriodicSignal x = PeriodicSignal::fit(t, ahead, T, harmonics, false, im.subject.code + " hip progress");
  for (ImportedSide* side : {&im.prosthetic, &im.sound}) {
    // The sound cycle starts at its own strike, contralateral_heel_strike % into the prosthetic one.
    const double shift = side == &im.prosthetic ? 0.0 : im.prosthetic.contralateral_heel_strike;
    for (int i = 0; i < kSamples; ++i) {
      const double at = std::fmod(i + shift, kSamples) / kSamples * T;
      side->hip_y.push_back(y.value(at));
      side->hip_x.push_back(x.value(at));
    }
  }
}

}  // namespace

StrideImport import_strides(const std::vector<NormalisedStride>& strides, const StrideSubject& subject,
                            const StrideImportSettings& settings, const StrideImportOptions& options) {
  check_range("--cycles", options.cycles, 1, 1000);
  const auto [prosthetic, sound] = prosthetic_and_sound(strides, subject);
  StrideImport im;
  im.subject = subject;
  im.speed = std::isnan(options.speed) ? trial_speed(prosthetic->trial, prosthetic->source) : options.speed;
  check_range("belt speed [m/s]", im.speed, 0.05, 5.0);
  im.thigh_length = settings.thigh_per_height * subject.height;
  im.shank_length = settings.shank_per_height * subject.height;
  im.foot_length = settings.foot_per_height * subject.height;
  im.ankle_height = settings.ankle_height_per_height * subject.height;
  const LegGeometry leg{im.thigh_length, im.shank_length, im.foot_length, im.ankle_height, settings.heel_share};

  im.prosthetic.role = "prosthetic", im.sound.role = "sound";
  for (auto [side, stride] : {std::make_pair(&im.prosthetic, prosthetic), std::make_pair(&im.sound, sound)}) {
    side->stride = *stride;
    side->thigh = closed_cycle(stride->thigh);
    side->knee = closed_cycle(stride->knee);
    side->ankle = closed_cycle(stride->ankle);
  }
  const SideAngles p_angles{im.prosthetic.thigh, im.prosthetic.knee, im.prosthetic.ankle};
  const SideAngles s_angles{im.sound.thigh, im.sound.knee, im.sound.ankle};

  // Each side stands from its heel strike to its toe-off (the kinematic rule: no force plate).
  im.prosthetic.toe_off = kinematic_toe_off(leg, p_angles);
  im.sound.toe_off = kinematic_toe_off(leg, s_angles);
  const double to_p = im.prosthetic.toe_off, to_s = im.sound.toe_off;
  im.contralateral_estimated = std::isnan(options.contralateral_phase);
  const double phase = contralateral_heel_strike(leg, p_angles, s_angles, to_p, to_s, settings,
                                                 options.contralateral_phase, subject.code);
  im.double_support_mismatch = contralateral_mismatch(leg, p_angles, s_angles, to_p, to_s, phase);
  if (std::isnan(im.double_support_mismatch))
    throw ParameterError(subject.code + ": with the sound heel strike at " + format(phase, 4) +
                         " % the stances (toe-offs at " + format(to_p, 3) + " and " + format(to_s, 3) +
                         " %) leave no double support");
  im.prosthetic.contralateral_heel_strike = phase;
  im.sound.contralateral_heel_strike = kSamples - phase;

  const std::vector<double> progress = reconstruct_hip(leg, p_angles, s_angles, phase, im);
  im.stride_length = progress.back();
  if (!(im.stride_length > 0.05))
    throw DataError(subject.code + ": the kinematic stride length is " + format(im.stride_length, 3) +
                    " m; the strides do not describe forward walking with these segment lengths");
  im.stride_time_estimated = std::isnan(options.stride_time);
  im.stride_time = im.stride_time_estimated ? im.stride_length / im.speed : options.stride_time;
  check_range("stride time [s]", im.stride_time, 0.3, 5.0);
  smooth_hip(progress, settings.hip_harmonics, im);
  return im;
}

std::string StrideImport::describe() const {
  std::ostringstream os;
  os.precision(4);
  os << subject.code << ": segment lengths from height " << subject.height << " m (thigh " << thigh_length
     << ", shank " << shank_length << ", foot " << foot_length << ", ankle height " << ankle_height << " m); ";
  os << "sound heel strike at " << prosthetic.contralateral_heel_strike << " % of the prosthetic cycle ("
     << (contralateral_estimated ? "estimated: both feet on the ground in both double supports" : "given") << "; the two "
     << "chains then differ by " << double_support_mismatch * 1000 << " mm RMS); kinematic stride length "
     << stride_length << " m; stride time " << stride_time << " s ("
     << (stride_time_estimated ? "estimated: stride length / belt speed " : "given; belt speed ") << speed << " m/s)";
  return os.str();
}

void write_imported_side(const StrideImport& im, const ImportedSide& side, const std::string& stem, int cycles,
                         const StrideImportSettings& settings) {
  check_range("--cycles", cycles, 1, 1000);
  const double T = im.stride_time, dt = T / kSamples;
  {
    AtomicFile csv(stem + ".csv");
    std::ostream& out = csv.stream();
    out << "t,hip_x,hip_y,hip_x_ground,thigh_angle,knee_angle,shank_angle,ankle_angle,foot_angle\n";
    out.precision(10);
    for (int r = 0; r <= cycles * kSamples; ++r) {
      const int i = r % kSamples;
      const double t = r * dt;
      const double shank = side.thigh[i] - side.knee[i];
      out << t << "," << side.hip_x[i] << "," << side.hip_y[i] << "," << im.speed * t + side.hip_x[i] << ","
          << side.thigh[i] << "," << side.knee[i] << "," << shank << "," << side.ankle[i] << "," << shank + side.ankle[i]
          << "\n";
    }
    csv.commit();
  }
  {
    AtomicFile events(stem + "_events.csv");
    std::ostream& out = events.stream();
    out << "event,t,method\n";
    out.precision(10);
    for (int k = 0; k <= cycles; ++k) {
      out << "heel_strike," << k * T << ",record\n";
      if (k < cycles) out << "toe_off," << (k + side.toe_off / kSamples) * T << ",record\n";
    }
    events.commit();
  }
  AtomicFile yaml(stem + ".subject.yaml");
  std::ostream& out = yaml.stream();
  const std::string strides_note = "side " + side.stride.side + ", trial " + side.stride.trial + ", stride " + side.stride.stride_id;
  out << "# " << im.subject.code << ", " << side.role << " side (" << strides_note << "), imported by import_strides from "
      << side.stride.source << " and " << im.subject.source << ".\n# " << im.describe() << "\n";
  const auto entry = [&](const std::string& name, double value, const std::string& unit, const std::string& note) {
    out << name << ": {value: " << format(value, 8) << ", unit: " << yaml_quoted(unit) << ", note: " << yaml_quoted(note) << "}\n";
  };
  const auto text = [&](const std::string& name, const std::string& value) {
    out << name << ": {text: " << yaml_quoted(value) << "}\n";
  };
  entry("height", im.subject.height, "m", "subject table");
  entry("body_mass", im.subject.body_mass, "kg", "subject table, with the prosthesis");
  entry("subject_thigh_length", im.thigh_length, "m", format(settings.thigh_per_height) + " x height (Winter 2009, Table 4.1)");
  entry("subject_shank_length", im.shank_length, "m", format(settings.shank_per_height) + " x height (Winter 2009, Table 4.1)");
  entry("belt_speed", im.speed, "m/s", "treadmill belt, from the trial name " + side.stride.trial);
  entry("stride_time", T, "s",
        im.stride_time_estimated ? "estimated: kinematic stride length / belt speed (import_strides; about +-10 %)"
                                 : "given (--stride-time)");
  entry("stride_length", im.stride_length, "m", "kinematic: the supporting feet's retreat in the hip frame over a cycle");
  entry("contralateral_heel_strike", side.contralateral_heel_strike, "%",
        std::string("the other side's heel strike in this side's cycle, ") +
            (im.contralateral_estimated ? "estimated: both chains equally deep in both double supports" : "given"));
  entry("double_support_mismatch", im.double_support_mismatch, "m", "RMS depth difference of the two chains over the double supports");
  entry("toe_off", side.toe_off, "%", "the toe most behind the hip (Zeni et al. 2008)");
  entry("stance_penetration", settings.stance_penetration, "m", "target mean sole penetration of a straight prosthetic leg over stance (params/stride_import.yaml)");
  text("side", side.role);
  text("amputated_side", im.subject.amputated_side);
  text("knee", im.subject.knee);
  if (!im.subject.foot.empty()) text("foot", im.subject.foot);
  yaml.commit();
}

}  // namespace gait
