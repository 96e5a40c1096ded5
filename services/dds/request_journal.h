#pragma once

// The durable state of one service instance (issue 8, "Nothing lost"): `--state-dir DIR` keeps it
// in DIR/<instance>.journal.db3, one SQLite file per instance (WAL mode), readable with the
// sqlite3 shell:
//
//   CREATE TABLE requests(id TEXT PRIMARY KEY, deadline_ns INTEGER NOT NULL,
//                         accepted_ns INTEGER NOT NULL, data BLOB NOT NULL);
//   CREATE TABLE answered(seq INTEGER PRIMARY KEY, id TEXT NOT NULL UNIQUE, answered_ns INTEGER NOT NULL);
//
//  - requests: the entry stage (the segmenter) stores every MeshRequest it accepts (data = the
//    sample's serialized payload as on the wire, see serialize_sample) until the request's
//    GraspResult is out. A request is *accepted* once its row is committed: from then on the
//    system answers it even if every service is killed and the client has gone away; the
//    segmenter lists accepted ids in its heartbeat (ServiceStatus.accepted) so that a client knows
//    when it may leave. After a restart the segmenter offers every row again.
//  - answered: every stage stores the id of every request it learnt is answered (its own result,
//    for a planner, once delivered; a peer's GraspResult; an id a heartbeat lists as answered, or
//    a planner's as finished), newest `answered_memory` kept. After a restart they are finished work again: a
//    planner never answers one twice, and no stage redoes one.
// The services write the journal on a thread of its own (DDS listener threads, which deliver
// every sample and heartbeat of a participant, never wait for the disk), except a planner's own
// answers, recorded in its worker once delivered.
// Without --state-dir nothing is persisted (as before issue 8): a restart forgets everything, and
// only the TRANSIENT_LOCAL histories of live writers (a client's unanswered requests, a stage's
// outputs for unfinished requests) bring work back to a restarted service.
//
// Why a journal of gbc's own rather than Fast DDS PERSISTENT durability with its SQLite plugin
// (builtin.SQLITE3 in 2.9.1):
//  - a persistent *reader* stores, per writer, the last sequence number it was *notified* of
//    (StatefulPersistentReader::set_last_notified), when the sample arrives, not when the stage
//    has done its work: a segmenter killed while segmenting a request would, after its restart,
//    never receive that request again. That is at-most-once; "accepted" could not mean anything;
//  - a persistent *writer* restores its history with its sequence numbers, but Fast DDS sends
//    history only to TRANSIENT_LOCAL readers: a result stored and not yet sent never reaches a
//    VOLATILE controller after the planner's restart, and the de-duplication of re-sent samples
//    rests on a Fast DDS-specific parameter (PID_PERSISTENCE_GUID) that another vendor's
//    controller (tests/interop, Cyclone DDS) does not read;
//  - the restored histories would hold instances whose requests were answered while the writer
//    was down, with no API to list and unregister them: writer instance limits (256 SegmentedMesh)
//    fill up;
//  - the MeshRequest writer belongs to the client, which may leave: the first durable copy has to
//    be made by the first stage anyway, and every stage writing every mesh (up to ~10 MB) to disk
//    buys nothing over re-running the deterministic stages from the journaled request.
//
// Exactly once, and what it rests on (StageRuntime, ShardedWork, the planner):
//  - accepted -> answered: the segmenter commits a request before it lists it as accepted, and
//    after any kill offers every stored request again; the stages are deterministic and simply
//    re-run it. Nothing downstream needs to be durable: a restarted instance gets its inputs from
//    the TRANSIENT_LOCAL histories of live writers, and inputs lost with a restarted writer are
//    regenerated (the entry stage re-runs its journal; a middle-stage instance that holds a
//    request whose owner provably lacks it adopts it, ShardedWork).
//  - never twice: a planner publishes a result only while it owns the request among the live
//    planners it sees (one that started a request before a peer joined hands it back), drops it
//    when the request is known answered (its GraspResult seen, listed in any heartbeat's
//    `answered` or a planner's `finished`, or in its journal). It journals its own answer just
//    before the write (a synchronous write: the datagrams are out when it returns) and announces
//    it once delivered (every matched reader acknowledged it, or 100 ms). Journaling after the
//    delivery instead left a window of up to 100 ms (a killed peer's reader never acknowledges)
//    right after a reader had the result, and killing everything just after a result was seen
//    repeated it in one restart test in ten or so. A restarted instance takes no work before
//    discovery has settled, by which time every live instance's heartbeat has told it the
//    answers of the last 10 s, which it missed (GraspResult is VOLATILE).
//  - what is left: (1) a planner killed between its journal commit and its write (microseconds),
//    or whose every datagram of the result was lost and never repaired because the planner died,
//    loses that answer (the request stays unanswered for good); (2) heartbeats slower than --stale-ms make two planners both
//    owners, the failure detector's assumption since issue 7; (3) answered ids are kept 16,384
//    deep: a stored request replayed after that many newer answers (only if the entry stage never
//    learnt of its answer) would be answered again.
//
// Commits use synchronous=NORMAL: a committed row survives the process being killed at any
// instant; after a power loss or kernel crash the last commits may be lost unless `fsync` is set
// (--state-fsync: each commit waits for the disk, 4-7 ms on the development VM against ~1 ms for
// a 30 kB row).

#include <cstddef>
#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "dds/sharded_work.h"

struct sqlite3;
struct sqlite3_stmt;

namespace gbc::dds {

/// The journal cannot be opened, locked or written (the message names the file and the cause).
class JournalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where and how a journal is kept.
struct RequestJournalOptions {
  std::string directory;                 ///< the --state-dir; created if missing
  std::string instance;                  ///< the service instance; names the file, so it must be stable across restarts
  bool fsync = false;                    ///< synchronous=FULL: commits survive a power loss too (slower)
  std::size_t answered_memory = ShardedWorkOptions{}.done_memory;  ///< answered ids kept, newest (as many as ShardedWork remembers)
};

/// One accepted, not yet answered request.
struct JournaledRequest {
  std::string id;
  std::int64_t deadline_ns = 0;        ///< wall-clock deadline, ns since the epoch
  std::int64_t accepted_ns = 0;        ///< when it was accepted (wall clock)
  std::vector<std::uint8_t> data;      ///< the serialized sample
};

/// The SQLite journal of one service instance (see the top of this file). Thread-safe.
/// Also holds an exclusive lock (flock on DIR/<instance>.lock) for its lifetime, so that two live
/// processes never share one instance's journal; a killed process releases it.
class RequestJournal {
 public:
  /// Opens (or creates) DIR/<instance>.journal.db3.
  /// @throws JournalError naming the file when it cannot be created or opened, when it is not a
  ///         journal, or when another live process holds the instance's lock.
  explicit RequestJournal(const RequestJournalOptions& options);
  ~RequestJournal();
  RequestJournal(const RequestJournal&) = delete;
  RequestJournal& operator=(const RequestJournal&) = delete;

  /// Stores an accepted request unless it is stored already or was answered.
  /// @param deadline_ns its wall-clock deadline (ns since the epoch).
  /// @return true when it was stored now (committed: the request is accepted).
  /// @throws JournalError (e.g. the disk is full): the request is then not accepted.
  bool accept(const std::string& id, std::int64_t deadline_ns, const std::vector<std::uint8_t>& data);

  /// Records `id` as answered and drops its stored request, if any (one transaction).
  /// @return true when it was not recorded as answered before. @throws JournalError.
  bool answered(const std::string& id);

  /// Whether `id` is recorded as answered (one of the newest answered_memory).
  bool is_answered(const std::string& id) const;

  /// The stored requests, oldest accepted first.
  std::vector<JournaledRequest> unanswered() const;

  /// The answered ids kept, oldest first.
  std::vector<std::string> answered_ids() const;

  /// Stored requests / answered ids kept.
  std::size_t unanswered_count() const;
  std::size_t answered_count() const;

  /// The journal file, DIR/<instance>.journal.db3.
  const std::string& path() const { return path_; }

  /// The file name an instance's journal gets in `directory` (characters other than letters,
  /// digits and ._@- become '_').
  static std::string file_for(const std::string& directory, const std::string& instance);

 private:
  void exec(const char* sql);
  [[noreturn]] void fail(const std::string& what) const;

  RequestJournalOptions options_;
  std::string path_;
  int lock_fd_ = -1;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* insert_request_ = nullptr;
  sqlite3_stmt* delete_request_ = nullptr;
  sqlite3_stmt* insert_answered_ = nullptr;
  sqlite3_stmt* find_answered_ = nullptr;
  sqlite3_stmt* prune_answered_ = nullptr;
  mutable std::mutex mutex_;
};

}  // namespace gbc::dds
