#include "dds/installed_file.h"

#include <filesystem>
#include <system_error>

namespace gbc::dds {

namespace fs = std::filesystem;

std::string installed_file(const std::string& relative, const std::string& build_tree_path,
                           const std::string& executable) {
  if (executable.empty()) return build_tree_path;
  const fs::path bin = fs::path(executable).parent_path();
  if (bin.filename() != "bin") return build_tree_path;
  const fs::path candidate = bin.parent_path() / "share" / relative;
  std::error_code ec;
  return fs::is_regular_file(candidate, ec) ? candidate.string() : build_tree_path;
}

std::string installed_file(const std::string& relative, const std::string& build_tree_path) {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return installed_file(relative, build_tree_path, ec ? std::string() : self.string());
}

std::string default_qos_file() { return installed_file("dds/qos.xml", GBC_DEFAULT_QOS_FILE); }

std::string default_handle_model() { return installed_file("model/handle_model.yml", GBC_DEFAULT_HANDLE_MODEL); }

}  // namespace gbc::dds
