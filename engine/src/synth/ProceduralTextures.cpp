#include "hf/synth/ProceduralTextures.h"

#include <algorithm>
#include <cmath>

#include "hf/core/Error.h"
#include "hf/core/ParallelFor.h"
#include "hf/core/Random.h"

namespace hf::synth {
namespace {

constexpr std::uint32_t kTextureStream = 0x7E47u;

// Tileable value noise: a period x period lattice of uniform values, smoothly
// interpolated; coordinates are in lattice cells and wrap.
class ValueNoise {
 public:
  ValueNoise(std::uint64_t seed, std::uint32_t octave, int period) : period_(period), values_(std::size_t(period * period)) {
    for (int i = 0; i < period * period; ++i)
      values_[std::size_t(i)] = CounterRng(seed, kTextureStream + octave, std::uint64_t(i)).uniform();
  }
  float at(float x, float y) const {
    const float fx = std::floor(x), fy = std::floor(y);
    const float ax = smooth(x - fx), ay = smooth(y - fy);
    const int x0 = wrap(int(fx)), y0 = wrap(int(fy)), x1 = wrap(x0 + 1), y1 = wrap(y0 + 1);
    const float top = lerp(value(x0, y0), value(x1, y0), ax);
    const float bottom = lerp(value(x0, y1), value(x1, y1), ax);
    return lerp(top, bottom, ay);
  }

 private:
  static float smooth(float t) { return t * t * (3.0f - 2.0f * t); }
  static float lerp(float a, float b, float t) { return a + (b - a) * t; }
  int wrap(int i) const { return ((i % period_) + period_) % period_; }
  float value(int x, int y) const { return values_[std::size_t(y * period_ + x)]; }
  int period_;
  std::vector<float> values_;
};

// Fractal noise in [0, 1] at texture position (s, t) in [0, 1): `octaves` layers from
// `basePeriod` cells per tile, each twice as fine and half as strong.
class FractalNoise {
 public:
  FractalNoise(std::uint64_t seed, int basePeriod, int octaves) : basePeriod_(float(basePeriod)) {
    for (int o = 0; o < octaves; ++o) layers_.emplace_back(seed, std::uint32_t(o), basePeriod << o);
  }
  float at(float s, float t) const {
    float sum = 0.0f, weight = 0.5f, total = 0.0f;
    for (std::size_t o = 0; o < layers_.size(); ++o) {
      const float cells = float(1 << o) * basePeriod_;
      sum += weight * layers_[o].at(s * cells, t * cells);
      total += weight;
      weight *= 0.5f;
    }
    return sum / total;
  }

 private:
  float basePeriod_;
  std::vector<ValueNoise> layers_;
};

Rgb8 toRgb8(const Eigen::Vector3f& srgb) {
  auto channel = [](float c) { return std::uint8_t(std::lround(255.0f * std::clamp(c, 0.0f, 1.0f))); };
  return Rgb8{channel(srgb.x()), channel(srgb.y()), channel(srgb.z())};
}

// Each kind maps texture position (s, t) in [0, 1) to a brightness factor or colour.
using Shader = Eigen::Vector3f (*)(float s, float t, const Eigen::Vector3f& base, const std::vector<FractalNoise>& n);

Eigen::Vector3f wood(float s, float t, const Eigen::Vector3f& base, const std::vector<FractalNoise>& n) {
  // Grain runs along s: rings are stripes in t, wobbled by low-frequency noise.
  const float ring = std::sin(6.2831853f * (14.0f * t + 2.5f * n[0].at(s, t)));
  const float grain = 0.85f + 0.1f * ring + 0.1f * (n[1].at(s, t) - 0.5f);
  return base * grain;
}

Eigen::Vector3f planks(float s, float t, const Eigen::Vector3f& base, const std::vector<FractalNoise>& n) {
  // 6 boards across the tile, each 2 butt joints long, staggered, with its own tone.
  constexpr int kBoards = 6;
  const int board = std::min(int(t * kBoards), kBoards - 1);
  const float across = t * kBoards - float(board);
  const float along = std::fmod(s * 2.0f + 0.37f * float(board), 1.0f);
  const int piece = int(s * 2.0f + 0.37f * float(board));
  const float tone = 0.8f + 0.35f * n[2].at((float(board) + 0.5f) / kBoards, float(piece % 4) / 4.0f + 0.1f);
  const float grainValue = std::sin(6.2831853f * (40.0f * across / kBoards + 3.0f * n[0].at(s, t)));
  float f = tone * (0.9f + 0.06f * grainValue + 0.12f * (n[1].at(s, t) - 0.5f));
  if (across < 0.04f || across > 0.96f || along < 0.006f) f *= 0.45f;  // gaps between boards
  return base * f;
}

Eigen::Vector3f plaster(float s, float t, const Eigen::Vector3f& base, const std::vector<FractalNoise>& n) {
  return base * (0.94f + 0.08f * n[0].at(s, t) + 0.04f * (n[1].at(s, t) - 0.5f));
}

Eigen::Vector3f carpet(float s, float t, const Eigen::Vector3f& base, const std::vector<FractalNoise>& n) {
  return base * (0.8f + 0.3f * n[1].at(s, t) + 0.1f * (n[0].at(s, t) - 0.5f));
}

Eigen::Vector3f tiles(float s, float t, const Eigen::Vector3f& base, const std::vector<FractalNoise>& n) {
  constexpr int kTiles = 4;
  const float u = s * kTiles - std::floor(s * kTiles), v = t * kTiles - std::floor(t * kTiles);
  if (u < 0.03f || v < 0.03f) return Eigen::Vector3f(0.55f, 0.55f, 0.53f);  // grout
  const int index = int(s * kTiles) + kTiles * int(t * kTiles);
  const float tone = 0.93f + 0.1f * n[2].at((float(index % kTiles) + 0.5f) / kTiles, (float(index / kTiles) + 0.5f) / kTiles);
  return base * (tone + 0.04f * (n[1].at(s, t) - 0.5f));
}

Eigen::Vector3f fabric(float s, float t, const Eigen::Vector3f& base, const std::vector<FractalNoise>& n) {
  const float weave = 0.5f + 0.5f * std::sin(6.2831853f * 64.0f * s) * std::sin(6.2831853f * 64.0f * t);
  return base * (0.85f + 0.12f * weave + 0.12f * (n[0].at(s, t) - 0.5f));
}

Eigen::Vector3f checker(float s, float t, const Eigen::Vector3f& base, const std::vector<FractalNoise>&) {
  const bool odd = (int(s * 8.0f) + int(t * 8.0f)) % 2 != 0;
  return odd ? base : Eigen::Vector3f(base * 0.35f);
}

struct Kind {
  const char* name;
  Shader shader;
};
constexpr Kind kKinds[] = {{"wood", wood},     {"planks", planks}, {"plaster", plaster}, {"carpet", carpet},
                           {"tiles", tiles},   {"fabric", fabric}, {"checker", checker}};

}  // namespace

const std::vector<std::string>& proceduralTextureNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> list;
    for (const Kind& kind : kKinds) list.emplace_back(kind.name);
    return list;
  }();
  return names;
}

bool isProceduralTexture(const std::string& name) {
  const auto& names = proceduralTextureNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::shared_ptr<const Texture> makeProceduralTexture(const std::string& kind, const Eigen::Vector3f& baseColour,
                                                     std::uint64_t seed, int size) {
  const Kind* found = nullptr;
  for (const Kind& k : kKinds)
    if (kind == k.name) found = &k;
  if (!found) {
    std::string list;
    for (const std::string& name : proceduralTextureNames()) list += (list.empty() ? "" : ", ") + name;
    throw Error("unknown procedural texture \"" + kind + "\" (known: " + list + ")");
  }
  HF_REQUIRE(size >= 8 && size <= 4096, "procedural texture size must be in [8, 4096], got " + std::to_string(size));
  const std::vector<FractalNoise> noise = {FractalNoise(seed, 4, 4), FractalNoise(seed ^ 0x9E3779B97F4A7C15ull, 32, 3),
                                           FractalNoise(seed ^ 0xC2B2AE3D27D4EB4Full, 8, 1)};
  Image<Rgb8> texels(size, size);
  // Every texel is a pure function of its position: rows can run on any thread.
  parallelFor<Backend::Cpu>(size, [&](std::int64_t y) {
    for (int x = 0; x < size; ++x) {
      const float s = (float(x) + 0.5f) / float(size), t = (float(y) + 0.5f) / float(size);
      texels(x, int(y)) = toRgb8(found->shader(s, t, baseColour, noise));
    }
  });
  return std::make_shared<const Texture>(std::move(texels), kind);
}

}  // namespace hf::synth
