// Inputs the fuzz targets (fuzz/) found or that guard what they check, replayed as plain
// tests: each must be refused with an InputError or loaded consistently, never crash.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "gvdx/common/error.h"
#include "gvdx/io/cli_parse.h"
#include "gvdx/io/config.h"
#include "gvdx/io/map_io.h"
#include "gvdx/sim/simulation.h"

namespace gvdx {
namespace {

TEST(FuzzRegression, StartParserRefusesWhatIsNotThreeFiniteNumbers) {
  for (const char* bad :
       {"", ",", "1,2,3,4", "1,,2", "nan,1,2", "1e400,0,0", "inf,1", " ", "1,2,", "0x", "1;2;3"})
    EXPECT_THROW(parseNumbers(bad, 3, "--start", true), InputError) << bad;
  EXPECT_EQ(parseNumbers("1,2", 3, "--start", true), (std::vector<double>{1, 2, 0}));
}

}  // namespace
}  // namespace gvdx
