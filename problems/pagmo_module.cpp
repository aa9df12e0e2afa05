// The pagmo side of pagmo_solver.hpp, built as its own shared module: loading libpagmo
// registers its serialisation types, about 50 ms at every process start, which only the
// commands that trace a front should pay (pagmo_module.hpp loads it on first use).
#include "pagmo_module.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include <pagmo/algorithms/moead.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/algorithms/nspso.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/problems/zdt.hpp>
#include <pagmo/utils/hypervolume.hpp>

namespace truckopt {
namespace {

double pagmo_hypervolume(const std::vector<std::vector<double>>& f, const std::vector<double>& reference) {
  std::vector<pagmo::vector_double> inside;
  for (const std::vector<double>& p : f) {
    bool in = true;
    for (std::size_t k = 0; k < p.size(); ++k) in = in && p[k] < reference[k];
    if (in) inside.push_back(p);
  }
  return inside.empty() ? 0.0 : pagmo::hypervolume(inside, false).compute(reference);
}



// Every evaluation in the order asked, its non-dominated set kept as it grows, and the
// front's hypervolume after each generation.
struct Archive {
  std::vector<std::vector<double>> x, f;
  std::vector<std::size_t> front;  // indices into x, f
  std::vector<double> hypervolume;
  std::vector<double> reference;
  std::size_t population = 0;
  GenerationFinished progress;

  void add(const std::vector<double>& xi, const std::vector<double>& fi) {
    x.push_back(xi);
    f.push_back(fi);
    bool dominated = false;
    for (std::size_t i : front) dominated = dominated || dominates(f[i], fi) || f[i] == fi;
    if (!dominated) {
      front.erase(std::remove_if(front.begin(), front.end(), [&](std::size_t i) { return dominates(fi, f[i]); }),
                  front.end());
      front.push_back(f.size() - 1);
    }
    if (f.size() % population) return;
    std::vector<std::vector<double>> points;
    for (std::size_t i : front) points.push_back(f[i]);
    hypervolume.push_back(pagmo_hypervolume(points, reference));
    if (progress) progress(static_cast<unsigned>(hypervolume.size() - 1), hypervolume.back(), static_cast<long>(f.size()));
  }
};

// pagmo's user-defined problem: default-, copy- and move-constructible, copied often, so
// it holds the problem and the archive by pointer (pareto_front keeps them alive).
struct Udp {
  const Problem* problem = nullptr;
  Archive* archive = nullptr;
  double penalty = 0.0;

  pagmo::vector_double penalised(const std::vector<double>& full) const {
    const std::size_t k = problem->get_nobj();
    double p = 0.0;
    for (std::size_t i = k; i < full.size(); ++i) p += std::max(0.0, full[i]) * std::max(0.0, full[i]);
    pagmo::vector_double f(full.begin(), full.begin() + static_cast<long>(k));
    for (double& v : f) v += penalty * p;
    return f;
  }
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {  // MOEA/D's offspring
    pagmo::vector_double f = penalised(problem->fitness(x));
    archive->add(x, f);
    return f;
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return problem->get_bounds(); }
  pagmo::vector_double::size_type get_nobj() const { return problem->get_nobj(); }
};

// pagmo's user-defined batch evaluator: the whole batch to Problem::batch_fitness.
struct Batch {
  pagmo::vector_double operator()(const pagmo::problem& p, const pagmo::vector_double& dvs) const {
    const Udp& udp = *p.extract<Udp>();
    const std::size_t n = p.get_nx();
    std::vector<std::vector<double>> xs;
    for (std::size_t i = 0; i < dvs.size(); i += n)
      xs.emplace_back(dvs.begin() + static_cast<long>(i), dvs.begin() + static_cast<long>(i + n));
    const std::vector<Evaluation> done = udp.problem->batch_fitness(xs);
    pagmo::vector_double out;
    for (std::size_t i = 0; i < done.size(); ++i) {  // in batch order: the archive is deterministic
      const pagmo::vector_double f = udp.penalised(done[i].fitness);
      udp.archive->add(xs[i], f);
      out.insert(out.end(), f.begin(), f.end());
    }
    return out;
  }
};

pagmo::algorithm make_algorithm(const MultiObjectiveOptions& o, std::size_t dimension, std::size_t nobj) {
  const double mutation = 1.0 / static_cast<double>(dimension);  // Deb's 1/n per variable
  switch (o.algorithm) {
    case MultiObjectiveAlgorithm::nsga2: {
      // Mutation's distribution index 10, not pagmo's 50: with 50 the steps are so small
      // that on ZDT2 (a concave front) the population collapsed onto its end (f1 = 0) in
      // two seeds of three; with 10 all reached 98 % of the true hypervolume.
      pagmo::nsga2 a(o.generations, 0.95, 10., mutation, 10., o.seed);
      a.set_bfe(pagmo::bfe(Batch{}));
      return pagmo::algorithm(a);
    }
    case MultiObjectiveAlgorithm::nspso: {
      // pagmo's defaults but for the leader range (its 60 % of the front suits large
      // populations): Coello's c1 = c2 = 2, chi = 1.
      pagmo::nspso a(o.generations, 0.6, 2.0, 2.0, 1.0, 0.5, 20u, "crowding distance", false, o.seed);
      a.set_bfe(pagmo::bfe(Batch{}));
      return pagmo::algorithm(a);
    }
    case MultiObjectiveAlgorithm::moead: {
      const unsigned neighbours = std::max(2u, std::min(20u, o.population - 1));
      // Differential evolution's crossover rate 0.5, not pagmo's 1.0: with 1.0 it reached
      // only 40-90 % of ZDT1-3's true hypervolume in 200 generations, with 0.5 96-99 %.
      return pagmo::algorithm(pagmo::moead(o.generations, nobj == 2 ? "grid" : "low discrepancy",
                                           "tchebycheff", neighbours, 0.5, 0.5, 20., 0.9, 2, true, o.seed));
    }
  }
  throw std::invalid_argument("unknown multi-objective algorithm");
}



class Zdt : public Problem {
 public:
  Zdt(unsigned id, unsigned dimension) : zdt_(id, dimension) {}
  std::vector<double> fitness(const std::vector<double>& x) const override { return zdt_.fitness(x); }
  std::pair<std::vector<double>, std::vector<double>> get_bounds() const override { return zdt_.get_bounds(); }
  std::size_t get_nobj() const override { return 2; }

 private:
  pagmo::zdt zdt_;
};


std::unique_ptr<Problem> zdt(unsigned id, unsigned dimension) {
  if (id == 5 || id < 1 || id > 6) throw std::invalid_argument("zdt: problems 1-4 and 6 (5 is binary)");
  return std::make_unique<Zdt>(id, dimension);
}

ParetoFront front_of(const Problem& problem, const MultiObjectiveOptions& o,
                         const std::vector<double>& reference, const GenerationFinished& progress) {
  if (problem.get_nobj() < 2) throw std::invalid_argument("pareto: the problem has one objective");
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument(why);
  if (reference.size() != problem.get_nobj())
    throw std::invalid_argument("pareto: the reference point needs one value per objective");
  Archive archive;
  archive.reference = reference;
  archive.population = o.population;
  archive.progress = progress;
  const pagmo::problem prob(Udp{&problem, &archive, o.penalty});
  pagmo::population pop(prob, pagmo::bfe(Batch{}), o.population, o.seed);
  make_algorithm(o, problem.get_bounds().first.size(), problem.get_nobj()).evolve(pop);

  ParetoFront front;
  std::sort(archive.front.begin(), archive.front.end());  // in the order found
  for (std::size_t i : archive.front) {
    front.x.push_back(archive.x[i]);
    front.f.push_back(archive.f[i]);
  }
  front.hypervolume = archive.hypervolume;
  front.evaluations = static_cast<long>(archive.f.size());
  return front;
}

constexpr PagmoModule kModule{&front_of, &pagmo_hypervolume, &zdt};

}  // namespace
}  // namespace truckopt

extern "C" const truckopt::PagmoModule* truckopt_pagmo_module() { return &truckopt::kModule; }
