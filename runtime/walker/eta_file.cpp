#include "runtime/walker/eta_file.hpp"

#include <cmath>
#include <fstream>

namespace gait {

nlohmann::json read_json_file(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw ParameterError(what + ": cannot read '" + path + "'");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    throw ParameterError(what + " '" + path + "': not JSON (" + e.what() + ")");
  }
  return j;
}

Eq18Vector read_eta_file(const std::string& path, double* cpg_phase) {
  nlohmann::json j = read_json_file(path, "eta file");
  if (j.is_object() && j.contains("cpg_phase")) {
    if (!j["cpg_phase"].is_number()) throw ParameterError("eta file '" + path + "': cpg_phase is not a number");
    *cpg_phase = j["cpg_phase"].get<double>();
  }
  if (j.is_object() && j.contains("eta")) j = j["eta"];
  if (!j.is_array() || j.size() != 10)
    throw ParameterError("eta file '" + path + "': expected an array of 10 numbers or {\"eta\": [10 numbers]}");
  Eq18Vector eta;
  for (int i = 0; i < 10; ++i) {
    if (!j[i].is_number() || !std::isfinite(j[i].get<double>()))
      throw ParameterError("eta file '" + path + "': entry " + std::to_string(i) + " (" + eq18_names()[i] +
                           ") is not a finite number");
    eta[i] = j[i].get<double>();
  }
  return eta;
}

std::vector<double> read_state_file(const std::string& path, const CoupledGaitModel& model) {
  const nlohmann::json j = read_json_file(path, "state file");
  if (!j.is_object() || !j.contains("names") || !j.contains("y") || !j["names"].is_array() || !j["y"].is_array())
    throw ParameterError("state file '" + path + "': expected {\"names\": [...], \"y\": [...]}");
  const std::vector<std::string> expected = model.state_names();
  if (j["names"].size() != expected.size() || j["y"].size() != expected.size())
    throw ParameterError("state file '" + path + "': " + std::to_string(j["y"].size()) + " values for the model's " +
                         std::to_string(expected.size()) + " states");
  std::vector<double> y(expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    if (!j["names"][i].is_string() || j["names"][i].get<std::string>() != expected[i])
      throw ParameterError("state file '" + path + "': entry " + std::to_string(i) + " is '" + j["names"][i].dump() +
                           "', the model's state there is '" + expected[i] + "'");
    if (!j["y"][i].is_number() || !std::isfinite(j["y"][i].get<double>()))
      throw ParameterError("state file '" + path + "': " + expected[i] + " is not a finite number");
    y[i] = j["y"][i].get<double>();
  }
  return y;
}

}  // namespace gait
