#include "sceam/server/session_journal.hpp"

#include <stdexcept>

namespace sceam::server {
namespace {

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS schema_version (version INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS sessions (
  id TEXT PRIMARY KEY,
  name TEXT NOT NULL,
  created_at TEXT NOT NULL,
  config TEXT NOT NULL
);
CREATE TABLE IF NOT EXISTS entries (
  ordinal INTEGER PRIMARY KEY,
  session_id TEXT NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,
  kind TEXT NOT NULL,
  seq INTEGER,
  payload BLOB NOT NULL,
  outcome BLOB NOT NULL
);
CREATE INDEX IF NOT EXISTS entries_by_session ON entries (session_id, ordinal);
CREATE TABLE IF NOT EXISTS poses (
  session_id TEXT NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,
  seq INTEGER NOT NULL,
  stamp REAL NOT NULL,
  x REAL NOT NULL,
  y REAL NOT NULL,
  theta REAL NOT NULL,
  match TEXT NOT NULL,
  revision INTEGER NOT NULL,
  PRIMARY KEY (session_id, seq)
) WITHOUT ROWID;
)sql";

constexpr const char* kInsertPose =
    "INSERT INTO poses (session_id, seq, stamp, x, y, theta, match, revision) "
    "VALUES (?, ?, ?, ?, ?, ?, ?, ?)";
constexpr const char* kPoseColumns = "seq, stamp, x, y, theta, match, revision";

void BindPose(SqliteStatement& insert, const std::string& session_id, const JournalPose& pose) {
  insert.Reset();
  insert.Bind(1, session_id)
      .Bind(2, static_cast<std::int64_t>(pose.seq))
      .BindReal(3, pose.pose.stamp_s)
      .BindReal(4, pose.pose.pose.x)
      .BindReal(5, pose.pose.pose.y)
      .BindReal(6, pose.pose.pose.theta)
      .Bind(7, ToString(pose.pose.status))
      .Bind(8, static_cast<std::int64_t>(pose.revision));
  insert.Step();
}

// Columns as kPoseColumns lists them.
JournalPose ReadPose(const SqliteStatement& row) {
  JournalPose pose;
  pose.seq = static_cast<std::uint64_t>(row.Integer(0));
  pose.pose.stamp_s = row.Real(1);
  pose.pose.pose = {row.Real(2), row.Real(3), row.Real(4)};
  const std::string match = row.Text(5);
  const std::optional<MatchStatus> status = MatchStatusFromString(match);
  if (!status) throw std::runtime_error("journal: unknown match status '" + match + "'");
  pose.pose.status = *status;
  pose.revision = static_cast<std::uint64_t>(row.Integer(6));
  return pose;
}

const char* KindName(JournalEntry::Kind kind) {
  switch (kind) {
    case JournalEntry::Kind::kFloorPlan:
      return "floorplan";
    case JournalEntry::Kind::kScan:
      return "scan";
    case JournalEntry::Kind::kPlan:
      return "plan";
    case JournalEntry::Kind::kGoalResult:
      return "goal_result";
  }
  return "scan";
}

JournalEntry::Kind KindFromName(const std::string& name) {
  if (name == "floorplan") return JournalEntry::Kind::kFloorPlan;
  if (name == "scan") return JournalEntry::Kind::kScan;
  if (name == "plan") return JournalEntry::Kind::kPlan;
  if (name == "goal_result") return JournalEntry::Kind::kGoalResult;
  throw std::runtime_error("journal: unknown entry kind '" + name + "'");
}

SqliteConnection& Initialise(SqliteConnection& connection, SessionJournal::Sync sync) {
  connection.Execute("PRAGMA journal_mode=WAL");
  connection.Execute(sync == SessionJournal::Sync::kFull ? "PRAGMA synchronous=FULL"
                                                         : "PRAGMA synchronous=NORMAL");
  connection.Execute("PRAGMA foreign_keys=ON");
  SqliteTransaction transaction(connection);
  connection.Execute(kSchema);
  SqliteStatement version = connection.Prepare("SELECT version FROM schema_version");
  if (!version.Step()) {
    connection.Prepare("INSERT INTO schema_version VALUES (?)")
        .Bind(1, std::int64_t{SessionJournal::kSchemaVersion})
        .Step();
  } else if (version.Integer(0) > SessionJournal::kSchemaVersion) {
    throw std::runtime_error("journal: schema version " + std::to_string(version.Integer(0)) +
                             " is newer than this sceamd's " +
                             std::to_string(SessionJournal::kSchemaVersion));
  } else if (version.Integer(0) < SessionJournal::kSchemaVersion) {
    version.Reset();
    connection.Prepare("UPDATE schema_version SET version = ?")
        .Bind(1, std::int64_t{SessionJournal::kSchemaVersion})
        .Step();
  }
  transaction.Commit();
  return connection;
}

}  // namespace

SessionJournal::SessionJournal(const std::filesystem::path& file, Sync sync)
    : connection_(file.string()),
      insert_entry_(Initialise(connection_, sync).handle(),
                    "INSERT INTO entries (session_id, kind, seq, payload, outcome) "
                    "VALUES (?, ?, ?, ?, ?)"),
      insert_pose_(connection_.handle(), kInsertPose) {}

void SessionJournal::CreateSession(const SessionRecord& record) {
  std::lock_guard lock(mutex_);
  connection_.Prepare("INSERT INTO sessions (id, name, created_at, config) VALUES (?, ?, ?, ?)")
      .Bind(1, record.id)
      .Bind(2, record.name)
      .Bind(3, record.created_at)
      .Bind(4, record.config)
      .Step();
}

void SessionJournal::DeleteSession(const std::string& id) {
  std::lock_guard lock(mutex_);
  SqliteTransaction transaction(connection_);
  connection_.Prepare("DELETE FROM poses WHERE session_id = ?").Bind(1, id).Step();
  connection_.Prepare("DELETE FROM entries WHERE session_id = ?").Bind(1, id).Step();
  connection_.Prepare("DELETE FROM sessions WHERE id = ?").Bind(1, id).Step();
  transaction.Commit();
}

void SessionJournal::Append(const std::string& session_id, std::span<const JournalEntry> entries) {
  std::lock_guard lock(mutex_);
  SqliteTransaction transaction(connection_);
  for (const JournalEntry& entry : entries) {
    insert_entry_.Reset();
    insert_entry_.Bind(1, session_id).Bind(2, KindName(entry.kind));
    if (entry.seq) {
      insert_entry_.Bind(3, static_cast<std::int64_t>(*entry.seq));
    } else {
      insert_entry_.BindNull(3);
    }
    insert_entry_.BindBlob(4, entry.payload).BindBlob(5, entry.outcome);
    insert_entry_.Step();
    if (entry.pose) BindPose(insert_pose_, session_id, *entry.pose);
  }
  insert_entry_.Reset();
  insert_pose_.Reset();
  transaction.Commit();
}

std::vector<SessionRecord> SessionJournal::Sessions() {
  std::lock_guard lock(mutex_);
  SqliteStatement select = connection_.Prepare(
      "SELECT id, name, created_at, config FROM sessions ORDER BY created_at, id");
  std::vector<SessionRecord> records;
  while (select.Step()) {
    records.push_back({select.Text(0), select.Text(1), select.Text(2), select.Text(3)});
  }
  return records;
}

void SessionJournal::ForEachEntry(const std::string& session_id,
                                  const std::function<void(const JournalEntry&)>& visit) {
  std::lock_guard lock(mutex_);
  SqliteStatement select = connection_.Prepare(
      "SELECT kind, seq, payload, outcome FROM entries WHERE session_id = ? ORDER BY ordinal");
  select.Bind(1, session_id);
  while (select.Step()) {
    JournalEntry entry;
    entry.kind = KindFromName(select.Text(0));
    if (auto seq = select.OptionalInteger(1)) entry.seq = static_cast<std::uint64_t>(*seq);
    entry.payload = select.Blob(2);
    entry.outcome = select.Blob(3);
    visit(entry);
  }
}

std::optional<JournalPose> SessionJournal::FindPose(const std::string& session_id,
                                                    std::uint64_t seq) {
  std::lock_guard lock(mutex_);
  SqliteStatement select = connection_.Prepare(std::string("SELECT ") + kPoseColumns +
                                               " FROM poses WHERE session_id = ? AND seq = ?");
  select.Bind(1, session_id).Bind(2, static_cast<std::int64_t>(seq));
  if (!select.Step()) return std::nullopt;
  return ReadPose(select);
}

void SessionJournal::ForEachPose(const std::string& session_id,
                                 const std::function<void(const JournalPose&)>& visit) {
  std::lock_guard lock(mutex_);
  SqliteStatement select = connection_.Prepare(std::string("SELECT ") + kPoseColumns +
                                               " FROM poses WHERE session_id = ? ORDER BY seq");
  select.Bind(1, session_id);
  while (select.Step()) visit(ReadPose(select));
}

std::size_t SessionJournal::PoseCount(const std::string& session_id) {
  std::lock_guard lock(mutex_);
  SqliteStatement count = connection_.Prepare("SELECT COUNT(*) FROM poses WHERE session_id = ?");
  count.Bind(1, session_id).Step();
  return static_cast<std::size_t>(count.Integer(0));
}

void SessionJournal::ReplacePoses(const std::string& session_id,
                                  std::span<const JournalPose> poses) {
  std::lock_guard lock(mutex_);
  SqliteTransaction transaction(connection_);
  connection_.Prepare("DELETE FROM poses WHERE session_id = ?").Bind(1, session_id).Step();
  for (const JournalPose& pose : poses) BindPose(insert_pose_, session_id, pose);
  insert_pose_.Reset();
  transaction.Commit();
}

}  // namespace sceam::server
