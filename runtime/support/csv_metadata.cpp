#include "runtime/support/csv_metadata.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "runtime/support/atomic_file.hpp"

namespace gait {

std::string csv_metadata_path(const std::string& csv_path) {
  const std::string suffix = ".csv";
  if (csv_path.size() > suffix.size() && csv_path.compare(csv_path.size() - suffix.size(), suffix.size(), suffix) == 0)
    return csv_path.substr(0, csv_path.size() - suffix.size()) + ".meta.json";
  return csv_path + ".meta.json";
}

void write_csv_metadata(const std::string& csv_path, nlohmann::json metadata) {
  metadata["file"] = std::filesystem::path(csv_path).filename().string();
  write_file_atomic(csv_metadata_path(csv_path), metadata.dump(2) + "\n");
}

std::optional<nlohmann::json> read_csv_metadata(const std::string& csv_path) {
  const std::string path = csv_metadata_path(csv_path);
  std::ifstream in(path);
  if (!in) return std::nullopt;
  try {
    nlohmann::json j = nlohmann::json::parse(in);
    if (!j.is_object()) throw std::runtime_error("not a JSON object");
    return j;
  } catch (const std::exception& e) {
    throw std::runtime_error("malformed metadata file '" + path + "': " + e.what());
  }
}

}  // namespace gait
