// PNG through libpng's classic API. libpng reports errors by longjmp, which must not
// cross C++ frames holding objects with destructors; so every libpng call sits in a
// small C-style function (pngRead*, pngWrite) that only touches raw pointers and
// reports failure by return value, and the C++ callers own all memory.

#include "hf/io/Png.h"

#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstring>

#include "hf/core/Error.h"
#include "hf/io/AtomicFile.h"

namespace hf::io {
namespace {

constexpr png_uint_32 kMaxSide = 16384;

struct ErrorSink {
  char message[256] = "unknown libpng error";
};

void onPngError(png_structp png, png_const_charp message) {
  auto* sink = static_cast<ErrorSink*>(png_get_error_ptr(png));
  std::snprintf(sink->message, sizeof sink->message, "%s", message);
  png_longjmp(png, 1);
}
void onPngWarning(png_structp, png_const_charp) {}  // warnings (e.g. bad sRGB chunks) are harmless

struct MemoryReader {
  const std::uint8_t* data;
  std::size_t size;
  std::size_t offset;
};

void readFromMemory(png_structp png, png_bytep out, png_size_t count) {
  auto* reader = static_cast<MemoryReader*>(png_get_io_ptr(png));
  if (count > reader->size - reader->offset) png_error(png, "file is truncated");
  std::memcpy(out, reader->data + reader->offset, count);
  reader->offset += count;
}

enum class Want { Rgb8, Gray16, Gray8 };

struct Header {
  png_uint_32 width = 0, height = 0;
  int bitDepth = 0, colorType = 0;
};

struct ReadSession {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ErrorSink sink;
  MemoryReader reader{};
  ~ReadSession() {
    if (png) png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
  }
};

// Reads the header and sets up transformations; false on a libpng error.
bool pngReadHeader(ReadSession& s, Want want, Header& header) {
  if (setjmp(png_jmpbuf(s.png))) return false;
  png_set_user_limits(s.png, kMaxSide, kMaxSide);
  png_set_read_fn(s.png, &s.reader, readFromMemory);
  png_read_info(s.png, s.info);
  png_get_IHDR(s.png, s.info, &header.width, &header.height, &header.bitDepth, &header.colorType, nullptr, nullptr,
               nullptr);
  if (want == Want::Rgb8) {
    if (header.colorType == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(s.png);
    if (header.colorType == PNG_COLOR_TYPE_GRAY || header.colorType == PNG_COLOR_TYPE_GRAY_ALPHA) {
      if (header.bitDepth < 8) png_set_expand_gray_1_2_4_to_8(s.png);
      png_set_gray_to_rgb(s.png);
    }
    if (header.bitDepth == 16) png_set_scale_16(s.png);
    png_set_strip_alpha(s.png);
  } else if (want == Want::Gray16) {
    png_set_swap(s.png);  // PNG stores 16-bit samples big-endian
  } else {
    if (header.bitDepth < 8) png_set_expand_gray_1_2_4_to_8(s.png);
  }
  png_read_update_info(s.png, s.info);
  return true;
}

bool pngReadRows(ReadSession& s, png_bytep* rows) {
  if (setjmp(png_jmpbuf(s.png))) return false;
  png_read_image(s.png, rows);
  png_read_end(s.png, nullptr);
  return true;
}

std::string describeFormat(const Header& h) {
  char text[64];
  const char* type = h.colorType == PNG_COLOR_TYPE_GRAY         ? "grey"
                     : h.colorType == PNG_COLOR_TYPE_GRAY_ALPHA ? "grey+alpha"
                     : h.colorType == PNG_COLOR_TYPE_RGB        ? "RGB"
                     : h.colorType == PNG_COLOR_TYPE_RGB_ALPHA  ? "RGBA"
                     : h.colorType == PNG_COLOR_TYPE_PALETTE    ? "palette"
                                                                : "unknown";
  std::snprintf(text, sizeof text, "%d-bit %s", h.bitDepth, type);
  return text;
}

template <class T>
Image<T> decode(std::span<const std::uint8_t> bytes, const std::string& name, Want want, std::size_t rowBytesPerPixel) {
  if (bytes.size() < 8 || png_sig_cmp(bytes.data(), 0, 8) != 0)
    throw Error(name + ": not a PNG file" + (bytes.empty() ? " (empty file)" : ""));
  ReadSession s;
  s.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &s.sink, onPngError, onPngWarning);
  if (!s.png) throw Error(name + ": cannot create a PNG reader (out of memory)");
  s.info = png_create_info_struct(s.png);
  if (!s.info) throw Error(name + ": cannot create a PNG reader (out of memory)");
  s.reader = MemoryReader{bytes.data(), bytes.size(), 0};

  Header header;
  if (!pngReadHeader(s, want, header)) throw Error(name + ": corrupt PNG (" + s.sink.message + ")");
  if (want == Want::Gray16 && !(header.colorType == PNG_COLOR_TYPE_GRAY && header.bitDepth == 16))
    throw Error(name + ": expected a 16-bit grey PNG (depth or mask), found " + describeFormat(header));
  if (want == Want::Gray8 && !(header.colorType == PNG_COLOR_TYPE_GRAY && header.bitDepth <= 8))
    throw Error(name + ": expected an 8-bit grey PNG, found " + describeFormat(header));
  if (png_get_rowbytes(s.png, s.info) != header.width * rowBytesPerPixel)
    throw Error(name + ": unexpected PNG layout " + describeFormat(header));

  Image<T> image(int(header.width), int(header.height));
  std::vector<png_bytep> rows(header.height);
  for (png_uint_32 y = 0; y < header.height; ++y) rows[y] = reinterpret_cast<png_bytep>(image.row(int(y)));
  if (!pngReadRows(s, rows.data())) throw Error(name + ": corrupt PNG (" + s.sink.message + ")");
  return image;
}

struct WriteSession {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ErrorSink sink;
  std::vector<std::uint8_t>* out = nullptr;
  ~WriteSession() {
    if (png) png_destroy_write_struct(&png, info ? &info : nullptr);
  }
};

void writeToMemory(png_structp png, png_bytep data, png_size_t count) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + count);
}
void flushMemory(png_structp) {}

bool pngWrite(WriteSession& s, int width, int height, int bitDepth, int colorType, const PngWriteOptions& options,
              png_bytep* rows) {
  const int level = options.compressionLevel;
  if (setjmp(png_jmpbuf(s.png))) return false;
  png_set_write_fn(s.png, s.out, writeToMemory, flushMemory);
  png_set_IHDR(s.png, s.info, png_uint_32(width), png_uint_32(height), bitDepth, colorType, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(s.png, level);
  png_set_compression_strategy(s.png, options.strategy == PngStrategy::HuffmanOnly ? Z_HUFFMAN_ONLY
                                      : options.strategy == PngStrategy::Rle       ? Z_RLE
                                                                                   : Z_DEFAULT_STRATEGY);
  // Adaptive filtering tries all five filters per row; at fast levels one cheap filter
  // (Sub) gives nearly the same size in a fraction of the time.
  if (level <= 3) png_set_filter(s.png, PNG_FILTER_TYPE_BASE, level == 0 ? PNG_FILTER_NONE : PNG_FILTER_SUB);
  png_write_info(s.png, s.info);
  if (bitDepth == 16) png_set_swap(s.png);
  png_write_image(s.png, rows);
  png_write_end(s.png, nullptr);
  return true;
}

template <class T>
std::vector<std::uint8_t> encode(const Image<T>& image, int bitDepth, int colorType, const PngWriteOptions& options) {
  HF_REQUIRE(!image.empty(), "encodePng: the image is empty");
  HF_REQUIRE(options.compressionLevel >= 0 && options.compressionLevel <= 9,
             "encodePng: compression level must be 0..9, got " + std::to_string(options.compressionLevel));
  std::vector<std::uint8_t> out;
  out.reserve(image.sizeBytes() / 2 + 1024);
  WriteSession s;
  s.out = &out;
  s.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &s.sink, onPngError, onPngWarning);
  if (!s.png) throw Error("encodePng: out of memory");
  s.info = png_create_info_struct(s.png);
  if (!s.info) throw Error("encodePng: out of memory");
  std::vector<png_bytep> rows(std::size_t(image.height()));
  for (int y = 0; y < image.height(); ++y)
    rows[std::size_t(y)] = reinterpret_cast<png_bytep>(const_cast<T*>(image.row(y)));
  if (!pngWrite(s, image.width(), image.height(), bitDepth, colorType, options, rows.data()))
    throw Error(std::string("encodePng: ") + s.sink.message);
  return out;
}

}  // namespace

Image<Rgb8> decodePngRgb(std::span<const std::uint8_t> bytes, const std::string& name) {
  return decode<Rgb8>(bytes, name, Want::Rgb8, 3);
}
Image<std::uint16_t> decodePngGray16(std::span<const std::uint8_t> bytes, const std::string& name) {
  return decode<std::uint16_t>(bytes, name, Want::Gray16, 2);
}
Image<std::uint8_t> decodePngGray8(std::span<const std::uint8_t> bytes, const std::string& name) {
  return decode<std::uint8_t>(bytes, name, Want::Gray8, 1);
}

Image<Rgb8> readPngRgb(const std::filesystem::path& path) {
  return decodePngRgb(readFileBytes(path), path.string());
}
Image<std::uint16_t> readPngGray16(const std::filesystem::path& path) {
  return decodePngGray16(readFileBytes(path), path.string());
}
Image<std::uint8_t> readPngGray8(const std::filesystem::path& path) {
  return decodePngGray8(readFileBytes(path), path.string());
}

std::vector<std::uint8_t> encodePng(const Image<Rgb8>& image, const PngWriteOptions& options) {
  return encode(image, 8, PNG_COLOR_TYPE_RGB, options);
}
std::vector<std::uint8_t> encodePng(const Image<std::uint16_t>& image, const PngWriteOptions& options) {
  return encode(image, 16, PNG_COLOR_TYPE_GRAY, options);
}
std::vector<std::uint8_t> encodePng(const Image<std::uint8_t>& image, const PngWriteOptions& options) {
  return encode(image, 8, PNG_COLOR_TYPE_GRAY, options);
}

void writePng(const std::filesystem::path& path, const Image<Rgb8>& image, const PngWriteOptions& options) {
  writeFileAtomic(path, encodePng(image, options));
}
void writePng(const std::filesystem::path& path, const Image<std::uint16_t>& image, const PngWriteOptions& options) {
  writeFileAtomic(path, encodePng(image, options));
}
void writePng(const std::filesystem::path& path, const Image<std::uint8_t>& image, const PngWriteOptions& options) {
  writeFileAtomic(path, encodePng(image, options));
}

}  // namespace hf::io
