#include "dds/request_journal.h"

#include <fcntl.h>
#include <sqlite3.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace gbc::dds {

namespace {

constexpr int kSchemaVersion = 1;

constexpr const char* kSchema =
    "CREATE TABLE IF NOT EXISTS requests(id TEXT PRIMARY KEY, deadline_ns INTEGER NOT NULL, "
    "accepted_ns INTEGER NOT NULL, data BLOB NOT NULL);"
    "CREATE TABLE IF NOT EXISTS answered(seq INTEGER PRIMARY KEY, id TEXT NOT NULL UNIQUE, "
    "answered_ns INTEGER NOT NULL);";

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// Resets a statement on scope exit (so that it holds no read lock between calls).
struct Reset {
  sqlite3_stmt* stmt;
  ~Reset() {
    sqlite3_reset(stmt);
    sqlite3_clear_bindings(stmt);
  }
};

}  // namespace

std::string RequestJournal::file_for(const std::string& directory, const std::string& instance) {
  std::string name = instance;
  for (char& c : name) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                      c == '_' || c == '@' || c == '-';
    if (!keep) c = '_';
  }
  return (std::filesystem::path(directory) / (name + ".journal.db3")).string();
}

RequestJournal::RequestJournal(const RequestJournalOptions& options) : options_(options) {
  if (options_.directory.empty()) throw JournalError("the state directory is empty");
  if (options_.instance.empty()) throw JournalError("the journal in '" + options_.directory + "' needs an instance name");
  std::error_code ec;
  std::filesystem::create_directories(options_.directory, ec);
  if (ec) throw JournalError("cannot create the state directory '" + options_.directory + "': " + ec.message());
  path_ = file_for(options_.directory, options_.instance);
  const std::string lock_path = path_.substr(0, path_.size() - std::string(".journal.db3").size()) + ".lock";
  lock_fd_ = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) throw JournalError("cannot open the lock file '" + lock_path + "': " + std::strerror(errno));
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(lock_fd_);
    lock_fd_ = -1;
    if (error == EWOULDBLOCK) {
      throw JournalError("the journal '" + path_ + "' is in use by another running process of instance '" +
                         options_.instance + "' (instance names must be unique)");
    }
    throw JournalError("cannot lock '" + lock_path + "': " + std::strerror(error));
  }
  try {
    if (sqlite3_open_v2(path_.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX, nullptr) !=
        SQLITE_OK) {
      fail("cannot open");
    }
    sqlite3_busy_timeout(db_, 5000);
    exec("PRAGMA journal_mode=WAL;");
    exec(options_.fsync ? "PRAGMA synchronous=FULL;" : "PRAGMA synchronous=NORMAL;");
    // The rows are written once and read back only at start: a small page cache keeps the
    // process' memory flat while the file turns over.
    exec("PRAGMA cache_size=-512;");
    int version = 0;
    {
      sqlite3_stmt* stmt = nullptr;
      if (sqlite3_prepare_v2(db_, "PRAGMA user_version;", -1, &stmt, nullptr) != SQLITE_OK) fail("cannot read its version");
      if (sqlite3_step(stmt) == SQLITE_ROW) version = sqlite3_column_int(stmt, 0);
      sqlite3_finalize(stmt);
    }
    if (version != 0 && version != kSchemaVersion) {
      throw JournalError("'" + path_ + "' is a journal of schema version " + std::to_string(version) + ", expected " +
                         std::to_string(kSchemaVersion));
    }
    exec(kSchema);
    exec(("PRAGMA user_version=" + std::to_string(kSchemaVersion) + ";").c_str());
    const auto prepare = [this](const char* sql, sqlite3_stmt** stmt) {
      if (sqlite3_prepare_v2(db_, sql, -1, stmt, nullptr) != SQLITE_OK) fail(std::string("cannot prepare '") + sql + "'");
    };
    prepare("INSERT OR IGNORE INTO requests(id, deadline_ns, accepted_ns, data) SELECT ?1, ?2, ?3, ?4 "
            "WHERE NOT EXISTS (SELECT 1 FROM answered WHERE id = ?1)",
            &insert_request_);
    prepare("DELETE FROM requests WHERE id = ?1", &delete_request_);
    prepare("INSERT OR IGNORE INTO answered(id, answered_ns) VALUES(?1, ?2)", &insert_answered_);
    prepare("SELECT 1 FROM answered WHERE id = ?1", &find_answered_);
    prepare("DELETE FROM answered WHERE seq <= (SELECT MAX(seq) FROM answered) - ?1", &prune_answered_);
  } catch (...) {
    for (sqlite3_stmt* s : {insert_request_, delete_request_, insert_answered_, find_answered_, prune_answered_}) {
      sqlite3_finalize(s);
    }
    sqlite3_close(db_);
    ::close(lock_fd_);
    throw;
  }
}

RequestJournal::~RequestJournal() {
  for (sqlite3_stmt* s : {insert_request_, delete_request_, insert_answered_, find_answered_, prune_answered_}) {
    sqlite3_finalize(s);
  }
  if (db_ != nullptr) sqlite3_close(db_);
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the flock
}

void RequestJournal::fail(const std::string& what) const {
  throw JournalError("journal '" + path_ + "': " + what + ": " + (db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory"));
}

void RequestJournal::exec(const char* sql) {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string text = message != nullptr ? message : "unknown error";
    sqlite3_free(message);
    throw JournalError("journal '" + path_ + "': " + text + " (in '" + sql + "')");
  }
}

bool RequestJournal::accept(const std::string& id, std::int64_t deadline_ns, const std::vector<std::uint8_t>& data) {
  std::lock_guard<std::mutex> lock(mutex_);
  Reset reset{insert_request_};
  static const std::uint8_t kEmpty = 0;
  sqlite3_bind_text(insert_request_, 1, id.c_str(), static_cast<int>(id.size()), SQLITE_TRANSIENT);
  sqlite3_bind_int64(insert_request_, 2, deadline_ns);
  sqlite3_bind_int64(insert_request_, 3, now_ns());
  sqlite3_bind_blob64(insert_request_, 4, data.empty() ? &kEmpty : data.data(), static_cast<sqlite3_uint64>(data.size()),
                      SQLITE_STATIC);
  if (sqlite3_step(insert_request_) != SQLITE_DONE) fail("cannot store request " + id);
  return sqlite3_changes(db_) == 1;
}

bool RequestJournal::answered(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  exec("BEGIN IMMEDIATE;");
  bool added = false;
  try {
    {
      Reset reset{delete_request_};
      sqlite3_bind_text(delete_request_, 1, id.c_str(), static_cast<int>(id.size()), SQLITE_TRANSIENT);
      if (sqlite3_step(delete_request_) != SQLITE_DONE) fail("cannot drop request " + id);
    }
    {
      Reset reset{insert_answered_};
      sqlite3_bind_text(insert_answered_, 1, id.c_str(), static_cast<int>(id.size()), SQLITE_TRANSIENT);
      sqlite3_bind_int64(insert_answered_, 2, now_ns());
      if (sqlite3_step(insert_answered_) != SQLITE_DONE) fail("cannot record " + id + " as answered");
      added = sqlite3_changes(db_) == 1;
    }
    if (added) {  // a range delete on the primary key: cheap, so on every insert
      Reset reset{prune_answered_};
      sqlite3_bind_int64(prune_answered_, 1, static_cast<sqlite3_int64>(options_.answered_memory));
      if (sqlite3_step(prune_answered_) != SQLITE_DONE) fail("cannot prune answered ids");
    }
    exec("COMMIT;");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK;", nullptr, nullptr, nullptr);
    throw;
  }
  return added;
}

bool RequestJournal::is_answered(const std::string& id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  Reset reset{find_answered_};
  sqlite3_bind_text(find_answered_, 1, id.c_str(), static_cast<int>(id.size()), SQLITE_TRANSIENT);
  const int rc = sqlite3_step(find_answered_);
  if (rc != SQLITE_ROW && rc != SQLITE_DONE) fail("cannot look up " + id);
  return rc == SQLITE_ROW;
}

std::vector<JournaledRequest> RequestJournal::unanswered() const {
  std::lock_guard<std::mutex> lock(mutex_);
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db_, "SELECT id, deadline_ns, accepted_ns, data FROM requests ORDER BY accepted_ns, rowid", -1,
                         &stmt, nullptr) != SQLITE_OK) {
    fail("cannot read the requests");
  }
  std::vector<JournaledRequest> out;
  int rc = 0;
  while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) {
    JournaledRequest r;
    const unsigned char* id = sqlite3_column_text(stmt, 0);
    r.id = id != nullptr ? reinterpret_cast<const char*>(id) : "";
    r.deadline_ns = sqlite3_column_int64(stmt, 1);
    r.accepted_ns = sqlite3_column_int64(stmt, 2);
    const auto* blob = static_cast<const std::uint8_t*>(sqlite3_column_blob(stmt, 3));
    r.data.assign(blob, blob + sqlite3_column_bytes(stmt, 3));
    out.push_back(std::move(r));
  }
  sqlite3_finalize(stmt);
  if (rc != SQLITE_DONE) fail("cannot read the requests");
  return out;
}

std::vector<std::string> RequestJournal::answered_ids() const {
  std::lock_guard<std::mutex> lock(mutex_);
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db_, "SELECT id FROM answered ORDER BY seq", -1, &stmt, nullptr) != SQLITE_OK) {
    fail("cannot read the answered ids");
  }
  std::vector<std::string> out;
  int rc = 0;
  while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) {
    const unsigned char* id = sqlite3_column_text(stmt, 0);
    out.emplace_back(id != nullptr ? reinterpret_cast<const char*>(id) : "");
  }
  sqlite3_finalize(stmt);
  if (rc != SQLITE_DONE) fail("cannot read the answered ids");
  return out;
}

std::size_t RequestJournal::unanswered_count() const {
  std::lock_guard<std::mutex> lock(mutex_);
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db_, "SELECT COUNT(*) FROM requests", -1, &stmt, nullptr) != SQLITE_OK) fail("cannot count");
  const std::size_t n = sqlite3_step(stmt) == SQLITE_ROW ? static_cast<std::size_t>(sqlite3_column_int64(stmt, 0)) : 0;
  sqlite3_finalize(stmt);
  return n;
}

std::size_t RequestJournal::answered_count() const {
  std::lock_guard<std::mutex> lock(mutex_);
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db_, "SELECT COUNT(*) FROM answered", -1, &stmt, nullptr) != SQLITE_OK) fail("cannot count");
  const std::size_t n = sqlite3_step(stmt) == SQLITE_ROW ? static_cast<std::size_t>(sqlite3_column_int64(stmt, 0)) : 0;
  sqlite3_finalize(stmt);
  return n;
}

}  // namespace gbc::dds
