// A service or tool started with --secure on an expired or tampered permissions file, or an
// expired certificate, stops at once with exit status 1 and a message naming the file and the
// cause; it never serves (issue 8, "DDS Security"). DDS domain 66.
#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "security_files.h"
#include "service_processes.h"

namespace {

using gbc_security_test::fs::path;
using gbc_security_test::ScratchDir;
using namespace std::chrono_literals;

// Starts gbc-<stage> --secure `dir` and waits for it to end; returns its log.
std::string start_and_wait(const std::string& stage, const path& dir, const std::string& name, std::string& ended) {
  gbc_test::ChildProcess child({gbc_test::service_binary(stage), "--domain", std::to_string(GBC_TEST_DOMAIN), "--instance",
                                stage + "-" + name, "--secure", dir.string()},
                               path(GBC_TEST_BINARY_DIR) / ("start_" + name + ".log"));
  const auto until = gbc_test::Clock::now() + 30s;
  while (child.running() && gbc_test::Clock::now() < until) std::this_thread::sleep_for(20ms);
  ended = child.stop(1000ms);  // still running after 30 s: the test fails on `ended`
  return gbc_test::read_text(child.log());
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(SecureServiceStart, ExpiredPermissionsStopTheServiceWithTheFileAndDate) {
  ScratchDir scratch("start-expired");
  const path ids = scratch / "ids";
  ASSERT_TRUE(gbc_security_test::make_identities(ids, "--identities segmenter"));
  ASSERT_TRUE(gbc_security_test::resign_grant(ids, "segmenter", "2020-01-01T00:00:00", "2021-01-01T00:00:00"));
  std::string ended;
  const std::string log = start_and_wait("segmenter", ids, "expired", ended);
  EXPECT_EQ(ended, "exit 1") << log;
  EXPECT_TRUE(contains(log, "gbc-segmenter: fatal: the DDS Security files of identity 'segmenter' in " + ids.string() +
                                " cannot be used:\n  - " + (ids / "segmenter" / "permissions.p7s").string() +
                                ": the grant for CN=segmenter,O=gbc expired on 2021-01-01T00:00:00"))
      << log;
  EXPECT_FALSE(contains(log, "serving")) << log;
}

TEST(SecureServiceStart, TamperedPermissionsStopTheServiceWithTheFile) {
  ScratchDir scratch("start-tampered");
  const path ids = scratch / "ids";
  ASSERT_TRUE(gbc_security_test::make_identities(ids, "--identities planner"));
  gbc_security_test::tamper_permissions(ids / "planner" / "permissions.p7s");
  std::string ended;
  const std::string log = start_and_wait("planner", ids, "tampered", ended);
  EXPECT_EQ(ended, "exit 1") << log;
  EXPECT_TRUE(contains(log, "gbc-planner: fatal: the DDS Security files of identity 'planner' in " + ids.string() +
                                " cannot be used:\n  - " + (ids / "planner" / "permissions.p7s").string() +
                                ": its signature does not verify against " + (ids / "ca.pem").string()))
      << log;
  EXPECT_FALSE(contains(log, "serving")) << log;
}

TEST(SecureServiceStart, ExpiredCertificateStopsTheServiceWithTheFile) {
  ScratchDir scratch("start-cert");
  const path ids = scratch / "ids";
  ASSERT_TRUE(gbc_security_test::make_identities(
      ids, "--identities fitter --valid-from 2020-01-01T00:00:00 --valid-until 2021-01-01T00:00:00"));
  std::string ended;
  const std::string log = start_and_wait("fitter", ids, "cert", ended);
  EXPECT_EQ(ended, "exit 1") << log;
  EXPECT_TRUE(contains(log, "  - " + (ids / "fitter" / "cert.pem").string() +
                                ": the certificate of CN=fitter,O=gbc expired (valid 2020-01-01T00:00:00Z .. "
                                "2021-01-01T00:00:00Z)"))
      << log;
  EXPECT_FALSE(contains(log, "serving")) << log;
}

TEST(SecureServiceStart, ToolWithTamperedPermissionsStopsWithTheFile) {
  ScratchDir scratch("start-tool");
  const path ids = scratch / "ids";
  ASSERT_TRUE(gbc_security_test::make_identities(ids, "--identities tools"));
  gbc_security_test::tamper_permissions(ids / "tools" / "permissions.p7s");
  const path log = scratch / "status.log";
  const int status = gbc_security_test::run_shell("'" + std::string(GBC_CLI_PATH) + "' status --domain " +
                                                      std::to_string(GBC_TEST_DOMAIN) + " --wait 0 --secure '" +
                                                      ids.string() + "'",
                                                  log);
  const std::string text = gbc_security_test::read_file(log);
  EXPECT_EQ(status, 1) << text;
  EXPECT_TRUE(contains(text, "gbc status: the DDS Security files of identity 'tools' in " + ids.string() +
                                 " cannot be used:\n  - " + (ids / "tools" / "permissions.p7s").string() +
                                 ": its signature does not verify"))
      << text;
}

}  // namespace
