// Tests of model/contact/hertz_functions.cpp: the table the build wrote holds the very
// doubles the computation gives, and its nodes solve Hertz's ratio equation.
#include "contact/hertz_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace truckopt {
namespace {

TEST(HertzTable, TheBuildsTableIsTheComputationBitForBit) {
  const HertzNodes computed = compute_hertz_nodes();
  for (int i = 0; i < HertzNodes::kCount; ++i)
    for (const auto& [built, fresh] : {std::pair{&kHertzNodes.value[i], &computed.value[i]},
                                        std::pair{&kHertzNodes.slope[i], &computed.slope[i]}}) {
      ASSERT_EQ(std::memcmp(built, fresh, sizeof(HertzEllipse)), 0)
          << "node " << i << ": " << built->k << " " << built->f1 << " " << built->f2 << " against " << fresh->k
          << " " << fresh->f1 << " " << fresh->f2;
    }
}

TEST(HertzTable, EachNodeIsTheReferenceEllipseOfItsRatio) {
  const double h = HertzNodes::kMaxLogRatio / (HertzNodes::kCount - 1);
  for (int i = 0; i < HertzNodes::kCount; i += 50) {
    const HertzEllipse reference = solve_hertz_ellipse(std::exp(h * i));
    const HertzEllipse& node = kHertzNodes.value[i];
    EXPECT_NEAR(node.k, reference.k, 1e-12 * reference.k) << i;
    EXPECT_NEAR(node.f1, reference.f1, 1e-12 * reference.f1) << i;
    EXPECT_NEAR(node.f2, reference.f2, 1e-12 * reference.f2) << i;
  }
}

}  // namespace
}  // namespace truckopt
