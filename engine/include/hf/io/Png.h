#pragma once
// PNG files: 8-bit RGB colour, 16-bit grey depth and masks, 8-bit grey. Readers check
// the pixel format and say what they found; writers are atomic (AtomicFile.h).

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "hf/core/Image.h"
#include "hf/core/PixelTypes.h"

namespace hf::io {

struct PngWriteOptions {
  /// zlib level 0..9; 1 is the fast default for dataset frames (about 3x faster than 6
  /// for ~10% larger files).
  int compressionLevel = 1;
};

/// Colour PNG as 8-bit RGB: RGB, RGBA (alpha dropped), grey and palette images are
/// converted; 16-bit channels are reduced to 8 bits.
Image<Rgb8> readPngRgb(const std::filesystem::path& path);
/// 16-bit grey PNG (depth in millimetres, masks); an 8-bit or colour file is an error.
Image<std::uint16_t> readPngGray16(const std::filesystem::path& path);
/// 8-bit grey PNG; a colour or 16-bit file is an error.
Image<std::uint8_t> readPngGray8(const std::filesystem::path& path);

/// Decoding from memory; `name` is used in error messages.
Image<Rgb8> decodePngRgb(std::span<const std::uint8_t> bytes, const std::string& name);
Image<std::uint16_t> decodePngGray16(std::span<const std::uint8_t> bytes, const std::string& name);
Image<std::uint8_t> decodePngGray8(std::span<const std::uint8_t> bytes, const std::string& name);

std::vector<std::uint8_t> encodePng(const Image<Rgb8>& image, const PngWriteOptions& options = {});
std::vector<std::uint8_t> encodePng(const Image<std::uint16_t>& image, const PngWriteOptions& options = {});
std::vector<std::uint8_t> encodePng(const Image<std::uint8_t>& image, const PngWriteOptions& options = {});

/// Atomic writes.
void writePng(const std::filesystem::path& path, const Image<Rgb8>& image, const PngWriteOptions& options = {});
void writePng(const std::filesystem::path& path, const Image<std::uint16_t>& image,
              const PngWriteOptions& options = {});
void writePng(const std::filesystem::path& path, const Image<std::uint8_t>& image,
              const PngWriteOptions& options = {});

}  // namespace hf::io
