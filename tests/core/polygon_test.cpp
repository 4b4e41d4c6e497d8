// Tests for core/polygon: clipping against analytic areas.
#include "core/polygon.h"

#include <gtest/gtest.h>

namespace penumbra {

TEST(Polygon, SquareArea) {
  Polygon2 sq{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_FLOAT_EQ(signedArea(sq), 4.0f);
}

TEST(Polygon, OverlapOfTwoSquares) {
  Polygon2 a{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  Polygon2 b{{1, 1}, {3, 1}, {3, 3}, {1, 3}};
  EXPECT_NEAR(signedArea(clipConvex(a, b)), 1.0f, 1e-6f);
  Polygon2 far{{5, 5}, {6, 5}, {6, 6}, {5, 6}};
  EXPECT_EQ(clipConvex(a, far).size(), 0u);
}

TEST(Polygon, RotatedSquareInsideSquare) {
  // A diamond of half-diagonal 1 centred in a 2x2 square: area 2.
  Polygon2 sq{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  Polygon2 diamond{{0, -1}, {1, 0}, {0, 1}, {-1, 0}};
  EXPECT_NEAR(signedArea(clipConvex(diamond, sq)), 2.0f, 1e-6f);
}

TEST(Polygon, HalfSpaceClip) {
  Polygon3 sq{{-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}};
  Polygon3 half = clipToHalfSpace(sq, {1, 0, 0}, 0.5f);
  ASSERT_EQ(half.size(), 4u);
  for (auto& p : half) EXPECT_GE(p.x, 0.5f - 1e-6f);
}

}  // namespace penumbra
