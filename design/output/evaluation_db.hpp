// The evaluation database of an optimisation run (evaluations.db in the run folder): every
// finished evaluation is committed as it finishes, so a killed run loses none, and
// `--resume` answers the points it holds, with their outcomes.
//
// Schema version 2 (PRAGMA user_version): `evaluations` (x and fitness as exact text
// lists, the wall time, the critical speed with its status, frequency and mode, the
// sustained L/V and the limits' margins, as columns; NULL where the problem computed none)
// and `scenario_outcomes` (one row per evaluation and scenario: status, message, wear work,
// peak flange force, sustained L/V). A database of version 1 (whose outcomes were prose
// in a `details` column) is refused with one line: it cannot be read back as data.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "evaluation_store.hpp"

struct sqlite3;

namespace truckopt {

inline constexpr int kEvaluationSchemaVersion = 2;

class EvaluationDatabase : public EvaluationStore {
 public:
  // Opens (creating if needed) the database at `path` and loads what it holds; throws
  // std::runtime_error for a file of another schema version or one SQLite cannot read.
  explicit EvaluationDatabase(const std::string& path);
  ~EvaluationDatabase() override;
  EvaluationDatabase(const EvaluationDatabase&) = delete;
  EvaluationDatabase& operator=(const EvaluationDatabase&) = delete;

  std::optional<Evaluation> find(const std::vector<double>& x) const override;
  // One transaction: the evaluation and its scenarios' rows, on disk when this returns.
  void record(const EvaluationRecord& r) override;
  std::size_t size() const;

 private:
  static std::string key(const std::vector<double>& v);  // exact: 17 significant digits
  void load();
  sqlite3* db_ = nullptr;
  std::string path_;
  mutable std::mutex mutex_;
  std::map<std::string, Evaluation> known_;
};

// A run folder's evaluations.db: kept with `resume`, else started afresh.
std::shared_ptr<EvaluationDatabase> open_evaluations(const std::string& folder, bool resume);

}  // namespace truckopt
