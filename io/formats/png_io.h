// graspscope: io/formats/png_io.h
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/image/image.h"

namespace graspscope::io {

/// A decoded PNG with its channels as stored: palettes become RGB, 1/2/4-bit grey becomes
/// 8-bit (0 → 0, max → 255), nothing else is converted, so the caller can refuse what it
/// cannot use (an 8-bit depth image, say) instead of getting a silently rescaled one.
struct PngImage {
  int width = 0, height = 0;
  int channels = 0;                   ///< 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA.
  int bitDepth = 0;                   ///< 8 or 16.
  std::vector<std::uint8_t> data8;    ///< With bitDepth 8: width·height·channels.
  std::vector<std::uint16_t> data16;  ///< With bitDepth 16: width·height·channels, host order.
};

/// Decodes `path`; throws graspscope::Error naming it (missing, not a PNG, truncated, ...).
PngImage readPng(const std::string& path);

/// Encodes an RGBA image as an RGB PNG (alpha dropped unless keepAlpha). Compression level 1:
/// a 1280×720 picture encodes in a few milliseconds instead of ~200 ms at stb's default.
std::vector<std::uint8_t> encodePng(const ImageRgba8& image, bool keepAlpha = false,
                                    int compressionLevel = 1);
/// encodePng + an atomic write.
void writePng(const std::string& path, const ImageRgba8& image, bool keepAlpha = false);

/// Writes an 8-bit single-channel PNG (masks, labels) atomically.
void writePngGray8(const std::string& path, int width, int height,
                   const std::vector<std::uint8_t>& values);

/// Writes a 16-bit single-channel PNG (depth in mm, labels) atomically.
void writePngGray16(const std::string& path, int width, int height,
                    const std::vector<std::uint16_t>& values);

}  // namespace graspscope::io
