#include "output/evaluation_db.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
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

// A prepared statement, finalised when it goes out of scope.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql, const std::string& path) {
    if (sqlite3_prepare_v2(db, sql, -1, &st_, nullptr) != SQLITE_OK)
      throw std::runtime_error(path + ": " + sqlite3_errmsg(db));
  }
  ~Statement() { sqlite3_finalize(st_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  sqlite3_stmt* get() const { return st_; }

  void bind(int i, const std::string& s) { sqlite3_bind_text(st_, i, s.c_str(), -1, SQLITE_TRANSIENT); }
  void bind(int i, double v) { sqlite3_bind_double(st_, i, v); }
  void bind(int i, const std::optional<double>& v) {
    if (v) sqlite3_bind_double(st_, i, *v);
    else sqlite3_bind_null(st_, i);
  }
  void bind_null(int i) { sqlite3_bind_null(st_, i); }

  bool null(int c) const { return sqlite3_column_type(st_, c) == SQLITE_NULL; }
  std::string text(int c) const {
    const unsigned char* t = sqlite3_column_text(st_, c);
    return t ? reinterpret_cast<const char*>(t) : "";
  }
  // SQLite stores a NaN as NULL: a metric read back as NULL was not a number.
  double real(int c) const { return null(c) ? std::numeric_limits<double>::quiet_NaN() : sqlite3_column_double(st_, c); }
  std::optional<double> optional(int c) const {
    if (null(c)) return std::nullopt;
    return sqlite3_column_double(st_, c);
  }

 private:
  sqlite3_stmt* st_ = nullptr;
};

void exec(sqlite3* db, const std::string& sql, const std::string& path) {
  char* err = nullptr;
  if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : "?";
    sqlite3_free(err);
    throw std::runtime_error(path + ": " + msg);
  }
}

int user_version(sqlite3* db, const std::string& path) {
  Statement st(db, "PRAGMA user_version", path);
  return sqlite3_step(st.get()) == SQLITE_ROW ? sqlite3_column_int(st.get(), 0) : 0;
}

bool has_table(sqlite3* db, const char* name, const std::string& path) {
  Statement st(db, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?", path);
  st.bind(1, std::string(name));
  return sqlite3_step(st.get()) == SQLITE_ROW;
}

}  // namespace

std::string EvaluationDatabase::key(const std::vector<double>& v) {
  std::string k;
  for (std::size_t i = 0; i < v.size(); ++i) k += fmt::format("{}{:.17g}", i ? "," : "", v[i]);
  return k;
}

EvaluationDatabase::EvaluationDatabase(const std::string& path) : path_(path) {
  if (sqlite3_open(path.c_str(), &db_) != SQLITE_OK) {
    sqlite3_close(db_);
    throw std::runtime_error(path + ": cannot open the evaluation database");
  }
  try {
    const int version = user_version(db_, path);
    if (version == 0 && has_table(db_, "evaluations", path))
      throw std::runtime_error(path + ": an evaluation database of an older truckopt (schema 1, outcomes as "
                                      "text); run again without --resume to start afresh");
    if (version != 0 && version != kEvaluationSchemaVersion)
      throw std::runtime_error(fmt::format("{}: an evaluation database of schema version {}, this truckopt "
                                           "reads version {}; run again without --resume to start afresh",
                                           path, version, kEvaluationSchemaVersion));
    // Write-ahead logging: each evaluation is its own transaction, on disk when record()
    // returns, and a process killed mid-write leaves the database as of its last commit
    // (the WAL is replayed or dropped on the next open). NORMAL syncing is safe against a
    // killed process, the failure this guards; FULL would add an fsync per evaluation
    // against power loss.
    exec(db_,
         "PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL; PRAGMA busy_timeout=5000;"
         "CREATE TABLE IF NOT EXISTS evaluations (id INTEGER PRIMARY KEY, x TEXT UNIQUE NOT NULL,"
         " fitness TEXT NOT NULL, wall_time_s REAL, critical_speed_m_s REAL, critical_speed_status TEXT,"
         " critical_frequency_hz REAL, critical_mode TEXT, sustained_l_over_v REAL,"
         " critical_speed_margin REAL, l_over_v_margin REAL, finished TEXT DEFAULT CURRENT_TIMESTAMP);"
         "CREATE TABLE IF NOT EXISTS scenario_outcomes (evaluation INTEGER NOT NULL REFERENCES evaluations(id),"
         " scenario INTEGER NOT NULL, status TEXT NOT NULL, message TEXT, total_wear_work_J REAL,"
         " peak_flange_force_N REAL, sustained_l_over_v REAL, PRIMARY KEY (evaluation, scenario));" +
             fmt::format("PRAGMA user_version = {};", kEvaluationSchemaVersion),
         path);
    load();
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

void EvaluationDatabase::load() {
  std::map<sqlite3_int64, std::string> keys;
  Statement st(db_,
               "SELECT id, x, fitness, wall_time_s, critical_speed_m_s, critical_speed_status,"
               " critical_frequency_hz, critical_mode, sustained_l_over_v, critical_speed_margin,"
               " l_over_v_margin FROM evaluations",
               path_);
  while (sqlite3_step(st.get()) == SQLITE_ROW) {
    Evaluation e;
    const std::string k = st.text(1);
    e.x = parse_list(k);
    e.fitness = parse_list(st.text(2));
    e.wall_time = st.null(3) ? 0.0 : sqlite3_column_double(st.get(), 3);
    if (!st.null(5)) {
      CriticalSpeedOutcome c;
      if (!parse_critical_speed_status(st.text(5), c.status))
        throw std::runtime_error(path_ + ": unknown critical-speed status '" + st.text(5) + "'");
      c.speed = st.real(4);
      c.frequency = st.real(6);
      c.mode = st.text(7);
      e.outcome.critical_speed = c;
    }
    e.outcome.sustained_l_over_v = st.optional(8);
    e.outcome.critical_speed_margin = st.optional(9);
    e.outcome.l_over_v_margin = st.optional(10);
    keys[sqlite3_column_int64(st.get(), 0)] = k;
    known_[k] = std::move(e);
  }
  Statement sc(db_,
               "SELECT evaluation, scenario, status, message, total_wear_work_J, peak_flange_force_N,"
               " sustained_l_over_v FROM scenario_outcomes ORDER BY evaluation, scenario",
               path_);
  while (sqlite3_step(sc.get()) == SQLITE_ROW) {
    const auto it = keys.find(sqlite3_column_int64(sc.get(), 0));
    if (it == keys.end()) throw std::runtime_error(path_ + ": a scenario outcome of no evaluation");
    std::vector<ScenarioOutcome>& list = known_[it->second].outcome.scenarios;
    if (sqlite3_column_int64(sc.get(), 1) != static_cast<sqlite3_int64>(list.size()))
      throw std::runtime_error(path_ + ": scenario outcomes out of order");
    ScenarioOutcome o;
    if (!parse_run_status(sc.text(2), o.status))
      throw std::runtime_error(path_ + ": unknown run status '" + sc.text(2) + "'");
    o.message = sc.text(3);
    o.total_wear_work = sc.real(4);
    o.peak_flange_force = sc.real(5);
    o.sustained_l_over_v = sc.real(6);
    list.push_back(std::move(o));
  }
}

EvaluationDatabase::~EvaluationDatabase() { sqlite3_close(db_); }

std::optional<Evaluation> EvaluationDatabase::find(const std::vector<double>& x) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = known_.find(key(x));
  if (it == known_.end()) return std::nullopt;
  return it->second;
}

void EvaluationDatabase::record(const EvaluationRecord& r) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string k = key(r.x), f = key(r.fitness);
  const Outcome& o = r.outcome;
  exec(db_, "BEGIN IMMEDIATE", path_);
  try {
    Statement st(db_,
                 "INSERT OR IGNORE INTO evaluations (x, fitness, wall_time_s, critical_speed_m_s,"
                 " critical_speed_status, critical_frequency_hz, critical_mode, sustained_l_over_v,"
                 " critical_speed_margin, l_over_v_margin) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                 path_);
    st.bind(1, k);
    st.bind(2, f);
    st.bind(3, r.wall_time);
    if (o.critical_speed) {
      st.bind(4, o.critical_speed->speed);
      st.bind(5, std::string(to_string(o.critical_speed->status)));
      st.bind(6, o.critical_speed->frequency);
      st.bind(7, o.critical_speed->mode);
    } else {
      for (int i = 4; i <= 7; ++i) st.bind_null(i);
    }
    st.bind(8, o.sustained_l_over_v);
    st.bind(9, o.critical_speed_margin);
    st.bind(10, o.l_over_v_margin);
    if (sqlite3_step(st.get()) != SQLITE_DONE) throw std::runtime_error(path_ + ": cannot record an evaluation");
    if (sqlite3_changes(db_) == 1) {  // not a point already held
      const sqlite3_int64 id = sqlite3_last_insert_rowid(db_);
      for (std::size_t i = 0; i < o.scenarios.size(); ++i) {
        Statement sc(db_,
                     "INSERT INTO scenario_outcomes (evaluation, scenario, status, message, total_wear_work_J,"
                     " peak_flange_force_N, sustained_l_over_v) VALUES (?, ?, ?, ?, ?, ?, ?)",
                     path_);
        sqlite3_bind_int64(sc.get(), 1, id);
        sqlite3_bind_int64(sc.get(), 2, static_cast<sqlite3_int64>(i));
        sc.bind(3, std::string(to_string(o.scenarios[i].status)));
        sc.bind(4, o.scenarios[i].message);
        sc.bind(5, o.scenarios[i].total_wear_work);
        sc.bind(6, o.scenarios[i].peak_flange_force);
        sc.bind(7, o.scenarios[i].sustained_l_over_v);
        if (sqlite3_step(sc.get()) != SQLITE_DONE)
          throw std::runtime_error(path_ + ": cannot record an evaluation's scenarios");
      }
    }
    exec(db_, "COMMIT", path_);  // on disk (in the WAL) when this returns
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
  known_.emplace(k, r);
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
