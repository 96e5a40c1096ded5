#include "config/yaml_fields.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace gbc::config_yaml {

namespace {

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string integer_range(long long lo, long long hi, long long type_lo, long long type_hi) {
  if (lo <= type_lo && hi >= type_hi) return "an integer";
  if (hi >= type_hi) return "an integer >= " + std::to_string(lo);
  if (lo <= type_lo) return "an integer <= " + std::to_string(hi);
  return "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

}  // namespace

NumberRange NumberRange::finite() { return NumberRange{}; }

NumberRange NumberRange::at_least(double lo) {
  NumberRange r;
  r.lo = lo;
  return r;
}

NumberRange NumberRange::above(double lo) {
  NumberRange r;
  r.lo = lo;
  r.lo_open = true;
  return r;
}

NumberRange NumberRange::between(double lo, bool lo_open, double hi, bool hi_open) {
  NumberRange r;
  r.lo = lo;
  r.lo_open = lo_open;
  r.hi = hi;
  r.hi_open = hi_open;
  return r;
}

NumberRange NumberRange::not_nan() {
  NumberRange r;
  r.allow_infinite = true;
  return r;
}

bool NumberRange::contains(double v) const {
  if (std::isnan(v)) return false;
  if (!std::isfinite(v) && !allow_infinite) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string NumberRange::describe() const {
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
  const std::string kind = allow_infinite ? "a number (.inf allowed)" : "a finite number";
  if (has_lo && has_hi) {
    return "a number in " + std::string(lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) +
           (hi_open ? ")" : "]");
  }
  if (has_lo) return kind + (lo_open ? " > " : " >= ") + format_number(lo);
  if (has_hi) return kind + (hi_open ? " < " : " <= ") + format_number(hi);
  return kind;
}

std::string show(const YAML::Node& node) {
  if (!node.IsDefined()) return "(nothing)";
  if (node.IsNull()) return "null";
  YAML::Node flow = YAML::Clone(node);  // a loaded node keeps its block style otherwise
  if (!flow.IsScalar()) flow.SetStyle(YAML::EmitterStyle::Flow);
  YAML::Emitter out;
  out << YAML::Flow << flow;
  return out.c_str();
}

std::string format_number(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[40];
  int precision = 1;
  for (; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  // %g writes 2000 as 2e+03 at precision 1: below 1e17 keep every integer digit instead.
  const int exponent = v == 0.0 ? 0 : static_cast<int>(std::floor(std::log10(std::fabs(v))));
  if (exponent >= precision && exponent < 17) std::snprintf(buf, sizeof buf, "%.*g", exponent + 1, v);
  return buf;
}

std::string resolve_path(const std::string& path, const std::string& base_dir) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  if (p.is_relative() && !base_dir.empty()) return (fs::path(base_dir) / p).lexically_normal().string();
  return p.lexically_normal().string();
}

// ---------------------------------------------------------------------------------------------
// FieldReader

FieldReader::FieldReader(const YAML::Node& node, std::string section, std::string base_dir)
    : section_(std::move(section)), base_dir_(std::move(base_dir)) {
  if (!node.IsDefined() || node.IsNull()) {
    node_ = YAML::Node(YAML::NodeType::Map);
  } else if (node.IsMap()) {
    node_ = node;
  } else {
    throw std::invalid_argument((section_.empty() ? std::string("the document") : section_) +
                                " must be a map of `key: value` options, got " + show(node));
  }
}

YAML::Node FieldReader::lookup(const std::string& key) {
  known_.push_back(key);
  const YAML::Node& map = node_;  // the const operator[] never inserts
  return map[key];
}

std::string FieldReader::where(const std::string& key) const { return section_.empty() ? key : section_ + "." + key; }

void FieldReader::fail_value(const std::string& key, const std::string& expected, const YAML::Node& value) const {
  throw std::invalid_argument(where(key) + " must be " + expected + ", got " + show(value));
}

void FieldReader::number(const std::string& key, double& value, const NumberRange& range) {
  const YAML::Node node = lookup(key);
  if (!node) return;
  double v = 0.0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    fail_value(key, range.describe(), node);
  }
  if (!range.contains(v)) fail_value(key, range.describe(), node);
  value = v;
}

void FieldReader::number_or_auto(const std::string& key, double& value, bool& is_auto, const NumberRange& range) {
  const YAML::Node node = lookup(key);
  if (!node) return;
  if (node.IsScalar() && node.Scalar() == "auto") {
    is_auto = true;
    return;
  }
  const std::string expected = "auto or " + range.describe();
  double v = 0.0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    fail_value(key, expected, node);
  }
  if (!range.contains(v)) fail_value(key, expected, node);
  value = v;
  is_auto = false;
}

void FieldReader::integer(const std::string& key, int& value, long long lo, long long hi) {
  long long v = 0;
  if (read_integer(key, lo, hi, std::numeric_limits<int>::min(), std::numeric_limits<int>::max(), v)) {
    value = static_cast<int>(v);
  }
}

void FieldReader::integer(const std::string& key, std::int64_t& value, long long lo, long long hi) {
  long long v = 0;
  if (read_integer(key, lo, hi, std::numeric_limits<long long>::min(), std::numeric_limits<long long>::max(), v)) {
    value = v;
  }
}

void FieldReader::integer(const std::string& key, std::uint32_t& value) {
  unsigned long long v = 0;
  if (read_unsigned(key, std::numeric_limits<std::uint32_t>::max(), v)) value = static_cast<std::uint32_t>(v);
}

void FieldReader::integer(const std::string& key, std::uint64_t& value) {
  unsigned long long v = 0;
  if (read_unsigned(key, std::numeric_limits<std::uint64_t>::max(), v)) value = v;
}

bool FieldReader::read_integer(const std::string& key, long long lo, long long hi, long long type_lo,
                               long long type_hi, long long& out) {
  const YAML::Node node = lookup(key);
  if (!node) return false;
  lo = std::max(lo, type_lo);
  hi = std::min(hi, type_hi);
  const std::string expected = integer_range(lo, hi, type_lo, type_hi);
  try {
    out = node.as<long long>();
  } catch (const YAML::Exception&) {
    fail_value(key, expected, node);
  }
  if (out < lo || out > hi) fail_value(key, expected, node);
  return true;
}

bool FieldReader::read_unsigned(const std::string& key, unsigned long long max, unsigned long long& out) {
  const YAML::Node node = lookup(key);
  if (!node) return false;
  const std::string expected = "an integer in [0, " + std::to_string(max) + "]";
  // yaml-cpp would wrap a negative text around; refuse the sign first.
  if (!node.IsScalar() || node.Scalar().empty() || node.Scalar()[0] == '-') fail_value(key, expected, node);
  try {
    out = node.as<unsigned long long>();
  } catch (const YAML::Exception&) {
    fail_value(key, expected, node);
  }
  if (out > max) fail_value(key, expected, node);
  return true;
}

void FieldReader::boolean(const std::string& key, bool& value) {
  const YAML::Node node = lookup(key);
  if (!node) return;
  try {
    value = node.as<bool>();
  } catch (const YAML::Exception&) {
    fail_value(key, "true or false", node);
  }
}

void FieldReader::path(const std::string& key, std::string& value) {
  const YAML::Node node = lookup(key);
  if (!node) return;
  if (node.IsNull()) {
    value.clear();
    return;
  }
  if (!node.IsScalar()) fail_value(key, "a file path", node);
  value = node.Scalar().empty() ? std::string() : resolve_path(node.Scalar(), base_dir_);
}

FieldReader FieldReader::child(const std::string& key) {
  const YAML::Node node = lookup(key);
  return FieldReader(node, where(key), base_dir_);
}

bool FieldReader::has(const std::string& key) { return lookup(key).IsDefined(); }

void FieldReader::finish() const {
  for (const auto& kv : node_) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : show(kv.first);
    bool known = false;
    for (const std::string& k : known_) known = known || k == key;
    if (known) continue;
    std::vector<std::string> valid;  // declared keys, each once, in declaration order
    for (const std::string& k : known_) {
      bool seen = false;
      for (const std::string& v : valid) seen = seen || v == k;
      if (!seen) valid.push_back(k);
    }
    throw std::invalid_argument("unknown key '" + key + "' " +
                                (section_.empty() ? std::string("at the top level") : "in section " + section_) +
                                "; valid keys: " + join(valid));
  }
}

// ---------------------------------------------------------------------------------------------
// FieldWriter

FieldWriter::FieldWriter(YAML::Node node) : node_(std::move(node)) {}

void FieldWriter::number(const std::string& key, const double& value, const NumberRange&) {
  node_[key] = format_number(value);
}

void FieldWriter::number_or_auto(const std::string& key, const double& value, const bool& is_auto, const NumberRange&) {
  node_[key] = is_auto ? std::string("auto") : format_number(value);
}

void FieldWriter::integer(const std::string& key, const int& value, long long, long long) {
  node_[key] = static_cast<long long>(value);
}

void FieldWriter::integer(const std::string& key, const std::int64_t& value, long long, long long) {
  node_[key] = static_cast<long long>(value);
}

void FieldWriter::integer(const std::string& key, const std::uint32_t& value) {
  node_[key] = static_cast<unsigned long long>(value);
}

void FieldWriter::integer(const std::string& key, const std::uint64_t& value) {
  node_[key] = static_cast<unsigned long long>(value);
}

void FieldWriter::boolean(const std::string& key, const bool& value) { node_[key] = value; }

void FieldWriter::path(const std::string& key, const std::string& value) { node_[key] = value; }

FieldWriter FieldWriter::child(const std::string& key) {
  node_[key] = YAML::Node(YAML::NodeType::Map);
  return FieldWriter(node_[key]);
}

}  // namespace gbc::config_yaml
