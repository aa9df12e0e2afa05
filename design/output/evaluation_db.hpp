// The evaluation database of an optimisation run (evaluations.db in the run folder): every
// finished evaluation is committed as it finishes, so a killed run loses none, and
// `--resume` answers the points it holds, with their outcomes.
//
// Schema version 3 (PRAGMA user_version): `study` (the identity of the study the
// evaluations belong to: one row per part, its canonical text and digest, as
// input/study_identity.hpp makes them), `evaluations` (x and fitness as exact text
// lists, the wall time, the critical speed with its status, frequency and mode, the
// sustained L/V and the limits' margins, as columns; NULL where the problem computed none)
// and `scenario_outcomes` (one row per evaluation and scenario: status, message, wear work,
// peak flange force, sustained L/V). A database of version 1 (whose outcomes were prose
// in a `details` column) is refused with one line: it cannot be read back as data; one of
// version 2 (no study identity) likewise: it cannot say which study it answers.
//
// Every row read back is checked (SQLite column types, numbers finite and below 1e100 in
// magnitude, statuses known): a damaged or hand-edited database is refused naming its
// row and column, never trusted and never silently skipped.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "evaluation_store.hpp"

struct sqlite3;

namespace truckopt {

inline constexpr int kEvaluationSchemaVersion = 3;
// (part, canonical text) in order: a study's identity (input/study_identity.hpp).
using StudyParts = std::vector<std::pair<std::string, std::string>>;

class EvaluationDatabase : public EvaluationStore {
 public:
  // Opens (creating if needed) the database at `path` for the study `identity` and loads
  // what it holds; throws std::runtime_error, in one line ending with how to start afresh,
  // for a file of another schema version, one SQLite cannot read, one written for another
  // study (naming the part that differs) or one with a damaged row (naming it).
  explicit EvaluationDatabase(const std::string& path, const StudyParts& identity = {});
  ~EvaluationDatabase() override;
  EvaluationDatabase(const EvaluationDatabase&) = delete;
  EvaluationDatabase& operator=(const EvaluationDatabase&) = delete;

  std::optional<Evaluation> find(const std::vector<double>& x) const override;
  // One transaction: the evaluation and its scenarios' rows, on disk when this returns.
  void record(const EvaluationRecord& r) override;
  std::size_t size() const;

 private:
  static std::string key(const std::vector<double>& v);  // exact: 17 significant digits
  void check_identity(const StudyParts& identity);
  void load();
  sqlite3* db_ = nullptr;
  std::string path_;
  mutable std::mutex mutex_;
  std::map<std::string, Evaluation> known_;
};

// A run folder's evaluations.db for the study `identity`: kept with `resume`, else
// started afresh.
std::shared_ptr<EvaluationDatabase> open_evaluations(const std::string& folder, bool resume,
                                                     const StudyParts& identity);

}  // namespace truckopt
