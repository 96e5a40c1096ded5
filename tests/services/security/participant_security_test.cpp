// The check of the DDS Security files before Fast DDS reads them (services/dds/participant_security.h)
// on identities made by deploy/security/make-identities.sh, and what the script grants. No DDS
// participant is created here (tests/services/security/*_test.cpp with a DDS domain do that).
#include "dds/participant_security.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "security_files.h"

namespace {

using gbc::dds::check_security_files;
using gbc::dds::SecurityCheck;
using gbc::dds::SecurityOptions;
using gbc_security_test::fs::path;
using gbc_security_test::ScratchDir;

constexpr int kDomain = 7;

std::string all_problems(const SecurityCheck& c) {
  std::string text;
  for (const std::string& p : c.problems) text += p + "\n";
  return text;
}

// The single problem of a check (fails the test when there are none or several).
std::string only_problem(const SecurityCheck& c) {
  EXPECT_EQ(c.problems.size(), 1u) << all_problems(c);
  return c.problems.empty() ? std::string() : c.problems.front();
}

SecurityCheck check(const path& dir, const std::string& identity, int domain = kDomain) {
  return check_security_files(SecurityOptions{dir.string(), identity}, domain);
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The topics of one <publish> or <subscribe> section of an unsigned permissions document.
std::set<std::string> granted(const std::string& xml, const std::string& section) {
  std::set<std::string> topics;
  const auto b = xml.find("<" + section + ">"), e = xml.find("</" + section + ">");
  if (b == std::string::npos) return topics;
  const std::string part = xml.substr(b, e - b);
  const std::regex topic("<topic>([^<]*)</topic>");
  for (auto it = std::sregex_iterator(part.begin(), part.end(), topic); it != std::sregex_iterator(); ++it) {
    topics.insert((*it)[1]);
  }
  return topics;
}

TEST(ParticipantSecurity, FreshIdentitiesPassTheCheck) {
  ScratchDir scratch("fresh");
  const path dir = scratch / "ids";
  ASSERT_TRUE(gbc_security_test::make_identities(dir));
  for (const std::string identity : {"segmenter", "fitter", "classifier", "planner", "tools", "controller"}) {
    const SecurityCheck c = check(dir, identity);
    EXPECT_TRUE(c.ok()) << identity << ":\n" << all_problems(c);
    EXPECT_EQ(c.subject, "CN=" + identity + ",O=gbc");
    EXPECT_EQ(c.files.permissions, (dir / identity / "permissions.p7s").string());
  }
}

TEST(ParticipantSecurity, MissingFileIsNamed) {
  ScratchDir scratch("missing");
  const path dir = scratch / "ids";
  ASSERT_TRUE(gbc_security_test::make_identities(dir, "--identities segmenter"));
  gbc_security_test::fs::remove(dir / "segmenter" / "key.pem");
  const std::string p = only_problem(check(dir, "segmenter"));
  EXPECT_TRUE(contains(p, (dir / "segmenter" / "key.pem").string() + " does not exist")) << p;
}

TEST(ParticipantSecurity, UnknownIdentityAndMissingDirectoryAreNamed) {
  ScratchDir scratch("unknown");
  const path dir = scratch / "ids";
  ASSERT_TRUE(gbc_security_test::make_identities(dir, "--identities segmenter"));
  std::string p = only_problem(check(dir, "fitter"));
  EXPECT_TRUE(contains(p, "has no identity 'fitter'")) << p;
  p = only_problem(check(scratch / "nowhere", "fitter"));
  EXPECT_TRUE(contains(p, "the --secure directory " + (scratch / "nowhere").string() + " does not exist")) << p;
}

TEST(ParticipantSecurity, IdentityThatIsNotANameIsRefused) {
  try {
    gbc::dds::security_files(SecurityOptions{"/tmp", "../segmenter"});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(contains(e.what(), "the identity '../segmenter' is not a name of [a-z0-9_-]")) << e.what();
  }
}

TEST(ParticipantSecurity, ExpiredPermissionsAreNamedWithTheirDate) {
  ScratchDir scratch("expired-grant");
  const path dir = scratch / "ids";
  ASSERT_TRUE(gbc_security_test::make_identities(dir, "--identities segmenter"));
  ASSERT_TRUE(gbc_security_test::resign_grant(dir, "segmenter", "2020-01-01T00:00:00", "2021-01-01T00:00:00"));
  const std::string p = only_problem(check(dir, "segmenter"));
  EXPECT_TRUE(contains(p, (dir / "segmenter" / "permissions.p7s").string() +
                              ": the grant for CN=segmenter,O=gbc expired on 2021-01-01T00:00:00"))
      << p;
}

TEST(ParticipantSecurity, GrantNotValidYetIsNamed) {
  ScratchDir scratch("future-grant");
  const path dir = scratch / "ids";
  ASSERT_TRUE(gbc_security_test::make_identities(dir, "--identities planner"));
  ASSERT_TRUE(gbc_security_test::resign_grant(dir, "planner", "2999-01-01T00:00:00", "2999-12-31T00:00:00"));
  const std::string p = only_problem(check(dir, "planner"));
  EXPECT_TRUE(contains(p, "the grant for CN=planner,O=gbc is not valid before 2999-01-01T00:00:00")) << p;
}

TEST(ParticipantSecurity, TamperedPermissionsFailTheSignatureCheck) {
  ScratchDir scratch("tampered");
  const path dir = scratch / "ids";
  ASSERT_TRUE(gbc_security_test::make_identities(dir, "--identities controller"));
  gbc_security_test::tamper_permissions(dir / "controller" / "permissions.p7s");
  const std::string p = only_problem(check(dir, "controller"));
  EXPECT_TRUE(contains(p, (dir / "controller" / "permissions.p7s").string() + ": its signature does not verify against " +
                              (dir / "ca.pem").string()))
      << p;
}

TEST(ParticipantSecurity, TamperedGovernanceFailsTheSignatureCheck) {
  ScratchDir scratch("tampered-gov");
  const path dir = scratch / "ids";
  ASSERT_TRUE(gbc_security_test::make_identities(dir, "--identities tools"));
  const path gov = dir / "governance.p7s";
  std::string text = gbc_security_test::read_file(gov);
  const auto at = text.find("<allow_unauthenticated_participants>false");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("<allow_unauthenticated_participants>false").size(), "<allow_unauthenticated_participants>true");
  gbc_security_test::write_file(gov, text);
  const std::string p = only_problem(check(dir, "tools"));
  EXPECT_TRUE(contains(p, gov.string() + ": its signature does not verify")) << p;
}

TEST(ParticipantSecurity, DocumentThatIsNotSignedIsRefused) {
  ScratchDir scratch("unsigned");
  const path dir = scratch / "ids";
  ASSERT_TRUE(gbc_security_test::make_identities(dir, "--identities tools"));
  gbc_security_test::fs::copy_file(dir / "tools" / "permissions.xml", dir / "tools" / "permissions.p7s",
                                   gbc_security_test::fs::copy_options::overwrite_existing);
  const std::string p = only_problem(check(dir, "tools"));
  EXPECT_TRUE(contains(p, (dir / "tools" / "permissions.p7s").string() + " is not an S/MIME signed document")) << p;
}

TEST(ParticipantSecurity, ExpiredCertificateIsNamed) {
  ScratchDir scratch("expired-cert");
  const path dir = scratch / "ids";
  ASSERT_TRUE(gbc_security_test::make_identities(dir, "--identities fitter"));
  // The same CA again (the script reuses it), the fitter re-issued for a window in the past.
  ASSERT_TRUE(gbc_security_test::make_identities(
      dir, "--identities fitter --valid-from 2020-01-01T00:00:00 --valid-until 2021-01-01T00:00:00"));
  const SecurityCheck c = check(dir, "fitter");
  ASSERT_EQ(c.problems.size(), 2u) << all_problems(c);
  EXPECT_TRUE(contains(c.problems[0], (dir / "fitter" / "cert.pem").string() +
                                          ": the certificate of CN=fitter,O=gbc expired (valid 2020-01-01T00:00:00Z .. "
                                          "2021-01-01T00:00:00Z)"))
      << c.problems[0];
  EXPECT_TRUE(contains(c.problems[1], "the grant for CN=fitter,O=gbc expired on 2021-01-01T00:00:00")) << c.problems[1];
}

TEST(ParticipantSecurity, EverythingExpiresAtItsTime) {
  ScratchDir scratch("later");
  const path dir = scratch / "ids";
  ASSERT_TRUE(gbc_security_test::make_identities(dir, "--identities classifier --days 30"));
  const SecurityOptions options{dir.string(), "classifier"};
  EXPECT_TRUE(check_security_files(options, kDomain, std::time(nullptr) + 29 * 86400).ok());
  const SecurityCheck later = check_security_files(options, kDomain, std::time(nullptr) + 40 * 86400);
  ASSERT_EQ(later.problems.size(), 2u) << all_problems(later);
  EXPECT_TRUE(contains(later.problems[0], "cert.pem: the certificate of CN=classifier,O=gbc expired")) << later.problems[0];
  EXPECT_TRUE(contains(later.problems[1], "permissions.p7s: the grant for CN=classifier,O=gbc expired")) << later.problems[1];
}

TEST(ParticipantSecurity, CertificateOfAnotherCaIsRefused) {
  ScratchDir scratch("rogue");
  const path dir = scratch / "ids", rogue = scratch / "rogue";
  ASSERT_TRUE(gbc_security_test::make_identities(dir, "--identities planner"));
  ASSERT_TRUE(gbc_security_test::make_identities(rogue, "--identities planner"));
  for (const char* file : {"cert.pem", "key.pem"}) {
    gbc_security_test::fs::copy_file(rogue / "planner" / file, dir / "planner" / file,
                                     gbc_security_test::fs::copy_options::overwrite_existing);
  }
  const std::string p = only_problem(check(dir, "planner"));
  EXPECT_TRUE(contains(p, (dir / "planner" / "cert.pem").string() + " does not verify against the CA " +
                              (dir / "ca.pem").string() + ": unable to get local issuer certificate"))
      << p;
}

TEST(ParticipantSecurity, DocumentsSignedByAnotherCaAreRefused) {
  ScratchDir scratch("rogue-docs");
  const path dir = scratch / "ids", rogue = scratch / "rogue";
  ASSERT_TRUE(gbc_security_test::make_identities(dir, "--identities controller"));
  ASSERT_TRUE(gbc_security_test::make_identities(rogue, "--identities tools"));
  // The controller's own certificate with tools' rights, signed by a CA of its own.
  gbc_security_test::fs::copy_file(rogue / "tools" / "permissions.p7s", dir / "controller" / "permissions.p7s",
                                   gbc_security_test::fs::copy_options::overwrite_existing);
  const std::string p = only_problem(check(dir, "controller"));
  EXPECT_TRUE(contains(p, (dir / "controller" / "permissions.p7s").string() + ": its signature does not verify")) << p;
}

TEST(ParticipantSecurity, CaSignedWithAnAlgorithmFastDdsDoesNotKnowIsRefused) {
  ScratchDir scratch("sha384");
  const path dir = scratch / "ids";
  ASSERT_TRUE(gbc_security_test::make_identities(dir, "--identities fitter"));
  // The same CA key and name, self-signed again with SHA-384: every signature still verifies.
  const path log = scratch / "req.log";
  ASSERT_EQ(gbc_security_test::run_shell("openssl req -new -x509 -sha384 -days 30 -subj '/O=gbc/CN=gbc DDS CA' -key '" +
                                             (dir / "ca-private" / "ca.key").string() + "' -out '" +
                                             (dir / "ca.pem").string() + "'",
                                         log),
            0)
      << gbc_security_test::read_file(log);
  // The documents name their signer by the CA certificate's serial: signed again by the new one.
  ASSERT_TRUE(gbc_security_test::sign_with_ca(dir, dir / "governance.xml", dir / "governance.p7s"));
  ASSERT_TRUE(gbc_security_test::sign_with_ca(dir, dir / "fitter" / "permissions.xml", dir / "fitter" / "permissions.p7s"));
  const std::string p = only_problem(check(dir, "fitter"));
  EXPECT_TRUE(contains(p, (dir / "ca.pem").string() +
                              " is signed with ecdsa-with-SHA384; Fast DDS 2.9 accepts only ecdsa-with-SHA256 and "
                              "sha256WithRSAEncryption"))
      << p;
}

TEST(ParticipantSecurity, KeyOfAnotherIdentityIsRefused) {
  ScratchDir scratch("wrong-key");
  const path dir = scratch / "ids";
  ASSERT_TRUE(gbc_security_test::make_identities(dir, "--identities segmenter,fitter"));
  gbc_security_test::fs::copy_file(dir / "fitter" / "key.pem", dir / "segmenter" / "key.pem",
                                   gbc_security_test::fs::copy_options::overwrite_existing);
  const std::string p = only_problem(check(dir, "segmenter"));
  EXPECT_TRUE(contains(p, (dir / "segmenter" / "key.pem").string() + " is not the private key of " +
                              (dir / "segmenter" / "cert.pem").string()))
      << p;
}

TEST(ParticipantSecurity, PermissionsOfAnotherIdentityAreRefused) {
  ScratchDir scratch("wrong-grant");
  const path dir = scratch / "ids";
  ASSERT_TRUE(gbc_security_test::make_identities(dir, "--identities controller,tools"));
  gbc_security_test::fs::copy_file(dir / "tools" / "permissions.p7s", dir / "controller" / "permissions.p7s",
                                   gbc_security_test::fs::copy_options::overwrite_existing);
  const std::string p = only_problem(check(dir, "controller"));
  EXPECT_TRUE(contains(p, "has no grant for the subject 'CN=controller,O=gbc' of " +
                              (dir / "controller" / "cert.pem").string() + " (its grants are for 'CN=tools,O=gbc')"))
      << p;
}

TEST(ParticipantSecurity, DomainOutsideTheRulesIsNamed) {
  ScratchDir scratch("domains");
  const path dir = scratch / "ids";
  ASSERT_TRUE(gbc_security_test::make_identities(dir, "--identities fitter --domains 0-10"));
  EXPECT_TRUE(check(dir, "fitter", 10).ok()) << all_problems(check(dir, "fitter", 10));
  const SecurityCheck c = check(dir, "fitter", 11);
  ASSERT_EQ(c.problems.size(), 2u) << all_problems(c);
  EXPECT_TRUE(contains(c.problems[0], "governance.p7s: no domain_rule of the governance covers DDS domain 11")) << c.problems[0];
  EXPECT_TRUE(contains(c.problems[1], "the grant for CN=fitter,O=gbc allows nothing on DDS domain 11")) << c.problems[1];
}

TEST(ParticipantSecurity, PropertiesRefuseUnusableFilesListingEveryProblem) {
  ScratchDir scratch("properties-bad");
  const path dir = scratch / "ids";
  ASSERT_TRUE(gbc_security_test::make_identities(dir, "--identities segmenter"));
  gbc_security_test::fs::remove(dir / "segmenter" / "key.pem");
  gbc_security_test::fs::remove(dir / "governance.p7s");
  try {
    gbc::dds::security_properties(SecurityOptions{dir.string(), "segmenter"}, kDomain);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_TRUE(contains(what, "the DDS Security files of identity 'segmenter' in " + dir.string() + " cannot be used:"))
        << what;
    EXPECT_TRUE(contains(what, "\n  - " + (dir / "governance.p7s").string() + " does not exist")) << what;
    EXPECT_TRUE(contains(what, "\n  - " + (dir / "segmenter" / "key.pem").string() + " does not exist")) << what;
  }
}

TEST(ParticipantSecurity, PropertiesSelectTheBuiltinPluginsAndTheFiles) {
  ScratchDir scratch("properties");
  const path dir = scratch / "ids";
  ASSERT_TRUE(gbc_security_test::make_identities(dir, "--identities tools"));
  const auto policy = gbc::dds::security_properties(SecurityOptions{dir.string(), "tools"}, kDomain);
  std::map<std::string, std::string> p;
  for (const auto& property : policy.properties()) p[property.name()] = property.value();
  EXPECT_EQ(p["dds.sec.auth.plugin"], "builtin.PKI-DH");
  EXPECT_EQ(p["dds.sec.access.plugin"], "builtin.Access-Permissions");
  EXPECT_EQ(p["dds.sec.crypto.plugin"], "builtin.AES-GCM-GMAC");
  EXPECT_EQ(p["dds.sec.auth.builtin.PKI-DH.identity_ca"], "file://" + (dir / "ca.pem").string());
  EXPECT_EQ(p["dds.sec.auth.builtin.PKI-DH.identity_certificate"], "file://" + (dir / "tools" / "cert.pem").string());
  EXPECT_EQ(p["dds.sec.auth.builtin.PKI-DH.private_key"], "file://" + (dir / "tools" / "key.pem").string());
  EXPECT_EQ(p["dds.sec.access.builtin.Access-Permissions.permissions_ca"], "file://" + (dir / "ca.pem").string());
  EXPECT_EQ(p["dds.sec.access.builtin.Access-Permissions.governance"], "file://" + (dir / "governance.p7s").string());
  EXPECT_EQ(p["dds.sec.access.builtin.Access-Permissions.permissions"],
            "file://" + (dir / "tools" / "permissions.p7s").string());
  EXPECT_EQ(p.size(), 9u);
}

// What each identity may publish and subscribe is what its process creates (services/*/*_main.cpp,
// services/dds/stage_runtime.cpp, services/cli/*_command.cpp): nothing more.
TEST(MakeIdentities, GrantEachIdentityWhatItsProcessCreates) {
  ScratchDir scratch("grants");
  const path dir = scratch / "ids";
  ASSERT_TRUE(gbc_security_test::make_identities(dir));
  using Topics = std::set<std::string>;
  const Topics status_and_results = {"gbc/ServiceStatus", "gbc/GraspResult"};
  const auto with = [](Topics t, std::initializer_list<std::string> more) {
    t.insert(more);
    return t;
  };
  const std::map<std::string, std::pair<Topics, Topics>> expected = {
      {"segmenter", {{"gbc/SegmentedMesh", "gbc/ServiceStatus"}, with(status_and_results, {"gbc/MeshRequest"})}},
      {"fitter", {{"gbc/PartModels", "gbc/ServiceStatus"}, with(status_and_results, {"gbc/SegmentedMesh"})}},
      {"classifier", {{"gbc/HandleChoice", "gbc/ServiceStatus"}, with(status_and_results, {"gbc/PartModels"})}},
      {"planner",
       {{"gbc/GraspResult", "gbc/ServiceStatus"}, with(status_and_results, {"gbc/SegmentedMesh", "gbc/HandleChoice"})}},
      {"tools", {{"gbc/*"}, {"gbc/*"}}},
      {"controller", {{}, {"gbc/GraspResult"}}},
  };
  for (const auto& [identity, topics] : expected) {
    const std::string xml = gbc_security_test::read_file(dir / identity / "permissions.xml");
    EXPECT_EQ(granted(xml, "publish"), topics.first) << identity;
    EXPECT_EQ(granted(xml, "subscribe"), topics.second) << identity;
    EXPECT_TRUE(contains(xml, "<subject_name>CN=" + identity + ",O=gbc</subject_name>")) << identity;
    EXPECT_TRUE(contains(xml, "<default>DENY</default>")) << identity;
  }
  const std::string governance = gbc_security_test::read_file(dir / "governance.xml");
  EXPECT_TRUE(contains(governance, "<allow_unauthenticated_participants>false</allow_unauthenticated_participants>"));
  EXPECT_TRUE(contains(governance, "<enable_join_access_control>true</enable_join_access_control>"));
  EXPECT_TRUE(contains(governance, "<topic_expression>gbc/*</topic_expression>"));
  EXPECT_TRUE(contains(governance, "<data_protection_kind>ENCRYPT</data_protection_kind>"));
  EXPECT_TRUE(contains(governance, "<metadata_protection_kind>ENCRYPT</metadata_protection_kind>"));
}

TEST(MakeIdentities, RefusesBadArgumentsWithTheValue) {
  ScratchDir scratch("args");
  const path log = scratch / "log.txt";
  const std::string script = std::string("'") + GBC_MAKE_IDENTITIES + "' '" + (scratch / "ids").string() + "' ";
  EXPECT_EQ(gbc_security_test::run_shell(script + "--days 0", log), 2);
  EXPECT_TRUE(contains(gbc_security_test::read_file(log), "--days must be a positive integer, got '0'"));
  EXPECT_EQ(gbc_security_test::run_shell(script + "--domains 5-300", log), 2);
  EXPECT_TRUE(contains(gbc_security_test::read_file(log), "--domains must be MIN-MAX within 0-232, got '5-300'"));
  EXPECT_EQ(gbc_security_test::run_shell(script + "--identities ../x", log), 2);
  EXPECT_TRUE(contains(gbc_security_test::read_file(log), "identity names are [a-z0-9_-]+, got '../x'"));
  EXPECT_EQ(gbc_security_test::run_shell(script + "--valid-from 2020-01-01T00:00:00", log), 2);
  EXPECT_TRUE(contains(gbc_security_test::read_file(log), "--valid-from and --valid-until go together"));
}

}  // namespace
