#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace gbc::cli {

/// A command-line mistake (unknown option, missing value or argument); `gbc` prints the
/// message with the command's usage and exits with kExitUsage.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The options and positional arguments of one `gbc` subcommand: declared, then parsed.
/// Options are `--name VALUE` or `--name=VALUE`; flags are `--name`; `-h`/`--help` is built in.
class CommandLine {
 public:
  /// @param usage    one line, e.g. "gbc inspect FILE [--units m|mm|auto] [--json]".
  /// @param summary  one paragraph saying what the command does.
  CommandLine(std::string usage, std::string summary);

  /// Declares `--name` taking a value, shown as `--name META` with `help` and its default.
  void add_option(const std::string& name, const std::string& meta, const std::string& help,
                  const std::string& default_value = "");
  /// Declares the flag `--name`.
  void add_flag(const std::string& name, const std::string& help);
  /// Declares a positional argument (for the help text); `min_positional` are required.
  void add_positional(const std::string& meta, const std::string& help);
  void set_positional_count(size_t min_count, size_t max_count);

  /// Parses args (without the program and subcommand names).
  /// @throws UsageError on an unknown option, a missing value or a wrong positional count.
  void parse(const std::vector<std::string>& args);

  bool help_requested() const { return help_requested_; }
  bool flag(const std::string& name) const;
  /// The option's value, or its default when absent.
  const std::string& option(const std::string& name) const;
  /// The option's value as an integer / a finite number.
  /// @throws UsageError naming the option and the text when it is not one.
  long long integer_option(const std::string& name) const;
  double number_option(const std::string& name) const;
  bool has_option(const std::string& name) const { return given_.count(name) != 0; }
  const std::vector<std::string>& positional() const { return positional_; }

  /// Usage, summary and one line per option, for `-h`.
  std::string help() const;
  const std::string& usage() const { return usage_; }

 private:
  struct Spec {
    bool takes_value = false;
    std::string meta, help, default_value;
  };
  std::string usage_, summary_;
  std::vector<std::string> order_;
  std::map<std::string, Spec> specs_;
  std::vector<std::pair<std::string, std::string>> positional_help_;
  size_t min_positional_ = 0, max_positional_ = 0;
  bool help_requested_ = false;
  std::map<std::string, std::string> given_;
  std::vector<std::string> positional_;
};

}  // namespace gbc::cli
