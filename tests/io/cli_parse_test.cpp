// formatDouble / formatNumbers: the text printed into command lines (soak rerun lines, floorplan
// starts) reads back through the command-line parser as exactly the same double.

#include "gvdx/io/cli_parse.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace gvdx {
namespace {

TEST(FormatNumbers, ReadBackBitForBitThroughTheStartParser) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> yaw(-M_PI, M_PI), coord(-500.0, 500.0);
  for (int i = 0; i < 10000; ++i) {
    const double x = coord(rng), y = std::ldexp(coord(rng), -30), a = yaw(rng);
    const std::vector<double> back = parseNumbers(formatNumbers({x, y, a}), 3, "--start");
    ASSERT_EQ(back, (std::vector<double>{x, y, a})) << formatDouble(a);
  }
}

TEST(FormatDouble, IsShortAndKeepsWholeNumbersFloats) {
  EXPECT_EQ(formatDouble(0.1), "0.1");
  EXPECT_EQ(formatDouble(2.0), "2.0");
  EXPECT_EQ(formatDouble(-0.0), "-0.0");
  EXPECT_EQ(formatDouble(1e300), "1e+300");
  EXPECT_EQ(formatDouble(1200.0 / 3.0 + 4.0 / 6.0), "400.6666666666667");
}

}  // namespace
}  // namespace gvdx
