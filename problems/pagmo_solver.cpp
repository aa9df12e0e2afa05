// What needs no pagmo (names, dominance, the knee); the rest is forwarded to the pagmo
// module (pagmo_module.hpp), loaded on first use.
#include "pagmo_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "pagmo_module.hpp"

namespace truckopt {

bool parse_multi_objective_algorithm(const std::string& name, MultiObjectiveAlgorithm& out) {
  if (name == "nsga2") out = MultiObjectiveAlgorithm::nsga2;
  else if (name == "moead") out = MultiObjectiveAlgorithm::moead;
  else if (name == "nspso") out = MultiObjectiveAlgorithm::nspso;
  else return false;
  return true;
}

std::string to_string(MultiObjectiveAlgorithm a) {
  switch (a) {
    case MultiObjectiveAlgorithm::nsga2: return "nsga2";
    case MultiObjectiveAlgorithm::moead: return "moead";
    case MultiObjectiveAlgorithm::nspso: return "nspso";
  }
  return "?";
}

bool dominates(const std::vector<double>& a, const std::vector<double>& b) {
  bool better = false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k] > b[k]) return false;
    better = better || a[k] < b[k];
  }
  return better;
}

std::vector<std::size_t> non_dominated(const std::vector<std::vector<double>>& f) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < f.size(); ++i) {
    bool keep = true;
    for (std::size_t j = 0; j < f.size() && keep; ++j)
      keep = !(dominates(f[j], f[i]) || (j < i && f[j] == f[i]));
    if (keep) out.push_back(i);
  }
  return out;
}

std::size_t knee(const std::vector<std::vector<double>>& f) {
  const std::size_t k = f.front().size();
  std::vector<double> lo(k, std::numeric_limits<double>::infinity()), hi(k, -lo[0]);
  for (const auto& p : f)
    for (std::size_t j = 0; j < k; ++j) lo[j] = std::min(lo[j], p[j]), hi[j] = std::max(hi[j], p[j]);
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < f.size(); ++i) {
    double d = 0.0;
    for (std::size_t j = 0; j < k; ++j) {
      const double range = hi[j] - lo[j];
      d += range > 0 ? std::pow((f[i][j] - lo[j]) / range, 2) : 0.0;
    }
    if (d < best_d) best_d = d, best = i;
  }
  return best;
}

std::size_t extreme(const std::vector<std::vector<double>>& f, std::size_t objective) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < f.size(); ++i)
    if (f[i][objective] < f[best][objective]) best = i;
  return best;
}

bool MultiObjectiveOptions::IsValid(std::string* why) const {
  const char* reason = nullptr;
  if (algorithm == MultiObjectiveAlgorithm::nsga2 && (population < 8 || population % 4 != 0))
    reason = "pareto: NSGA-II needs a population that is a multiple of 4, at least 8";
  else if (population < 3)
    reason = "pareto: the population needs at least 3 designs";
  else if (!(penalty >= 0))
    reason = "pareto: the constraint penalty must be at least 0";
  if (reason && why) *why = reason;
  return reason == nullptr;
}

double hypervolume(const std::vector<std::vector<double>>& f, const std::vector<double>& reference) {
  return pagmo_module().hypervolume(f, reference);
}

std::unique_ptr<Problem> zdt_problem(unsigned id, unsigned dimension) {
  return pagmo_module().zdt_problem(id, dimension);
}

ParetoFront pareto_front(const Problem& problem, const MultiObjectiveOptions& o,
                         const std::vector<double>& reference, const GenerationFinished& progress) {
  return pagmo_module().pareto_front(problem, o, reference, progress);
}

}  // namespace truckopt
