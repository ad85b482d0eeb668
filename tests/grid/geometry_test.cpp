#include "gvdx/grid/geometry.h"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>

namespace gvdx {
namespace {

TEST(GridGeometry, RejectsNonPositiveOrNonFiniteResolution) {
  EXPECT_THROW(GridGeometry(10, 10, 0.0), std::invalid_argument);
  EXPECT_THROW(GridGeometry(10, 10, -0.1), std::invalid_argument);
  EXPECT_THROW(GridGeometry(10, 10, std::nan("")), std::invalid_argument);
  EXPECT_THROW(GridGeometry(-1, 10, 0.1), std::invalid_argument);
  EXPECT_THROW(GridGeometry(1, 1, 0.1, {std::nan(""), 0}), std::invalid_argument);
}

TEST(GridGeometry, WorldCellRoundTripUsesLowerLeftOrigin) {
  GridGeometry g(20, 10, 0.1, {-1.0, 2.0});
  EXPECT_EQ(g.cellOf({-1.0, 2.0}), (Cell{0, 0}));
  EXPECT_EQ(g.cellOf({-0.95, 2.05}), (Cell{0, 0}));
  EXPECT_EQ(g.cellOf({-1.01, 2.0}), (Cell{-1, 0}));
  EXPECT_EQ(g.cellOf({0.99, 2.99}), (Cell{19, 9}));
  EXPECT_FALSE(g.contains(Point2{1.0, 2.5}));
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) {
      Cell c{x, y};
      EXPECT_EQ(g.cellOf(g.centerOf(c)), c);
      EXPECT_EQ(g.cellAt(g.index(c)), c);
    }
  EXPECT_DOUBLE_EQ(g.widthMetres(), 2.0);
  EXPECT_EQ(g.cellsCeil(0.18), 2);
  EXPECT_EQ(g.cellsCeil(0.2), 2);
}

TEST(GridGeometry, IndexIsRowMajorWithRowZeroFirst) {
  GridGeometry g(7, 3, 1.0);
  EXPECT_EQ(g.index({0, 0}), 0u);
  EXPECT_EQ(g.index({6, 0}), 6u);
  EXPECT_EQ(g.index({0, 1}), 7u);
  EXPECT_EQ(g.cellCount(), 21u);
}

TEST(CellBox, ExtendUniteGrowClip) {
  CellBox b;
  EXPECT_TRUE(b.empty());
  b.extend({3, 4});
  EXPECT_EQ(b, (CellBox{3, 4, 4, 5}));
  b.extend({1, 6});
  EXPECT_EQ(b, (CellBox{1, 4, 4, 7}));
  EXPECT_EQ(b.area(), 9u);
  CellBox other{10, 10, 12, 11};
  b.unite(other);
  EXPECT_EQ(b, (CellBox{1, 4, 12, 11}));
  b.unite(CellBox{});
  EXPECT_EQ(b, (CellBox{1, 4, 12, 11}));
  GridGeometry g(8, 8, 1.0);
  EXPECT_EQ(b.grown(2).clippedTo(g), (CellBox{0, 2, 8, 8}));
  EXPECT_TRUE((CellBox{9, 9, 12, 12}).clippedTo(g).empty());
}

TEST(WrapAngle, MapsIntoHalfOpenPiRange) {
  EXPECT_NEAR(wrapAngle(3 * std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrapAngle(-std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrapAngle(0.5), 0.5, 1e-12);
  EXPECT_NEAR(wrapAngle(-7.0), -7.0 + 2 * std::numbers::pi, 1e-12);
}

}  // namespace
}  // namespace gvdx
