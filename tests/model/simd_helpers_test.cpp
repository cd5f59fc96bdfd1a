// The 8-lane helpers of fdm_node/model/src/simd_clones.hpp: lane_sums8 (the 8 x 8 transpose-add) against
// the sums it replaces, any_lane_not_negative against a per-lane test.
#include "simd_clones.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace helix::model {
namespace {

// Lane l of vector q holds (q + 1) 2^l: every lane sum is (q + 1) 255, exact in any order of the additions,
// and a lane dropped, counted twice or taken from another vector changes it.
TEST(LaneSums, EachOutputIsTheSumOfItsOwnVectorsLanes) {
  alignas(64) double data[8][8];
  for (int q = 0; q < 8; ++q) {
    for (int l = 0; l < 8; ++l) data[q][l] = (q + 1) * std::ldexp(1.0, l);
  }
  alignas(64) double out[8];
  lane_sums8(reinterpret_cast<const Lanes*>(&data[0][0]), out);
  for (int q = 0; q < 8; ++q) EXPECT_EQ(out[q], (q + 1) * 255.0) << "vector " << q;
}

// General values: the pairwise order agrees with a long double sum to a few units in the last place.
TEST(LaneSums, AgreesWithAnExtendedPrecisionSum) {
  alignas(64) double data[8][8];
  for (int q = 0; q < 8; ++q) {
    for (int l = 0; l < 8; ++l) data[q][l] = std::sin(1.7 * q + 0.37 * l + 0.1) * std::exp(0.3 * l);
  }
  alignas(64) double out[8];
  lane_sums8(reinterpret_cast<const Lanes*>(&data[0][0]), out);
  for (int q = 0; q < 8; ++q) {
    long double sum = 0.0L, magnitude = 0.0L;
    for (int l = 0; l < 8; ++l) sum += data[q][l], magnitude += std::abs(data[q][l]);
    // 3 levels of pairwise additions: error below 3 eps times the sum of magnitudes.
    EXPECT_NEAR(out[q], static_cast<double>(sum), 3.0 * 2.3e-16 * static_cast<double>(magnitude)) << "vector " << q;
  }
}

// The rotor's small-AoA shortcut rests on this test: a vector whose lanes are all < 0 (inside the range)
// gives false; one lane at 0, above 0, or a positive NaN, in any position, gives true.
TEST(AnyLaneNotNegative, FindsTheOneLaneThatIsNotNegative) {
  alignas(64) double v[8];
  for (int l = 0; l < 8; ++l) v[l] = -0.1 - l;
  EXPECT_FALSE(any_lane_not_negative(v));
  for (double probe : {0.0, 1e-300, 0.5, std::numeric_limits<double>::infinity(),
                       std::numeric_limits<double>::quiet_NaN()}) {
    for (int l = 0; l < 8; ++l) {
      const double keep = v[l];
      v[l] = probe;
      EXPECT_TRUE(any_lane_not_negative(v)) << "lane " << l << " = " << probe;
      v[l] = keep;
    }
  }
  v[3] = -std::numeric_limits<double>::denorm_min();  // tiny but negative: still inside
  EXPECT_FALSE(any_lane_not_negative(v));
}

}  // namespace
}  // namespace helix::model
