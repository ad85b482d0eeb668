#include "gvdx/viz/png.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "gvdx/common/error.h"

namespace gvdx {
namespace {

// As in map_io.cpp: the setjmp frame holds only trivially destructible locals.
struct PngWriteJob {
  png_structp png = nullptr;
  png_infop info = nullptr;
  std::jmp_buf jump;
  char message[256] = {};
  std::vector<std::uint8_t>* out = nullptr;
  const Image* img = nullptr;
};

extern "C" {
static void pngWriteError(png_structp png, png_const_charp msg) {
  auto* job = static_cast<PngWriteJob*>(png_get_error_ptr(png));
  std::snprintf(job->message, sizeof job->message, "%s", msg ? msg : "libpng error");
  std::longjmp(job->jump, 1);
}
static void pngWriteWarning(png_structp, png_const_charp) {}
static void pngWriteData(png_structp png, png_bytep data, png_size_t n) {
  auto* job = static_cast<PngWriteJob*>(png_get_io_ptr(png));
  try {
    job->out->insert(job->out->end(), data, data + n);
  } catch (...) {
    png_error(png, "out of memory");
  }
}
static void pngFlush(png_structp) {}
}

bool pngWriteAll(PngWriteJob* job) {
  if (setjmp(job->jump)) return false;
  png_set_write_fn(job->png, job, pngWriteData, pngFlush);
  png_set_IHDR(job->png, job->info, png_uint_32(job->img->width()), png_uint_32(job->img->height()),
               8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(job->png, 3);      // pictures compress well; speed matters more
  png_set_filter(job->png, 0, PNG_FILTER_UP);  // cheap and good on flat map pictures
  png_write_info(job->png, job->info);
  const std::uint8_t* base = job->img->data().data();
  const std::size_t stride = std::size_t(job->img->width()) * 3;
  for (int y = 0; y < job->img->height(); ++y) {
    png_write_row(job->png, const_cast<png_bytep>(base + std::size_t(y) * stride));
  }
  png_write_end(job->png, job->info);
  return true;
}

}  // namespace

std::vector<std::uint8_t> encodePng(const Image& img) {
  if (img.width() <= 0 || img.height() <= 0) {
    throw std::runtime_error("encodePng: cannot encode an empty image");
  }
  std::vector<std::uint8_t> out;
  PngWriteJob job;
  job.out = &out;
  job.img = &img;
  job.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &job, pngWriteError, pngWriteWarning);
  if (!job.png) throw std::runtime_error("encodePng: cannot initialise libpng");
  job.info = png_create_info_struct(job.png);
  const bool ok = job.info && pngWriteAll(&job);
  png_destroy_write_struct(&job.png, job.info ? &job.info : nullptr);
  if (!ok) throw std::runtime_error(std::string("encodePng: ") + job.message);
  return out;
}

void writePng(const Image& img, const std::string& path) {
  const auto bytes = encodePng(img);
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path + ": cannot open PNG file for writing");
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  out.flush();
  if (!out) throw InputError(path + ": cannot write PNG file");
}

}  // namespace gvdx
