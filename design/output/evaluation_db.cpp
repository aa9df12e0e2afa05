#include "output/evaluation_db.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <sqlite3.h>

#include "input/study_identity.hpp"

namespace truckopt {
namespace {

// A number read back is a finite value of a sane magnitude: a fitness, a metric or a
// design coordinate beyond it is damage (or an edit), not a result.
constexpr double kSaneMagnitude = 1e100;
bool sane(double v) { return std::isfinite(v) && std::fabs(v) < kSaneMagnitude; }

// "a,b,c" of sane numbers, each consumed whole; nullopt for anything else.
std::optional<std::vector<double>> parse_list(const std::string& s) {
  std::vector<double> v;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !sane(x)) return std::nullopt;
    v.push_back(x);
  }
  if (v.empty() || (!s.empty() && s.back() == ',')) return std::nullopt;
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

 private:
  sqlite3_stmt* st_ = nullptr;
};

// The current row of a SELECT, each value checked as it is read: a value of the wrong
// type or an insane number throws one line naming the database, table, row and column.
class Row {
 public:
  Row(const Statement& st, const std::string& path, const char* table) : st_(st), path_(path), table_(table) {
    if (sqlite3_column_type(st.get(), 0) != SQLITE_INTEGER) fail(0, "the row id is not an integer");
    id_ = sqlite3_column_int64(st.get(), 0);
  }
  sqlite3_int64 id() const { return id_; }
  bool null(int c) const { return st_.null(c); }
  sqlite3_int64 integer(int c) const {
    if (sqlite3_column_type(st_.get(), c) != SQLITE_INTEGER) fail(c, "expected a whole number, found " + shown(c));
    return sqlite3_column_int64(st_.get(), c);
  }
  std::string text(int c, bool nullable) const {
    const int t = sqlite3_column_type(st_.get(), c);
    if (t == SQLITE_NULL && nullable) return "";
    if (t != SQLITE_TEXT) fail(c, "expected text, found " + shown(c));
    return st_.text(c);
  }
  std::vector<double> list(int c) const {
    const std::optional<std::vector<double>> v = parse_list(text(c, false));
    if (!v) fail(c, "'" + st_.text(c).substr(0, 60) + "' is not a list of finite numbers below 1e100 in magnitude");
    return *v;
  }
  // A REAL (or INTEGER) column; SQLite stores a NaN as NULL, so a metric read back as NULL
  // was not a number.
  std::optional<double> optional(int c) const {
    const int t = sqlite3_column_type(st_.get(), c);
    if (t == SQLITE_NULL) return std::nullopt;
    if (t != SQLITE_FLOAT && t != SQLITE_INTEGER) fail(c, "expected a number, found " + shown(c));
    const double v = sqlite3_column_double(st_.get(), c);
    if (!sane(v)) fail(c, fmt::format("{} is not a finite number below 1e100 in magnitude", v));
    return v;
  }
  double real(int c) const { return optional(c).value_or(std::numeric_limits<double>::quiet_NaN()); }
  [[noreturn]] void fail(int c, const std::string& what) const {
    throw std::runtime_error(fmt::format("{}: row {} of {}, column {}: {}; the database is damaged or was edited: "
                                         "run again without --resume to start afresh",
                                         path_, id_, table_, sqlite3_column_name(st_.get(), c), what));
  }

 private:
  std::string shown(int c) const {
    switch (sqlite3_column_type(st_.get(), c)) {
      case SQLITE_NULL: return "NULL";
      case SQLITE_TEXT: return "text '" + st_.text(c).substr(0, 60) + "'";
      case SQLITE_BLOB: return "a blob";
      default: return "the number " + st_.text(c);
    }
  }
  const Statement& st_;
  const std::string& path_;
  const char* table_;
  sqlite3_int64 id_ = 0;
};

// The first line where two canonical texts differ, as "then -> now", for the refusal.
std::string first_difference(const std::string& then, const std::string& now) {
  std::stringstream a(then), b(now);
  std::string la, lb;
  auto trim = [](std::string s) {
    s.erase(0, s.find_first_not_of(' '));
    return s.size() > 70 ? s.substr(0, 70) + "..." : s;
  };
  while (true) {
    const bool ha = static_cast<bool>(std::getline(a, la)), hb = static_cast<bool>(std::getline(b, lb));
    if (!ha && !hb) return "";
    if (!ha) la.clear();
    if (!hb) lb.clear();
    if (la != lb) return "'" + trim(la) + "' then, '" + trim(lb) + "' now";
  }
}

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

EvaluationDatabase::EvaluationDatabase(const std::string& path, const StudyParts& identity) : path_(path) {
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
         " peak_flange_force_N REAL, sustained_l_over_v REAL, PRIMARY KEY (evaluation, scenario));"
         "CREATE TABLE IF NOT EXISTS study (position INTEGER PRIMARY KEY, part TEXT NOT NULL, canonical TEXT NOT NULL,"
         " digest TEXT NOT NULL);" +
             fmt::format("PRAGMA user_version = {};", kEvaluationSchemaVersion),
         path);
    check_identity(identity);
    load();
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

// A new database takes the study's identity; one that holds an identity answers only the
// same study, part for part.
// The study table's rows: ("identity", the digest of every part), then the parts. The
// first row makes a database of an empty identity distinguishable from one that lost it.
StudyParts identity_rows(const StudyParts& identity) {
  std::string all;
  for (const auto& [part, text] : identity) all += part + "\n" + identity_digest(text) + "\n";
  StudyParts rows{{"identity", identity_digest(all)}};
  rows.insert(rows.end(), identity.begin(), identity.end());
  return rows;
}

// A new database takes the study's identity; one that holds an identity answers only the
// same study, part for part.
void EvaluationDatabase::check_identity(const StudyParts& identity) {
  StudyParts stored;
  {
    Statement st(db_, "SELECT position, part, canonical FROM study ORDER BY position", path_);
    while (sqlite3_step(st.get()) == SQLITE_ROW) {
      const Row row(st, path_, "study");
      stored.push_back({row.text(1, false), row.text(2, false)});
    }
  }
  const StudyParts wanted = identity_rows(identity);
  if (stored.empty()) {
    Statement any(db_, "SELECT 1 FROM evaluations LIMIT 1", path_);
    if (sqlite3_step(any.get()) == SQLITE_ROW)
      throw std::runtime_error(path_ + ": holds evaluations but no study identity; the database is damaged or was "
                                       "edited: run again without --resume to start afresh");
    exec(db_, "BEGIN IMMEDIATE", path_);
    try {
      for (std::size_t i = 0; i < wanted.size(); ++i) {
        Statement in(db_, "INSERT INTO study (position, part, canonical, digest) VALUES (?, ?, ?, ?)", path_);
        sqlite3_bind_int64(in.get(), 1, static_cast<sqlite3_int64>(i));
        in.bind(2, wanted[i].first);
        in.bind(3, wanted[i].second);
        in.bind(4, identity_digest(wanted[i].second));
        if (sqlite3_step(in.get()) != SQLITE_DONE) throw std::runtime_error(path_ + ": cannot record the study");
      }
      exec(db_, "COMMIT", path_);
    } catch (...) {
      sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
      throw;
    }
    return;
  }
  if (stored == wanted) return;
  const std::string afresh = "; run again without --resume to start afresh";
  std::string what = "its study identity differs";  // only the digest row edited
  for (std::size_t i = 1; i < std::max(stored.size(), wanted.size()); ++i) {
    if (i < stored.size() && i < wanted.size() && stored[i] == wanted[i]) continue;
    if (i >= wanted.size()) what = "its " + stored[i].first + " is not part of this study";
    else if (i >= stored.size()) what = "its study had no " + wanted[i].first;
    else if (stored[i].first != wanted[i].first) what = "its " + stored[i].first + " is " + wanted[i].first + " now";
    else what = "its " + wanted[i].first + " differs (" + first_difference(stored[i].second, wanted[i].second) + ")";
    break;
  }
  throw std::runtime_error(path_ + " was written for another study: " + what + afresh);
}

void EvaluationDatabase::load() {
  std::map<sqlite3_int64, std::string> keys;
  Statement st(db_,
               "SELECT id, x, fitness, wall_time_s, critical_speed_m_s, critical_speed_status,"
               " critical_frequency_hz, critical_mode, sustained_l_over_v, critical_speed_margin,"
               " l_over_v_margin FROM evaluations",
               path_);
  while (sqlite3_step(st.get()) == SQLITE_ROW) {
    const Row row(st, path_, "evaluations");
    Evaluation e;
    const std::string k = row.text(1, false);
    e.x = row.list(1);
    e.fitness = row.list(2);
    const std::optional<double> wall = row.optional(3);
    if (wall && *wall < 0) row.fail(3, "a negative wall time");
    e.wall_time = wall.value_or(0.0);
    if (!row.null(5)) {
      CriticalSpeedOutcome c;
      if (!parse_critical_speed_status(row.text(5, false), c.status))
        row.fail(5, "unknown critical-speed status '" + row.text(5, false) + "'");
      c.speed = row.real(4);
      c.frequency = row.real(6);
      c.mode = row.text(7, true);
      e.outcome.critical_speed = c;
    }
    e.outcome.sustained_l_over_v = row.optional(8);
    e.outcome.critical_speed_margin = row.optional(9);
    e.outcome.l_over_v_margin = row.optional(10);
    keys[row.id()] = k;
    known_[k] = std::move(e);
  }
  Statement sc(db_,
               "SELECT rowid, evaluation, scenario, status, message, total_wear_work_J, peak_flange_force_N,"
               " sustained_l_over_v FROM scenario_outcomes ORDER BY evaluation, scenario",
               path_);
  while (sqlite3_step(sc.get()) == SQLITE_ROW) {
    const Row row(sc, path_, "scenario_outcomes");
    const auto it = keys.find(row.integer(1));
    if (it == keys.end()) row.fail(1, "a scenario outcome of no evaluation");
    std::vector<ScenarioOutcome>& list = known_[it->second].outcome.scenarios;
    if (row.integer(2) != static_cast<sqlite3_int64>(list.size())) row.fail(2, "scenario outcomes out of order");
    ScenarioOutcome o;
    if (!parse_run_status(row.text(3, false), o.status))
      row.fail(3, "unknown run status '" + row.text(3, false) + "'");
    o.message = row.text(4, true);
    o.total_wear_work = row.real(5);
    o.peak_flange_force = row.real(6);
    o.sustained_l_over_v = row.real(7);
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

std::shared_ptr<EvaluationDatabase> open_evaluations(const std::string& folder, bool resume,
                                                     const StudyParts& identity) {
  const std::string path = folder + "/evaluations.db";
  if (!resume) std::filesystem::remove(path);
  return std::make_shared<EvaluationDatabase>(path, identity);
}

}  // namespace truckopt
