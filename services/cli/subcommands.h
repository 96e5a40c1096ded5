#pragma once

#include <string>
#include <vector>

namespace gbc::cli {

/// Each `gbc` subcommand takes its arguments (after the subcommand name) and returns an
/// ExitStatus. It throws UsageError for command-line mistakes; main maps exceptions to statuses.
int run_inspect(const std::vector<std::string>& args);
int run_generate(const std::vector<std::string>& args);
int run_segment(const std::vector<std::string>& args);
int run_eval_seg(const std::vector<std::string>& args);
int run_fit(const std::vector<std::string>& args);
int run_train(const std::vector<std::string>& args);
int run_handle(const std::vector<std::string>& args);
int run_eval_handle(const std::vector<std::string>& args);
int run_plan(const std::vector<std::string>& args);
int run_submit(const std::vector<std::string>& args);
int run_status(const std::vector<std::string>& args);
int run_watch(const std::vector<std::string>& args);
int run_record(const std::vector<std::string>& args);
int run_replay(const std::vector<std::string>& args);

}  // namespace gbc::cli
