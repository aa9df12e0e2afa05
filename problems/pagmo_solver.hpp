// Multi-objective search with pagmo 2 (NSGA-II, MOEA/D, NSPSO) on the same Problem shape
// as the single-objective solvers, with get_nobj() > 1.
//
// Constraints: pagmo's multi-objective methods reject nonlinear constraints, so they become
// a penalty added to every objective, penalty * sum max(0, g)^2 (here rather than pagmo's
// `unconstrain`, so that it is the same penalty the single-objective adapters use).
//
// Batches: NSGA-II and NSPSO evaluate each generation through pagmo's batch fitness
// evaluator, which hands it to Problem::batch_fitness in one piece (threads, or MPI ranks,
// and the evaluation store); MOEA/D is steady-state (each offspring updates its neighbours
// before the next is made) and asks one design at a time. The initial population is one
// batch for all three.
//
// The front: every design evaluated goes into an archive, and the front reported is the
// archive's non-dominated set, so no good design a population later lost is dropped. Each
// generation makes `population` designs, so its hypervolume is the archive's after
// population * (g + 1) evaluations.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "problem.hpp"

namespace truckopt {

enum class MultiObjectiveAlgorithm { nsga2, moead, nspso };
bool parse_multi_objective_algorithm(const std::string& name, MultiObjectiveAlgorithm& out);
std::string to_string(MultiObjectiveAlgorithm a);

struct MultiObjectiveOptions {
  MultiObjectiveAlgorithm algorithm = MultiObjectiveAlgorithm::nsga2;
  unsigned population = 24;  // NSGA-II wants a multiple of 4, at least 8
  unsigned generations = 50;
  unsigned seed = 1;
  double penalty = 1e3;
  // False, with the reason in *why, for a population the algorithm cannot use (NSGA-II: a
  // multiple of 4, at least 8; any: at least 3) or a negative penalty.
  bool IsValid(std::string* why) const;
};

struct ParetoFront {
  std::vector<std::vector<double>> x, f;  // the non-dominated designs and their objectives
  std::vector<double> hypervolume;        // after the initial population, then each generation
  long evaluations = 0;
};

// Called after the initial population (generation 0) and each generation.
using GenerationFinished = std::function<void(unsigned generation, double hypervolume, long evaluations)>;

// Minimises every objective; `reference` is the hypervolume's reference point (worse than
// the front in every objective: points not better than it in all enclose no volume).
ParetoFront pareto_front(const Problem& problem, const MultiObjectiveOptions& options,
                         const std::vector<double>& reference, const GenerationFinished& progress = {});

// pagmo's ZDT test problem `id` (1-4 and 6; 5 is binary) with `dimension` variables, as
// one of our problems: for checking the machinery against a known front.
std::unique_ptr<Problem> zdt_problem(unsigned id, unsigned dimension);

// Whether a is no worse than b in every objective and better in one (all minimised).
bool dominates(const std::vector<double>& a, const std::vector<double>& b);
// The non-dominated subset of `f` (indices, in order; duplicates keep the first).
std::vector<std::size_t> non_dominated(const std::vector<std::vector<double>>& f);
// The hypervolume `f` dominates up to `reference` (points outside it count nothing).
double hypervolume(const std::vector<std::vector<double>>& f, const std::vector<double>& reference);
// The knee of a front `f` (non-empty): the point nearest the ideal point once every
// objective is scaled to [0, 1] over the front (the design that gives up least, in
// proportion, on every count); the first such point on a tie.
std::size_t knee(const std::vector<std::vector<double>>& f);
// The point of `f` (non-empty) lowest in `objective`; the first on a tie.
std::size_t extreme(const std::vector<std::vector<double>>& f, std::size_t objective);

}  // namespace truckopt
