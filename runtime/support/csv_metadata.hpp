// What a CSV output is, beside it: `<name>.meta.json` next to `<name>.csv`. Every CSV this project
// writes starts with its header line (pandas.read_csv reads it without options); how the run was
// configured, its fingerprint and whether it ended early are in this JSON sidecar. Readers of
// this project also accept files that carry them in a first '#' comment line instead.
#pragma once
#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace gait {

// "out/sweep.csv" -> "out/sweep.meta.json" (a name without ".csv" gets ".meta.json" appended).
std::string csv_metadata_path(const std::string& csv_path);

// Writes the sidecar of `csv_path` atomically; `metadata` gets "file" (the CSV's file name).
void write_csv_metadata(const std::string& csv_path, nlohmann::json metadata);

// The sidecar of `csv_path`, or nullopt when there is none; a malformed one throws
// std::runtime_error naming it.
std::optional<nlohmann::json> read_csv_metadata(const std::string& csv_path);

}  // namespace gait
