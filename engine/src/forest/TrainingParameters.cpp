#include "hf/forest/TrainingParameters.h"

#include <cmath>

#include "hf/core/Error.h"

namespace hf::forest {

std::string toString(SubsamplingType type) {
  return type == SubsamplingType::ClassUniform ? "classUniform" : "pixelUniform";
}

SubsamplingType parseSubsamplingType(const std::string& text) {
  if (text == "classUniform") return SubsamplingType::ClassUniform;
  if (text == "pixelUniform") return SubsamplingType::PixelUniform;
  throw Error("subsamplingType must be classUniform or pixelUniform, got '" + text + "'");
}

TrainingParameters TrainingParameters::fast() {
  TrainingParameters p;
  p.trees = 3;
  p.maxTrainingSamples = 300;
  p.featureCount = 250;
  p.numThresholds = 20;
  p.samplesPerImage = 2000;
  p.maxDepth = 15;
  p.minSampleCount = 200;
  p.boxRadius = 60;
  p.regionSize = 3;
  p.percentageUsageOfDispersion = 80.0;
  p.useCIELab = false;
  return p;
}

TrainingParameters TrainingParameters::standard() {
  TrainingParameters p = fast();
  p.trees = 10;
  p.featureCount = 5750;
  p.samplesPerImage = 4500;
  p.percentageUsageOfDispersion = 50.0;
  p.useCIELab = true;
  return p;
}

TrainingParameters TrainingParameters::preset(const std::string& name) {
  if (name == "fast") return fast();
  if (name == "standard") return standard();
  throw Error("preset must be fast or standard, got '" + name + "'");
}

namespace {
void requireRange(bool ok, const std::string& option, const std::string& range, double value) {
  if (!ok) {
    std::string v = std::to_string(value);
    if (std::floor(value) == value && std::abs(value) < 1e15) v = std::to_string(std::int64_t(value));
    throw Error("training parameter --" + option + " must be " + range + ", got " + v);
  }
}
}  // namespace

void TrainingParameters::validate() const {
  requireRange(trees >= 1 && trees <= 1000, "trees", "in [1, 1000]", trees);
  requireRange(maxTrainingSamples >= 1, "maxTrainingSamples", ">= 1", maxTrainingSamples);
  requireRange(featureCount >= 1 && featureCount <= 65535, "featureCount", "in [1, 65535]", featureCount);
  requireRange(numThresholds >= 1 && numThresholds <= 128, "numThresholds", "in [1, 128]", numThresholds);
  requireRange(samplesPerImage >= 1 && samplesPerImage <= 1000000, "samplesPerImage", "in [1, 1000000]",
               samplesPerImage);
  requireRange(maxDepth >= 1 && maxDepth <= 30, "maxDepth", "in [1, 30]", maxDepth);
  requireRange(minSampleCount >= 1, "minSampleCount", ">= 1", minSampleCount);
  requireRange(boxRadius >= 0 && boxRadius <= 32767, "boxRadius", "in [0, 32767]", boxRadius);
  requireRange(regionSize >= 1 && regionSize <= 32767, "regionSize", "in [1, 32767]", regionSize);
  requireRange(cacheSizeLimitMiB >= 0, "cacheSizeLimit", ">= 0 MiB (0 = automatic)", double(cacheSizeLimitMiB));
  requireRange(maxAdditionalSamples >= 0, "maxAdditionalSamples", ">= 0", maxAdditionalSamples);
  requireRange(percentageUsageOfDispersion >= 0.0 && percentageUsageOfDispersion <= 100.0,
               "percentageUsageOfDispersion", "in [0, 100]", percentageUsageOfDispersion);
  requireRange(std::isfinite(backgroundWeight) && backgroundWeight >= 0.0, "backgroundWeight", ">= 0",
               backgroundWeight);
  requireRange(voteCube.bins >= 1 && voteCube.bins <= 64, "voteBins", "in [1, 64]", voteCube.bins);
  requireRange(std::isfinite(voteCube.size) && voteCube.size > 0.0f, "voteCubeSize", "> 0 metres", voteCube.size);
  requireRange(orientation.bins >= 1 && orientation.bins <= 64, "orientationBins", "in [1, 64]", orientation.bins);
}

}  // namespace hf::forest
