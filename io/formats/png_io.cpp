// graspscope: io/formats/png_io.cpp
#include "io/formats/png_io.h"

#include <png.h>

#include <csetjmp>
#include <cstring>
#include <memory>

#include "engine/core/error.h"
#include "io/formats/atomic_file.h"

namespace graspscope::io {
namespace {

// libpng reports errors by longjmp. Everything the decoder touches after setjmp lives in this
// heap object, reached through a pointer that never changes, so no local is left indeterminate.
struct DecodeState {
  const std::uint8_t* bytes = nullptr;
  std::size_t size = 0, offset = 0;
  std::string error;
  PngImage image;
  std::vector<png_bytep> rows;
};

void readCallback(png_structp png, png_bytep out, png_size_t count) {
  auto* s = static_cast<DecodeState*>(png_get_io_ptr(png));
  if (s->offset + count > s->size) png_error(png, "file is truncated");
  std::memcpy(out, s->bytes + s->offset, count);
  s->offset += count;
}

void errorCallback(png_structp png, png_const_charp message) {
  auto* s = static_cast<DecodeState*>(png_get_error_ptr(png));
  s->error = message;
  png_longjmp(png, 1);
}

void warningCallback(png_structp, png_const_charp) {}

bool decode(DecodeState* s) {
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, s, errorCallback, warningCallback);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, s, readCallback);
  png_read_info(png, info);
  const int colorType = png_get_color_type(png, info);
  const int depth = png_get_bit_depth(png, info);
  if (colorType == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colorType == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (depth == 16) png_set_swap(png);  // PNG stores 16-bit samples big-endian
  png_read_update_info(png, info);

  PngImage& img = s->image;
  img.width = static_cast<int>(png_get_image_width(png, info));
  img.height = static_cast<int>(png_get_image_height(png, info));
  img.channels = png_get_channels(png, info);
  img.bitDepth = png_get_bit_depth(png, info);
  const std::size_t rowBytes = png_get_rowbytes(png, info);
  s->rows.resize(img.height);
  if (img.bitDepth == 16) {
    img.data16.resize(rowBytes / 2 * img.height);
    for (int y = 0; y < img.height; ++y)
      s->rows[y] = reinterpret_cast<png_bytep>(img.data16.data() + rowBytes / 2 * y);
  } else {
    img.data8.resize(rowBytes * img.height);
    for (int y = 0; y < img.height; ++y)
      s->rows[y] = img.data8.data() + rowBytes * y;
  }
  png_read_image(png, s->rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

struct EncodeState {
  std::vector<std::uint8_t> out;
  std::string error;
};

void writeCallback(png_structp png, png_bytep data, png_size_t count) {
  auto* s = static_cast<EncodeState*>(png_get_io_ptr(png));
  s->out.insert(s->out.end(), data, data + count);
}

void encodeErrorCallback(png_structp png, png_const_charp message) {
  static_cast<EncodeState*>(png_get_error_ptr(png))->error = message;
  png_longjmp(png, 1);
}

bool encode(EncodeState* s, int width, int height, int colorType, int bitDepth, int level,
            png_bytep* rows) {
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, s, encodeErrorCallback, warningCallback);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, s, writeCallback, nullptr);
  png_set_compression_level(png, level);
  // The Sub filter alone keeps level-1 files small for renders at a fraction of adaptive cost.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_IHDR(png, info, width, height, bitDepth, colorType, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (bitDepth == 16) png_set_swap(png);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

PngImage readPng(const std::string& path) {
  const auto bytes = readFileBytes(path);
  if (bytes.size() < 8 || png_sig_cmp(bytes.data(), 0, 8) != 0)
    throw Error(path, "is not a PNG file");
  auto state = std::make_unique<DecodeState>();
  state->bytes = bytes.data();
  state->size = bytes.size();
  if (!decode(state.get()))
    throw Error(path,
                "cannot decode PNG: " + (state->error.empty() ? "libpng failed" : state->error));
  return std::move(state->image);
}

std::vector<std::uint8_t> encodePng(const ImageRgba8& image, bool keepAlpha, int level) {
  const int channels = keepAlpha ? 4 : 3;
  std::vector<std::uint8_t> packed;
  if (!keepAlpha) {
    packed.resize(static_cast<std::size_t>(image.width) * image.height * 3);
    const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
    for (std::size_t i = 0; i < n; ++i)
      std::memcpy(&packed[i * 3], &image.pixels[i * 4], 3);
  }
  std::uint8_t* base = keepAlpha ? const_cast<std::uint8_t*>(image.pixels.data()) : packed.data();
  std::vector<png_bytep> rows(image.height);
  for (int y = 0; y < image.height; ++y)
    rows[y] = base + static_cast<std::size_t>(y) * image.width * channels;
  auto state = std::make_unique<EncodeState>();
  if (!encode(state.get(), image.width, image.height,
              keepAlpha ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB, 8, level, rows.data()))
    throw Error("PNG encoding failed: " + state->error);
  return std::move(state->out);
}

void writePng(const std::string& path, const ImageRgba8& image, bool keepAlpha) {
  writeFileAtomic(path, encodePng(image, keepAlpha));
}

void writePngGray8(const std::string& path, int width, int height,
                   const std::vector<std::uint8_t>& values) {
  if (values.size() != static_cast<std::size_t>(width) * height)
    throw Error(path, "image buffer does not match its size");
  std::vector<png_bytep> rows(height);
  for (int y = 0; y < height; ++y)
    rows[y] = const_cast<png_bytep>(values.data() + static_cast<std::size_t>(y) * width);
  auto state = std::make_unique<EncodeState>();
  if (!encode(state.get(), width, height, PNG_COLOR_TYPE_GRAY, 8, 6, rows.data()))
    throw Error(path, "PNG encoding failed: " + state->error);
  writeFileAtomic(path, state->out);
}

void writePngGray16(const std::string& path, int width, int height,
                    const std::vector<std::uint16_t>& values) {
  if (values.size() != static_cast<std::size_t>(width) * height)
    throw Error(path, "image buffer does not match its size");
  std::vector<std::uint16_t> copy(values);
  std::vector<png_bytep> rows(height);
  for (int y = 0; y < height; ++y)
    rows[y] = reinterpret_cast<png_bytep>(copy.data() + static_cast<std::size_t>(y) * width);
  auto state = std::make_unique<EncodeState>();
  if (!encode(state.get(), width, height, PNG_COLOR_TYPE_GRAY, 16, 6, rows.data()))
    throw Error(path, "PNG encoding failed: " + state->error);
  writeFileAtomic(path, state->out);
}

}  // namespace graspscope::io
