#pragma once

// Durable storage of sessions: SQLite in WAL mode, one row per session (its complete
// config), one row per accepted mutation (a floor plan, a scan, a plan, a goal result)
// in arrival order, and beside each scan its acknowledged pose, so that the trajectory and
// a retried scan's acknowledgement are read from here rather than kept in memory.
// A restart rebuilds every session by replaying its entries through the same code that
// applied them, which is deterministic. Append returns only after the transaction is
// committed: with Sync::kFull (fsync per commit) it survives a crash of the machine, with
// Sync::kNormal (WAL fsynced at checkpoints) a crash of the process, kill -9 included.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sceam/mapping/trajectory.hpp"
#include "sceam/server/sqlite_connection.hpp"

namespace sceam::server {

struct SessionRecord {
  std::string id;
  std::string name;
  std::string created_at;  // RFC 3339, UTC
  std::string config;      // JSON text of the complete SessionConfig
};

// What a scan's acknowledgement said.
struct JournalPose {
  std::uint64_t seq = 0;
  TrajectoryPose pose;
  std::uint64_t revision = 0;
};

struct JournalEntry {
  // A plan and a goal result change only the strategy's memory.
  enum class Kind { kFloorPlan, kScan, kPlan, kGoalResult };

  Kind kind = Kind::kScan;
  std::optional<std::uint64_t> seq;                // scans only
  std::vector<std::uint8_t> payload;               // MessagePack of the canonical JSON input
  std::vector<std::uint8_t> outcome;               // MessagePack of what applying it produced
  std::optional<JournalPose> pose = std::nullopt;  // scans only
};

class SessionJournal {
 public:
  // 2 added the plan and goal-result kinds: a version-1 database is read as it is, and a
  // version-1 daemon refuses a version-2 one rather than meet kinds it does not know.
  // 3 added the poses table: an older database has none, and its sessions fill it in
  // (ReplacePoses) when they are replayed.
  static constexpr int kSchemaVersion = 3;
  enum class Sync { kFull, kNormal };

  // Opens or creates `file`, refusing a database written by a newer schema.
  SessionJournal(const std::filesystem::path& file, Sync sync);

  void CreateSession(const SessionRecord& record);
  void DeleteSession(const std::string& id);
  // All entries in one transaction.
  void Append(const std::string& session_id, std::span<const JournalEntry> entries);

  std::vector<SessionRecord> Sessions();
  void ForEachEntry(const std::string& session_id,
                    const std::function<void(const JournalEntry&)>& visit);

  std::optional<JournalPose> FindPose(const std::string& session_id, std::uint64_t seq);
  // In seq order, which is the order the scans were applied in.
  void ForEachPose(const std::string& session_id,
                   const std::function<void(const JournalPose&)>& visit);
  std::size_t PoseCount(const std::string& session_id);
  void ReplacePoses(const std::string& session_id, std::span<const JournalPose> poses);

 private:
  std::mutex mutex_;
  SqliteConnection connection_;
  SqliteStatement insert_entry_;
  SqliteStatement insert_pose_;
};

}  // namespace sceam::server
