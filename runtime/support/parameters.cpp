#include "runtime/support/parameters.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "runtime/support/shared_files.hpp"

namespace gait {

ParameterSet ParameterSet::load(const std::string& path) {
  ParameterSet set;
  set.source_ = path;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ParameterError(path + ": cannot open parameter file");
  } catch (const YAML::Exception& e) {
    throw ParameterError(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) throw ParameterError(path + ": expected a mapping of name: {value, unit}");
  for (const auto& kv : root) {
    const std::string name = kv.first.as<std::string>();
    const YAML::Node& node = kv.second;
    const int line = node.Mark().line + 1;
    auto fail = [&](const std::string& msg) {
      throw ParameterError(path + ":" + std::to_string(line) + ": parameter '" + name + "': " + msg);
    };
    if (node.IsMap() && node["text"]) {  // a word, not a number: {text: left, note: ...}
      for (const auto& field : node) {
        const std::string key = field.first.as<std::string>();
        if (key != "text" && key != "note") fail("unknown field '" + key + "' of a text entry (text, note)");
      }
      if (!node["text"].IsScalar()) fail("text must be a single word or quoted string");
      set.texts_[name] = {node["text"].as<std::string>(), line};
      continue;
    }
    if (!node.IsMap() || !node["value"] || !node["unit"]) fail("expected {value: <number>, unit: <unit>} or {text: <word>}");
    for (const auto& field : node) {
      const std::string key = field.first.as<std::string>();
      if (key != "value" && key != "unit" && key != "note" && key != "fit_range")
        fail("unknown field '" + key + "' (value, unit, note, fit_range)");
    }
    Entry e;
    try {
      e.value = node["value"].as<double>();
    } catch (const YAML::Exception&) {
      fail("value '" + node["value"].as<std::string>("?") + "' is not a number");
    }
    if (!std::isfinite(e.value)) fail("value is not finite");
    e.unit = node["unit"].as<std::string>();
    e.line = line;
    if (const YAML::Node range = node["fit_range"]) {
      double lo = NAN, hi = NAN;
      try {
        if (range.IsSequence() && range.size() == 2) lo = range[0].as<double>(), hi = range[1].as<double>();
      } catch (const YAML::Exception&) {
      }
      if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi))
        fail("fit_range must be [lower, upper] with finite lower < upper");
      if (e.value < lo || e.value > hi) {
        std::ostringstream os;
        os << "value " << e.value << " is outside its fit_range [" << lo << ", " << hi << "]";
        fail(os.str());
      }
      e.fit_range = std::make_pair(lo, hi);
    }
    set.entries_[name] = e;
  }
  return set;
}

std::string ParameterSet::where(const Entry& e) const {
  return e.line > 0 ? source_ + ":" + std::to_string(e.line) : source_;
}

const ParameterSet::Entry& ParameterSet::entry(const std::string& name, const std::string& unit) const {
  auto it = entries_.find(name);
  if (it == entries_.end() && texts_.count(name))
    throw ParameterError(source_ + ":" + std::to_string(texts_.at(name).second) + ": parameter '" + name +
                         "' is text ('" + texts_.at(name).first + "'), expected a number [" + unit + "]");
  if (it == entries_.end()) throw ParameterError(source_ + ": missing parameter '" + name + "' [" + unit + "]");
  if (it->second.unit != unit)
    throw ParameterError(where(it->second) + ": parameter '" + name + "' has unit '" + it->second.unit +
                         "', expected '" + unit + "'");
  return it->second;
}

double ParameterSet::get(const std::string& name, const std::string& unit) const {
  return entry(name, unit).value;
}

double ParameterSet::get_positive(const std::string& name, const std::string& unit) const {
  const Entry& e = entry(name, unit);
  if (!(e.value > 0)) {
    std::ostringstream os;
    os << where(e) << ": parameter '" << name << "' = " << e.value << " must be > 0";
    throw ParameterError(os.str());
  }
  return e.value;
}

double ParameterSet::get_nonnegative(const std::string& name, const std::string& unit) const {
  const Entry& e = entry(name, unit);
  if (!(e.value >= 0)) {
    std::ostringstream os;
    os << where(e) << ": parameter '" << name << "' = " << e.value << " must be >= 0";
    throw ParameterError(os.str());
  }
  return e.value;
}

void ParameterSet::set(const std::string& name, double value, const std::string& unit) {
  if (!std::isfinite(value)) throw ParameterError("parameter '" + name + "' set to a non-finite value");
  auto it = entries_.find(name);
  if (it != entries_.end() && it->second.unit == unit) {
    it->second.value = value;
    return;
  }
  Entry e;
  e.value = value;
  e.unit = unit;
  entries_[name] = e;
}

const std::string& ParameterSet::unit(const std::string& name) const {
  auto it = entries_.find(name);
  if (it == entries_.end()) throw ParameterError(source_ + ": missing parameter '" + name + "'");
  return it->second.unit;
}

std::optional<std::pair<double, double>> ParameterSet::fit_range(const std::string& name) const {
  auto it = entries_.find(name);
  return it == entries_.end() ? std::nullopt : it->second.fit_range;
}

std::string ParameterSet::where(const std::string& name) const {
  auto it = entries_.find(name);
  return it == entries_.end() ? source_ : where(it->second);
}

std::vector<std::string> ParameterSet::names() const {
  std::vector<std::string> out;
  for (const auto& kv : entries_) out.push_back(kv.first);
  return out;
}

const std::string& ParameterSet::text(const std::string& name) const {
  auto it = texts_.find(name);
  if (it == texts_.end()) throw ParameterError(source_ + ": missing text entry '" + name + "'");
  return it->second.first;
}

std::string default_params_dir() {
  if (const char* env = std::getenv("GAIT_PARAMS_DIR")) return env;
  return shared_file("params");
}

int ParameterSet::line(const std::string& name) const {
  auto it = entries_.find(name);
  return it == entries_.end() ? 0 : it->second.line;
}

double InputRange::check(const std::string& given_as, double value) const {
  const bool inside = std::isfinite(value) && (lower_open ? value > lower : value >= lower) &&
                      (upper_open ? value < upper : value <= upper);
  if (!inside) {
    std::ostringstream os;
    os << given_as << " = " << value << " is outside the allowed range " << (lower_open ? "(" : "[") << lower << ", "
       << upper << (upper_open ? ")" : "]");
    throw ParameterError(os.str());
  }
  return value;
}

double check_range(const std::string& what, double value, double lo, double hi) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    std::ostringstream os;
    os << what << " = " << value << " is outside the allowed range [" << lo << ", " << hi << "]";
    throw ParameterError(os.str());
  }
  return value;
}

}  // namespace gait
