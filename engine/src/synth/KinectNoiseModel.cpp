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

// Horizontal then vertical Gaussian blur with clamped borders.
void blur(const Image<Eigen::Vector3f>& in, float sigma, Image<Eigen::Vector3f>& out) {
  const int radius = std::max(1, int(std::ceil(3.0f * sigma)));
  std::vector<float> weights(std::size_t(2 * radius + 1));
  float sum = 0.0f;
  for (int i = -radius; i <= radius; ++i) sum += weights[std::size_t(i + radius)] = std::exp(-0.5f * float(i * i) / (sigma * sigma));
  for (float& w : weights) w /= sum;
  const int width = in.width(), height = in.height();
  Image<Eigen::Vector3f> temp(width, height, Eigen::Vector3f::Zero());
  out.resize(width, height, Eigen::Vector3f::Zero());
  parallelFor<Backend::Cpu>(height, [&](std::int64_t y) {
    const Eigen::Vector3f* row = in.row(int(y));
    Eigen::Vector3f* dst = temp.row(int(y));
    for (int x = 0; x < width; ++x) {
      Eigen::Vector3f acc = Eigen::Vector3f::Zero();
      for (int i = -radius; i <= radius; ++i) acc += weights[std::size_t(i + radius)] * row[std::clamp(x + i, 0, width - 1)];
      dst[x] = acc;
    }
  });
  parallelFor<Backend::Cpu>(height, [&](std::int64_t y) {
    Eigen::Vector3f* dst = out.row(int(y));
    for (int x = 0; x < width; ++x) dst[x] = Eigen::Vector3f::Zero();
    for (int i = -radius; i <= radius; ++i) {
      const Eigen::Vector3f* src = temp.row(std::clamp(int(y) + i, 0, height - 1));
      const float w = weights[std::size_t(i + radius)];
      for (int x = 0; x < width; ++x) dst[x] += w * src[x];
    }
  });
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
                                  Image<float>& noisy) const {
  const int width = clean.depth.width(), height = clean.depth.height();
  HF_REQUIRE(intrinsics.width == width && intrinsics.height == height,
             "applyDepth: the render is " + std::to_string(width) + "x" + std::to_string(height) +
                 ", the intrinsics " + std::to_string(intrinsics.width) + "x" + std::to_string(intrinsics.height));
  const KinectNoiseParameters& p = parameters_;
  const std::int64_t pixels = std::int64_t(width) * height;
  noisy.resize(width, height, 0.0f);
  const float* depth = clean.depth.data();
  const float* incidence = clean.incidenceCos.data();

  // 1. Which surface points the sensor can measure at all: lit by the projector and
  // not seen at a grazing angle.
  std::vector<std::uint8_t> measurable(std::size_t(pixels), 0);
  const float cosLimit = std::cos(p.grazing.maxAngleDegrees * 0.01745329252f);
  const float shadowFocalBaseline = intrinsics.fx * p.shadow.baselineMetres;
  parallelFor<Backend::Cpu>(height, [&](std::int64_t y) {
    const std::int64_t rowStart = y * width;
    // Scan from the right: a point is shadowed when a point to its right lands on the
    // same or a smaller projector column (it is nearer to the projector on that ray).
    float minProjectorColumn = 3.0e38f;
    for (int x = width - 1; x >= 0; --x) {
      const std::int64_t i = rowStart + x;
      const float z = depth[i];
      if (!(z > 0.0f)) continue;
      bool ok = !p.grazing.enabled || incidence[i] >= cosLimit;
      if (p.shadow.enabled) {
        const float column = float(x) - shadowFocalBaseline / z;
        if (minProjectorColumn < column - 1e-3f) ok = false;
        minProjectorColumn = std::min(minProjectorColumn, column);
      }
      measurable[std::size_t(i)] = ok ? 1 : 0;
    }
  });

  // 2. Chebyshev distance (capped at radius + 1) to the nearest depth discontinuity.
  const int radius = p.edgeDropout.enabled ? p.edgeDropout.radiusPixels : 0;
  std::vector<std::uint8_t> edgeDistance;
  if (p.edgeDropout.enabled) {
    const std::uint8_t far = std::uint8_t(radius + 1);
    std::vector<std::uint8_t> edge(std::size_t(pixels), 0), rowDistance(std::size_t(pixels), far);
    edgeDistance.assign(std::size_t(pixels), far);
    const float jump = p.edgeDropout.jumpFraction;
    auto isJump = [&](float a, float b) { return (a > 0.0f) != (b > 0.0f) || std::abs(a - b) > jump * std::min(a, b); };
    parallelFor<Backend::Cpu>(height, [&](std::int64_t y) {
      for (int x = 0; x < width; ++x) {
        const std::int64_t i = y * width + x;
        const float z = depth[i];
        if (!(z > 0.0f)) continue;
        const bool e = (x > 0 && isJump(z, depth[i - 1])) || (x + 1 < width && isJump(z, depth[i + 1])) ||
                       (y > 0 && isJump(z, depth[i - width])) || (y + 1 < height && isJump(z, depth[i + width]));
        edge[std::size_t(i)] = e ? 1 : 0;
      }
    });
    parallelFor<Backend::Cpu>(height, [&](std::int64_t y) {
      for (int x = 0; x < width; ++x) {
        std::uint8_t best = far;
        for (int dx = -radius; dx <= radius; ++dx) {
          const int xx = x + dx;
          if (xx >= 0 && xx < width && edge[std::size_t(y * width + xx)]) best = std::min(best, std::uint8_t(std::abs(dx)));
        }
        rowDistance[std::size_t(y * width + x)] = best;
      }
    });
    parallelFor<Backend::Cpu>(height, [&](std::int64_t y) {
      for (int x = 0; x < width; ++x) {
        std::uint8_t best = far;
        for (int dy = -radius; dy <= radius; ++dy) {
          const std::int64_t yy = y + dy;
          if (yy < 0 || yy >= height) continue;
          best = std::min(best, std::max(std::uint8_t(std::abs(dy)), rowDistance[std::size_t(yy * width + x)]));
        }
        edgeDistance[std::size_t(y * width + x)] = best;
      }
    });
  }

  // 3. Per pixel: lateral displacement, axial noise, quantisation, dropouts, range.
  const auto& q = p.quantisation;
  const float quantFocalBaseline = q.focalPixels * q.baselineMetres;
  float* out = noisy.data();
  const std::uint64_t frameBase = std::uint64_t(frame) * std::uint64_t(pixels);
  parallelFor<Backend::Cpu>(pixels, [&](std::int64_t i) {
    CounterRng rng(seed_, kernels::kStreamDepth, frameBase + std::uint64_t(i));
    float lateralX, lateralY, axial, unused;
    kernels::gaussianPair(rng, lateralX, lateralY);
    kernels::gaussianPair(rng, axial, unused);
    const int x = int(i % width), y = int(i / width);
    std::int64_t source = i;
    if (p.lateral.enabled && depth[i] > 0.0f) {
      const float theta = std::acos(std::clamp(incidence[i], 0.0f, 1.0f));
      const float sigma = kernels::lateralSigma(theta, p.lateral.sigmaPixels, p.lateral.angleCoefficientPixels);
      const int sx = std::clamp(x + int(std::lround(lateralX * sigma)), 0, width - 1);
      const int sy = std::clamp(y + int(std::lround(lateralY * sigma)), 0, height - 1);
      source = std::int64_t(sy) * width + sx;
    }
    float z = depth[source];
    if (!(z > 0.0f) || !measurable[std::size_t(source)]) {
      out[i] = 0.0f;
      return;
    }
    if (p.axial.enabled) {
      float sigma = kernels::axialSigma(z, p.axial.a, p.axial.b, p.axial.z0);
      if (q.enabled) {
        // Nguyen's sigma_z was measured on quantised depth: leave room for the
        // quantisation's own variance (step^2 / 12).
        const float step = kernels::quantisationStep(z, quantFocalBaseline, q.stepsPerPixel);
        sigma = std::sqrt(std::max(0.0f, sigma * sigma - step * step / 12.0f));
      }
      z += sigma * axial;
    }
    if (q.enabled && z > 0.0f) z = kernels::quantiseDepth(z, quantFocalBaseline, q.stepsPerPixel);
    if (p.edgeDropout.enabled) {
      const int distance = edgeDistance[std::size_t(i)];
      if (distance <= radius) {
        const float probability = p.edgeDropout.probability * float(radius + 1 - distance) / float(radius + 1);
        if (rng.uniform() < probability) z = 0.0f;
      }
    }
    if (p.range.enabled && (z < p.range.minMetres || z > p.range.maxMetres)) z = 0.0f;
    out[i] = z > 0.0f ? z : 0.0f;
  });
}

void KinectNoiseModel::applyColour(const Image<Eigen::Vector3f>& radiance, std::int64_t frame, double timeSeconds,
                                   Image<Rgb8>& noisy) const {
  const KinectNoiseParameters& p = parameters_;
  const int width = radiance.width(), height = radiance.height();
  const std::int64_t pixels = std::int64_t(width) * height;
  Image<Eigen::Vector3f> blurred;
  const Image<Eigen::Vector3f>* source = &radiance;
  if (p.blur.enabled) {
    blur(radiance, p.blur.sigmaPixels, blurred);
    source = &blurred;
  }
  const float gain = exposureGain(timeSeconds);
  const SrgbTables& tables = SrgbTables::instance();
  noisy.resize(width, height);
  const Eigen::Vector3f* in = source->data();
  Rgb8* out = noisy.data();
  const std::uint64_t frameBase = std::uint64_t(frame) * std::uint64_t(pixels);
  const bool noise = p.colourNoise.enabled;
  const float read2 = p.colourNoise.readSigma * p.colourNoise.readSigma, shot = p.colourNoise.shotGain;
  parallelFor<Backend::Cpu>(pixels, [&](std::int64_t i) {
    Eigen::Vector3f value = gain * in[i];
    if (noise) {
      CounterRng rng(seed_, kernels::kStreamColour, frameBase + std::uint64_t(i));
      float n[4];
      kernels::gaussianPair(rng, n[0], n[1]);
      kernels::gaussianPair(rng, n[2], n[3]);
      for (int c = 0; c < 3; ++c) {
        const float v = std::max(0.0f, value[c]);
        value[c] = v + n[c] * std::sqrt(read2 + shot * v);
      }
    }
    out[i] = Rgb8{tables.encode(value.x()), tables.encode(value.y()), tables.encode(value.z())};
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
