#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "gvdx/common/error.h"
#include "gvdx/io/map_io.h"
#include "gvdx/viz/chart.h"
#include "gvdx/viz/image.h"
#include "gvdx/viz/png.h"
#include "gvdx/viz/svg.h"
#include "gvdx/viz/svg_render.h"

namespace gvdx {
namespace {

int countPixels(const Image& img, Rgb c) {
  int n = 0;
  for (int y = 0; y < img.height(); ++y) {
    for (int x = 0; x < img.width(); ++x) n += img.at(x, y) == c;
  }
  return n;
}
// Pixels within tol of c in every channel (the renderer anti-aliases edges).
int countNear(const Image& img, Rgb c, int tol = 8) {
  int n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const Rgb p = img.at(x, y);
      n += std::abs(p.r - c.r) <= tol && std::abs(p.g - c.g) <= tol && std::abs(p.b - c.b) <= tol;
    }
  return n;
}
// Pixels that differ between two images of one size, inside the box [x0, x1) x [y0, y1).
int differingPixels(const Image& a, const Image& b, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) n += !(a.at(x, y) == b.at(x, y));
  return n;
}
int countSubstr(const std::string& s, const std::string& sub) {
  int n = 0;
  for (auto p = s.find(sub); p != std::string::npos; p = s.find(sub, p + 1)) ++n;
  return n;
}

TEST(Png, EncodeDecodeRoundTripsPixels) {
  Image img(7, 5, colors::kWhite);
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 7; ++x) img.set(x, y, {std::uint8_t(x * 30), std::uint8_t(y * 50), 77});
  }
  const auto bytes = encodePng(img);
  ASSERT_GT(bytes.size(), 8u);

  png_image decoded{};
  decoded.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_memory(&decoded, bytes.data(), bytes.size()));
  EXPECT_EQ(decoded.width, 7u);
  EXPECT_EQ(decoded.height, 5u);
  decoded.format = PNG_FORMAT_RGB;
  std::vector<std::uint8_t> px(PNG_IMAGE_SIZE(decoded));
  ASSERT_TRUE(png_image_finish_read(&decoded, nullptr, px.data(), 0, nullptr));
  EXPECT_EQ(px, img.data());

  // The map loader's own decoder agrees.
  auto again = decodeMapImage(bytes, "memory");
  EXPECT_EQ(again.channels, 3);
  EXPECT_EQ(again.samples, img.data());
}

TEST(Png, WriteFileAndFailToWrite) {
  auto dir = std::filesystem::path(::testing::TempDir()) / "gvdx_viz_png";
  std::filesystem::create_directories(dir);
  Image img(3, 3, colors::kRed);
  writePng(img, (dir / "a.png").string());
  EXPECT_EQ(readMapImage((dir / "a.png").string()).samples, img.data());
  try {
    writePng(img, (dir / "missing" / "b.png").string());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("b.png"), std::string::npos);
  }
  EXPECT_THROW(encodePng(Image()), std::runtime_error);
}

TEST(Image, Primitives) {
  Image img(20, 10, colors::kWhite);
  img.line({0.5, 2.5}, {19.5, 2.5}, colors::kBlack);
  for (int x = 0; x < 20; ++x) EXPECT_EQ(img.at(x, 2), colors::kBlack) << x;
  EXPECT_EQ(countPixels(img, colors::kBlack), 20);

  img.fill(colors::kWhite);
  img.line({2, 5}, {18, 5}, colors::kBlack, 3.0);  // rows 4, 5 and 6 (centres within 1.5)
  EXPECT_EQ(img.at(10, 4), colors::kBlack);
  EXPECT_EQ(img.at(10, 6), colors::kBlack);
  EXPECT_EQ(img.at(10, 8), colors::kWhite);

  Image d(41, 41, colors::kWhite);
  d.disc({20.5, 20.5}, 10, colors::kBlue);
  EXPECT_NEAR(countPixels(d, colors::kBlue), M_PI * 100, 20);
  d.fill(colors::kWhite);
  d.circle({20.5, 20.5}, 10, colors::kRed);
  EXPECT_EQ(d.at(20, 20), colors::kWhite);
  EXPECT_EQ(d.at(30, 20), colors::kRed);
  EXPECT_NEAR(countPixels(d, colors::kRed), 2 * M_PI * 10, 12);

  Image p(10, 10);
  p.polyline({{0.5, 0.5}, {9.5, 0.5}, {9.5, 9.5}}, colors::kGreen);
  EXPECT_EQ(p.at(5, 0), colors::kGreen);
  EXPECT_EQ(p.at(9, 5), colors::kGreen);
  EXPECT_EQ(p.at(5, 5), colors::kWhite);

  p.fillRect(-5, -5, 2, 2, colors::kRed);  // clipped
  EXPECT_EQ(countPixels(p, colors::kRed), 4);
  p.set(-1, 3, colors::kRed);
  p.set(10, 3, colors::kRed);
  EXPECT_EQ(countPixels(p, colors::kRed), 4);
  p.blend(5, 5, colors::kBlack, 0.5);
  EXPECT_EQ(p.at(5, 5), (Rgb{128, 128, 128}));
}

TEST(Image, FarAwayAndNonFiniteCoordinatesAreSafe) {
  Image img(16, 16, colors::kWhite);
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  img.line({-1e15, 8.5}, {1e15, 8.5}, colors::kBlack);  // clipped, not 1e15 steps
  EXPECT_EQ(countPixels(img, colors::kBlack), 16);
  img.line({-1e15, -1e15}, {1e15, 1e15}, colors::kBlack, 5);
  img.line({nan, 0}, {3, 3}, colors::kRed);
  img.line({0, 0}, {inf, 3}, colors::kRed);
  img.disc({nan, 1}, 3, colors::kRed);
  img.disc({1, 1}, inf, colors::kRed);
  img.circle({8, 8}, 1e12, colors::kRed);  // far outside: nothing on screen
  img.polyline({{0, 0}, {nan, nan}, {5, 5}}, colors::kBlack);
  EXPECT_EQ(countPixels(img, colors::kRed), 0);
  img.disc({1e300, -1e300}, 1e300, colors::kRed);
  img.circle({-1e300, 1e300}, 5, colors::kRed);
  img.line({1e308, -1e308}, {-1e308, 1e308}, colors::kRed, 3);
  img.disc({5, 5}, 2, colors::kRed);  // and the image still draws
  EXPECT_GT(countPixels(img, colors::kRed), 0);
  img.fill(colors::kWhite);
  EXPECT_EQ(countPixels(img, colors::kRed), 0);
  EXPECT_THROW(Image(-1, 5), std::invalid_argument);
  EXPECT_THROW(Image(1 << 20, 1 << 20), std::invalid_argument);
}

TEST(MapCanvas, WorldToPixelMapping) {
  GridGeometry g(10, 5, 0.5, {-1.0, 2.0});
  MapCanvas canvas(g, 4);
  EXPECT_EQ(canvas.image().width(), 40);
  EXPECT_EQ(canvas.image().height(), 20);
  auto near = [](Point2 a, Point2 b) { return distance(a, b) < 1e-9; };
  EXPECT_TRUE(near(canvas.toPixel({-1.0, 2.0}), {0, 20}));  // origin: bottom-left corner
  EXPECT_TRUE(near(canvas.toPixel({4.0, 4.5}), {40, 0}));   // far corner: top-right
  EXPECT_TRUE(near(canvas.toPixel(g.centerOf({0, 0})), {2, 18}));
  EXPECT_TRUE(near(canvas.toWorld(canvas.toPixel({1.3, 3.7})), {1.3, 3.7}));
  EXPECT_DOUBLE_EQ(canvas.pixelsPerMetre(), 8.0);

  OccupancyGrid grid(g, kFree);
  grid.at({0, 0}) = kOccupied;
  grid.at({9, 4}) = kUnknown;
  MapCanvas m(grid, 2);
  EXPECT_EQ(m.image().at(0, 9), colors::kBlack);  // cell (0,0): bottom-left
  EXPECT_EQ(m.image().at(1, 8), colors::kBlack);
  EXPECT_EQ(m.image().at(19, 0), colors::kUnknown);  // cell (9,4): top-right
  EXPECT_EQ(m.image().at(10, 5), colors::kWhite);

  m.marker(g.centerOf({5, 2}), 0.8, colors::kRed);
  EXPECT_EQ(m.image().at(10, 5), colors::kRed);
  m.fillCell({3, 1}, colors::kGreen);
  EXPECT_EQ(m.image().at(6, 6), colors::kGreen);
  EXPECT_EQ(m.image().at(7, 7), colors::kGreen);
  m.line(g.centerOf({0, 2}), g.centerOf({9, 2}), colors::kBlue);
  EXPECT_EQ(m.image().at(15, 5), colors::kBlue);
  m.pose({0.0, 3.0, 0.0}, 1.0, colors::kPurple);
  m.circle({1.5, 3.0}, 1.0, colors::kOrange);
  m.disc({1.5, 3.0}, 0.2, colors::kCyan);
  EXPECT_GT(countPixels(m.image(), colors::kOrange), 5);
  EXPECT_THROW(MapCanvas(g, 0), std::invalid_argument);
  // A grid of another geometry far away draws nothing and does not overflow.
  OccupancyGrid far(GridGeometry(3, 3, 1e290, {1e300, -1e300}), kOccupied);
  Image before = m.image();
  m.drawMap(far);
  EXPECT_EQ(m.image(), before);
}

TEST(MapCanvas, CellColours) {
  EXPECT_EQ(cellColor(kFree), colors::kWhite);
  EXPECT_EQ(cellColor(kOccupied), colors::kBlack);
  EXPECT_EQ(cellColor(kUnknown), colors::kUnknown);
  EXPECT_EQ(cellColor(50), (Rgb{127, 127, 127}));
}

TEST(Svg, ContainsTheElements) {
  SvgDocument doc(200, 100);
  SvgStyle red;
  red.stroke = "#ff0000";
  doc.polyline({{0, 0}, {10, 20}, {std::nan(""), 1}, {30, 5.5}}, red);
  doc.circle({5, 5}, 3);
  SvgStyle filled;
  filled.fill = svgColor({1, 2, 255});
  doc.rect(1, 2, 3, 4, filled);
  doc.line({0, 0}, {1, 1});
  doc.text({10, 10}, "a < b & \"c\"", 12, "middle");
  const std::string s = doc.str();
  EXPECT_EQ(s.rfind("<?xml", 0), 0u);
  EXPECT_NE(s.find("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"200\" height=\"100\""),
            std::string::npos);
  EXPECT_NE(s.find("<polyline points=\"0,0 10,20 30,5.5\""), std::string::npos);
  EXPECT_NE(s.find("stroke=\"#ff0000\""), std::string::npos);
  EXPECT_NE(s.find("<circle cx=\"5\" cy=\"5\" r=\"3\""), std::string::npos);
  EXPECT_NE(s.find("<rect x=\"1\" y=\"2\" width=\"3\" height=\"4\""), std::string::npos);
  EXPECT_NE(s.find("fill=\"#0102ff\""), std::string::npos);
  EXPECT_NE(s.find("<line x1=\"0\""), std::string::npos);
  EXPECT_NE(s.find(">a &lt; b &amp; &quot;c&quot;</text>"), std::string::npos);
  EXPECT_NE(s.find("text-anchor=\"middle\""), std::string::npos);
  EXPECT_EQ(s.substr(s.size() - 7), "</svg>\n");
  EXPECT_THROW(doc.write("/nonexistent-dir/x.svg"), InputError);
}

TEST(Chart, NiceTicks) {
  EXPECT_EQ(niceTicks(0, 1, 5), (std::vector<double>{0, 0.2, 0.4, 0.6000000000000001, 0.8, 1}));
  auto t = niceTicks(3, 97, 6);
  ASSERT_GE(t.size(), 4u);
  EXPECT_DOUBLE_EQ(t[1] - t[0], 20);
  EXPECT_TRUE(niceTicks(1, 1).empty());
  EXPECT_TRUE(niceTicks(0, std::nan("")).empty());
  EXPECT_LE(niceTicks(-1e300, 1e300).size(), 30u);
}

TEST(Chart, LineChartSvgAndPng) {
  std::vector<ChartSeries> series = {
      {"gvd", {{0, 0}, {10, 0.5}, {20, 0.9}, {30, 1.0}}, std::nullopt},
      {"nearest", {{0, 0}, {10, 0.3}, {25, 0.8}, {40, 0.99}}, colors::kRed},
  };
  ChartOptions o;
  o.title = "Coverage";
  o.x_label = "time [s]";
  o.y_label = "coverage";
  const std::string svg = lineChartSvg(series, o);
  EXPECT_EQ(countSubstr(svg, "<polyline"), 2);
  EXPECT_NE(svg.find(">Coverage</text>"), std::string::npos);
  EXPECT_NE(svg.find(">gvd</text>"), std::string::npos);
  EXPECT_NE(svg.find(">nearest</text>"), std::string::npos);
  EXPECT_NE(svg.find(">time [s]</text>"), std::string::npos);
  EXPECT_NE(svg.find(">0.4</text>"), std::string::npos);  // a y tick
  EXPECT_NE(svg.find(">40</text>"), std::string::npos);   // an x tick
  EXPECT_NE(svg.find(svgColor(colors::kRed)), std::string::npos);

  // The PNG is the SVG rendered by librsvg: its size, the series' colours, text in real fonts.
  const Image img = renderSvg(svg);
  EXPECT_EQ(img.width(), 640);
  EXPECT_EQ(img.height(), 400);
  EXPECT_GT(countNear(img, colors::kRed), 50);
  EXPECT_GT(countNear(img, colors::palette(0)), 50);
  EXPECT_LT(countPixels(img, colors::kWhite), 640 * 400 * 98 / 100);  // not blank
  EXPECT_FALSE(encodePng(img).empty());
  // The text is drawn: another x label changes the pixels under it (and only there, bar the
  // label's own width), a lower-case series name differs from its upper-case spelling.
  ChartOptions relabelled = o;
  relabelled.x_label = "time [min]";
  const Image other = renderSvg(lineChartSvg(series, relabelled));
  EXPECT_GT(differingPixels(img, other, 0, 370, 640, 400), 20);
  EXPECT_EQ(differingPixels(img, other, 0, 0, 640, 340), 0);
  std::vector<ChartSeries> upper = series;
  upper[0].name = "GVD";
  EXPECT_GT(differingPixels(img, renderSvg(lineChartSvg(upper, o)), 0, 0, 640, 400), 10);

  // Degenerate data still gives a picture.
  EXPECT_NO_THROW(renderSvg(lineChartSvg({}, {})));
  EXPECT_NO_THROW(lineChartSvg({{"flat", {{1, 5}, {1, 5}}, std::nullopt}}));
  EXPECT_NO_THROW(renderSvg(lineChartSvg({{"nan", {{std::nan(""), 1}}, std::nullopt}})));
}

TEST(SvgRender, RejectsWhatItCannotRender) {
  EXPECT_THROW(renderSvg("not svg"), std::runtime_error);
  EXPECT_THROW(renderSvg("<svg xmlns=\"http://www.w3.org/2000/svg\"></svg>"), std::runtime_error);
  const std::string dir = ::testing::TempDir() + "/gvdx_chart_files";
  std::filesystem::create_directories(dir);
  writeSvgAndPng(SvgDocument(50, 30).str(), dir + "/c");
  EXPECT_TRUE(std::filesystem::exists(dir + "/c.svg"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/c.png"));
  EXPECT_THROW(writeSvgAndPng(SvgDocument(50, 30).str(), dir + "/missing/c"), InputError);
}

TEST(Chart, BarChart) {
  BarChartData d;
  d.categories = {"env1", "env2", "env3"};
  d.series = {{"gvd", {10, 20, 30}, std::nullopt}, {"nearest", {12, 25, -5}, std::nullopt}};
  ChartOptions o;
  o.title = "Time";
  const std::string svg = barChartSvg(d, o);
  // 6 bars + background + legend box.
  EXPECT_EQ(countSubstr(svg, "<rect"), 8);
  EXPECT_NE(svg.find(">env2</text>"), std::string::npos);
  EXPECT_GT(countNear(renderSvg(svg), colors::palette(1)), 100);
}

TEST(Chart, LogScaleBarsSpanDecades) {
  BarChartData d;
  d.categories = {"a", "b"};
  d.series = {{"fast", {0.3, 0.5}, std::nullopt}, {"slow", {600, -1}, std::nullopt}};
  ChartOptions o;
  o.y_log = true;
  const std::string svg = barChartSvg(d, o);
  // Decade ticks from 0.1 to 1000; the non-positive value is not drawn (3 bars + 2 boxes).
  for (const char* tick : {">0.1</text>", ">1</text>", ">10</text>", ">1000</text>"})
    EXPECT_NE(svg.find(tick), std::string::npos) << tick;
  EXPECT_EQ(svg.find(">10000</text>"), std::string::npos);
  EXPECT_EQ(countSubstr(svg, "<rect"), 5);
  // On a log axis the small values still get visible bars.
  EXPECT_GT(countNear(renderSvg(svg), colors::palette(0)), 100);
  o.y_max = 1e5;  // headroom, in values
  EXPECT_NE(barChartSvg(d, o).find(">100000</text>"), std::string::npos);
}

}  // namespace
}  // namespace gvdx
