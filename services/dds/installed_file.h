#pragma once

#include <string>

namespace gbc::dds {

/// Where a data file that gbc ships (endpoint QoS, the handle model) is for the running program:
/// `<prefix>/share/<relative>` when the executable runs from `<prefix>/bin/` and that file exists
/// (deploy/systemd/install.sh installs into /opt/gbc/{bin,share}), else `build_tree_path`, the
/// source tree's copy that executables run from a build tree use. An installed host needs no
/// source tree and no --qos or --model flags.
/// @param relative e.g. "dds/qos.xml".  @param build_tree_path the fallback, returned unchanged.
std::string installed_file(const std::string& relative, const std::string& build_tree_path);

/// As installed_file(relative, build_tree_path) for the executable at `executable` (an absolute
/// path, as /proc/self/exe names it); an empty `executable` gives build_tree_path.
std::string installed_file(const std::string& relative, const std::string& build_tree_path,
                           const std::string& executable);

/// The endpoint QoS profiles used without --qos: installed share/dds/qos.xml, else the source tree's.
std::string default_qos_file();

/// The handle model used without --model (or classifier.model): installed
/// share/model/handle_model.yml, else the source tree's common/classify/model/handle_model.yml.
std::string default_handle_model();

}  // namespace gbc::dds
