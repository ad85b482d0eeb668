#include "gvdx/io/map_io.h"

#include <png.h>
#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "gvdx/common/error.h"
#include "gvdx/io/cli_parse.h"

namespace gvdx {
namespace fs = std::filesystem;

const char* mapModeName(MapMode mode) {
  switch (mode) {
    case MapMode::kTrinary:
      return "trinary";
    case MapMode::kScale:
      return "scale";
    case MapMode::kRaw:
      return "raw";
  }
  return "trinary";
}

namespace {

// Largest side accepted whatever the cell limit, so that sizes always fit an int.
constexpr std::uint64_t kMaxSide = 1u << 30;

[[noreturn]] void fail(const std::string& source, const std::string& problem) {
  throw InputError(source + ": " + problem);
}

std::vector<std::uint8_t> readFileBytes(const std::string& path, std::uint64_t max_bytes,
                                        const char* what) {
  if (path.empty()) fail("(empty path)", std::string("no ") + what + " file given");
  std::error_code ec;
  if (!fs::exists(path, ec)) fail(path, std::string(what) + " file does not exist");
  if (fs::is_directory(path, ec)) fail(path, std::string(what) + " path is a folder, not a file");
  // Devices and pipes could block or never end: only plain files are read.
  if (!fs::is_regular_file(path, ec)) fail(path, std::string(what) + " path is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, std::string("cannot open ") + what + " file for reading");
  in.seekg(0, std::ios::end);
  std::streamoff size = in.tellg();
  if (size < 0) fail(path, std::string("cannot read ") + what + " file");
  if (std::uint64_t(size) > max_bytes) {
    fail(path, std::string(what) + " file is " + std::to_string(size) +
                   " bytes, over the limit of " + std::to_string(max_bytes) + " bytes");
  }
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  in.seekg(0, std::ios::beg);
  if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size)) {
    fail(path, std::string("cannot read ") + what + " file");
  }
  return bytes;
}

void checkSize(std::uint64_t w, std::uint64_t h, const std::string& source,
               const MapLoadLimits& limits) {
  if (w == 0 || h == 0) {
    fail(source, "image has zero size (" + std::to_string(w) + " x " + std::to_string(h) + ")");
  }
  if (w > kMaxSide || h > kMaxSide || w * h > limits.max_cells) {
    fail(source, "image is " + std::to_string(w) + " x " + std::to_string(h) +
                     " pixels, over the limit of " + std::to_string(limits.max_cells) + " cells");
  }
}

// ---------------------------------------------------------------------------------------- PNM

class PnmParser {
 public:
  PnmParser(const std::vector<std::uint8_t>& b, const std::string& source)
      : b_(b), source_(source) {}

  MapImage parse(const MapLoadLimits& limits) {
    const char kind = char(b_[1]);
    const bool ascii = kind == '2' || kind == '3';
    const int channels = (kind == '3' || kind == '6') ? 3 : 1;
    pos_ = 2;
    if (pos_ < b_.size() && !isSpace(b_[pos_]) && b_[pos_] != '#') {
      fail(source_, "bad PNM header: magic number is not followed by white space");
    }
    const std::uint64_t w = headerNumber("width");
    const std::uint64_t h = headerNumber("height");
    const std::uint64_t maxval = headerNumber("maxval");
    if (maxval == 0 || maxval > 65535) {
      fail(source_,
           "bad PNM header: maxval is " + std::to_string(maxval) + ", must be in 1..65535");
    }
    checkSize(w, h, source_, limits);
    if (pos_ >= b_.size() || !isSpace(b_[pos_])) {
      if (pos_ >= b_.size() && w * h > 0) fail(source_, "truncated PNM file: no pixel data");
      fail(source_, "bad PNM header: maxval is not followed by white space");
    }
    ++pos_;  // exactly one white space character before a binary raster

    const std::uint64_t n = w * h * std::uint64_t(channels);
    MapImage img;
    img.width = int(w);
    img.height = int(h);
    img.channels = channels;
    img.has_alpha = false;
    if (!ascii) {
      const std::uint64_t bps = maxval < 256 ? 1 : 2;
      const std::uint64_t have = b_.size() - pos_;
      if (have < n * bps) {
        fail(source_, "truncated PNM file: pixel data has " + std::to_string(have) +
                          " bytes, expected " + std::to_string(n * bps));
      }
      img.samples.resize(std::size_t(n));
      for (std::uint64_t i = 0; i < n; ++i) {
        std::uint32_t v =
            bps == 1 ? b_[pos_ + i] : (std::uint32_t(b_[pos_ + 2 * i]) << 8) | b_[pos_ + 2 * i + 1];
        img.samples[std::size_t(i)] = to8(v, std::uint32_t(maxval), i);
      }
    } else {
      --pos_;
      img.samples.resize(std::size_t(n));
      for (std::uint64_t i = 0; i < n; ++i) {
        skipSpaceAndComments();
        if (pos_ >= b_.size()) {
          fail(source_, "truncated PNM file: found " + std::to_string(i) + " of " +
                            std::to_string(n) + " samples");
        }
        if (!std::isdigit(b_[pos_])) {
          fail(source_, "malformed PNM data: sample " + std::to_string(i) + " is '" + token() +
                            "', not a number");
        }
        std::uint64_t v = digits("sample");
        if (v > maxval) valueTooLarge(v, maxval, i);
        img.samples[std::size_t(i)] = to8(std::uint32_t(v), std::uint32_t(maxval), i);
      }
    }
    return img;
  }

 private:
  static bool isSpace(std::uint8_t c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
  }

  void skipSpaceAndComments() {
    while (pos_ < b_.size()) {
      if (isSpace(b_[pos_])) {
        ++pos_;
      } else if (b_[pos_] == '#') {
        while (pos_ < b_.size() && b_[pos_] != '\n' && b_[pos_] != '\r') ++pos_;
      } else {
        break;
      }
    }
  }

  std::string token() const {
    std::string t;
    for (std::size_t p = pos_; p < b_.size() && !isSpace(b_[p]) && t.size() < 16; ++p) {
      t += std::isprint(b_[p]) ? char(b_[p]) : '?';
    }
    return t;
  }

  std::uint64_t digits(const char* what) {
    std::uint64_t v = 0;
    while (pos_ < b_.size() && std::isdigit(b_[pos_])) {
      v = v * 10 + std::uint64_t(b_[pos_] - '0');
      if (v > 4'000'000'000ull)
        fail(source_, std::string("bad PNM file: ") + what + " is too large");
      ++pos_;
    }
    return v;
  }

  std::uint64_t headerNumber(const char* what) {
    skipSpaceAndComments();
    if (pos_ >= b_.size()) fail(source_, std::string("truncated PNM header: no ") + what);
    if (!std::isdigit(b_[pos_])) {
      fail(source_, std::string("bad PNM header: ") + what + " is '" + token() + "', not a number");
    }
    return digits(what);
  }

  [[noreturn]] void valueTooLarge(std::uint64_t v, std::uint64_t maxval, std::uint64_t i) const {
    fail(source_, "malformed PNM data: sample " + std::to_string(i) + " is " + std::to_string(v) +
                      ", over maxval " + std::to_string(maxval));
  }

  std::uint8_t to8(std::uint32_t v, std::uint32_t maxval, std::uint64_t i) const {
    if (v > maxval) valueTooLarge(v, maxval, i);
    if (maxval == 255) return std::uint8_t(v);
    return std::uint8_t((std::uint64_t(v) * 510 + maxval) / (2 * std::uint64_t(maxval)));
  }

  const std::vector<std::uint8_t>& b_;
  const std::string& source_;
  std::size_t pos_ = 0;
};

// ---------------------------------------------------------------------------------------- PNG
// libpng reports errors by longjmp. The functions that call setjmp hold only trivially
// destructible locals, and all C++ objects live in the caller, so a longjmp never skips a
// destructor.

struct PngJob {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
  std::size_t pos = 0;
  png_structp png = nullptr;
  png_infop info = nullptr;
  std::jmp_buf jump;
  char message[256] = {};
  png_uint_32 width = 0, height = 0;
  int channels = 0;
  bool has_alpha = false;
  std::size_t rowbytes = 0;
  png_bytepp rows = nullptr;
};

extern "C" {
static void pngOnError(png_structp png, png_const_charp msg) {
  auto* job = static_cast<PngJob*>(png_get_error_ptr(png));
  std::snprintf(job->message, sizeof job->message, "%s", msg ? msg : "unknown libpng error");
  std::longjmp(job->jump, 1);
}
static void pngOnWarning(png_structp, png_const_charp) {}
static void pngOnRead(png_structp png, png_bytep out, png_size_t n) {
  auto* job = static_cast<PngJob*>(png_get_io_ptr(png));
  if (n > job->size - job->pos) png_error(png, "unexpected end of file (truncated PNG)");
  std::memcpy(out, job->data + job->pos, n);
  job->pos += n;
}
}

bool pngReadHeader(PngJob* job) {
  if (setjmp(job->jump)) return false;
  png_set_read_fn(job->png, job, pngOnRead);
  png_read_info(job->png, job->info);
  const int color = png_get_color_type(job->png, job->info);
  const int depth = png_get_bit_depth(job->png, job->info);
  if (color == PNG_COLOR_TYPE_PALETTE) {
    png_set_palette_to_rgb(job->png);
    if (png_get_valid(job->png, job->info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(job->png);
  }
  if (color == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(job->png);
  if (color == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(job->png);
  if (depth == 16) png_set_scale_16(job->png);
  png_set_interlace_handling(job->png);
  png_read_update_info(job->png, job->info);
  job->width = png_get_image_width(job->png, job->info);
  job->height = png_get_image_height(job->png, job->info);
  job->channels = png_get_channels(job->png, job->info);
  job->has_alpha = (png_get_color_type(job->png, job->info) & PNG_COLOR_MASK_ALPHA) != 0;
  job->rowbytes = png_get_rowbytes(job->png, job->info);
  return true;
}

bool pngReadPixels(PngJob* job) {
  if (setjmp(job->jump)) return false;
  png_read_image(job->png, job->rows);
  return true;
}

class PngGuard {
 public:
  explicit PngGuard(PngJob& job) : job_(job) {}
  ~PngGuard() {
    if (job_.png) png_destroy_read_struct(&job_.png, job_.info ? &job_.info : nullptr, nullptr);
  }
  PngGuard(const PngGuard&) = delete;
  PngGuard& operator=(const PngGuard&) = delete;

 private:
  PngJob& job_;
};

MapImage decodePng(const std::vector<std::uint8_t>& bytes, const std::string& source,
                   const MapLoadLimits& limits) {
  PngJob job;
  job.data = bytes.data();
  job.size = bytes.size();
  PngGuard guard(job);
  job.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &job, pngOnError, pngOnWarning);
  if (!job.png) fail(source, "cannot initialise the PNG decoder");
  job.info = png_create_info_struct(job.png);
  if (!job.info) fail(source, "cannot initialise the PNG decoder");
  if (!pngReadHeader(&job)) fail(source, std::string("malformed PNG: ") + job.message);
  checkSize(job.width, job.height, source, limits);
  if ((job.channels != 1 && job.channels != 3 && job.channels != 4) ||
      job.rowbytes != std::size_t(job.width) * std::size_t(job.channels)) {
    fail(source, "unsupported PNG pixel layout");
  }
  MapImage img;
  img.width = int(job.width);
  img.height = int(job.height);
  img.channels = job.channels;
  img.has_alpha = job.has_alpha;
  img.samples.resize(job.rowbytes * job.height);
  std::vector<png_bytep> rows(job.height);
  for (png_uint_32 y = 0; y < job.height; ++y) rows[y] = img.samples.data() + y * job.rowbytes;
  job.rows = rows.data();
  if (!pngReadPixels(&job)) fail(source, std::string("malformed PNG: ") + job.message);
  return img;
}

// --------------------------------------------------------------------------------------- YAML

std::string describe(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "empty";
}

double yamlNumber(const YAML::Node& n, const std::string& source, const std::string& key) {
  if (!n.IsScalar()) fail(source, "key '" + key + "' is " + describe(n) + ", must be a number");
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(source, "key '" + key + "' is " + describe(n) + ", must be a number");
  }
  if (!std::isfinite(v)) fail(source, "key '" + key + "' is " + describe(n) + ", must be finite");
  return v;
}

std::string quoteYaml(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// The optional `negate`: 0, 1, true or false.
void parseNegate(const YAML::Node& n, const std::string& source, MapMetadata& m) {
  if (!n.IsDefined() || n.IsNull()) return;
  if (n.IsScalar()) {
    int i = 0;
    bool b = false;
    if (YAML::convert<int>::decode(n, i) && (i == 0 || i == 1)) {
      m.negate = i == 1;
      return;
    }
    if (YAML::convert<bool>::decode(n, b)) {
      m.negate = b;
      return;
    }
  }
  fail(source, "key 'negate' is " + describe(n) + ", must be 0, 1, true or false");
}

// The optional thresholds, each in [0, 1], free below occupied.
void parseThresholds(const YAML::Node& doc, const std::string& source, MapMetadata& m) {
  for (auto [key, dst] : {std::pair{"occupied_thresh", &m.occupied_thresh},
                          std::pair{"free_thresh", &m.free_thresh}}) {
    if (const YAML::Node n = doc[key]; n.IsDefined() && !n.IsNull()) {
      *dst = yamlNumber(n, source, key);
      if (*dst < 0 || *dst > 1) {
        fail(source,
             std::string("key '") + key + "' is " + formatDouble(*dst) + ", must be in [0, 1]");
      }
    }
  }
  if (m.free_thresh >= m.occupied_thresh) {
    fail(source, "free_thresh (" + formatDouble(m.free_thresh) +
                     ") must be less than occupied_thresh (" + formatDouble(m.occupied_thresh) +
                     ")");
  }
}

// The optional `mode`: trinary, scale or raw.
void parseMode(const YAML::Node& n, const std::string& source, MapMetadata& m) {
  if (!n.IsDefined() || n.IsNull()) return;
  const std::string s = n.IsScalar() ? n.Scalar() : "";
  if (s == "trinary") {
    m.mode = MapMode::kTrinary;
  } else if (s == "scale") {
    m.mode = MapMode::kScale;
  } else if (s == "raw") {
    m.mode = MapMode::kRaw;
  } else {
    fail(source, "key 'mode' is " + describe(n) + ", must be trinary, scale or raw");
  }
}

YAML::Node loadYamlMapping(const std::string& yaml_text, const std::string& source) {
  YAML::Node doc;
  try {
    doc = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    fail(source, "YAML syntax error at line " + std::to_string(e.mark.line + 1) + ", column " +
                     std::to_string(e.mark.column + 1) + ": " + e.msg);
  } catch (const YAML::Exception& e) {
    fail(source, std::string("cannot parse YAML: ") + e.what());
  }
  if (!doc.IsMap())
    fail(source,
         "not a map description (expected a YAML mapping with 'image', "
         "'resolution' and 'origin')");
  return doc;
}

}  // namespace

MapMetadata parseMapYaml(const std::string& yaml_text, const std::string& source,
                         const std::string& yaml_dir) {
  const YAML::Node cdoc = loadYamlMapping(yaml_text, source);
  auto get = [&](const char* key, bool required) {
    YAML::Node n = cdoc[key];
    if (required && (!n.IsDefined() || n.IsNull()))
      fail(source, std::string("missing key '") + key + "'");
    return n;
  };

  MapMetadata m;
  YAML::Node image = get("image", true);
  if (!image.IsScalar())
    fail(source, "key 'image' is " + describe(image) + ", must be a file name");
  m.image_path = image.Scalar();
  if (m.image_path.empty()) fail(source, "key 'image' is an empty string");

  m.resolution = yamlNumber(get("resolution", true), source, "resolution");
  if (m.resolution <= 0) {
    fail(source, "key 'resolution' is " + formatDouble(m.resolution) + ", must be > 0");
  }

  YAML::Node origin = get("origin", true);
  if (!origin.IsSequence() || origin.size() != 3) {
    fail(source,
         "key 'origin' is " + describe(origin) + ", must be a list of 3 numbers [x, y, yaw]");
  }
  m.origin.x = yamlNumber(origin[0], source, "origin[0]");
  m.origin.y = yamlNumber(origin[1], source, "origin[1]");
  m.origin_yaw = yamlNumber(origin[2], source, "origin[2]");

  parseNegate(get("negate", false), source, m);
  parseThresholds(cdoc, source, m);
  parseMode(get("mode", false), source, m);

  if (fs::path(m.image_path).is_absolute() || yaml_dir.empty()) {
    m.resolved_image_path = m.image_path;
  } else {
    m.resolved_image_path = (fs::path(yaml_dir) / m.image_path).string();
  }
  return m;
}

MapImage decodeMapImage(const std::vector<std::uint8_t>& bytes, const std::string& source,
                        const MapLoadLimits& limits) {
  static const std::uint8_t kPngMagic[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.empty()) fail(source, "image file is empty");
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), kPngMagic, 8) == 0) {
    return decodePng(bytes, source, limits);
  }
  if (bytes.size() >= 2 && bytes[0] == 'P' &&
      (bytes[1] == '2' || bytes[1] == '3' || bytes[1] == '5' || bytes[1] == '6')) {
    return PnmParser(bytes, source).parse(limits);
  }
  if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '1' || bytes[1] == '4')) {
    fail(source, "bitmap PBM images (P1/P4) are not supported; use PGM (P2/P5) or PNG");
  }
  fail(source, "unknown image format (not PGM P2/P5, PPM P3/P6 or PNG by its first bytes)");
}

MapImage readMapImage(const std::string& path, const MapLoadLimits& limits) {
  // A PGM P2 needs at least 2 bytes per sample; allow generous room for comments.
  const std::uint64_t max_bytes = std::uint64_t(limits.max_cells) * 32 + (1u << 20);
  return decodeMapImage(readFileBytes(path, max_bytes, "image"), path, limits);
}

std::int8_t pixelToCell(const std::uint8_t* s, int channels, bool has_alpha,
                        const MapMetadata& meta) {
  if (channels < 1) return kUnknown;
  if (channels == 1) has_alpha = false;
  const int avg_channels = (meta.mode == MapMode::kTrinary || !has_alpha) ? channels : channels - 1;
  int sum = 0;
  for (int k = 0; k < avg_channels; ++k) sum += s[k];
  double avg = sum / double(avg_channels);
  const int alpha = has_alpha ? s[channels - 1] : 255;
  if (meta.negate) avg = 255.0 - avg;
  if (meta.mode == MapMode::kRaw) {
    const int v = int(avg);
    return v <= 100 ? std::int8_t(v) : kUnknown;
  }
  const double occ = (255.0 - avg) / 255.0;
  if (occ > meta.occupied_thresh) return kOccupied;
  if (occ < meta.free_thresh) return kFree;
  if (meta.mode == MapMode::kTrinary || alpha < 1) return kUnknown;
  const double ratio = (occ - meta.free_thresh) / (meta.occupied_thresh - meta.free_thresh);
  return std::int8_t(int(99.0 * ratio));
}

OccupancyGrid mapImageToGrid(const MapImage& image, const MapMetadata& meta) {
  if (image.width < 0 || image.height < 0 || image.channels < 1 || image.channels > 4 ||
      image.samples.size() !=
          std::size_t(image.width) * std::size_t(image.height) * std::size_t(image.channels)) {
    throw std::invalid_argument("mapImageToGrid: samples do not match width x height x channels");
  }
  OccupancyGrid grid(GridGeometry(image.width, image.height, meta.resolution, meta.origin));
  const std::size_t w = std::size_t(image.width);
  const std::size_t ch = std::size_t(image.channels);
  for (int j = 0; j < image.height; ++j) {
    const std::uint8_t* row = image.samples.data() + std::size_t(j) * w * ch;
    const std::size_t out = std::size_t(image.height - 1 - j) * w;
    for (std::size_t i = 0; i < w; ++i) {
      grid[out + i] = pixelToCell(row + i * ch, image.channels, image.has_alpha, meta);
    }
  }
  return grid;
}

LoadedMap loadMap(const std::string& yaml_path, const MapLoadLimits& limits) {
  auto bytes = readFileBytes(yaml_path, limits.max_yaml_bytes, "map YAML");
  std::string text(bytes.begin(), bytes.end());
  LoadedMap out;
  out.yaml_path = yaml_path;
  out.meta = parseMapYaml(text, yaml_path, fs::path(yaml_path).parent_path().string());
  MapImage image;
  try {
    image = readMapImage(out.meta.resolved_image_path, limits);
  } catch (const InputError& e) {
    throw InputError(std::string(e.what()) + " (image of map " + yaml_path + ")");
  }
  out.grid = mapImageToGrid(image, out.meta);
  return out;
}

std::string saveMap(const OccupancyGrid& grid, const std::string& yaml_path,
                    const MapSaveOptions& options) {
  if (grid.width() <= 0 || grid.height() <= 0) fail(yaml_path, "cannot save an empty map");
  const fs::path yaml(yaml_path);
  const std::string image_name =
      options.image_name.empty() ? yaml.stem().string() + ".pgm" : options.image_name;
  const fs::path image_path = yaml.parent_path() / image_name;
  const GridGeometry& g = grid.geometry();

  {
    std::ofstream out(image_path, std::ios::binary);
    if (!out) fail(image_path.string(), "cannot open map image for writing");
    char header[128];
    std::snprintf(header, sizeof header, "P5\n# CREATOR: gvdx %.3f m/pix\n%d %d\n255\n",
                  g.resolution(), g.width(), g.height());
    out << header;
    std::vector<char> row(std::size_t(g.width()));
    for (int y = g.height() - 1; y >= 0; --y) {
      for (int x = 0; x < g.width(); ++x) {
        switch (options.thresholds.classify(grid.at({x, y}))) {
          case CellState::kFree:
            row[std::size_t(x)] = char(254);
            break;
          case CellState::kOccupied:
            row[std::size_t(x)] = char(0);
            break;
          case CellState::kUnknown:
            row[std::size_t(x)] = char(205);
            break;
        }
      }
      out.write(row.data(), std::streamsize(row.size()));
    }
    out.flush();
    if (!out) fail(image_path.string(), "cannot write map image");
  }
  {
    std::ofstream out(yaml);
    if (!out) fail(yaml_path, "cannot open map YAML for writing");
    out << "image: " << quoteYaml(image_name) << "\n"
        << "resolution: " << formatDouble(g.resolution()) << "\n"
        << "origin: [" << formatDouble(g.origin().x) << ", " << formatDouble(g.origin().y) << ", "
        << formatDouble(options.origin_yaw) << "]\n"
        << "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n";
    out.flush();
    if (!out) fail(yaml_path, "cannot write map YAML");
  }
  return image_path.string();
}

}  // namespace gvdx
