// DDS Security between processes (issue 8, "DDS Security"): a participant without a valid
// certificate never receives a sample, and its samples never reach an authenticated reader; a
// controller identity cannot publish a MeshRequest (nor read one, nor forge a GraspResult).
//
// The participants whose reception is counted are processes of their own (security_probe):
// Fast DDS 2.9 does not reliably deliver between two secured participants of one process.
// Identities come from deploy/security/make-identities.sh into a scratch directory. DDS domain 65.
#include <gtest/gtest.h>

#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "dds/participant.h"
#include "security_files.h"
#include "service_processes.h"

namespace {

using gbc_security_test::fs::path;
using gbc_security_test::ScratchDir;
using namespace std::chrono_literals;

const std::string kDomain = std::to_string(GBC_TEST_DOMAIN);

// The counts of a reader probe's "received TAG=K ..." line; fails when there is no such line.
::testing::AssertionResult received_counts(gbc_test::ChildProcess& probe, std::map<std::string, int>& counts) {
  std::istringstream log(gbc_test::read_text(probe.log()));
  std::string line;
  while (std::getline(log, line)) {
    if (line.rfind("received", 0) != 0) continue;
    std::istringstream fields(line.substr(8));
    std::string field;
    while (fields >> field) {
      const auto eq = field.find('=');
      counts[field.substr(0, eq)] = std::stoi(field.substr(eq + 1));
    }
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << probe.log() << " has no 'received' line (" << probe.how_it_ended()
                                       << "):\n" << gbc_test::tail_of(probe.log());
}

// Fast DDS 2.9 leaves a few percent of the secured participant pairs that start together
// unauthenticated for good (neither side reports the peer authorized; seen with 7 participants
// starting at once under load, never with a single pair, never without security): an attempt
// whose positive control got nothing is inconclusive and repeated with fresh processes. The
// negative assertions hold in every attempt.
constexpr int kAttempts = 3;

TEST(DdsSecurity, ParticipantWithoutValidCertificateNeverReceivesASample) {
  ScratchDir scratch("access");
  const path ids = scratch / "ids", rogue = scratch / "rogue";
  ASSERT_TRUE(gbc_security_test::make_identities(ids, "--identities planner,controller"));
  // An attacker's PKI: a CA of its own, the same identity names, permissions it signed itself.
  ASSERT_TRUE(gbc_security_test::make_identities(rogue, "--identities planner,controller"));

  const auto secure = [](const path& dir, const std::string& identity) {
    return std::vector<std::string>{"--secure", dir.string(), "--identity", identity};
  };
  const auto plus = [](std::vector<std::string> a, std::initializer_list<std::string> b) {
    a.insert(a.end(), b);
    return a;
  };
  bool conclusive = false;
  for (int attempt = 1; attempt <= kAttempts && !conclusive; ++attempt) {
    const auto probe = [&](const std::string& name, std::vector<std::string> args) {
      std::vector<std::string> argv = {GBC_SECURITY_PROBE_PATH, "--domain", kDomain, "--seconds", "8"};
      argv.insert(argv.end(), args.begin(), args.end());
      return std::make_unique<gbc_test::ChildProcess>(
          argv, path(GBC_TEST_BINARY_DIR) / ("access_" + name + "_" + std::to_string(attempt) + ".log"));
    };
    // Readers first, then writers, all running at once for the same window. Each reader has a
    // writer it may hear (its positive control): the valid controller the valid planner, the
    // rogue controller the rogue planner (same rogue CA), the plain reader the plain writer.
    std::vector<std::unique_ptr<gbc_test::ChildProcess>> readers, writers;
    readers.push_back(probe("reader_valid", plus(secure(ids, "controller"), {"--read"})));
    readers.push_back(probe("reader_rogue", plus(secure(rogue, "controller"), {"--read"})));
    readers.push_back(probe("reader_plain", {"--read"}));
    writers.push_back(probe("writer_valid", plus(secure(ids, "planner"), {"--write", "valid"})));
    writers.push_back(probe("writer_rogue", plus(secure(rogue, "planner"), {"--write", "rogue"})));
    writers.push_back(probe("writer_plain", {"--write", "plain"}));
    for (auto* group : {&readers, &writers}) {
      for (auto& p : *group) {
        ASSERT_TRUE(p->wait_for_exit(60s)) << p->log() << " still runs after 60 s";
        ASSERT_EQ(p->how_it_ended(), "exit 0") << p->log() << ":\n" << gbc_test::tail_of(p->log());
      }
    }
    std::map<std::string, int> valid, rogue_seen, plain;
    ASSERT_TRUE(received_counts(*readers[0], valid));
    ASSERT_TRUE(received_counts(*readers[1], rogue_seen));
    ASSERT_TRUE(received_counts(*readers[2], plain));

    // Nothing crosses between the gbc PKI and the others, in either direction.
    EXPECT_EQ(valid.count("rogue"), 0u) << "a result forged under another CA reached the controller";
    EXPECT_EQ(valid.count("plain"), 0u) << "an unauthenticated result reached the controller";
    EXPECT_EQ(rogue_seen.count("valid"), 0u) << "a participant with another CA's certificate read gbc results";
    EXPECT_EQ(plain.count("valid"), 0u) << "a participant without a certificate read gbc results";
    EXPECT_EQ(plain.count("rogue"), 0u);
    EXPECT_EQ(rogue_seen.count("plain"), 0u);
    if (::testing::Test::HasFailure()) return;

    // Positive controls: every reader could receive (the plain pair never needs a handshake).
    EXPECT_GT(plain["plain"], 0) << "the unsecured reader got nothing from the unsecured writer";
    conclusive = valid["valid"] > 0 && rogue_seen["rogue"] > 0;
    if (!conclusive) {
      std::cerr << "[security test] attempt " << attempt << " inconclusive: valid controller got " << valid["valid"]
                << " from the valid planner, rogue reader " << rogue_seen["rogue"]
                << " from the rogue writer (a handshake that never completed)\n";
    }
  }
  EXPECT_TRUE(conclusive) << "no attempt of " << kAttempts
                          << " had both secured positive controls receive (the authenticated controller from the "
                             "authenticated planner, the rogue reader from the rogue writer)";
}

std::string creation_error(const std::function<void()>& create) {
  try {
    create();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(DdsSecurity, ControllerIdentityCannotPublishMeshRequest) {
  ScratchDir scratch("controller");
  const path ids = scratch / "ids";
  ASSERT_TRUE(gbc_security_test::make_identities(ids, "--identities controller,tools"));
  gbc::dds::ParticipantOptions options;
  options.domain = GBC_TEST_DOMAIN;
  options.name = "security-test-controller";
  options.security = {ids.string(), "controller"};
  {
    gbc::dds::Participant controller(options);
    // Fast DDS' access control refuses the endpoint when it is created: nothing is ever sent.
    EXPECT_EQ(creation_error([&] { controller.create_writer(gbc::dds::Topic::kMeshRequest); }),
              "cannot create a DDS writer of gbc/MeshRequest");
    EXPECT_EQ(creation_error([&] { controller.create_reader(gbc::dds::Topic::kMeshRequest); }),
              "cannot create a DDS reader of gbc/MeshRequest");
    EXPECT_EQ(creation_error([&] { controller.create_writer(gbc::dds::Topic::kGraspResult); }),
              "cannot create a DDS writer of gbc/GraspResult");
    EXPECT_EQ(creation_error([&] { controller.create_reader(gbc::dds::Topic::kServiceStatus); }),
              "cannot create a DDS reader of gbc/ServiceStatus");
    // What a controller is for.
    EXPECT_EQ(creation_error([&] { EXPECT_NE(controller.create_reader(gbc::dds::Topic::kGraspResult), nullptr); }), "");
  }
  // The same call with the tools identity: the refusal above is the permissions', not the code's.
  options.security.identity = "tools";
  options.name = "security-test-tools";
  gbc::dds::Participant tools(options);
  EXPECT_EQ(creation_error([&] { EXPECT_NE(tools.create_writer(gbc::dds::Topic::kMeshRequest), nullptr); }), "");
}

TEST(DdsSecurity, GbcSubmitAsControllerIsRefused) {
  ScratchDir scratch("submit");
  const path ids = scratch / "ids", mesh = scratch / "mug.ply";
  ASSERT_TRUE(gbc_security_test::make_identities(ids, "--identities controller"));
  ASSERT_EQ(gbc_security_test::run_shell("'" + std::string(GBC_CLI_PATH) + "' generate mug --out '" + mesh.string() + "'",
                                         scratch / "generate.log"),
            0)
      << gbc_security_test::read_file(scratch / "generate.log");
  const path log = scratch / "submit.log";
  const int status = gbc_security_test::run_shell("'" + std::string(GBC_CLI_PATH) + "' submit '" + mesh.string() +
                                                      "' --domain " + kDomain + " --secure '" + ids.string() +
                                                      "' --identity controller --wait-for-services 1",
                                                  log);
  const std::string text = gbc_security_test::read_file(log);
  EXPECT_EQ(status, 1) << text;
  // gbc submit makes its readers before its writer: the first refusal is ServiceStatus'.
  EXPECT_NE(text.find("cannot create a DDS reader of gbc/ServiceStatus"), std::string::npos) << text;
  EXPECT_EQ(text.find("cannot create a DDS writer of"), std::string::npos) << text;
}

}  // namespace
