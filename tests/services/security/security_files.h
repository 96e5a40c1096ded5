#pragma once

// What the DDS Security tests share: a scratch directory, the identities of
// deploy/security/make-identities.sh (GBC_MAKE_IDENTITIES) made into it, and the ways the tests
// spoil them (a grant re-signed with past dates, a signed document changed afterwards).

#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace gbc_security_test {

namespace fs = std::filesystem;

inline std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

/// Runs a shell command, its stdout and stderr into `log`; returns its exit status (-1: no exit).
inline int run_shell(const std::string& command, const fs::path& log) {
  const int raw = std::system((command + " >'" + log.string() + "' 2>&1").c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

/// A fresh directory under /tmp, removed with the object unless the test failed (kept for reading).
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag) {
    std::string pattern = (fs::temp_directory_path() / ("gbc-security-" + tag + "-XXXXXX")).string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + pattern);
    path_ = pattern;
  }
  ~ScratchDir() {
    if (::testing::Test::HasFailure()) {
      std::cerr << "[security test] kept " << path_ << " for reading\n";
      return;
    }
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

/// Runs deploy/security/make-identities.sh OUT `args`; fails the test with its output otherwise.
inline ::testing::AssertionResult make_identities(const fs::path& out, const std::string& args = "") {
  const fs::path log = out.string() + ".make-identities.log";
  const int status = run_shell("'" + std::string(GBC_MAKE_IDENTITIES) + "' '" + out.string() + "' " + args, log);
  if (status == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "make-identities.sh " << out << " " << args << " exited " << status << ":\n"
                                       << read_file(log);
}

/// Signs `xml` into `p7s` with the CA of the identities directory `dir` (openssl smime, as the
/// script does): how an operator re-signs an edited document.
inline ::testing::AssertionResult sign_with_ca(const fs::path& dir, const fs::path& xml, const fs::path& p7s) {
  const fs::path log = p7s.string() + ".sign.log";
  const int status = run_shell("openssl smime -sign -text -md sha256 -in '" + xml.string() + "' -out '" + p7s.string() +
                                   "' -signer '" + (dir / "ca.pem").string() + "' -inkey '" +
                                   (dir / "ca-private" / "ca.key").string() + "'",
                               log);
  if (status == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "openssl smime -sign exited " << status << ":\n" << read_file(log);
}

/// Replaces the text of the first <tag>...</tag> in `text`.
inline std::string replace_element(std::string text, const std::string& tag, const std::string& value) {
  const std::string open = "<" + tag + ">", close = "</" + tag + ">";
  const auto b = text.find(open), e = text.find(close);
  if (b == std::string::npos || e == std::string::npos || e < b) throw std::runtime_error("no <" + tag + "> in the text");
  return text.replace(b + open.size(), e - b - open.size(), value);
}

/// Gives the grant of `identity` the validity [from, until] and signs it again with the CA:
/// a correctly signed permissions file that has expired (or is not valid yet).
inline ::testing::AssertionResult resign_grant(const fs::path& dir, const std::string& identity, const std::string& from,
                                               const std::string& until) {
  const fs::path xml = dir / identity / "permissions.xml";
  write_file(xml, replace_element(replace_element(read_file(xml), "not_before", from), "not_after", until));
  return sign_with_ca(dir, xml, dir / identity / "permissions.p7s");
}

/// Changes the signed text of a permissions file without signing it again: the identity grants
/// itself the publication of gbc/MeshRequest.
inline void tamper_permissions(const fs::path& p7s) {
  std::string text = read_file(p7s);
  const std::string anchor = "<subscribe>";
  const auto at = text.find(anchor);
  if (at == std::string::npos) throw std::runtime_error("no <subscribe> in " + p7s.string());
  text.insert(at, "<publish><topics><topic>gbc/MeshRequest</topic></topics></publish>\n        ");
  write_file(p7s, text);
}

}  // namespace gbc_security_test
