// JPEG through libjpeg(-turbo). As with libpng, errors longjmp, so the decoding sits in
// a C-style function that touches raw pointers only; the caller owns the image.

#include "hf/io/Jpeg.h"

#include <algorithm>
#include <cctype>
#include <csetjmp>
#include <cstdio>

#include "hf/Config.h"
#include "hf/core/Error.h"
#include "hf/io/AtomicFile.h"
#include "hf/io/Png.h"

#if HF_HAVE_JPEG
#include <jpeglib.h>
#endif

namespace hf::io {

#if HF_HAVE_JPEG
namespace {

constexpr JDIMENSION kMaxSide = 16384;

struct JpegErrorManager {
  jpeg_error_mgr base;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void onJpegError(j_common_ptr info) {
  auto* manager = reinterpret_cast<JpegErrorManager*>(info->err);
  (*info->err->format_message)(info, manager->message);
  std::longjmp(manager->jump, 1);
}
void onJpegMessage(j_common_ptr) {}  // warnings (corrupt-data hints) are not fatal

struct Decoder {
  jpeg_decompress_struct info{};
  JpegErrorManager error{};
};

bool jpegReadHeader(Decoder& d, const std::uint8_t* data, std::size_t size) {
  if (setjmp(d.error.jump)) return false;
  jpeg_mem_src(&d.info, data, static_cast<unsigned long>(size));
  jpeg_read_header(&d.info, TRUE);
  d.info.out_color_space = JCS_RGB;
  jpeg_start_decompress(&d.info);
  return true;
}

bool jpegReadRows(Decoder& d, std::uint8_t* pixels, std::size_t rowBytes) {
  if (setjmp(d.error.jump)) return false;
  while (d.info.output_scanline < d.info.output_height) {
    JSAMPROW row = pixels + std::size_t(d.info.output_scanline) * rowBytes;
    jpeg_read_scanlines(&d.info, &row, 1);
  }
  jpeg_finish_decompress(&d.info);
  return true;
}

}  // namespace

bool jpegSupported() { return true; }

Image<Rgb8> decodeJpegRgb(std::span<const std::uint8_t> bytes, const std::string& name) {
  if (bytes.size() < 4 || bytes[0] != 0xFF || bytes[1] != 0xD8)
    throw Error(name + ": not a JPEG file" + (bytes.empty() ? " (empty file)" : ""));
  Decoder d;
  d.info.err = jpeg_std_error(&d.error.base);
  d.error.base.error_exit = onJpegError;
  d.error.base.output_message = onJpegMessage;
  jpeg_create_decompress(&d.info);
  struct Destroy {
    jpeg_decompress_struct* info;
    ~Destroy() { jpeg_destroy_decompress(info); }
  } destroy{&d.info};

  if (!jpegReadHeader(d, bytes.data(), bytes.size()))
    throw Error(name + ": corrupt JPEG (" + d.error.message + ")");
  if (d.info.output_width > kMaxSide || d.info.output_height > kMaxSide || d.info.output_components != 3)
    throw Error(name + ": unsupported JPEG (" + std::to_string(d.info.output_width) + "x" +
                std::to_string(d.info.output_height) + ", " + std::to_string(d.info.output_components) +
                " components)");
  Image<Rgb8> image(int(d.info.output_width), int(d.info.output_height));
  if (!jpegReadRows(d, reinterpret_cast<std::uint8_t*>(image.data()), std::size_t(image.width()) * 3))
    throw Error(name + ": corrupt JPEG (" + d.error.message + ")");
  return image;
}

#else

bool jpegSupported() { return false; }

Image<Rgb8> decodeJpegRgb(std::span<const std::uint8_t>, const std::string& name) {
  throw Error(name + ": cannot read JPEG: this build has no JPEG support (install libjpeg62-turbo-dev and reconfigure)");
}

#endif

Image<Rgb8> readJpegRgb(const std::filesystem::path& path) { return decodeJpegRgb(readFileBytes(path), path.string()); }

Image<Rgb8> readColorImage(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if (extension == ".png") return readPngRgb(path);
  if (extension == ".jpg" || extension == ".jpeg") return readJpegRgb(path);
  throw Error(path.string() + ": unknown colour image type '" + extension + "' (expected .png, .jpg or .jpeg)");
}

}  // namespace hf::io
