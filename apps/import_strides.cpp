// import_strides: time-normalised strides (one per side, per cent of the gait cycle, the format
// of ../shared/data/amputee/hood2020_strides.csv) into the project's record format, one subject
// at a time, so that prosthesis_sim, fit_knee, period_sweep and the walkers' gait-quality report
// take an amputee as they take the bundled record (runtime/signals/stride_import.hpp: what is
// estimated and how). Writes, per subject CODE, into --out:
//   CODE.csv, CODE_events.csv, CODE.subject.yaml              the prosthetic side
//   CODE_sound.csv, CODE_sound_events.csv, CODE_sound.subject.yaml   the sound side
//   CODE_import.png                                           the reconstruction, to look at
//
//   import_strides --strides data/amputee/hood2020_strides.csv --subjects data/amputee/subjects.csv
//                  --subject TF19 --out out/amputees
#include <CLI/CLI.hpp>

#include <cstdio>

#include "runtime/interface/exit_status.hpp"
#include "runtime/support/atomic_file.hpp"
#include "runtime/presentation/import_figures.hpp"
#include "runtime/signals/stride_import.hpp"
#include "runtime/support/shared_files.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Import time-normalised strides of a subject (both sides) as the project's gait records"};
  gait::use_command_line_conventions(app);
  std::string strides_path = gait::shared_file("data/amputee/hood2020_strides.csv");
  std::string subjects_path = gait::shared_file("data/amputee/subjects.csv"), out = "out/amputees";
  std::string params_dir = gait::default_params_dir();
  std::vector<std::string> codes;
  gait::StrideImportOptions options;
  app.add_option("--strides", strides_path, "stride table (subject, TrialName, Side, VariableName, Dim, StrideID, GCpc_0..GCpc_100; default: the bundled data/amputee/hood2020_strides.csv)");
  app.add_option("--subjects", subjects_path, "subject table (Subject Code, Mass(kg), Height(m), Amputation side, Prescribed Prosthesis Knee; default: the bundled data/amputee/subjects.csv)");
  app.add_option("--subject", codes, "subject code(s), comma-separated (e.g. TF19)")->required()->delimiter(',');
  app.add_option("--out", out, "output folder");
  app.add_option("--cycles", options.cycles, "cycles of the repeated stride in each record");
  app.add_option("--stride-time", options.stride_time, "stride time [s] (default: estimated, kinematic stride length / belt speed)");
  app.add_option("--contralateral-phase", options.contralateral_phase,
                 "the sound heel strike in % of the prosthetic cycle (default: estimated)");
  app.add_option("--speed", options.speed, "belt speed [m/s] (default: from the trial name, 0p8 = 0.8 m/s)");
  app.add_option("--params", params_dir, "parameter folder with stride_import.yaml");
  if (const auto status = gait::parse_command_line(app, argc, argv)) return *status;
  return gait::run_app([&] {
    const gait::StrideImportSettings settings =
        gait::StrideImportSettings::load(params_dir);
    gait::ensure_directory(out);
    for (const std::string& code : codes) {
      std::vector<std::string> notes;
      const auto strides = gait::read_normalised_strides(strides_path, code, &notes);
      for (const auto& n : notes) std::fprintf(stderr, "import_strides: note: %s\n", n.c_str());
      const gait::StrideImport im =
          gait::import_strides(strides, gait::read_stride_subject(subjects_path, code), settings, options);
      gait::write_imported_side(im, im.prosthetic, out + "/" + code, options.cycles, settings);
      gait::write_imported_side(im, im.sound, out + "/" + code + "_sound", options.cycles, settings);
      gait::write_import_figure(im, out + "/" + code + "_import.png");
      std::printf("%s\n  -> %s/%s{.csv,_events.csv,.subject.yaml}, %s_sound.*, %s_import.png\n", im.describe().c_str(),
                  out.c_str(), code.c_str(), code.c_str(), code.c_str());
    }
    return 0;
  });
}
