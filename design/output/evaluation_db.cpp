#include "output/evaluation_db.hpp"

#include <filesystem>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <sqlite3.h>

namespace truckopt {
namespace {

std::vector<double> parse_list(const std::string& s) {
  std::vector<double> v;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) v.push_back(std::stod(item));
  return v;
}

}  // namespace

std::string EvaluationDatabase::key(const std::vector<double>& v) {
  std::string k;
  for (std::size_t i = 0; i < v.size(); ++i) k += fmt::format("{}{:.17g}", i ? "," : "", v[i]);
  return k;
}

EvaluationDatabase::EvaluationDatabase(const std::string& path) : path_(path) {
  if (sqlite3_open(path.c_str(), &db_) != SQLITE_OK)
    throw std::runtime_error(path + ": cannot open the evaluation database");
  // Write-ahead logging: each evaluation is its own transaction, on disk when record()
  // returns, and a process killed mid-write leaves the database as of its last commit
  // (the WAL is replayed or dropped on the next open). NORMAL syncing is safe against a
  // killed process, the failure this guards; FULL would add an fsync per evaluation
  // against power loss.
  const char* schema =
      "PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL; PRAGMA busy_timeout=5000;"
      "CREATE TABLE IF NOT EXISTS evaluations (id INTEGER PRIMARY KEY, x TEXT UNIQUE NOT NULL,"
      " fitness TEXT NOT NULL, wall_time_s REAL, details TEXT, finished TEXT DEFAULT "
      "CURRENT_TIMESTAMP)";
  char* err = nullptr;
  if (sqlite3_exec(db_, schema, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : "?";
    sqlite3_free(err);
    throw std::runtime_error(path + ": " + msg);
  }
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db_, "SELECT x, fitness FROM evaluations", -1, &st, nullptr);
  while (sqlite3_step(st) == SQLITE_ROW)
    known_[reinterpret_cast<const char*>(sqlite3_column_text(st, 0))] =
        parse_list(reinterpret_cast<const char*>(sqlite3_column_text(st, 1)));
  sqlite3_finalize(st);
}

EvaluationDatabase::~EvaluationDatabase() { sqlite3_close(db_); }

std::optional<std::vector<double>> EvaluationDatabase::find(const std::vector<double>& x) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = known_.find(key(x));
  if (it == known_.end()) return std::nullopt;
  return it->second;
}

void EvaluationDatabase::record(const EvaluationRecord& r) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string k = key(r.x), f = key(r.fitness);
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db_,
                     "INSERT OR IGNORE INTO evaluations (x, fitness, wall_time_s, details) "
                     "VALUES (?, ?, ?, ?)",
                     -1, &st, nullptr);
  sqlite3_bind_text(st, 1, k.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(st, 2, f.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_double(st, 3, r.wall_time);
  sqlite3_bind_text(st, 4, r.details.c_str(), -1, SQLITE_TRANSIENT);
  const int rc = sqlite3_step(st);  // autocommit: on disk when this returns
  sqlite3_finalize(st);
  if (rc != SQLITE_DONE) throw std::runtime_error(path_ + ": cannot record an evaluation");
  known_[k] = r.fitness;
}

std::size_t EvaluationDatabase::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return known_.size();
}

std::shared_ptr<EvaluationDatabase> open_evaluations(const std::string& folder, bool resume) {
  const std::string path = folder + "/evaluations.db";
  if (!resume) std::filesystem::remove(path);
  return std::make_shared<EvaluationDatabase>(path);
}

}  // namespace truckopt
