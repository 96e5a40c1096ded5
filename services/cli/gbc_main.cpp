// gbc: the command-line front end of Grasping By Components.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "command_line.h"
#include "exit_status.h"
#include "subcommands.h"

namespace {

struct Subcommand {
  const char* name;
  const char* summary;
  int (*run)(const std::vector<std::string>&);
};

const Subcommand kSubcommands[] = {
    {"inspect", "load a mesh, clean it and print the intake report", gbc::cli::run_inspect},
    {"generate", "write a synthetic object with its ground-truth part labels", gbc::cli::run_generate},
    {"segment", "cut a mesh into parts at its concavities (Chen & Georganas, Zhang)", gbc::cli::run_segment},
    {"eval-seg", "score the segmenter against human part labels", gbc::cli::run_eval_seg},
    {"fit", "fit a superquadric (tapering, bending) to every part of a labelled PLY", gbc::cli::run_fit},
    {"train", "train the handle classifier on synthetic two-part objects (10-fold CV)", gbc::cli::run_train},
    {"handle", "segment, fit and classify: which part of a mesh a person grasps", gbc::cli::run_handle},
    {"eval-handle", "score the chosen handle against workshop-tools grasp frames", gbc::cli::run_eval_handle},
    {"plan", "segment, fit, classify and plan: a certified force-closure grasp on the handle", gbc::cli::run_plan},
    {"submit", "send meshes to the running services and print their grasps", gbc::cli::run_submit},
    {"status", "list the running service instances from their heartbeats", gbc::cli::run_status},
    {"watch", "a robot-controller example: receive grasps, verify their certificates", gbc::cli::run_watch},
    {"record", "store every sample of gbc topics in an SQLite file (rosbag2-like)", gbc::cli::run_record},
    {"replay", "publish a recording again with its original timing", gbc::cli::run_replay},
};

void print_overview(std::ostream& out) {
  out << "usage: gbc COMMAND [ARGS...]   (gbc COMMAND -h for a command's options)\n\n"
         "Grasping By Components: where to put a robot hand's fingertips on an unseen object.\n\n"
         "commands:\n";
  for (const Subcommand& sub : kSubcommands) {
    out << "  " << sub.name << std::string(12 - std::string(sub.name).size(), ' ') << sub.summary
        << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_overview(std::cerr);
    return gbc::cli::kExitUsage;
  }
  const std::string name = argv[1];
  if (name == "-h" || name == "--help" || name == "help") {
    print_overview(std::cout);
    return gbc::cli::kExitOk;
  }
  const std::vector<std::string> args(argv + 2, argv + argc);
  for (const Subcommand& sub : kSubcommands) {
    if (name != sub.name) continue;
    try {
      return sub.run(args);
    } catch (const gbc::cli::UsageError& e) {
      std::cerr << "gbc " << name << ": " << e.what() << " (see gbc " << name << " -h)\n";
      return gbc::cli::kExitUsage;
    } catch (const std::exception& e) {
      std::cerr << "gbc " << name << ": internal error: " << e.what() << "\n";
      return gbc::cli::kExitInternalError;
    } catch (...) {
      std::cerr << "gbc " << name << ": internal error: unknown exception\n";
      return gbc::cli::kExitInternalError;
    }
  }
  std::cerr << "gbc: unknown command '" << name << "'\n\n";
  print_overview(std::cerr);
  return gbc::cli::kExitUsage;
}
