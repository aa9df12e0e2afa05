#include "newton_system.hpp"

#include <cmath>
#include <stdexcept>

namespace truckopt {

NewtonSystem::NewtonSystem(int n, std::vector<KinematicPair> pairs)
    : n_(n), pairs_(std::move(pairs)), in_pair_(static_cast<std::size_t>(n), 0),
      position_(static_cast<std::size_t>(n), 0), place_(static_cast<std::size_t>(n), -1), work_(n) {
  for (const auto& [q, v] : pairs_) {
    if (q < 0 || q >= n || v < 0 || v >= n || q == v)
      throw std::invalid_argument("Newton system: a kinematic pair out of range");
    for (int s : {q, v}) {
      if (in_pair_[static_cast<std::size_t>(s)])
        throw std::invalid_argument("Newton system: a state in two kinematic pairs");
      in_pair_[static_cast<std::size_t>(s)] = 1;
    }
    position_[static_cast<std::size_t>(q)] = 1;
  }
}

bool NewtonSystem::set_jacobian(const Eigen::MatrixXd& J) {
  for (const auto& [q, v] : pairs_)
    for (int j = 0; j < n_; ++j)
      if (j == v ? !(std::abs(J(q, j) - 1.0) < 1e-6) : J(q, j) != 0.0) return false;
  // Alone: outside the pairs, its row and column zero off the diagonal.
  auto alone = [&](int z) {
    if (in_pair_[static_cast<std::size_t>(z)]) return false;
    for (int j = 0; j < n_; ++j)
      if (j != z && (J(z, j) != 0.0 || J(j, z) != 0.0)) return false;
    return true;
  };
  rest_.clear();
  alone_.clear();
  for (int s = 0; s < n_; ++s) {
    place_[static_cast<std::size_t>(s)] = -1;
    if (position_[static_cast<std::size_t>(s)]) continue;
    if (alone(s)) {
      alone_.push_back(s);
    } else {
      place_[static_cast<std::size_t>(s)] = static_cast<int>(rest_.size());
      rest_.push_back(s);
    }
  }
  const auto m = static_cast<Eigen::Index>(rest_.size());
  const auto pair_count = static_cast<Eigen::Index>(pairs_.size());
  jacobian_rest_.resize(m, m);
  for (Eigen::Index b = 0; b < m; ++b)
    for (Eigen::Index a = 0; a < m; ++a) jacobian_rest_(a, b) = J(rest_[a], rest_[b]);
  jacobian_positions_.resize(m, pair_count);
  rate_place_.resize(pairs_.size());
  for (Eigen::Index p = 0; p < pair_count; ++p) {
    const auto& [q, v] = pairs_[static_cast<std::size_t>(p)];
    rate_place_[static_cast<std::size_t>(p)] = place_[static_cast<std::size_t>(v)];
    for (Eigen::Index a = 0; a < m; ++a) jacobian_positions_(a, p) = J(rest_[a], q);
  }
  jacobian_alone_.resize(static_cast<Eigen::Index>(alone_.size()));
  for (std::size_t k = 0; k < alone_.size(); ++k)
    jacobian_alone_[static_cast<Eigen::Index>(k)] = J(alone_[k], alone_[k]);
  // Sized here, so that form(), factorise() and solve() do not allocate.
  reduced_.resize(m, m);
  coupling_.resize(m, pair_count);
  solved_.resize(m);
  alone_diagonal_.resize(static_cast<Eigen::Index>(alone_.size()));
  if (lu_.rows() != m) lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(m);
  return true;
}

void NewtonSystem::form(double gamma) {
  gamma_ = gamma;
  reduced_ = -gamma * jacobian_rest_;
  reduced_.diagonal().array() += 1.0;
  coupling_ = gamma * jacobian_positions_;
  for (std::size_t p = 0; p < rate_place_.size(); ++p)
    reduced_.col(rate_place_[p]) -= gamma * coupling_.col(static_cast<Eigen::Index>(p));
  alone_diagonal_.array() = 1.0 - gamma * jacobian_alone_.array();
}

bool NewtonSystem::factorise() {
  double smallest = alone_diagonal_.size() ? alone_diagonal_.cwiseAbs().minCoeff() : 1.0;
  if (!rest_.empty()) {
    lu_.compute(reduced_);
    smallest = std::min(smallest, lu_.matrixLU().diagonal().cwiseAbs().minCoeff());
  }
  return smallest > 0.0 && std::isfinite(smallest);
}

void NewtonSystem::solve(double* b) const {
  const auto m = static_cast<Eigen::Index>(rest_.size());
  auto y = work_.head(m);
  for (Eigen::Index a = 0; a < m; ++a) y[a] = b[rest_[a]];
  for (Eigen::Index p = 0; p < coupling_.cols(); ++p)
    y += coupling_.col(p) * b[pairs_[static_cast<std::size_t>(p)].first];
  if (m > 0) solved_ = lu_.solve(y);
  for (Eigen::Index a = 0; a < m; ++a) b[rest_[a]] = solved_[a];
  for (const auto& [q, v] : pairs_) b[q] += gamma_ * b[v];
  for (std::size_t k = 0; k < alone_.size(); ++k)
    b[alone_[k]] /= alone_diagonal_[static_cast<Eigen::Index>(k)];
}

}  // namespace truckopt
