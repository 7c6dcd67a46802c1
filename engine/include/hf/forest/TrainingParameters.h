#pragma once
// Everything that shapes a trained forest, named as CURFIL's curfil_train options
// (thesis Appendix B). Stored in every tree file. Units, ranges, meanings and the presets
// are described once, in forest::trainingSchema() (TrainingSchema.h); the functions
// below are thin wrappers over it.

#include <cstdint>
#include <string>

namespace hf::forest {

/// Voting cube of the node statistics (thesis §5.1).
struct VoteCubeGeometry {
  int bins = 8;       ///< bins per side
  float size = 1.0f;  ///< edge length, metres
  friend bool operator==(const VoteCubeGeometry&, const VoteCubeGeometry&) = default;
};

/// Orientation histogram over (qx, qy, qz) with qw >= 0 (thesis §5.1).
struct OrientationGeometry {
  int bins = 11;  ///< bins per side over [-1, 1]
  friend bool operator==(const OrientationGeometry&, const OrientationGeometry&) = default;
};

/// How the training pixels of an image are drawn (only pixels with valid depth).
enum class SubsamplingType {
  ClassUniform,  ///< equal shares for each class present in the image
  PixelUniform,  ///< uniformly over the image's pixels
};
/// "classUniform" / "pixelUniform"; parse throws hf::Error for other text.
std::string toString(SubsamplingType type);
SubsamplingType parseSubsamplingType(const std::string& text);

struct TrainingParameters {
  int trees = 3;                     ///< --trees
  int maxTrainingSamples = 300;      ///< --maxTrainingSamples: images per tree
  int featureCount = 250;            ///< --featureCount: random features per level
  int numThresholds = 20;            ///< --numThresholds: thresholds per feature and node
  int samplesPerImage = 2000;        ///< --samplesPerImage
  int maxDepth = 15;                 ///< --maxDepth: levels (root = depth 1)
  int minSampleCount = 200;          ///< --minSampleCount: fewer samples → leaf
  int boxRadius = 60;                ///< --boxRadius: max |offset| in pixel·metres
  int regionSize = 3;                ///< --regionSize: max region half-extent in pixel·metres
  bool useCIELab = false;            ///< --useCIELab
  bool useDepthFilling = false;      ///< --useDepthFilling
  std::int64_t cacheSizeLimitMiB = 0;  ///< --cacheSizeLimit: feature-plane cache per tree; 0 = automatic
  int maxAdditionalSamples = 0;      ///< --maxAdditionalSamples: extra samples per tree pushed down (Listing 4.1)
  double percentageUsageOfDispersion = 50.0;  ///< --percentageUsageOfDispersion: % of nodes with the offset objective
  bool trainAllDepths = false;       ///< --trainAllDepths: statistics in every node
  bool randomBucketEachTree = false; ///< --randomBucketEachTree: each tree its own random image subset
  SubsamplingType subsamplingType = SubsamplingType::ClassUniform;  ///< --subsamplingType
  double backgroundWeight = 0.0;     ///< --backgroundWeight λ (Eq. 5–7); 0 = plain information gain
  bool relaxedOffsetUncertainty = false;  ///< --relaxedOffsetUncertainty: per-class Eq. 4
  std::uint64_t randomSeed = 4711;   ///< --randomSeed
  VoteCubeGeometry voteCube;         ///< --voteBins, --voteCubeSize
  OrientationGeometry orientation;   ///< --orientationBins

  /// Table 7.2 of the thesis ("Fast Forest"): trainingSchema().preset("fast").
  static TrainingParameters fast();
  /// Table 7.1 of the thesis ("standard forest"): trainingSchema().preset("standard").
  static TrainingParameters standard();
  /// A preset of trainingSchema() by name; throws hf::Error naming the presets otherwise.
  static TrainingParameters preset(const std::string& name);

  /// Checks every field against trainingSchema(); throws hf::Error naming the first one
  /// out of range.
  void validate() const;

  friend bool operator==(const TrainingParameters&, const TrainingParameters&) = default;
};

}  // namespace hf::forest
