#include "hf/fusion/FusionSchema.h"

#include <string>
#include <utility>

#include "hf/core/ParameterBindings.h"

namespace hf::fusion {
namespace {

constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;

ParameterSpec spec(std::string name, std::string unit, double minimum, double maximum, std::string group,
                   std::string meaning) {
  return parameterSpec(std::move(name), std::move(unit), minimum, maximum, std::move(group), std::move(meaning));
}
template <class Field>
Parameter<FusionOptions> real(ParameterSpec s, Field field) {
  return realParameter<FusionOptions>(std::move(s), field);
}
template <class Field>
Parameter<FusionOptions> integer(ParameterSpec s, Field field) {
  return integerParameter<FusionOptions>(std::move(s), field);
}
template <class Field>
Parameter<FusionOptions> boolean(ParameterSpec s, Field field) {
  return booleanParameter<FusionOptions>(std::move(s), field);
}

std::vector<Parameter<FusionOptions>> volumeParameters() {
  return {
      real(spec("volumeSize", "m", 0.01, 100.0, "Volume", "Edge length of the cubic TSDF volume."),
           [](auto& o) -> auto& { return o.volumeSize; }),
      integer(spec("voxelsPerSide", "", 8, 4096, "Volume",
                   "Voxels along each edge of the volume (256; 512 for room-sized scenes)."),
              [](auto& o) -> auto& { return o.voxelsPerSide; }),
      real(spec("truncation", "m", 0.0, 10.0, "Volume",
                "Truncation distance of the signed distance; 0 picks 4 voxels, at least 1 cm."),
           [](auto& o) -> auto& { return o.truncation; }),
      real(spec("volumeNearDistance", "m", -100.0, 100.0, "Volume",
                "Distance of the volume's near face in front of the first camera (may be negative), where no "
                "volume pose is given."),
           [](auto& o) -> auto& { return o.volumeNearDistance; }),
      real(spec("maxWeight", "", 1.0, 65535.0, "Volume", "Cap of the running-average weight: older frames fade beyond it."),
           [](auto& o) -> auto& { return o.maxWeight; }),
      real(spec("nearWeightDepth", "m", 0.0, 100.0, "Volume",
                "Pixels nearer than this depth D add (D / depth)^2 to the voxel weights, others 1 (depth noise grows "
                "with depth squared); 0: every pixel adds 1."),
           [](auto& o) -> auto& { return o.nearWeightDepth; }),
      boolean(spec("colorVolume", "", 0, 1, "Volume",
                   "Keep an RGB volume for colour renders and mesh colours (half of the volume's memory)."),
              [](auto& o) -> auto& { return o.colorVolume; }),
      real(spec("minDepth", "m", 0.01, 100.0, "Depth", "Depth nearer than this counts as missing."),
           [](auto& o) -> auto& { return o.minDepth; }),
      real(spec("maxDepth", "m", 0.5, 100.0, "Depth", "Depth beyond this counts as missing."),
           [](auto& o) -> auto& { return o.maxDepth; }),
  };
}

std::vector<Parameter<FusionOptions>> trackingParameters() {
  const char* levels[3][2] = {{"icpIterationsFull", "full"}, {"icpIterationsHalf", "half"}, {"icpIterationsQuarter", "quarter"}};
  std::vector<Parameter<FusionOptions>> parameters;
  for (std::size_t level = 0; level < 3; ++level)
    parameters.push_back(integer(spec(levels[level][0], "", 0, 100, "Tracking",
                                      std::string("ICP iterations at ") + levels[level][1] +
                                          " resolution (coarse to fine; KinectFusion: 10, 5, 4)."),
                                 [level](auto& o) -> auto& { return o.icpIterations[level]; }));
  parameters.push_back(real(spec("icpDistanceThreshold", "m", 1e-4, 10.0, "Tracking",
                                 "Point pairs further apart than this are rejected."),
                            [](auto& o) -> auto& { return o.icpDistanceThreshold; }));
  // Stored in radians, shown in degrees.
  Parameter<FusionOptions> angle;
  angle.spec = spec("icpAngleThreshold", "deg", 0.1, 180.0, "Tracking",
                    "Point pairs whose normals differ by more than this angle are rejected.");
  angle.spec.type = ParameterType::Real;
  angle.get = [](const FusionOptions& o) -> ParameterValue {
    return floatAsDecimal(float(double(o.icpAngleThreshold) * kDegreesPerRadian));
  };
  angle.set = [](FusionOptions& o, const ParameterValue& v) {
    o.icpAngleThreshold = float(std::get<double>(v) / kDegreesPerRadian);
  };
  parameters.push_back(std::move(angle));
  parameters.push_back(boolean(spec("icpDepthWeights", "", 0, 1, "Tracking",
                                    "Weigh each point pair by (1 m / depth)^3, as depth noise grows with depth "
                                    "squared; off: every pair weighs the same, as in KinectFusion."),
                               [](auto& o) -> auto& { return o.icpDepthWeights; }));
  parameters.push_back(real(spec("icpHuber", "m", 0.0, 1.0, "Tracking",
                                 "Pairs whose point-to-plane residual r exceeds this weigh it over r (Huber); 0: off."),
                            [](auto& o) -> auto& { return o.icpHuber; }));
  parameters.push_back(real(spec("photometricWeight", "m^2", 0.0, 1000.0, "Tracking",
                                 "Weight of the colour images' intensity residuals (per intensity^2) against the "
                                 "depth's metres; 0.01 is a good start and needs colour registered to depth; 0: depth "
                                 "alone."),
                            [](auto& o) -> auto& { return o.photometricWeight; }));
  parameters.push_back(integer(spec("normalSpan", "voxels", 1, 4, "Tracking",
                                    "Model normals are central differences of the TSDF over this many voxels on "
                                    "each side."),
                               [](auto& o) -> auto& { return o.normalSpan; }));
  return parameters;
}

std::vector<Parameter<FusionOptions>> failureParameters() {
  return {
      real(spec("maxPoseStd", "m", 0.0, 1.0, "Tracking failure",
                "A frame whose pose standard deviation along its weakest direction (at 640x480) exceeds this is "
                "lost as degenerate; 0: off."),
           [](auto& o) -> auto& { return o.maxPoseStd; }),
      real(spec("minConstraint", "", 0.0, 1.0 / 3.0, "Tracking failure",
                "A frame whose weakest translation direction holds less than this share of the normals' "
                "information (1/3: even) is lost as degenerate, as on a single plane; 0: off."),
           [](auto& o) -> auto& { return o.minConstraint; }),
      real(spec("minInlierFraction", "", 0.0, 1.0, "Tracking failure",
                "A frame with fewer inliers than this share of its valid pixels at full resolution is lost."),
           [](auto& o) -> auto& { return o.minInlierFraction; }),
      real(spec("maxResidual", "m", 1e-5, 1.0, "Tracking failure",
                "A frame whose RMS point-to-plane residual exceeds this is lost."),
           [](auto& o) -> auto& { return o.maxResidual; }),
      integer(spec("resetAfterLostFrames", "frames", 0, 1000000, "Tracking failure",
                   "Consecutive lost frames after which the model is cleared and restarts at the last good pose; "
                   "0: never."),
              [](auto& o) -> auto& { return o.resetAfterLostFrames; }),
  };
}

}  // namespace

const ParameterSchema<FusionOptions>& fusionSchema() {
  static const ParameterSchema<FusionOptions> schema = [] {
    std::vector<Parameter<FusionOptions>> parameters = volumeParameters();
    for (auto* group : {trackingParameters, failureParameters})
      for (Parameter<FusionOptions>& p : group()) parameters.push_back(std::move(p));
    return ParameterSchema<FusionOptions>("fusion options", std::move(parameters), FusionOptions{});
  }();
  return schema;
}

}  // namespace hf::fusion
