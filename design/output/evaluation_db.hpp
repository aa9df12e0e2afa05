// The evaluation database of an optimisation run (evaluations.db in the run folder): every
// finished evaluation is committed as it finishes, so a killed run loses none, and
// `--resume` answers the points it holds.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "evaluation_store.hpp"

struct sqlite3;

namespace truckopt {

class EvaluationDatabase : public EvaluationStore {
 public:
  // Opens (creating if needed) the database at `path` and loads what it holds.
  explicit EvaluationDatabase(const std::string& path);
  ~EvaluationDatabase() override;
  EvaluationDatabase(const EvaluationDatabase&) = delete;
  EvaluationDatabase& operator=(const EvaluationDatabase&) = delete;

  std::optional<std::vector<double>> find(const std::vector<double>& x) const override;
  void record(const EvaluationRecord& r) override;
  std::size_t size() const;

 private:
  static std::string key(const std::vector<double>& v);  // exact: 17 significant digits
  sqlite3* db_ = nullptr;
  std::string path_;
  mutable std::mutex mutex_;
  std::map<std::string, std::vector<double>> known_;
};

// A run folder's evaluations.db: kept with `resume`, else started afresh.
std::shared_ptr<EvaluationDatabase> open_evaluations(const std::string& folder, bool resume);

}  // namespace truckopt
