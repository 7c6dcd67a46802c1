#include "hf/annotate/MaskSheet.h"

#include <algorithm>

#include "hf/core/Error.h"
#include "hf/io/DatasetReader.h"
#include "hf/io/ObjectAnnotationJson.h"

namespace hf::annotate {

namespace {

constexpr int kGap = 4;

// Box-filtered downscale of a colour image to `width` (height in proportion).
Image<Rgb8> shrink(const Image<Rgb8>& image, int width) {
  const int height = std::max(1, image.height() * width / std::max(1, image.width()));
  Image<Rgb8> out(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const int x0 = x * image.width() / width, x1 = std::max(x0 + 1, (x + 1) * image.width() / width);
      const int y0 = y * image.height() / height, y1 = std::max(y0 + 1, (y + 1) * image.height() / height);
      int r = 0, g = 0, b = 0, n = 0;
      for (int yy = y0; yy < y1; ++yy)
        for (int xx = x0; xx < x1; ++xx) {
          const Rgb8 p = image(xx, yy);
          r += p.r, g += p.g, b += p.b, ++n;
        }
      out(x, y) = Rgb8{std::uint8_t(r / n), std::uint8_t(g / n), std::uint8_t(b / n)};
    }
  return out;
}

}  // namespace

Rgb8 maskIdColour(std::uint16_t id) {
  // Green first: it stands out on skin, wood and red furniture alike.
  static constexpr Rgb8 kPalette[] = {{40, 220, 60},  {0, 130, 255}, {255, 225, 25}, {230, 25, 75},
                                      {245, 130, 48}, {145, 30, 180}, {70, 240, 240}, {240, 50, 230}};
  return kPalette[(id + 7) % 8];
}

Image<Rgb8> overlayMask(const Image<Rgb8>& color, const Image<std::uint16_t>& mask, float alpha) {
  HF_REQUIRE(color.sameSize(mask), "mask overlay: the colour image and the mask differ in size");
  Image<Rgb8> out = color;
  for (int y = 0; y < mask.height(); ++y)
    for (int x = 0; x < mask.width(); ++x) {
      const std::uint16_t id = mask(x, y);
      if (id == 0) continue;
      const Rgb8 c = maskIdColour(id);
      bool edge = false;
      for (const auto& [dx, dy] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
        const int nx = x + dx, ny = y + dy;
        edge = edge || !mask.view().contains(nx, ny) || mask(nx, ny) != id;
      }
      const float a = edge ? 1.0f : alpha;
      Rgb8& p = out(x, y);
      p.r = std::uint8_t(float(p.r) * (1 - a) + float(c.r) * a);
      p.g = std::uint8_t(float(p.g) * (1 - a) + float(c.g) * a);
      p.b = std::uint8_t(float(p.b) * (1 - a) + float(c.b) * a);
    }
  return out;
}

Image<Rgb8> makeMaskSheet(const std::filesystem::path& dataset, const MaskSheetOptions& options) {
  const io::DatasetReader reader(dataset);
  if (reader.frameCount() == 0) throw Error("mask sheet: " + dataset.string() + " holds no frames");
  HF_REQUIRE(options.columns >= 1 && options.rows >= 1 && options.thumbnailWidth >= 8, "mask sheet: bad layout");
  std::vector<std::int64_t> frames;  // the frames to choose from
  for (std::int64_t i = 0; i < reader.frameCount(); ++i)
    if (!options.skipFramesWithoutObjects || !io::readObjectAnnotations(reader.paths(i).json).empty()) frames.push_back(i);
  if (frames.empty()) throw Error("mask sheet: " + dataset.string() + " holds no frame with an annotated object");
  const int tiles = int(std::min<std::int64_t>(std::int64_t(frames.size()), std::int64_t(options.columns) * options.rows));
  const int columns = std::min(options.columns, tiles);
  const int rows = (tiles + columns - 1) / columns;
  const Intrinsics& k = reader.info(0).intrinsics;
  const int tileHeight = std::max(1, k.height * options.thumbnailWidth / std::max(1, k.width));
  Image<Rgb8> sheet(columns * options.thumbnailWidth + (columns + 1) * kGap, rows * tileHeight + (rows + 1) * kGap,
                    Rgb8{32, 32, 32});
  for (int t = 0; t < tiles; ++t) {
    const std::int64_t n = std::int64_t(frames.size());
    const std::int64_t i = frames[std::size_t(tiles == 1 ? 0 : std::int64_t(t) * (n - 1) / (tiles - 1))];
    const io::DatasetFrame frame = reader.read(i);
    const Image<std::uint16_t> mask =
        frame.mask.empty() ? Image<std::uint16_t>(frame.color.width(), frame.color.height(), 0) : frame.mask;
    const Image<Rgb8> tile = shrink(overlayMask(frame.color, mask), options.thumbnailWidth);
    const int x0 = kGap + (t % columns) * (options.thumbnailWidth + kGap), y0 = kGap + (t / columns) * (tileHeight + kGap);
    for (int y = 0; y < tile.height() && y0 + y < sheet.height(); ++y)
      for (int x = 0; x < tile.width() && x0 + x < sheet.width(); ++x) sheet(x0 + x, y0 + y) = tile(x, y);
  }
  return sheet;
}

}  // namespace hf::annotate
