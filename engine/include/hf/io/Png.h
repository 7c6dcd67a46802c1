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

/// How zlib looks for redundancy. After PNG's row filters, camera colour has almost no
/// repeated strings, so Huffman coding alone keeps nearly all of the gain at a fraction
/// of the time; run-length suits masks and depth with large constant areas.
enum class PngStrategy { Default, HuffmanOnly, Rle };

struct PngWriteOptions {
  /// zlib level 0..9 (0 stores uncompressed); 1 is fast, 9 smallest.
  int compressionLevel = 1;
  PngStrategy strategy = PngStrategy::Default;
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
