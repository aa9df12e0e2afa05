// The linear system of a BDF method's modified Newton iteration, (I - gamma J) x = b,
// solved in fewer unknowns than the states where the Jacobian's structure allows:
//
// - A position whose derivative is another state's value, q' = v (a body's lateral
//   position and its rate), has the row e_v in J, known exactly. Its row of the system,
//   x_q - gamma x_v = b_q, gives x_q = b_q + gamma x_v; put into the other rows it leaves
//   the matrix S = I - gamma J_WW - gamma^2 J_WQ E_V over the other states W (E_V places
//   each position's column at its rate's), and the right-hand side b_W + gamma J_WQ b_Q.
// - A state that no other state's derivative depends on and whose own derivative depends
//   on no other state (its row and column of J zero off the diagonal: a friction element's
//   contact deflection on a car whose elements never stick) is solved alone,
//   x_z = b_z / (1 - gamma J_zz).
//
// With the freight car's 54 states (17 positions, and 8 deflections that stay zero on a car
// whose friction never sticks) S is 29 x 29: its LU takes about a sixth of the arithmetic
// of the whole matrix's (bench/README.md, twelfth pass). The solution is that of
// I - gamma J with the positions' rows exact, where a difference quotient has them to
// rounding.
#pragma once

#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

namespace truckopt {

// (q, v): state q's derivative is exactly state v's value.
using KinematicPair = std::pair<int, int>;

class NewtonSystem {
 public:
  // Throws std::invalid_argument for pairs out of range, a state in two pairs, or q == v.
  NewtonSystem(int n, std::vector<KinematicPair> pairs);

  // Takes a new Jacobian J (n x n): which states are solved alone, and the parts of J the
  // reduced system is made of. The rows of the pairs' positions are only checked: false,
  // and nothing taken, when one is not its rate's (a difference quotient has 1 there to
  // rounding and 0 elsewhere), a pair that the caller declared wrongly.
  bool set_jacobian(const Eigen::MatrixXd& jacobian);
  // Forms the reduced system of I - gamma J for the last Jacobian.
  void form(double gamma);
  // Factorises what form() left; false when the matrix is singular (or not finite).
  bool factorise();
  // b := (I - gamma J)^-1 b, for the J and gamma of the last form().
  void solve(double* b) const;

  int reduced_size() const { return static_cast<int>(rest_.size()); }

 private:
  int n_;
  std::vector<KinematicPair> pairs_;
  std::vector<char> in_pair_;         // per state: a pair's position or rate
  std::vector<char> position_;        // per state: a pair's position
  std::vector<int> rest_, alone_;     // the states of S, and those solved alone
  std::vector<int> place_;            // per state: its index in rest_, or -1
  double gamma_ = 0.0;
  Eigen::MatrixXd jacobian_rest_;     // J_WW
  Eigen::MatrixXd jacobian_positions_;  // J_WQ, one column per pair
  Eigen::VectorXd jacobian_alone_;    // J_zz
  std::vector<int> rate_place_;       // per pair: its rate's index in rest_
  Eigen::MatrixXd reduced_;           // S
  Eigen::MatrixXd coupling_;          // gamma J_WQ
  Eigen::VectorXd alone_diagonal_;    // 1 - gamma J_zz
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  mutable Eigen::VectorXd work_, solved_;
};

}  // namespace truckopt
