#include "hf/synth/KinectNoiseModel.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "KinectNoiseKernels.h"
#include "hf/core/Error.h"
#include "hf/core/ParallelFor.h"
#include "hf/core/Random.h"
#include "hf/synth/ColourSpace.h"

namespace hf::synth {
namespace {

constexpr std::uint32_t kStreamExposure = 0xE0001u;
// Relative amplitudes and periods (fractions of the slowest) of the exposure drift.
constexpr float kExposureAmplitude[3] = {1.0f, 0.5f, 0.25f};
constexpr float kExposurePeriod[3] = {1.0f, 0.43f, 0.21f};

void requireRange(bool ok, const std::string& context, const std::string& what) {
  if (!ok) throw Error(context + ": " + what);
}

// Normalised Gaussian weights for radius ceil(3 sigma).
std::vector<float> gaussianWeights(float sigma) {
  const int radius = std::max(1, int(std::ceil(3.0f * sigma)));
  std::vector<float> weights(std::size_t(2 * radius + 1));
  float sum = 0.0f;
  for (int i = -radius; i <= radius; ++i)
    sum += weights[std::size_t(i + radius)] = std::exp(-0.5f * float(i * i) / (sigma * sigma));
  for (float& w : weights) w /= sum;
  return weights;
}

}  // namespace

KinectNoiseParameters KinectNoiseParameters::none() {
  KinectNoiseParameters p;
  p.range.enabled = p.axial.enabled = p.lateral.enabled = p.quantisation.enabled = false;
  p.grazing.enabled = p.shadow.enabled = p.edgeDropout.enabled = false;
  p.colourNoise.enabled = p.blur.enabled = p.exposure.enabled = false;
  return p;
}

void KinectNoiseParameters::validate(const std::string& context) const {
  auto finite = [](float v) { return std::isfinite(v); };
  requireRange(finite(range.minMetres) && finite(range.maxMetres) && range.minMetres >= 0.0f &&
                   range.maxMetres > range.minMetres,
               context, "depth range must satisfy 0 <= min < max");
  requireRange(finite(axial.a) && finite(axial.b) && finite(axial.z0) && axial.a >= 0.0f && axial.b >= 0.0f, context,
               "axial noise coefficients must be finite and >= 0");
  requireRange(finite(lateral.sigmaPixels) && finite(lateral.angleCoefficientPixels) && lateral.sigmaPixels >= 0.0f &&
                   lateral.angleCoefficientPixels >= 0.0f,
               context, "lateral noise coefficients must be finite and >= 0");
  requireRange(quantisation.stepsPerPixel > 0.0f && quantisation.baselineMetres > 0.0f &&
                   quantisation.focalPixels > 0.0f && finite(quantisation.stepsPerPixel * quantisation.baselineMetres *
                                                             quantisation.focalPixels),
               context, "quantisation steps, baseline and focal length must be positive");
  requireRange(finite(grazing.maxAngleDegrees) && grazing.maxAngleDegrees > 0.0f && grazing.maxAngleDegrees <= 90.0f,
               context, "grazing angle limit must be in (0, 90] degrees");
  requireRange(finite(shadow.baselineMetres) && shadow.baselineMetres >= 0.0f, context,
               "projector baseline must be >= 0");
  requireRange(edgeDropout.radiusPixels >= 0 && edgeDropout.radiusPixels <= 16 && edgeDropout.probability >= 0.0f &&
                   edgeDropout.probability <= 1.0f && edgeDropout.jumpFraction > 0.0f && finite(edgeDropout.jumpFraction),
               context, "edge dropout needs radius in [0, 16], probability in [0, 1] and a positive jump");
  requireRange(finite(colourNoise.readSigma) && finite(colourNoise.shotGain) && colourNoise.readSigma >= 0.0f &&
                   colourNoise.shotGain >= 0.0f,
               context, "colour noise coefficients must be finite and >= 0");
  requireRange(finite(blur.sigmaPixels) && blur.sigmaPixels > 0.0f && blur.sigmaPixels <= 5.0f, context,
               "blur sigma must be in (0, 5] pixels");
  requireRange(finite(exposure.sigmaStops) && exposure.sigmaStops >= 0.0f && finite(exposure.periodSeconds) &&
                   exposure.periodSeconds > 0.0f,
               context, "exposure sigma must be >= 0 and its period > 0 seconds");
}

KinectNoiseModel::KinectNoiseModel(const KinectNoiseParameters& parameters, std::uint64_t seed)
    : parameters_(parameters), seed_(seed) {
  parameters_.validate("Kinect noise parameters");
  CounterRng rng(seed, kStreamExposure, 0);
  for (float& phase : exposurePhase_) phase = rng.uniform(0.0f, 6.28318530718f);
  for (int i = 0; i <= 256; ++i)
    lateralSigmaByCos_[i] = kernels::lateralSigma(std::acos(float(i) / 256.0f), parameters_.lateral.sigmaPixels,
                                                  parameters_.lateral.angleCoefficientPixels);
}

float KinectNoiseModel::axialSigma(float z) const {
  return kernels::axialSigma(z, parameters_.axial.a, parameters_.axial.b, parameters_.axial.z0);
}

float KinectNoiseModel::quantisationStep(float z) const {
  const auto& q = parameters_.quantisation;
  return kernels::quantisationStep(z, q.focalPixels * q.baselineMetres, q.stepsPerPixel);
}

float KinectNoiseModel::exposureGain(double t) const {
  if (!parameters_.exposure.enabled) return 1.0f;
  double s = 0.0, variance = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double period = double(parameters_.exposure.periodSeconds) * double(kExposurePeriod[k]);
    s += double(kExposureAmplitude[k]) * std::sin(6.283185307179586 * t / period + double(exposurePhase_[k]));
    variance += 0.5 * double(kExposureAmplitude[k]) * double(kExposureAmplitude[k]);
  }
  return float(std::exp2(double(parameters_.exposure.sigmaStops) * s / std::sqrt(variance)));
}

void KinectNoiseModel::applyDepth(const RenderResult& clean, const Intrinsics& intrinsics, std::int64_t frame,
                                  Image<float>& noisy, NoiseWorkspace* workspace) const {
  const int width = clean.depth.width(), height = clean.depth.height();
  HF_REQUIRE(intrinsics.width == width && intrinsics.height == height,
             "applyDepth: the render is " + std::to_string(width) + "x" + std::to_string(height) +
                 ", the intrinsics " + std::to_string(intrinsics.width) + "x" + std::to_string(intrinsics.height));
  NoiseWorkspace local;
  NoiseWorkspace& ws = workspace ? *workspace : local;
  const KinectNoiseParameters& p = parameters_;
  const std::int64_t pixels = std::int64_t(width) * height;
  noisy.resize(width, height, 0.0f);
  const float* depth = clean.depth.data();
  const float* incidence = clean.incidenceCos.data();
  ws.measurable.resize(std::size_t(pixels));
  ws.rowEdgeDistance.resize(std::size_t(pixels));
  std::uint8_t* measurable = ws.measurable.data();
  std::uint8_t* rowEdgeDistance = ws.rowEdgeDistance.data();

  // Pass 1, per row: which points the sensor can measure at all (lit by the projector,
  // not at a grazing angle), and each pixel's distance along the row to a depth edge.
  const float cosLimit = std::cos(p.grazing.maxAngleDegrees * 0.01745329252f);
  const float shadowFocalBaseline = intrinsics.fx * p.shadow.baselineMetres;
  const int radius = p.edgeDropout.enabled ? p.edgeDropout.radiusPixels : 0;
  const std::uint8_t far = std::uint8_t(radius + 1);
  const float jump = p.edgeDropout.jumpFraction;
  // A depth edge between pixels a and b = a + step: one of them sees nothing, or the jump
  // exceeds `jump` of the depth and three times the steps on either side (a slanted floor
  // changes depth fast, but evenly).
  auto isJump = [&](int x, int y, int dx, int dy) {
    const int xb = x + dx, yb = y + dy;
    if (xb < 0 || yb < 0 || xb >= width || yb >= height) return false;
    const float a = depth[std::int64_t(y) * width + x], b = depth[std::int64_t(yb) * width + xb];
    if ((a > 0.0f) != (b > 0.0f)) return true;
    const float d = std::abs(a - b);
    if (!(d > jump * std::min(a, b))) return false;
    float neighbourStep = 3.0e38f;
    const int xp = x - dx, yp = y - dy, xn = xb + dx, yn = yb + dy;
    if (xp >= 0 && yp >= 0 && xp < width && yp < height) {
      const float p0 = depth[std::int64_t(yp) * width + xp];
      if (p0 > 0.0f) neighbourStep = std::min(neighbourStep, std::abs(a - p0));
    }
    if (xn >= 0 && yn >= 0 && xn < width && yn < height) {
      const float n0 = depth[std::int64_t(yn) * width + xn];
      if (n0 > 0.0f) neighbourStep = std::min(neighbourStep, std::abs(n0 - b));
    }
    return neighbourStep > 1e30f || d > 3.0f * neighbourStep;
  };
  parallelFor<Backend::Cpu>(height, [&](std::int64_t y) {
    const std::int64_t rowStart = y * width;
    // Scan from the right: a point is shadowed when a point to its right lands on the
    // same or a smaller projector column (it is nearer to the projector on that ray).
    float minProjectorColumn = 3.0e38f;
    for (int x = width - 1; x >= 0; --x) {
      const std::int64_t i = rowStart + x;
      const float z = depth[i];
      bool ok = z > 0.0f;
      if (ok && p.grazing.enabled) ok = incidence[i] >= cosLimit;
      if (z > 0.0f && p.shadow.enabled) {
        const float column = float(x) - shadowFocalBaseline / z;
        if (minProjectorColumn < column - 1e-3f) ok = false;
        minProjectorColumn = std::min(minProjectorColumn, column);
      }
      measurable[i] = ok ? 1 : 0;
    }
    if (!p.edgeDropout.enabled) return;
    // Edge pixels of this row (a 4-neighbour across a depth jump), then the distance
    // to the nearest one along the row, both ways, capped at radius + 1.
    std::uint8_t* distance = rowEdgeDistance + rowStart;
    std::uint8_t last = far;
    for (int x = 0; x < width; ++x) {
      const std::int64_t i = rowStart + x;
      const float z = depth[i];
      const int yi = int(y);
      const bool edge = z > 0.0f && (isJump(x, yi, -1, 0) || isJump(x, yi, 1, 0) || isJump(x, yi, 0, -1) ||
                                     isJump(x, yi, 0, 1));
      last = edge ? 0 : std::uint8_t(std::min<int>(far, last + 1));
      distance[x] = last;
    }
    last = far;
    for (int x = width - 1; x >= 0; --x) {
      last = distance[x] == 0 ? 0 : std::uint8_t(std::min<int>(far, last + 1));
      distance[x] = std::min(distance[x], last);
    }
  });

  // Pass 2, per pixel: lateral displacement, axial noise, quantisation, edge dropouts,
  // range. One Philox block gives all of a pixel's random numbers.
  const auto& q = p.quantisation;
  const float quantFocalBaseline = q.focalPixels * q.baselineMetres;
  const kernels::GaussianTable& gauss = kernels::GaussianTable::instance();
  float* out = noisy.data();
  // One Philox block (four words) serves two horizontally adjacent pixels.
  const std::int64_t pairsPerRow = (width + 1) / 2;
  const std::uint64_t frameBase = std::uint64_t(frame) * std::uint64_t(pairsPerRow * height);
  parallelFor<Backend::Cpu>(height, [&](std::int64_t row) {
    const int y = int(row);
    std::uint32_t words[4] = {0, 0, 0, 0};
    int wordsPair = -1;
    for (int x = 0; x < width; ++x) {
      const std::int64_t i = std::int64_t(y) * width + x;
      out[i] = 0.0f;
      if (!(depth[i] > 0.0f)) continue;
      if (wordsPair != x / 2) {
        wordsPair = x / 2;
        CounterRng rng(seed_, kernels::kStreamDepth, frameBase + std::uint64_t(y * pairsPerRow + wordsPair));
        for (std::uint32_t& w : words) w = rng.nextU32();
      }
      // Per pixel: a word of two lateral normals, a word of an axial normal (low half)
      // and a dropout uniform (high half).
      const std::uint32_t lateralWord = words[2 * (x & 1)], axialWord = words[2 * (x & 1) + 1];
      const std::uint32_t dropoutBits = axialWord >> 16;
      std::int64_t source = i;
      if (p.lateral.enabled) {
        float lateralX, lateralY;
        gauss.pair(lateralWord, lateralX, lateralY);
        const float sigma = lateralSigmaByCos_[int(std::clamp(incidence[i], 0.0f, 1.0f) * 256.0f + 0.5f)];
        const int sx = std::clamp(x + kernels::roundToInt(lateralX * sigma), 0, width - 1);
        const int sy = std::clamp(y + kernels::roundToInt(lateralY * sigma), 0, height - 1);
        source = std::int64_t(sy) * width + sx;
      }
      float z = depth[source];
      if (!(z > 0.0f) || !measurable[source]) continue;
      if (p.axial.enabled) {
        float sigma = kernels::axialSigma(z, p.axial.a, p.axial.b, p.axial.z0);
        if (q.enabled) {
          // Nguyen's sigma_z was measured on quantised depth: leave room for the
          // quantisation's own variance (step^2 / 12).
          const float step = kernels::quantisationStep(z, quantFocalBaseline, q.stepsPerPixel);
          sigma = std::sqrt(std::max(0.0f, sigma * sigma - step * step / 12.0f));
        }
        z += sigma * gauss.normal(axialWord & 0xFFFFu);
      }
      if (q.enabled && z > 0.0f) z = kernels::quantiseDepth(z, quantFocalBaseline, q.stepsPerPixel);
      if (p.edgeDropout.enabled) {
        // Chebyshev distance to an edge: the smallest row distance within the radius.
        int distance = far;
        for (int dy = -radius; dy <= radius; ++dy) {
          const int yy = y + dy;
          if (yy < 0 || yy >= height) continue;
          distance = std::min(distance, std::max(std::abs(dy), int(rowEdgeDistance[std::int64_t(yy) * width + x])));
        }
        if (distance <= radius) {
          const float probability = p.edgeDropout.probability * float(radius + 1 - distance) / float(radius + 1);
          if ((float(dropoutBits) + 0.5f) * (1.0f / 65536.0f) < probability) z = 0.0f;
        }
      }
      if (p.range.enabled && (z < p.range.minMetres || z > p.range.maxMetres)) z = 0.0f;
      out[i] = z > 0.0f ? z : 0.0f;
    }
  });
}

void KinectNoiseModel::applyColour(const Image<Eigen::Vector3f>& radiance, std::int64_t frame, double timeSeconds,
                                   Image<Rgb8>& noisy, NoiseWorkspace* workspace) const {
  NoiseWorkspace local;
  NoiseWorkspace& ws = workspace ? *workspace : local;
  const KinectNoiseParameters& p = parameters_;
  const int width = radiance.width(), height = radiance.height();
  const std::vector<float> weights = p.blur.enabled ? gaussianWeights(p.blur.sigmaPixels) : std::vector<float>{1.0f};
  const int radius = int(weights.size() / 2);
  // Pass 1: horizontal blur.
  if (p.blur.enabled) {
    if (!ws.blurRows.sameSize(width, height)) ws.blurRows.resize(width, height, Eigen::Vector3f::Zero());
    parallelFor<Backend::Cpu>(height, [&](std::int64_t y) {
      const Eigen::Vector3f* row = radiance.row(int(y));
      Eigen::Vector3f* dst = ws.blurRows.row(int(y));
      for (int x = 0; x < width; ++x) {
        Eigen::Vector3f acc = Eigen::Vector3f::Zero();
        if (x >= radius && x + radius < width) {
          for (int k = -radius; k <= radius; ++k) acc += weights[std::size_t(k + radius)] * row[x + k];
        } else {
          for (int k = -radius; k <= radius; ++k) acc += weights[std::size_t(k + radius)] * row[std::clamp(x + k, 0, width - 1)];
        }
        dst[x] = acc;
      }
    });
  }
  // Pass 2, per row: vertical blur, exposure, sensor noise, sRGB encoding.
  const Image<Eigen::Vector3f>& rows = p.blur.enabled ? ws.blurRows : radiance;
  const float gain = exposureGain(timeSeconds);
  const SrgbTables& tables = SrgbTables::instance();
  const kernels::GaussianTable& gauss = kernels::GaussianTable::instance();
  noisy.resize(width, height);
  // One Philox block serves two horizontally adjacent pixels (three normals each).
  const std::int64_t pairsPerRow = (width + 1) / 2;
  const std::uint64_t frameBase = std::uint64_t(frame) * std::uint64_t(pairsPerRow * height);
  const bool noise = p.colourNoise.enabled;
  const float read2 = p.colourNoise.readSigma * p.colourNoise.readSigma, shot = p.colourNoise.shotGain;
  parallelFor<Backend::Cpu>(height, [&](std::int64_t y) {
    const Eigen::Vector3f* taps[64];
    for (int k = -radius; k <= radius; ++k) taps[k + radius] = rows.row(std::clamp(int(y) + k, 0, height - 1));
    Rgb8* out = noisy.row(int(y));
    std::uint32_t words[4] = {0, 0, 0, 0};
    for (int x = 0; x < width; ++x) {
      Eigen::Vector3f value = Eigen::Vector3f::Zero();
      for (int k = 0; k <= 2 * radius; ++k) value += weights[std::size_t(k)] * taps[k][x];
      value *= gain;
      if (noise) {
        if ((x & 1) == 0) {
          CounterRng rng(seed_, kernels::kStreamColour, frameBase + std::uint64_t(y * pairsPerRow + x / 2));
          for (std::uint32_t& w : words) w = rng.nextU32();
        }
        float n[3], unused;
        gauss.pair(words[x & 1], n[0], n[1]);
        if (x & 1)
          gauss.pair(words[2], unused, n[2]);
        else
          gauss.pair(words[2], n[2], unused);
        for (int c = 0; c < 3; ++c) {
          const float v = std::max(0.0f, value[c]);
          value[c] = v + n[c] * std::sqrt(read2 + shot * v);
        }
      }
      out[x] = Rgb8{tables.encode(value.x()), tables.encode(value.y()), tables.encode(value.z())};
    }
  });
}

void encodeSrgb(const Image<Eigen::Vector3f>& radiance, Image<Rgb8>& out) {
  const SrgbTables& tables = SrgbTables::instance();
  out.resize(radiance.width(), radiance.height());
  const Eigen::Vector3f* in = radiance.data();
  Rgb8* dst = out.data();
  parallelFor<Backend::Cpu>(radiance.pixelCount(), [&](std::int64_t i) {
    dst[i] = Rgb8{tables.encode(in[i].x()), tables.encode(in[i].y()), tables.encode(in[i].z())};
  });
}

}  // namespace hf::synth
