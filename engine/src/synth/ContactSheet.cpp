#include "hf/synth/ContactSheet.h"

#include <algorithm>
#include <cmath>
#include <system_error>
#include <vector>

#include "hf/core/Error.h"
#include "hf/io/DatasetFrame.h"
#include "hf/io/DepthConversion.h"
#include "hf/io/Png.h"
#include "hf/io/TumSequence.h"

namespace hf::synth {
namespace {

constexpr int kGap = 4;

// Nearest-neighbour resize of any image to `width` (height kept in proportion).
template <class T>
Image<T> shrink(const Image<T>& image, int width) {
  const int height = std::max(1, image.height() * width / std::max(1, image.width()));
  Image<T> out(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) out(x, y) = image(x * image.width() / width, y * image.height() / height);
  return out;
}

Rgb8 idColour(std::uint16_t id) {
  static constexpr Rgb8 kPalette[] = {{230, 25, 75},  {60, 180, 75},  {255, 225, 25}, {0, 130, 200},
                                      {245, 130, 48}, {145, 30, 180}, {70, 240, 240}, {240, 50, 230}};
  return kPalette[(id - 1) % 8];
}

void paste(Image<Rgb8>& sheet, const Image<Rgb8>& tile, int x0, int y0) {
  for (int y = 0; y < tile.height() && y0 + y < sheet.height(); ++y)
    for (int x = 0; x < tile.width() && x0 + x < sheet.width(); ++x) sheet(x0 + x, y0 + y) = tile(x, y);
}

std::vector<std::filesystem::path> subfolders(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> list;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_directory(ec)) list.push_back(it->path());
  std::sort(list.begin(), list.end());
  return list;
}

}  // namespace

Rgb8 depthColour(float metres, float nearMetres, float farMetres) {
  if (!(metres > 0.0f)) return Rgb8{0, 0, 0};
  const float t = std::clamp((metres - nearMetres) / (farMetres - nearMetres), 0.0f, 1.0f);
  // Hue from red (0) to blue (240 degrees).
  const float h = 4.0f * t;
  const int sector = std::min(3, int(h));
  const float f = h - float(sector);
  float r = 0, g = 0, b = 0;
  switch (sector) {
    case 0: r = 1, g = f; break;
    case 1: r = 1 - f, g = 1; break;
    case 2: g = 1, b = f; break;
    default: g = 1 - f, b = 1; break;
  }
  return Rgb8{std::uint8_t(255 * r), std::uint8_t(255 * g), std::uint8_t(255 * b)};
}

Image<Rgb8> makeContactSheet(const std::filesystem::path& out, const ContactSheetOptions& options) {
  const std::vector<std::filesystem::path> sequences = subfolders(out / "tum");
  HF_REQUIRE(!sequences.empty(), "contact sheet: " + out.string() + " holds no sequences under tum/");
  const int rows = std::min<int>(options.rows, int(sequences.size()));
  const int w = options.thumbnailWidth;
  std::vector<std::vector<Image<Rgb8>>> tiles;
  for (int r = 0; r < rows; ++r) {
    const std::filesystem::path& tumFolder = sequences[std::size_t(r) * sequences.size() / std::size_t(rows)];
    const io::TumSequence tum = io::TumSequence::open(tumFolder);
    HF_REQUIRE(!tum.frames().empty(), "contact sheet: " + tumFolder.string() + " has no frames");
    const std::size_t index = std::size_t(std::lround(options.frameFraction * double(tum.frames().size() - 1)));
    const io::TumFrameEntry& entry = tum.frames()[index];
    const Image<Rgb8> colour = io::readPngRgb(entry.color);
    const Image<float> depth = io::depthImageFromUnits(io::readPngGray16(entry.depth), io::kTumMetresPerUnit);
    const std::filesystem::path dataset = out / "dataset" / tumFolder.filename();
    char stem[32];
    std::snprintf(stem, sizeof stem, "frame-%06zu", index);
    const Image<Rgb8> truthColour = io::readPngRgb(dataset / (std::string(stem) + ".color.png"));
    const Image<float> truthDepth = io::depthImageFromMillimetres(io::readPngGray16(dataset / (std::string(stem) + ".depth.png")));
    const Image<std::uint16_t> mask = io::readPngGray16(dataset / (std::string(stem) + ".mask.png"));

    Image<Rgb8> depthImage(depth.width(), depth.height()), truthDepthImage(depth.width(), depth.height());
    Image<Rgb8> maskImage = truthColour;
    for (int y = 0; y < depth.height(); ++y)
      for (int x = 0; x < depth.width(); ++x) {
        depthImage(x, y) = depthColour(depth(x, y));
        truthDepthImage(x, y) = depthColour(truthDepth(x, y));
        const Rgb8 c = truthColour(x, y);
        const std::uint8_t grey = std::uint8_t((c.r + c.g + c.b) / 6 + 40);
        if (mask(x, y) == 0) {
          maskImage(x, y) = Rgb8{grey, grey, grey};
        } else {
          const Rgb8 k = idColour(mask(x, y));
          maskImage(x, y) = Rgb8{std::uint8_t((k.r + c.r) / 2), std::uint8_t((k.g + c.g) / 2), std::uint8_t((k.b + c.b) / 2)};
        }
      }
    tiles.push_back({shrink(colour, w), shrink(depthImage, w), shrink(truthDepthImage, w), shrink(maskImage, w)});
  }
  const int tileHeight = tiles[0][0].height();
  Image<Rgb8> sheet(4 * w + 5 * kGap, rows * tileHeight + (rows + 1) * kGap, Rgb8{255, 255, 255});
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < 4; ++c) paste(sheet, tiles[std::size_t(r)][std::size_t(c)], kGap + c * (w + kGap), kGap + r * (tileHeight + kGap));
  return sheet;
}

}  // namespace hf::synth
