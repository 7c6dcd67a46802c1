#pragma once
// The Kinect v1 sensor model: turns a noise-free render into what the sensor reports.
// Depth effects (each switchable, docs/scene-format.md gives the maths):
//   projector shadow     no depth where the IR projector (baseline along camera +x)
//                        cannot see the surface; found per image row from disparities
//   grazing angles       no depth where the incidence angle exceeds a limit
//   lateral noise        each pixel reads the depth of a pixel displaced by
//                        N(0, sigma_L(theta)) per axis, sigma_L = s0 + s1 theta / (pi/2 - theta) px
//   axial noise          z + N(0, sigma_z(z)), sigma_z = a + b (z - z0)^2 m (Nguyen et al. 2012)
//   disparity quantisation  disparity f b / z rounded to 1/8 px (f = 580 px, b = 7.5 cm);
//                        when on, the Gaussian part is reduced so that Gaussian plus
//                        quantisation variance equals sigma_z^2 (Nguyen measured both together)
//   edge dropouts        no depth, with a probability falling off with the distance
//                        to a depth discontinuity
//   range                no depth closer than 0.5 m or beyond 4 m
// Colour effects: optical blur (Gaussian), exposure variation (smooth over time, in
// stops) and sensor noise N(0, read^2 + shot * value) in linear light.
// Every random number is drawn with CounterRng from (seed, effect, frame, pixel), so
// the result does not depend on the thread count.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "hf/core/Image.h"
#include "hf/core/Intrinsics.h"
#include "hf/core/PixelTypes.h"
#include "hf/synth/Renderer.h"

namespace hf::synth {

struct KinectNoiseParameters {
  struct Range {
    bool enabled = true;
    float minMetres = 0.5f, maxMetres = 4.0f;
  } range;
  struct Axial {
    bool enabled = true;
    float a = 0.0012f;    ///< metres
    float b = 0.0019f;    ///< metres per square metre
    float z0 = 0.4f;      ///< metres
  } axial;
  struct Lateral {
    bool enabled = true;
    float sigmaPixels = 0.8f;             ///< s0
    float angleCoefficientPixels = 0.035f;  ///< s1
  } lateral;
  struct Quantisation {
    bool enabled = true;
    float stepsPerPixel = 8.0f;   ///< sub-pixel disparity resolution
    float baselineMetres = 0.075f;
    float focalPixels = 580.0f;   ///< of the IR camera
  } quantisation;
  struct Grazing {
    bool enabled = true;
    float maxAngleDegrees = 80.0f;
  } grazing;
  struct Shadow {
    bool enabled = true;
    float baselineMetres = 0.075f;  ///< projector offset along the camera's +x axis
  } shadow;
  struct EdgeDropout {
    bool enabled = true;
    int radiusPixels = 2;        ///< pixels farther from an edge keep their depth
    float probability = 0.5f;    ///< at the edge; falls linearly to 0 beyond the radius
    float jumpFraction = 0.04f;  ///< a depth edge is a jump of more than this fraction of the depth
  } edgeDropout;
  struct ColourNoise {
    bool enabled = true;
    float readSigma = 0.004f;   ///< linear units
    float shotGain = 0.0005f;   ///< variance per unit of linear signal
  } colourNoise;
  struct Blur {
    bool enabled = true;
    float sigmaPixels = 0.7f;
  } blur;
  struct Exposure {
    bool enabled = true;
    float sigmaStops = 0.12f;    ///< standard deviation of log2(gain)
    float periodSeconds = 6.0f;  ///< of the slowest variation
  } exposure;

  /// Every effect off: the output equals the render.
  static KinectNoiseParameters none();
  /// Throws hf::Error naming `context` for a parameter out of its range.
  void validate(const std::string& context) const;
};

/// Scratch images of the noise model, kept between frames to avoid reallocation.
struct NoiseWorkspace {
  std::vector<std::uint8_t> measurable, rowEdgeDistance;
  Image<Eigen::Vector3f> blurRows;
};

class KinectNoiseModel {
 public:
  /// `seed` selects the random numbers (use one per sequence).
  explicit KinectNoiseModel(const KinectNoiseParameters& parameters, std::uint64_t seed = 0);

  const KinectNoiseParameters& parameters() const { return parameters_; }

  /// sigma_z(z) = a + b (z - z0)^2: standard deviation (metres) of the depth at z metres.
  float axialSigma(float z) const;
  /// The depth step (metres) between neighbouring quantised disparities at z metres.
  float quantisationStep(float z) const;
  /// The exposure gain (linear factor, 1 = nominal) at time t (seconds).
  float exposureGain(double t) const;

  /// Noisy depth (metres, 0 = no depth) of a noise-free render; `frame` selects the
  /// random numbers.
  void applyDepth(const RenderResult& clean, const Intrinsics& intrinsics, std::int64_t frame,
                  Image<float>& noisy, NoiseWorkspace* workspace = nullptr) const;
  /// Noisy 8-bit sRGB colour of a render's linear radiance at time t (seconds).
  void applyColour(const Image<Eigen::Vector3f>& radiance, std::int64_t frame, double timeSeconds,
                   Image<Rgb8>& noisy, NoiseWorkspace* workspace = nullptr) const;

 private:
  KinectNoiseParameters parameters_;
  std::uint64_t seed_;
  float exposurePhase_[3];
  float lateralSigmaByCos_[257];  ///< sigma_L (pixels) at incidence cosine i / 256
};

/// Noise-free 8-bit sRGB of linear radiance (the ground-truth colour).
void encodeSrgb(const Image<Eigen::Vector3f>& radiance, Image<Rgb8>& out);

}  // namespace hf::synth
