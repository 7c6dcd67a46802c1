#pragma once
// JPEG colour frames (7-Scenes) via libjpeg-turbo. In a build without libjpeg, reading
// throws a clear error.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "hf/core/Image.h"
#include "hf/core/PixelTypes.h"

namespace hf::io {

/// True when this build can decode JPEG.
bool jpegSupported();
Image<Rgb8> readJpegRgb(const std::filesystem::path& path);
Image<Rgb8> decodeJpegRgb(std::span<const std::uint8_t> bytes, const std::string& name);
/// A colour image by file extension: .png, .jpg or .jpeg.
Image<Rgb8> readColorImage(const std::filesystem::path& path);

}  // namespace hf::io
