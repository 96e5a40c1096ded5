#include "command_line.h"

#include <cmath>
#include <sstream>

namespace gbc::cli {

CommandLine::CommandLine(std::string usage, std::string summary)
    : usage_(std::move(usage)), summary_(std::move(summary)) {}

void CommandLine::add_option(const std::string& name, const std::string& meta,
                             const std::string& help, const std::string& default_value) {
  order_.push_back(name);
  specs_[name] = Spec{true, meta, help, default_value};
}

void CommandLine::add_flag(const std::string& name, const std::string& help) {
  order_.push_back(name);
  specs_[name] = Spec{false, "", help, ""};
}

void CommandLine::add_positional(const std::string& meta, const std::string& help) {
  positional_help_.emplace_back(meta, help);
}

void CommandLine::set_positional_count(size_t min_count, size_t max_count) {
  min_positional_ = min_count;
  max_positional_ = max_count;
}

void CommandLine::parse(const std::vector<std::string>& args) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "-h" || arg == "--help") {
      help_requested_ = true;
      return;
    }
    if (arg.rfind("--", 0) != 0 || arg == "--") {
      positional_.push_back(arg);
      continue;
    }
    std::string name = arg, value;
    bool inline_value = false;
    if (const size_t eq = arg.find('='); eq != std::string::npos) {
      name = arg.substr(0, eq);
      value = arg.substr(eq + 1);
      inline_value = true;
    }
    const auto spec = specs_.find(name);
    if (spec == specs_.end()) throw UsageError("unknown option " + name);
    if (!spec->second.takes_value) {
      if (inline_value) throw UsageError("option " + name + " takes no value");
      given_[name] = "";
      continue;
    }
    if (!inline_value) {
      if (i + 1 >= args.size()) throw UsageError("option " + name + " needs a value");
      value = args[++i];
    }
    given_[name] = value;
  }
  if (positional_.size() < min_positional_ || positional_.size() > max_positional_) {
    std::ostringstream msg;
    msg << "expected ";
    if (min_positional_ == max_positional_) {
      msg << min_positional_;
    } else if (max_positional_ == static_cast<size_t>(-1)) {
      msg << "at least " << min_positional_;
    } else {
      msg << min_positional_ << " to " << max_positional_;
    }
    msg << " argument(s), got " << positional_.size();
    throw UsageError(msg.str());
  }
}

bool CommandLine::flag(const std::string& name) const { return given_.count(name) != 0; }

const std::string& CommandLine::option(const std::string& name) const {
  if (const auto it = given_.find(name); it != given_.end()) return it->second;
  return specs_.at(name).default_value;
}

long long CommandLine::integer_option(const std::string& name) const {
  const std::string& text = option(name);
  size_t used = 0;
  long long value = 0;
  try {
    value = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) {
    throw UsageError("option " + name + " needs a whole number, got '" + text + "'");
  }
  return value;
}

double CommandLine::number_option(const std::string& name) const {
  const std::string& text = option(name);
  size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(value)) {
    throw UsageError("option " + name + " needs a finite number, got '" + text + "'");
  }
  return value;
}

std::string CommandLine::help() const {
  std::ostringstream out;
  out << "usage: " << usage_ << "\n\n" << summary_ << "\n";
  if (!positional_help_.empty()) {
    out << "\narguments:\n";
    for (const auto& [meta, text] : positional_help_) out << "  " << meta << "\n      " << text << "\n";
  }
  out << "\noptions:\n  -h, --help\n      show this help and exit\n";
  for (const std::string& name : order_) {
    const Spec& spec = specs_.at(name);
    out << "  " << name << (spec.takes_value ? " " + spec.meta : "") << "\n      " << spec.help;
    if (!spec.default_value.empty()) out << " (default: " << spec.default_value << ")";
    out << "\n";
  }
  return out.str();
}

}  // namespace gbc::cli
