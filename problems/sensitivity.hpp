// Global sensitivity of a model's outputs to its inputs over the unit box (a study's design
// space, each variable on its own scale), for "which of these parameters matter at all":
//
//   Morris screening (Morris 1991, Technometrics 33(2)): `trajectories` one-at-a-time paths
//   on a grid of `levels`, each moving every factor once by Delta = levels / (2 (levels - 1));
//   per factor the elementary effects' mean mu, mean absolute value mu* (Campolongo,
//   Cariboni and Saltelli 2007) and standard deviation sigma (interaction or curvature).
//   Costs trajectories x (k + 1) evaluations.
//
//   Sobol indices from Saltelli's sampling (Saltelli et al. 2010, Comput. Phys. Commun.
//   181: matrices A and B of N quasi-random points, and A_B^i, A with column i from B) with
//   Jansen's estimators (Jansen 1999, Comput. Phys. Commun. 117), both as Saltelli et al.
//   2010 Table 2 gives them:
//     first order  S_i  = 1 - sum_j (f(B)_j - f(A_B^i)_j)^2 / (2 N V)
//     total        S_Ti = sum_j (f(A)_j - f(A_B^i)_j)^2 / (2 N V)
//   with V the variance of f over A and B; 95 % intervals by bootstrap over the N rows.
//   Costs N (k + 2) evaluations. The points are Sobol's sequence (Boost), skipping `seed`
//   + 1 points.
//
// The sampling and the indices are apart so that a command evaluates the points however it
// evaluates (in batches, through its database, resumably).
#pragma once

#include <cstdint>
#include <vector>

namespace truckopt {

struct MorrisDesign {
  int factors = 0, trajectories = 0, levels = 4;
  double delta = 0.0;
  std::vector<std::vector<double>> points;  // trajectory t's point s at t (k + 1) + s
  std::vector<int> moved;                   // per step (t k + s): the factor moved to point s + 1
  std::vector<double> step;                 // per step: +delta or -delta
};
MorrisDesign morris_design(int factors, int trajectories, int levels, std::uint64_t seed);

struct MorrisIndices {
  std::vector<double> mu, mu_star, sigma;  // per factor, in the output's units
};
// `outputs[p]` is one output at design.points[p]; NaN for a design that failed, whose
// effects are left out.
MorrisIndices morris_indices(const MorrisDesign& design, const std::vector<double>& outputs);

struct SobolDesign {
  int factors = 0, samples = 0;
  // A (N points), then B (N), then A_B^1 ... A_B^k (N each).
  std::vector<std::vector<double>> points;
};
SobolDesign saltelli_design(int factors, int samples, std::uint64_t seed);

struct SobolIndices {
  std::vector<double> first, total;                        // per factor
  std::vector<double> first_low, first_high, total_low, total_high;  // 95 % bootstrap
  double variance = 0.0;
  std::size_t rows = 0;  // of the N whose every point ran (failed designs leave theirs out)
};
SobolIndices sobol_indices(const SobolDesign& design, const std::vector<double>& outputs, int bootstrap,
                           std::uint64_t seed);

}  // namespace truckopt
