// RequestJournal (services/dds/request_journal.h): accepted requests survive reopening, and a
// SIGKILL of the writing process right after a commit, until they are answered; answered ids are
// kept (newest first) and refuse a request again; one live process per instance; errors name the
// file; the file reads in the sqlite3 shell.
#include "dds/request_journal.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace gbc::dds {
namespace {

namespace fs = std::filesystem;

class RequestJournalTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gbc_request_journal_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  RequestJournalOptions options(const std::string& instance = "segmenter-1") const {
    RequestJournalOptions o;
    o.directory = dir_.string();
    o.instance = instance;
    return o;
  }
  fs::path dir_;
};

std::vector<std::uint8_t> bytes(const std::string& text) { return {text.begin(), text.end()}; }

TEST_F(RequestJournalTest, AcceptedRequestsSurviveReopeningUntilAnswered) {
  {
    RequestJournal j(options());
    EXPECT_TRUE(j.accept("r1", 111, bytes("one")));
    EXPECT_TRUE(j.accept("r2", 222, bytes("two")));
    EXPECT_TRUE(j.accept("r3", 333, {}));
    EXPECT_FALSE(j.accept("r2", 222, bytes("two again"))) << "stored already";
  }
  {
    RequestJournal j(options());
    const std::vector<JournaledRequest> held = j.unanswered();
    ASSERT_EQ(held.size(), 3u);
    EXPECT_EQ(held[0].id, "r1");
    EXPECT_EQ(held[0].deadline_ns, 111);
    EXPECT_EQ(held[0].data, bytes("one"));
    EXPECT_EQ(held[1].id, "r2");
    EXPECT_EQ(held[1].data, bytes("two")) << "the first copy is kept";
    EXPECT_EQ(held[2].id, "r3");
    EXPECT_TRUE(held[2].data.empty());
    EXPECT_GT(held[0].accepted_ns, 0);
    EXPECT_TRUE(j.answered("r2"));
    EXPECT_FALSE(j.answered("r2")) << "answered already";
  }
  RequestJournal j(options());
  std::vector<std::string> ids;
  for (const JournaledRequest& r : j.unanswered()) ids.push_back(r.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"r1", "r3"}));
  EXPECT_EQ(j.answered_ids(), std::vector<std::string>{"r2"});
  EXPECT_TRUE(j.is_answered("r2"));
  EXPECT_FALSE(j.is_answered("r1"));
  EXPECT_FALSE(j.accept("r2", 222, bytes("two"))) << "an answered request is not accepted again";
  EXPECT_EQ(j.unanswered_count(), 2u);
}

TEST_F(RequestJournalTest, KeepsTheNewestAnsweredIds) {
  RequestJournalOptions o = options();
  o.answered_memory = 5;
  RequestJournal j(o);
  for (int i = 0; i < 8; ++i) j.answered("a" + std::to_string(i));
  EXPECT_EQ(j.answered_ids(), (std::vector<std::string>{"a3", "a4", "a5", "a6", "a7"}));
  EXPECT_EQ(j.answered_count(), 5u);
  EXPECT_FALSE(j.is_answered("a2"));
  EXPECT_TRUE(j.accept("a0", 1, bytes("x"))) << "forgotten: it is a new request again";
}

TEST_F(RequestJournalTest, CommitsSurviveASigkillOfTheWriter) {
  constexpr int kCommitted = 20;
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // No destructor, no checkpoint, no close: the process dies right after its last commit.
    RequestJournal* j = new RequestJournal(options());
    for (int i = 0; i < kCommitted; ++i) j->accept("k" + std::to_string(i), i, std::vector<std::uint8_t>(1000, 7));
    j->answered("k0");
    ::kill(::getpid(), SIGKILL);
    ::_exit(3);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "status " << status;
  RequestJournal j(options());  // the lock died with the child
  const std::vector<JournaledRequest> held = j.unanswered();
  ASSERT_EQ(held.size(), static_cast<std::size_t>(kCommitted - 1));
  EXPECT_EQ(held.front().id, "k1");
  EXPECT_EQ(held.back().id, "k" + std::to_string(kCommitted - 1));
  EXPECT_EQ(held.back().data, std::vector<std::uint8_t>(1000, 7));
  EXPECT_EQ(j.answered_ids(), std::vector<std::string>{"k0"});
}

TEST_F(RequestJournalTest, OneLiveProcessPerInstance) {
  RequestJournal first(options("fitter-a"));
  try {
    RequestJournal second(options("fitter-a"));
    FAIL() << "no exception";
  } catch (const JournalError& e) {
    EXPECT_EQ(std::string(e.what()), "the journal '" + RequestJournal::file_for(dir_.string(), "fitter-a") +
                                         "' is in use by another running process of instance 'fitter-a' (instance "
                                         "names must be unique)");
  }
  RequestJournal other(options("fitter-b"));  // another instance in the same directory is fine
  EXPECT_NE(other.path(), first.path());
}

TEST_F(RequestJournalTest, RefusesAFileThatIsNotAJournal) {
  fs::create_directories(dir_);
  const std::string path = RequestJournal::file_for(dir_.string(), "planner-1");
  std::ofstream(path) << std::string(2000, 'x');  // not an SQLite header
  try {
    RequestJournal j(options("planner-1"));
    FAIL() << "no exception";
  } catch (const JournalError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("journal '" + path + "': file is not a database", 0), 0u) << e.what();
  }
}

TEST_F(RequestJournalTest, NamesItsFileAfterTheInstance) {
  EXPECT_EQ(RequestJournal::file_for("/var/lib/gbc", "fitter-2@host.lan"), "/var/lib/gbc/fitter-2@host.lan.journal.db3");
  EXPECT_EQ(RequestJournal::file_for("/var/lib/gbc", "a/b c"), "/var/lib/gbc/a_b_c.journal.db3");
  try {
    RequestJournalOptions o = options();
    o.instance.clear();
    RequestJournal j(o);
    FAIL() << "no exception";
  } catch (const JournalError& e) {
    EXPECT_EQ(std::string(e.what()), "the journal in '" + dir_.string() + "' needs an instance name");
  }
}

TEST_F(RequestJournalTest, ReadsInTheSqlite3Shell) {
  if (std::system("command -v sqlite3 >/dev/null 2>&1") != 0) GTEST_SKIP() << "the sqlite3 shell is not installed";
  std::string path;
  {
    RequestJournal j(options());
    j.accept("r1", 5, bytes("abc"));
    j.accept("r2", 6, bytes("de"));
    j.answered("r1");
    path = j.path();
  }
  const std::string command = "sqlite3 '" + path +
                              "' \"select id, deadline_ns, length(data) from requests; select id from answered\"";
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) out += buffer;
  EXPECT_EQ(::pclose(pipe), 0);
  EXPECT_EQ(out, "r2|6|2\nr1\n");
}

}  // namespace
}  // namespace gbc::dds
