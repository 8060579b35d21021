// Knee fits on imported amputee records: a synthetic time-normalised record made from the model
// at known k, c goes through the importer and the fit recovers k and c; and a fit with more free
// parameters never ends worse than its nested k, c fit.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "runtime/prosthesis/knee_fit.hpp"
#include "runtime/signals/stride_import.hpp"
#include "tests/temp_dir.hpp"

using namespace gait;

namespace {

const std::string kStrides = std::string(GAIT_SOURCE_DIR) + "/data/amputee/hood2020_strides.csv";
const std::string kSubjects = std::string(GAIT_SOURCE_DIR) + "/data/amputee/subjects.csv";

StrideImportSettings settings() {
  return StrideImportSettings::load(default_params_dir());
}

// The prosthetic side of an import as a record in `dir` and the experiment that it drives.
ProsthesisExperiment experiment_of(const StrideImport& im, const std::string& dir, const std::string& model) {
  write_imported_side(im, im.prosthetic, dir + "/" + im.subject.code, 4, settings());
  ProsthesisExperimentOptions o;
  o.gait_csv = dir + "/" + im.subject.code + ".csv";
  o.events_csv = dir + "/" + im.subject.code + "_events.csv";
  o.subject_file = dir + "/" + im.subject.code + ".subject.yaml";
  o.model = model;
  return ProsthesisExperiment(o);
}

// A stride table of the study's format holding `strides` (pelvis level, so the thigh is the hip
// angle), in degrees.
void write_table(const std::string& path, const std::vector<NormalisedStride>& strides) {
  std::ofstream out(path);
  out << "subject,TrialName,Side,VariableName,Dim,StrideID";
  for (int p = 0; p <= 100; ++p) out << ",GCpc_" << p;
  out << "\n";
  out.precision(17);
  for (const NormalisedStride& s : strides) {
    const std::vector<std::pair<std::string, std::vector<double>>> rows = {
        {"PelvisAngles", std::vector<double>(101, 0.0)}, {"HipAngles", s.thigh}, {"KneeAngles", s.knee}, {"AnkleAngles", s.ankle}};
    for (const auto& [name, values] : rows) {
      out << s.subject << "," << s.trial << "," << s.side << "," << name << ",2," << s.stride_id;
      for (double v : values) out << "," << v * 180 / M_PI;
      out << "\n";
    }
  }
}

}  // namespace

// TF19's strides with the prosthetic knee replaced by the single-axis knee's own response at a
// known k, c to the hip motion the importer reconstructs (a few rounds, since the knee moves the
// stance chain and so the hip), written as a study table, imported, and fitted from half the
// truth: the fit gives back k and c. The target is the knee simulated on the record the importer
// wrote, which holds the table's knee to within the last round's change.
TEST(AmputeeFits, SyntheticTimeNormalisedRecordThroughTheImporterGivesBackKAndC) {
  gait_test::TempDir dir("amputee_fit");
  std::vector<NormalisedStride> strides = read_normalised_strides(kStrides, "TF19");
  const StrideSubject subject = read_stride_subject(kSubjects, "TF19");
  StrideImportOptions fixed;  // the stride time and the phase held, so only the knee changes
  const StrideImport first = import_strides(strides, subject, settings(), fixed);
  fixed.stride_time = first.stride_time;
  fixed.contralateral_phase = first.prosthetic.contralateral_heel_strike;
  const double k = 30, c = 3.5;  // N m/rad, N m s/rad: the order of TF19's fit
  NormalisedStride& prosthetic = strides[0].side == "L" ? strides[0] : strides[1];
  for (int round = 0; round < 3; ++round) {
    const ProsthesisExperiment e = experiment_of(import_strides(strides, subject, settings(), fixed), dir.path(),
                                                 "prosthesis_single_axis");
    const ProsthesisRun run = e.simulate(k, c, 6);
    ASSERT_TRUE(run.ok()) << run.sim.message;
    ASSERT_EQ(run.knee_model.size(), 101u);  // the cycle's samples are the table's 0..100 %
    prosthetic.knee = run.knee_model;
  }
  const std::string table = dir.path().string() + "/strides.csv";
  write_table(table, strides);
  const ProsthesisExperiment e = experiment_of(import_strides(read_normalised_strides(table, "TF19"), subject, settings(), fixed),
                                               dir.path(), "prosthesis_single_axis");
  // The record's knee is the table's, in radians, at the table's per cent of the cycle.
  const std::vector<double>& recorded = e.cycle().column("knee_angle");
  ASSERT_EQ(recorded.size(), 101u);
  for (int i = 0; i < 100; ++i) EXPECT_NEAR(recorded[i], prosthetic.knee[i] - (prosthetic.knee[100] - prosthetic.knee[0]) * i / 100, 1e-9);
  const ProsthesisRun truth = e.simulate(k, c, 6);
  ASSERT_TRUE(truth.ok()) << truth.sim.message;
  double change = 0;
  for (int i = 0; i <= 100; ++i) change = std::max(change, std::abs(truth.knee_model[i] - recorded[i]));
  EXPECT_LT(change * 180 / M_PI, 3.0);  // deg: the record and its knee's response nearly agree
  KneeFitOptions options;
  options.start = {{"k", k / 2}, {"c", c / 2}};
  options.profiles = false;
  options.run.progress = false;
  const KneeFitResult fit = fit_knee(e, options, truth.knee_model);
  ASSERT_TRUE(fit.converged) << fit.report;
  EXPECT_NEAR(fit.parameters[0].value / k, 1.0, 0.01);
  EXPECT_NEAR(fit.parameters[1].value / c, 1.0, 0.01);
  EXPECT_LT(fit.rms_deg, 0.01);
}

// On the bundled record from half the paper's k and c, without the start grid, Levenberg-
// Marquardt over k, c and the cylinder's lower mount stops in a local minimum above the k, c
// fit's optimum; started from the nested optimum as well, it ends at or below it.
TEST(AmputeeFits, ALargerFitNeverEndsWorseThanItsNestedFit) {
  const ProsthesisExperiment experiment(ProsthesisExperimentOptions{});
  KneeFitOptions options;
  options.free = {"k", "c", "cylinder_lower_offset"};
  options.cycles = 4;
  options.grid_points = 0;
  options.profiles = false;
  options.run.progress = false;
  options.start_from_nested = false;
  const KneeFitResult alone = fit_knee(experiment, options);
  options.start_from_nested = true;
  const KneeFitResult nested_start = fit_knee(experiment, options);
  ASSERT_TRUE(std::isfinite(nested_start.nested_rms_deg));
  std::printf("k, c, mount alone %.3f deg; nested k, c %.3f deg; from the nested optimum too %.3f deg\n", alone.rms_deg,
              nested_start.nested_rms_deg, nested_start.rms_deg);
  EXPECT_GT(alone.rms_deg, nested_start.nested_rms_deg);  // the failure this guards against
  EXPECT_LE(nested_start.rms_deg, nested_start.nested_rms_deg + 1e-9);
}

// A fit over part of the cycle counts that part alone: the knee curve at known k, c with its
// first half replaced by nonsense is fitted over the second half and gives back k and c, with
// the RMS and the standard errors over the window's samples.
TEST(AmputeeFits, AFitOverAWindowOfTheCycleCountsThatWindowAlone) {
  const ProsthesisExperiment experiment(ProsthesisExperimentOptions{});
  KneeFitOptions options;
  options.cycles = 4;
  options.profiles = false;
  options.run.progress = false;
  options.phase_window = {0.5, 1.0};
  const double k = 15000, c = 900;
  const ProsthesisRun run = experiment.simulate(k, c, options.cycles, 200);
  ASSERT_TRUE(run.ok()) << run.sim.message;
  std::vector<double> target = run.knee_model;
  int outside = 0;
  for (std::size_t i = 0; i < target.size(); ++i)
    if (run.cycle_phase[i] < 0.5 - 1e-9) target[i] += 0.5, ++outside;  // rad: 29 deg off
  ASSERT_GT(outside, 20);
  const KneeFitResult fit = fit_knee(experiment, options, target);
  ASSERT_TRUE(fit.converged) << fit.report;
  EXPECT_NEAR(fit.k / k, 1.0, 0.01);
  EXPECT_NEAR(fit.c / c, 1.0, 0.01);
  EXPECT_LT(fit.rms_deg, 0.01);
  options.phase_window = {0.0, 1.0};  // the whole cycle sees the nonsense
  EXPECT_GT(fit_knee(experiment, options, target).rms_deg, 5.0);
}
