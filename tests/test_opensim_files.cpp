// The OpenSim files of walk and prosthesis_sim (--opensim): coordinates.mot and
// ground_reactions.sto are read back as OpenSim reads a Storage file (header, column labels,
// tab-separated table) and checked against the trajectory.csv of the same run: every angle is the
// radian column in degrees at the same time, the translations are in metres, and each foot's
// force is the sum of its contact points' forces.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/temp_dir.hpp"

namespace {

std::string quote(const std::string& s) { return "'" + s + "'"; }

// Runs an app of the build in `dir` (stdout and stderr into app.log there); its exit status.
int run_app(const std::string& app, const std::string& args, const gait_test::TempDir& dir) {
  const std::string exe = std::string(GAIT_BINARY_DIR) + "/apps/" + app;
  const std::string cmd = "cd " + quote(dir.str()) + " && " + quote(exe) + " " + args + " > app.log 2>&1";
  const int raw = std::system(cmd.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, sep);) out.push_back(f);
  return out;
}

// A table by column label; rows keyed by the time as written (both files print 10 digits).
struct Table {
  std::vector<std::string> labels;
  std::vector<std::vector<double>> rows;
  std::vector<std::string> times;  // the first column as text
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < labels.size(); ++i)
      if (labels[i] == name) return static_cast<int>(i);
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

struct Storage {
  std::string name_line;
  std::map<std::string, std::string> header;  // key=value lines
  Table table;
};

void read_rows(std::istream& in, char sep, Table& t) {
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    const std::vector<std::string> f = split(line, sep);
    t.times.push_back(f.at(0));
    std::vector<double> row;
    for (const auto& x : f) row.push_back(std::stod(x));
    t.rows.push_back(row);
  }
}

Storage read_storage(const std::string& path) {
  Storage s;
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot open " << path;
  std::getline(in, s.name_line);
  for (std::string line; std::getline(in, line) && line != "endheader";) {
    const auto eq = line.find('=');
    EXPECT_NE(eq, std::string::npos) << path << ": header line '" << line << "'";
    if (eq != std::string::npos) s.header[line.substr(0, eq)] = line.substr(eq + 1);
  }
  std::string labels;
  std::getline(in, labels);
  s.table.labels = split(labels, '\t');
  read_rows(in, '\t', s.table);
  return s;
}

Table read_trajectory(const std::string& path) {
  Table t;
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot open " << path;
  std::string line;
  while (std::getline(in, line) && !line.empty() && line[0] == '#') {
  }
  t.labels = split(line, ',');
  read_rows(in, ',', t);
  return t;
}

void expect_header(const Storage& s, const std::string& file, const std::string& in_degrees) {
  EXPECT_EQ(s.name_line, file);
  EXPECT_EQ(s.header.at("version"), "1");
  EXPECT_EQ(s.header.at("inDegrees"), in_degrees);
  EXPECT_EQ(std::stoul(s.header.at("nRows")), s.table.rows.size()) << file;
  EXPECT_EQ(std::stoul(s.header.at("nColumns")), s.table.labels.size()) << file;
  ASSERT_FALSE(s.table.rows.empty()) << file;
  EXPECT_EQ(s.table.labels.at(0), "time");
  for (std::size_t r = 0; r < s.table.rows.size(); ++r) {
    ASSERT_EQ(s.table.rows[r].size(), s.table.labels.size()) << file << " row " << r;
    if (r) {
      EXPECT_GT(s.table.rows[r][0], s.table.rows[r - 1][0]) << file << ": time must increase, row " << r;
    }
  }
}

// Every row of both files against the trajectory row with the same time.
void check_against_trajectory(const Storage& motion, const Storage& loads, const Table& tr,
                              const std::vector<std::string>& coordinates, const std::map<std::string, std::vector<std::string>>& feet) {
  std::map<std::string, std::size_t> row_at;
  for (std::size_t r = 0; r < tr.rows.size(); ++r) row_at.emplace(tr.times[r], r);
  std::vector<std::string> labels = {"time"};
  labels.insert(labels.end(), coordinates.begin(), coordinates.end());
  ASSERT_EQ(motion.table.labels, labels);
  for (std::size_t r = 0; r < motion.table.rows.size(); ++r) {
    const auto it = row_at.find(motion.table.times[r]);
    ASSERT_NE(it, row_at.end()) << "coordinates.mot time " << motion.table.times[r] << " is not in trajectory.csv";
    const std::vector<double>& traj = tr.rows[it->second];
    for (const auto& c : coordinates) {
      const bool translation = c == "x" || c == "y";
      const double expected = traj[tr.column(c)] * (translation ? 1.0 : 180.0 / M_PI);
      EXPECT_NEAR(motion.table.rows[r][motion.table.column(c)], expected, 1e-8 * std::max(1.0, std::abs(expected)))
          << c << " at t = " << motion.table.times[r];
    }
  }
  ASSERT_EQ(loads.table.labels.size(), 1 + 9 * feet.size());
  for (std::size_t r = 0; r < loads.table.rows.size(); ++r) {
    const auto it = row_at.find(loads.table.times[r]);
    ASSERT_NE(it, row_at.end()) << "ground_reactions.sto time " << loads.table.times[r] << " is not in trajectory.csv";
    const std::vector<double>& traj = tr.rows[it->second];
    const std::vector<double>& row = loads.table.rows[r];
    for (const auto& [foot, points] : feet) {
      double normal = 0, friction = 0;
      for (const auto& p : points) normal += traj[tr.column(p + "_normal")], friction += traj[tr.column(p + "_friction")];
      const auto at = [&](const std::string& suffix) { return row[loads.table.column(foot + suffix)]; };
      EXPECT_NEAR(at("_ground_force_vy"), normal, 1e-6 + 1e-8 * std::abs(normal)) << foot << " at t = " << loads.table.times[r];
      EXPECT_NEAR(at("_ground_force_vx"), friction, 1e-6 + 1e-8 * std::abs(friction)) << foot << " at t = " << loads.table.times[r];
      for (const char* zero : {"_ground_force_vz", "_ground_force_py", "_ground_force_pz", "_ground_torque_x", "_ground_torque_y"})
        EXPECT_EQ(at(zero), 0.0) << foot << zero;
      EXPECT_TRUE(std::isfinite(at("_ground_force_px")) && std::isfinite(at("_ground_torque_z")));
    }
  }
}

// Runs `app` with --opensim into <dir>/out and checks both files against its trajectory.csv;
// the ground reactions in *loads.
void check_app_files(const std::string& app, const std::string& args, const gait_test::TempDir& dir,
                     const std::vector<std::string>& coordinates, const std::map<std::string, std::vector<std::string>>& feet,
                     Storage* loads) {
  ASSERT_EQ(run_app(app, args + " --opensim --out out", dir), 0) << "see " << dir.file("app.log");
  const Storage motion = read_storage(dir.file("out/coordinates.mot"));
  *loads = read_storage(dir.file("out/ground_reactions.sto"));
  expect_header(motion, "coordinates.mot", "yes");
  expect_header(*loads, "ground_reactions.sto", "no");
  check_against_trajectory(motion, *loads, read_trajectory(dir.file("out/trajectory.csv")), coordinates, feet);
}

}  // namespace

TEST(OpenSimFiles, WalkCoordinatesAndGroundReactionsMatchTheTrajectory) {
  const gait_test::TempDir dir("gait_opensim_walk");
  Storage loads;
  ASSERT_NO_FATAL_FAILURE(check_app_files("walk", "--strides 2 --quiet", dir,
                                          {"x", "y", "a1", "a2", "a11", "b1", "a22", "thA", "thB", "b2"},
                                          {{"healthy", {"heel1", "toe1"}}, {"prosthesis", {"heel2", "toe2"}}}, &loads));
  // Two strides carry the body: the feet's vertical forces are not all zero.
  double peak = 0;
  for (const auto& row : loads.table.rows) peak = std::max(peak, row[loads.table.column("healthy_ground_force_vy")]);
  EXPECT_GT(peak, 300.0) << "N, the healthy foot's peak vertical ground reaction";
}

TEST(OpenSimFiles, ProsthesisSimCoordinatesAndGroundReactionsMatchTheTrajectory) {
  const gait_test::TempDir dir("gait_opensim_prosthesis");
  Storage loads;
  check_app_files("prosthesis_sim", "--cycles 2", dir, {"x", "y", "a2", "a22", "thA", "thB", "b2"},
                  {{"prosthesis", {"heel2", "toe2"}}}, &loads);
}
