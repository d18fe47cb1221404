#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace sceam::server {

// A prepared SQLite statement: bind by 1-based index, Step() until it returns false.
// Reset() makes it reusable. Errors throw std::runtime_error with SQLite's message.
class SqliteStatement {
 public:
  SqliteStatement(sqlite3* db, std::string_view sql);
  ~SqliteStatement();
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;

  SqliteStatement& Bind(int index, std::string_view text);
  SqliteStatement& Bind(int index, std::int64_t value);
  SqliteStatement& BindReal(int index, double value);
  SqliteStatement& BindNull(int index);
  SqliteStatement& BindBlob(int index, std::span<const std::uint8_t> bytes);

  bool Step();  // true while a row is available
  void Reset();

  std::string Text(int column) const;
  std::int64_t Integer(int column) const;
  std::optional<std::int64_t> OptionalInteger(int column) const;
  double Real(int column) const;
  std::vector<std::uint8_t> Blob(int column) const;

 private:
  sqlite3* db_;
  sqlite3_stmt* statement_ = nullptr;
};

// One connection to a database file. Not thread-safe: its owner serialises access.
class SqliteConnection {
 public:
  explicit SqliteConnection(const std::string& file);
  ~SqliteConnection();
  SqliteConnection(const SqliteConnection&) = delete;
  SqliteConnection& operator=(const SqliteConnection&) = delete;

  void Execute(std::string_view sql);  // statements without results
  SqliteStatement Prepare(std::string_view sql) { return {db_, sql}; }
  sqlite3* handle() { return db_; }

 private:
  sqlite3* db_ = nullptr;
};

// BEGIN IMMEDIATE ... COMMIT; rolled back unless Commit() was called.
class SqliteTransaction {
 public:
  explicit SqliteTransaction(SqliteConnection& connection);
  ~SqliteTransaction();
  void Commit();

 private:
  SqliteConnection& connection_;
  bool done_ = false;
};

}  // namespace sceam::server
