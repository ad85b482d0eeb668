// Replays fuzz/regressions/<target>/ (inputs the fuzz targets found, and the synthetic seeds of
// every image kind, config and argument form) through the fuzz targets' own bodies
// (fuzz/targets.h), as plain tests: under the ASan/UBSan CI pass too. A failing invariant aborts.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../../fuzz/targets.h"

namespace gvdx {
namespace {

namespace fs = std::filesystem;

int replay(const std::string& target, int (*body)(const std::uint8_t*, std::size_t)) {
  const fs::path dir = fs::path(GVDX_SOURCE_DIR) / "fuzz" / "regressions" / target;
  int n = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::ifstream in(entry.path(), std::ios::binary);
    const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), {}};
    SCOPED_TRACE(entry.path().string());
    EXPECT_EQ(body(bytes.data(), bytes.size()), 0);
    ++n;
  }
  return n;
}

TEST(FuzzRegression, MapLoaderInputsLoadOrAreRefused) {
  EXPECT_GT(replay("fuzz_map", fuzz::mapTarget), 10);
}

TEST(FuzzRegression, ConfigInputsLoadAndRoundTripOrAreRefused) {
  EXPECT_GT(replay("fuzz_config", fuzz::configTarget), 3);
}

TEST(FuzzRegression, SetArgumentsApplyAndRoundTripOrAreRefused) {
  EXPECT_GT(replay("fuzz_set", fuzz::setTarget), 3);
}

TEST(FuzzRegression, StartArgumentsParseOrAreRefused) {
  EXPECT_GT(replay("fuzz_start", fuzz::startTarget), 3);
}

TEST(FuzzRegression, StartParserRefusesWhatIsNotThreeFiniteNumbers) {
  for (const char* bad :
       {"", ",", "1,2,3,4", "1,,2", "nan,1,2", "1e400,0,0", "inf,1", " ", "1,2,", "0x", "1;2;3"})
    EXPECT_THROW(parseNumbers(bad, 3, "--start", true), InputError) << bad;
  EXPECT_EQ(parseNumbers("1,2", 3, "--start", true), (std::vector<double>{1, 2, 0}));
}

// The map target's oracle once wrongly demanded trinary values in raw mode and a cell of
// exactly 0 at the default start; raw and scale maps hold any occupancy 0..100, and the start
// must be free by the thresholds the simulator uses (these seeds tripped it).
TEST(FuzzRegression, RawAndScaleModeMapsGiveAFreeDefaultStart) {
  for (const char* mode : {"raw", "scale"}) {
    MapMetadata meta;
    meta.mode = std::string(mode) == "raw" ? MapMode::kRaw : MapMode::kScale;
    MapImage image;
    image.width = 3;
    image.height = 2;
    image.samples = {0, 10, 20, 30, 200, 254};
    const OccupancyGrid grid = mapImageToGrid(image, meta);
    const Pose2 start = largestClearancePose(grid);
    EXPECT_TRUE(grid.isFree(grid.geometry().cellOf(start.position()))) << mode;
  }
}

}  // namespace
}  // namespace gvdx
