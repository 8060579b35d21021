// The command-line contract of every program (runtime/interface/command_line.hpp, README "Exit status"): a
// command line that does not parse exits 2 with one line naming the option and the value; an
// out-of-range knee constant is refused with exit 2 and its range; a refusal writes nothing (no
// output folder); --help exits 0 and shows the defaults.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/temp_dir.hpp"

namespace {

struct ProgramRun {
  int status = -1;
  std::string out, err;
};

// Runs `program` (a path under the build folder) with `args` in `dir`; stdout and stderr kept.
ProgramRun run(const std::string& program, const std::string& args, const gait_test::TempDir& dir) {
  const std::string exe = std::string(GAIT_BINARY_DIR) + "/" + program;
  const std::string cmd = "cd '" + dir.str() + "' && '" + exe + "' " + args + " > out.txt 2> err.txt";
  const int raw = std::system(cmd.c_str());
  ProgramRun r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  auto slurp = [&](const char* name) {
    std::ifstream in(dir.file(name));
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  r.out = slurp("out.txt"), r.err = slurp("err.txt");
  return r;
}

// A program, its arguments and a text its error message must hold.
struct Case {
  std::string program, args, expected;
};

int lines(const std::string& text) {
  int n = 0;
  for (char ch : text) n += ch == '\n';
  return n;
}

}  // namespace

TEST(CommandLine, AParseErrorIsExitTwoWithOneLineNamingTheOptionAndTheValue) {
  const std::vector<Case> cases = {
      {"apps/prosthesis_sim", "--k abc", "--k = abc"},
      {"apps/prosthesis_sim", "--cycles 2.5", "--cycles = 2.5"},
      {"apps/prosthesis_sim", "--bogus", "--bogus"},
      {"apps/walk", "--strides", "--strides"},
      {"apps/gait_continuation", "", "--start-state is required"},
      {"apps/fit_knee", "--free", "--free"},
      {"apps/period_sweep", "--points x", "--points = x"},
      {"apps/find_gait", "--particles many", "--particles = many"},
      {"apps/search_gait", "--generations 1.5", "--generations = 1.5"},
      {"apps/import_strides", "--cycles", "--cycles"},
      {"apps/gait_eval", "--model", "--model"},
      {"apps/write_mjcf", "--nonsense", "--nonsense"},
      {"generator/gaitgen", "nofile.yaml", "nofile.yaml"},
  };
  for (const Case& c : cases) {
    gait_test::TempDir dir("command_line");
    const ProgramRun r = run(c.program, c.args, dir);
    EXPECT_EQ(r.status, 2) << c.program << " " << c.args << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << c.program << " " << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.program << " " << c.args << ": " << r.err;
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.str()), {}), 2) << "only out.txt and err.txt";
  }
}

TEST(CommandLine, AnOutOfRangeKneeConstantIsRefusedWithItsRangeAndWritesNothing) {
  const std::vector<Case> cases = {
      {"apps/walk", "--k -5 --strides 1 --out result", "--k = -5"},
      {"apps/walk", "--k 0 --strides 1 --out result", "--k = 0"},
      {"apps/walk", "--c -5 --strides 1 --out result", "--c = -5"},
      {"apps/walk", "--k 1e9 --strides 1 --out result", "--k = 1e+09"},
      {"apps/find_gait", "--k -1 --out result", "--k = -1"},
      {"apps/period_sweep", "--k -1 --out result", "--k = -1"},
      {"apps/period_sweep", "--c -1 --out result", "--c = -1"},
      {"apps/gait_continuation", "--k 20400,-3 --start-state x.json --out result", "--k = -3"},
      {"apps/prosthesis_sim", "--k -5 --out result", "k [N/m] = -5"},
      {"apps/fit_knee", "--cycles 0 --out result", "--cycles (simulated cycles per evaluation) = 0"},
      {"apps/fit_knee", "--cycle 9 --out result", "--cycle (the record's events have 2 cycles) = 9"},
  };
  for (const Case& c : cases) {
    gait_test::TempDir dir("command_line");
    const ProgramRun r = run(c.program, c.args, dir);
    EXPECT_EQ(r.status, 2) << c.program << " " << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.program << " " << c.args << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("result"))) << c.program << " " << c.args << " made its output folder";
  }
  // The range is the knee's, stated once for every app (runtime/mechanics/force_elements.hpp).
  gait_test::TempDir dir("command_line");
  const ProgramRun r = run("apps/walk", "--k -5 --strides 1 --out result", dir);
  EXPECT_NE(r.err.find("above 0 and at most 1e+07"), std::string::npos) << r.err;
}

TEST(CommandLine, AStiffnessBelowTheFitRangeIsSimulatedNotBlamedOnTheParameterFile) {
  // The fit_range of params/prosthesis.yaml bounds a fit, not what may be simulated.
  gait_test::TempDir dir("command_line");
  const ProgramRun r = run("apps/prosthesis_sim", "--k 400 --cycles 2 --out result", dir);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find("fit_range"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir.file("result/trajectory.csv")));
}

TEST(CommandLine, HelpExitsZeroAndShowsTheDefaults) {
  gait_test::TempDir dir("command_line");
  const ProgramRun walk = run("apps/walk", "--help", dir);
  EXPECT_EQ(walk.status, 0) << walk.err;
  EXPECT_NE(walk.out.find("--strides INT=5"), std::string::npos) << walk.out;
  EXPECT_NE(walk.out.find("--events-method"), std::string::npos) << "one spelling across apps";
  const ProgramRun sim = run("apps/prosthesis_sim", "--help", dir);
  EXPECT_EQ(sim.status, 0);
  EXPECT_NE(sim.out.find("--cycles INT=10"), std::string::npos) << sim.out;
}

TEST(CommandLine, AHeelStrikeOutOfPlaceIsBlamedOnTheEventsFile) {
  // The bundled events with the closing heel strike of cycle 2 moved from 2.5917 s to 2.70 s.
  gait_test::TempDir dir("command_line");
  std::ifstream in(std::string(GAIT_SOURCE_DIR) + "/data/gait_primary_events.csv");
  std::ofstream out(dir.file("events.csv"));
  for (std::string line; std::getline(in, line);)
    out << (line == "heel_strike,2.591666,grf_20N" ? "heel_strike,2.70,grf_20N" : line) << "\n";
  out.close();
  const ProgramRun r = run("apps/prosthesis_sim", "--events events.csv --cycles 2 --out result", dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("events.csv': the heel strikes at 1.40358 and 2.7 s"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("result")));
}
