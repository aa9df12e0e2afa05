// The compiled vector operations against SUNDIALS' own, bit for bit
// (model/integrators/serial_vector_ops.cpp).
#include "integrators/serial_vector_ops.hpp"

#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace truckopt {
namespace {

// Three pairs of vectors, SUNDIALS' and ours, holding the same values.
struct Vectors {
  int n;
  SUNContext context = nullptr;
  std::vector<N_Vector> theirs, ours;
  explicit Vectors(int length) : n(length) {
    SUNContext_Create(nullptr, &context);
    for (int k = 0; k < 3; ++k) {
      theirs.push_back(N_VNew_Serial(n, context));
      ours.push_back(N_VNew_Serial(n, context));
      use_compiled_vector_ops(ours.back());
    }
  }
  ~Vectors() {
    for (N_Vector v : theirs) N_VDestroy(v);
    for (N_Vector v : ours) N_VDestroy(v);
    SUNContext_Free(&context);
  }
  // Random magnitudes over 20 decades; with `special`, each vector also holds its own
  // signed zeros, infinities, a NaN and a subnormal, at elements no other vector uses for
  // them (which of two NaNs survives an operation is not specified).
  void fill(unsigned seed, bool special) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0), e(-30.0, 30.0);
    const double inf = std::numeric_limits<double>::infinity();
    const double values[] = {0.0, -0.0, inf, -inf, std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::denorm_min() * 7};
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < n; ++i) {
        double value = u(rng) * std::pow(10.0, e(rng) / 3.0);
        if (special && i / 6 == k) value = values[i % 6];
        NV_Ith_S(theirs[k], i) = NV_Ith_S(ours[k], i) = value;
      }
  }
  bool same(int k) const {
    return std::memcmp(NV_DATA_S(theirs[k]), NV_DATA_S(ours[k]), static_cast<std::size_t>(n) * sizeof(double)) == 0;
  }
};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

const int kLengths[] = {1, 7, 53, 54};

TEST(SerialVectorOps, LinearSumsAreSundialsBitForBit) {
  const std::vector<double> coefficients = {1.0, -1.0, 0.0, -0.0, 2.5, -2.5, 0.3, 1e-7, -4.0 / 3.0};
  // (x, y, z) as vector indices: distinct, and z aliasing x or y (CVODE's axpy cases).
  const int layouts[][3] = {{0, 1, 2}, {0, 1, 1}, {0, 1, 0}, {0, 0, 2}, {0, 0, 0}};
  for (int n : kLengths) {
    Vectors v(n);
    unsigned seed = 1;
    for (bool special : {false, true})
      for (double a : coefficients)
        for (double b : coefficients)
          for (const auto& l : layouts) {
            v.fill(seed++, special);
            N_VLinearSum_Serial(a, v.theirs[l[0]], b, v.theirs[l[1]], v.theirs[l[2]]);
            N_VLinearSum(a, v.ours[l[0]], b, v.ours[l[1]], v.ours[l[2]]);
            EXPECT_TRUE(v.same(l[2])) << "n " << n << ", a " << a << ", b " << b << ", z = " << l[2]
                                      << (special ? ", special values" : "");
          }
  }
}

TEST(SerialVectorOps, ScalingAndElementwiseOperationsAreSundialsBitForBit) {
  for (int n : kLengths) {
    Vectors v(n);
    for (bool special : {false, true}) {
      for (double c : {1.0, -1.0, 0.0, 0.75, -3e5}) {
        v.fill(100, special);
        N_VScale_Serial(c, v.theirs[0], v.theirs[1]);
        N_VScale(c, v.ours[0], v.ours[1]);
        EXPECT_TRUE(v.same(1)) << "n " << n << ", c " << c;
        N_VScale_Serial(c, v.theirs[2], v.theirs[2]);  // in place
        N_VScale(c, v.ours[2], v.ours[2]);
        EXPECT_TRUE(v.same(2)) << "n " << n << ", c " << c << " in place";
        N_VConst_Serial(c, v.theirs[0]);
        N_VConst(c, v.ours[0]);
        EXPECT_TRUE(v.same(0)) << "n " << n << ", c " << c;
      }
      v.fill(101, special);
      N_VAbs_Serial(v.theirs[0], v.theirs[1]);
      N_VAbs(v.ours[0], v.ours[1]);
      EXPECT_TRUE(v.same(1)) << "n " << n;
      N_VInv_Serial(v.theirs[0], v.theirs[2]);
      N_VInv(v.ours[0], v.ours[2]);
      EXPECT_TRUE(v.same(2)) << "n " << n;
    }
  }
}

TEST(SerialVectorOps, NormsAreSundialsBitForBit) {
  for (int n : kLengths) {
    Vectors v(n);
    auto compare = [&](const char* what) {
      const double theirs_sum = N_VWSqrSumLocal_Serial(v.theirs[0], v.theirs[1]);
      const double ours_sum = N_VWSqrSumLocal(v.ours[0], v.ours[1]);
      EXPECT_TRUE(same_bits(theirs_sum, ours_sum)) << what << ", n " << n << ": " << theirs_sum << " against " << ours_sum;
      const double theirs_norm = N_VWrmsNorm_Serial(v.theirs[0], v.theirs[1]);
      const double ours_norm = N_VWrmsNorm(v.ours[0], v.ours[1]);
      EXPECT_TRUE(same_bits(theirs_norm, ours_norm)) << what << ", n " << n << ": " << theirs_norm << " against " << ours_norm;
    };
    for (unsigned seed = 200; seed < 220; ++seed) {
      v.fill(seed, false);
      compare("random");
    }
    N_VConst_Serial(0.0, v.theirs[0]);
    N_VConst(0.0, v.ours[0]);
    compare("zero");
  }
}

TEST(SerialVectorOps, ClonesCarryEveryOperation) {
  Vectors v(4);
  N_Vector clone = N_VClone(v.ours[0]);
  const N_Vector_Ops a = clone->ops, ours = v.ours[0]->ops, theirs = v.theirs[0]->ops;
  EXPECT_EQ(a->nvlinearsum, ours->nvlinearsum);
  EXPECT_EQ(a->nvscale, ours->nvscale);
  EXPECT_EQ(a->nvconst, ours->nvconst);
  EXPECT_EQ(a->nvabs, ours->nvabs);
  EXPECT_EQ(a->nvinv, ours->nvinv);
  EXPECT_EQ(a->nvwsqrsumlocal, ours->nvwsqrsumlocal);
  EXPECT_EQ(a->nvwrmsnorm, ours->nvwrmsnorm);
  EXPECT_NE(ours->nvlinearsum, theirs->nvlinearsum);
  EXPECT_NE(ours->nvwrmsnorm, theirs->nvwrmsnorm);
  N_VDestroy(clone);
}

}  // namespace
}  // namespace truckopt
