// The compiled vector operations against SUNDIALS' own, bit for bit
// (model/integrators/serial_vector_ops.cpp).
#include "integrators/serial_vector_ops.hpp"

#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace truckopt {
namespace {

constexpr int kLength = 54;

struct Vectors {
  SUNContext context = nullptr;
  std::vector<N_Vector> theirs, ours;  // the same values in each pair
  Vectors() {
    SUNContext_Create(nullptr, &context);
    for (int k = 0; k < 3; ++k) {
      theirs.push_back(N_VNew_Serial(kLength, context));
      ours.push_back(N_VNew_Serial(kLength, context));
      use_compiled_vector_ops(ours.back());
    }
  }
  ~Vectors() {
    for (N_Vector v : theirs) N_VDestroy(v);
    for (N_Vector v : ours) N_VDestroy(v);
    SUNContext_Free(&context);
  }
  void fill(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0), e(-30.0, 30.0);
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < kLength; ++i) {
        const double value = u(rng) * std::pow(10.0, e(rng) / 3.0);
        NV_Ith_S(theirs[k], i) = NV_Ith_S(ours[k], i) = value;
      }
  }
  bool same(int k) const {
    return std::memcmp(NV_DATA_S(theirs[k]), NV_DATA_S(ours[k]), kLength * sizeof(double)) == 0;
  }
};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(SerialVectorOps, LinearSumsAreSundialsBitForBit) {
  Vectors v;
  const std::vector<double> coefficients = {1.0, -1.0, 0.0, 2.5, -2.5, 0.3, 1e-7, -4.0 / 3.0};
  // (x, y, z) as vector indices: distinct, and z aliasing x or y (CVODE's axpy cases).
  const int layouts[][3] = {{0, 1, 2}, {0, 1, 1}, {0, 1, 0}, {0, 0, 2}, {0, 0, 0}};
  unsigned seed = 1;
  for (double a : coefficients)
    for (double b : coefficients)
      for (const auto& l : layouts) {
        v.fill(seed++);
        N_VLinearSum_Serial(a, v.theirs[l[0]], b, v.theirs[l[1]], v.theirs[l[2]]);
        N_VLinearSum(a, v.ours[l[0]], b, v.ours[l[1]], v.ours[l[2]]);
        EXPECT_TRUE(v.same(l[2])) << "a " << a << ", b " << b << ", z = " << l[2];
      }
}

TEST(SerialVectorOps, ScalingAndElementwiseOperationsAreSundialsBitForBit) {
  Vectors v;
  for (double c : {1.0, -1.0, 0.0, 0.75, -3e5}) {
    v.fill(100);
    N_VScale_Serial(c, v.theirs[0], v.theirs[1]);
    N_VScale(c, v.ours[0], v.ours[1]);
    EXPECT_TRUE(v.same(1)) << c;
    N_VScale_Serial(c, v.theirs[2], v.theirs[2]);  // in place
    N_VScale(c, v.ours[2], v.ours[2]);
    EXPECT_TRUE(v.same(2)) << c;
    N_VConst_Serial(c, v.theirs[0]);
    N_VConst(c, v.ours[0]);
    EXPECT_TRUE(v.same(0)) << c;
  }
  v.fill(101);
  N_VAbs_Serial(v.theirs[0], v.theirs[1]);
  N_VAbs(v.ours[0], v.ours[1]);
  EXPECT_TRUE(v.same(1));
  N_VInv_Serial(v.theirs[0], v.theirs[2]);
  N_VInv(v.ours[0], v.ours[2]);
  EXPECT_TRUE(v.same(2));
}

TEST(SerialVectorOps, NormsAreSundialsBitForBit) {
  Vectors v;
  for (unsigned seed = 200; seed < 220; ++seed) {
    v.fill(seed);
    EXPECT_TRUE(same_bits(N_VWSqrSumLocal_Serial(v.theirs[0], v.theirs[1]), N_VWSqrSumLocal(v.ours[0], v.ours[1])));
    EXPECT_TRUE(same_bits(N_VWrmsNorm_Serial(v.theirs[0], v.theirs[1]), N_VWrmsNorm(v.ours[0], v.ours[1])));
  }
  N_VConst_Serial(0.0, v.theirs[0]);
  N_VConst(0.0, v.ours[0]);
  EXPECT_EQ(N_VWrmsNorm(v.ours[0], v.ours[1]), 0.0);
}

TEST(SerialVectorOps, ClonesCarryTheOperations) {
  Vectors v;
  N_Vector clone = N_VClone(v.ours[0]);
  EXPECT_EQ(clone->ops->nvlinearsum, v.ours[0]->ops->nvlinearsum);
  EXPECT_NE(clone->ops->nvlinearsum, v.theirs[0]->ops->nvlinearsum);
  N_VDestroy(clone);
}

}  // namespace
}  // namespace truckopt
