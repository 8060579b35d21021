#include "runtime/presentation/opensim_files.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "runtime/support/atomic_file.hpp"
#include "runtime/presentation/stick_figure.hpp"

namespace gait {

namespace {

constexpr double kDeg = 180.0 / M_PI;

// The rows written: increasing times, finite throughout.
std::vector<const std::vector<double>*> written_rows(const Trajectory& tr) {
  std::vector<const std::vector<double>*> rows;
  for (const auto& row : tr.rows) {
    if (!std::all_of(row.begin(), row.end(), [](double v) { return std::isfinite(v); })) break;
    if (!rows.empty() && !(row[0] > (*rows.back())[0])) continue;
    rows.push_back(&row);
  }
  return rows;
}

// A Storage file: the header, the column labels and the table (values by row).
void write_storage(const std::string& path, bool in_degrees, const std::vector<std::string>& labels,
                   const std::vector<std::vector<double>>& table) {
  AtomicFile file(path);
  std::ostream& os = file.stream();
  os.precision(10);
  os << std::filesystem::path(path).filename().string() << "\nversion=1\nnRows=" << table.size()
     << "\nnColumns=" << labels.size() << "\ninDegrees=" << (in_degrees ? "yes" : "no") << "\nendheader\n";
  for (std::size_t c = 0; c < labels.size(); ++c) os << (c ? "\t" : "") << labels[c];
  os << "\n";
  for (const auto& values : table) {
    for (std::size_t c = 0; c < values.size(); ++c) os << (c ? "\t" : "") << values[c];
    os << "\n";
  }
  file.commit();
}

// Which coordinates translate the whole model: dr/dq_j the same unit vector at every point (at q).
std::vector<bool> translations(const MultibodySystem& system, const double* q) {
  const int n = system.n_coords(), np = system.n_points();
  Kinematics k = system.make_workspace();
  const std::vector<double> qd(n, 0.0);
  system.evaluate(q, qd.data(), k);
  std::vector<bool> out(n);
  for (int j = 0; j < n; ++j) {
    const double ux = k.J[0 * n + j], uy = k.J[1 * n + j];
    bool alike = std::abs(std::hypot(ux, uy) - 1) < 1e-9;
    for (int p = 1; p < np && alike; ++p)
      alike = std::abs(k.J[(2 * p) * n + j] - ux) < 1e-9 && std::abs(k.J[(2 * p + 1) * n + j] - uy) < 1e-9;
    out[j] = alike;
  }
  return out;
}

}  // namespace

void write_opensim_coordinates(const MultibodySystem& system, const Trajectory& tr, const std::string& path) {
  const std::vector<const std::vector<double>*> rows = written_rows(tr);
  const int n = system.n_coords();
  std::vector<std::string> labels = {"time"};
  std::vector<int> columns;
  for (const std::string& c : system.coord_names()) labels.push_back(c), columns.push_back(tr.column(c));
  std::vector<bool> translation(n, false);
  if (!rows.empty()) {
    std::vector<double> q(n);
    for (int j = 0; j < n; ++j) q[j] = (*rows.front())[columns[j]];
    translation = translations(system, q.data());
  }
  std::vector<std::vector<double>> table;
  for (const auto* row : rows) {
    std::vector<double> values = {(*row)[0]};
    for (int j = 0; j < n; ++j) values.push_back((*row)[columns[j]] * (translation[j] ? 1.0 : kDeg));
    table.push_back(std::move(values));
  }
  write_storage(path, true, labels, table);
}

void write_opensim_ground_reactions(const MultibodySystem& system, const Trajectory& tr, const std::string& path) {
  const StickFigure figure(system);
  struct Contact {
    int point, normal, friction;  // model point, trajectory columns
  };
  struct Foot {
    std::string name;
    std::vector<Contact> contacts;
  };
  std::vector<Foot> feet;  // the limbs in the figure's order, each with its reported contact points
  for (const ContactColumns& c : contact_columns(figure, tr)) {
    if (feet.empty() || feet.back().name != c.limb) feet.push_back({c.limb, {}});
    feet.back().contacts.push_back({system.point(c.point), c.normal, c.friction});
  }
  std::vector<std::string> labels = {"time"};
  for (const Foot& foot : feet)
    for (const char* s : {"_ground_force_vx", "_ground_force_vy", "_ground_force_vz", "_ground_force_px",
                          "_ground_force_py", "_ground_force_pz", "_ground_torque_x", "_ground_torque_y",
                          "_ground_torque_z"})
      labels.push_back(foot.name + s);
  if (feet.empty()) throw std::invalid_argument(path + ": the trajectory has no ground contact forces (<point>_normal)");

  Kinematics k = system.make_workspace();
  std::vector<std::vector<double>> table;
  for (const auto* row : written_rows(tr)) {
    system.point_positions(&(*row)[1], k);
    std::vector<double> values = {(*row)[0]};
    for (const Foot& foot : feet) {
      double fx = 0, fy = 0, moment_x = 0, mean_x = 0;  // moment_x: sum of N_i x_i
      for (const Contact& c : foot.contacts) {
        const double normal = (*row)[c.normal], x = k.r[2 * c.point];
        fx += (*row)[c.friction], fy += normal, moment_x += normal * x, mean_x += x;
      }
      const double px = fy > 0 ? moment_x / fy : mean_x / foot.contacts.size();
      // Moment about (px, 0) of the forces (friction, normal) at the points (x_i, y_i).
      double torque_z = 0;
      for (const Contact& c : foot.contacts)
        torque_z += (k.r[2 * c.point] - px) * (*row)[c.normal] - k.r[2 * c.point + 1] * (*row)[c.friction];
      values.insert(values.end(), {fx, fy, 0.0, px, 0.0, 0.0, 0.0, 0.0, torque_z});
    }
    table.push_back(std::move(values));
  }
  write_storage(path, false, labels, table);
}

void write_opensim_files(const MultibodySystem& system, const Trajectory& trajectory, const std::string& folder) {
  write_opensim_coordinates(system, trajectory, folder + "/coordinates.mot");
  write_opensim_ground_reactions(system, trajectory, folder + "/ground_reactions.sto");
}

}  // namespace gait
