// The training parameters described once: names, units, ranges, meanings (thesis
// chapter 4, Tables 7.1 and 7.2, Appendix B) and the two presets of the thesis.

#include "hf/forest/TrainingSchema.h"

#include <charconv>
#include <cstdint>
#include <limits>
#include <utility>

namespace hf::forest {

namespace {

using P = TrainingParameters;
using T = ParameterType;

constexpr double kNoLimit = std::numeric_limits<double>::infinity();
constexpr double kInt32Max = double(std::numeric_limits<std::int32_t>::max());

// Group headings of forms and --help.
constexpr const char* kForest = "Forest";
constexpr const char* kSampling = "Sampling";
constexpr const char* kFeatures = "Features";
constexpr const char* kObjective = "Split objective";
constexpr const char* kStatistics = "Node statistics";
constexpr const char* kResources = "Resources";

// A float field travels as the double its shortest decimal text names (0.3f as 0.3, not
// 0.30000001192…), so files and forms show what was typed and a round trip is exact.
double decimalOf(float value) {
  char text[32];
  const auto written = std::to_chars(text, text + sizeof text, value);
  double result = 0.0;
  std::from_chars(text, written.ptr, result);
  return result;
}

ParameterValue toValue(int v) { return std::int64_t(v); }
ParameterValue toValue(std::int64_t v) { return v; }
// Seeds above 2^63 - 1 come out negative and are refused by the range (>= 0).
ParameterValue toValue(std::uint64_t v) { return std::int64_t(v); }
ParameterValue toValue(bool v) { return v; }
ParameterValue toValue(double v) { return v; }
ParameterValue toValue(float v) { return decimalOf(v); }
ParameterValue toValue(SubsamplingType v) { return toString(v); }

// The value is of the spec's type and in range (ParameterSchema checks before setting).
void fromValue(const ParameterValue& v, int& out) { out = int(std::get<std::int64_t>(v)); }
void fromValue(const ParameterValue& v, std::int64_t& out) { out = std::get<std::int64_t>(v); }
void fromValue(const ParameterValue& v, std::uint64_t& out) { out = std::uint64_t(std::get<std::int64_t>(v)); }
void fromValue(const ParameterValue& v, bool& out) { out = std::get<bool>(v); }
void fromValue(const ParameterValue& v, double& out) { out = std::get<double>(v); }
void fromValue(const ParameterValue& v, float& out) { out = float(std::get<double>(v)); }
void fromValue(const ParameterValue& v, SubsamplingType& out) { out = parseSubsamplingType(std::get<std::string>(v)); }

ParameterSpec spec(const char* name, T type, const char* unit, double minimum, double maximum, const char* group,
                   const char* meaning) {
  ParameterSpec s;
  s.name = name;
  s.type = type;
  s.unit = unit;
  s.minimum = minimum;
  s.maximum = maximum;
  s.group = group;
  s.meaning = meaning;
  return s;
}

ParameterSpec flag(const char* name, const char* group, const char* meaning) {
  return spec(name, T::Boolean, "", -kNoLimit, kNoLimit, group, meaning);
}

/// A parameter held in P::*member.
template <class M>
Parameter<P> field(ParameterSpec s, M P::*member) {
  return {std::move(s), [member](const P& p) { return toValue(p.*member); },
          [member](P& p, const ParameterValue& v) { fromValue(v, p.*member); }};
}

/// A parameter held in (P::*outer).*inner.
template <class S, class M>
Parameter<P> field(ParameterSpec s, S P::*outer, M S::*inner) {
  return {std::move(s), [outer, inner](const P& p) { return toValue((p.*outer).*inner); },
          [outer, inner](P& p, const ParameterValue& v) { fromValue(v, (p.*outer).*inner); }};
}

std::vector<Parameter<P>> parameters() {
  ParameterSpec subsampling = spec("subsamplingType", T::Choice, "", -kNoLimit, kNoLimit, kSampling,
                                   "How an image's training pixels are drawn (valid depth only): classUniform gives "
                                   "each class present an equal share, pixelUniform draws over all pixels alike.");
  subsampling.choices = {"classUniform", "pixelUniform"};
  ParameterSpec seed = spec("randomSeed", T::Integer, "", 0, kNoLimit, kSampling,
                            "Seed of every random choice (images, pixels, features, thresholds, objectives): the "
                            "same seed gives the same forest on the CPU and on CUDA.");
  seed.integerAsText = true;  // the forest file has always held it as a string
  return {
      field(spec("trees", T::Integer, "", 1, 1000, kForest,
                 "Trees in the forest (Table 7.1 'number of trees'); detection sums their votes."),
            &P::trees),
      field(spec("maxTrainingSamples", T::Integer, "", 1, kInt32Max, kSampling,
                 "Training images per tree (Table 7.1 'number of training images'); all of them when the set is "
                 "smaller."),
            &P::maxTrainingSamples),
      field(spec("featureCount", T::Integer, "", 1, 65535, kFeatures,
                 "Random features drawn per level and tried at every node of it (Table 7.1 'number of features "
                 "evaluated'); the largest share of the training time."),
            &P::featureCount),
      field(spec("numThresholds", T::Integer, "", 1, 128, kFeatures,
                 "Thresholds tried per feature and node, drawn from the node's responses (Table 7.1 'number of "
                 "thresholds')."),
            &P::numThresholds),
      field(spec("samplesPerImage", T::Integer, "", 1, 1000000, kSampling,
                 "Training pixels drawn per image (Table 7.1 'samples per image')."),
            &P::samplesPerImage),
      field(spec("maxDepth", T::Integer, "", 1, 30, kForest,
                 "Levels of a tree, the root being depth 1; nodes at this depth are leaves (Table 7.1 'max "
                 "depth')."),
            &P::maxDepth),
      field(spec("minSampleCount", T::Integer, "", 1, kInt32Max, kForest,
                 "A node with fewer training samples becomes a leaf (Table 7.1 'min samples threshold')."),
            &P::minSampleCount),
      field(spec("boxRadius", T::Integer, "px·m", 0, 32767, kFeatures,
                 "Largest offset of a feature's regions from the pixel, in pixel·metres: divided by the pixel's "
                 "depth, so features keep their size in the world (Table 7.1 'max patch offset radius')."),
            &P::boxRadius),
      field(spec("regionSize", T::Integer, "px·m", 1, 32767, kFeatures,
                 "Largest half-extent of a feature's averaged regions, in pixel·metres (Table 7.1 'max patch "
                 "size')."),
            &P::regionSize),
      field(flag("useCIELab", kFeatures,
                 "Colour features in CIELab (D65) instead of RGB (Table 7.1 'colour space')."),
            &P::useCIELab),
      field(flag("useDepthFilling", kFeatures,
                 "Fill missing depth from the nearest valid pixel of the row (up to 8 pixels) before features "
                 "are computed."),
            &P::useDepthFilling),
      field(spec("cacheSizeLimit", T::Integer, "MiB", 0, double(std::int64_t(1) << 40), kResources,
                 "Memory for the training images' feature planes; images beyond it stream from disk. 0 = "
                 "automatic: half the RAM (CUDA: the free GPU memory less 3 GiB)."),
            &P::cacheSizeLimitMiB),
      field(spec("maxAdditionalSamples", T::Integer, "", 0, kInt32Max, kStatistics,
                 "Extra samples per tree pushed down the finished tree into its statistics (Listing 4.1, leaf "
                 "augmentation)."),
            &P::maxAdditionalSamples),
      field(spec("percentageUsageOfDispersion", T::Real, "%", 0, 100, kObjective,
                 "Share of split nodes that minimise the offset uncertainty (Eq. 3) instead of the class "
                 "entropy (Table 7.1 'probability of uncertainty offset objective'); nearly pure nodes always "
                 "do."),
            &P::percentageUsageOfDispersion),
      field(flag("trainAllDepths", kStatistics,
                 "Statistics in every node, not only the leaves, so detection can choose the depth (Appendix "
                 "B)."),
            &P::trainAllDepths),
      field(flag("randomBucketEachTree", kSampling,
                 "Each tree draws its own random subset of the training images; otherwise all trees share one."),
            &P::randomBucketEachTree),
      field(std::move(subsampling), &P::subsamplingType),
      field(spec("backgroundWeight", T::Real, "", 0, 1e6, kObjective,
                 "λ of the background-weighted information gain (Eq. 5-7); 0 = Shannon information gain "
                 "(Eq. 1-2)."),
            &P::backgroundWeight),
      field(flag("relaxedOffsetUncertainty", kObjective,
                 "Offset uncertainty per object class (Eq. 4) instead of over all object samples together."),
            &P::relaxedOffsetUncertainty),
      field(std::move(seed), &P::randomSeed),
      field(spec("voteBins", T::Integer, "", 1, 64, kStatistics,
                 "Bins per side of each node's voting cube of object-centre offsets (§5.1)."),
            &P::voteCube, &VoteCubeGeometry::bins),
      field(spec("voteCubeSize", T::Real, "m", 0.001, 100, kStatistics,
                 "Edge of the voting cube, centred on the pixel's 3D point (§5.1)."),
            &P::voteCube, &VoteCubeGeometry::size),
      field(spec("orientationBins", T::Integer, "", 1, 64, kStatistics,
                 "Bins per side of each node's orientation histogram over qx, qy, qz of the object's rotation "
                 "with qw >= 0 (§5.1)."),
            &P::orientation, &OrientationGeometry::bins),
  };
}

using Settings = std::vector<std::pair<const char*, const char*>>;

// The rows of thesis Table 7.2 ("Fast Forest"); the fields it does not name keep their
// defaults.
const Settings kFast = {{"trees", "3"},          {"maxTrainingSamples", "300"}, {"featureCount", "250"},
                        {"numThresholds", "20"}, {"samplesPerImage", "2000"},   {"maxDepth", "15"},
                        {"minSampleCount", "200"}, {"boxRadius", "60"},         {"regionSize", "3"},
                        {"percentageUsageOfDispersion", "80"}, {"useCIELab", "false"}};
// The rows of thesis Table 7.1 (the "standard" forest).
const Settings kStandard = {{"trees", "10"},         {"maxTrainingSamples", "300"}, {"featureCount", "5750"},
                            {"numThresholds", "20"}, {"samplesPerImage", "4500"},   {"maxDepth", "15"},
                            {"minSampleCount", "200"}, {"boxRadius", "60"},         {"regionSize", "3"},
                            {"percentageUsageOfDispersion", "50"}, {"useCIELab", "true"}};

ParameterSchema<P> makeSchema() {
  const ParameterSchema<P> plain("training parameters", parameters(), P{});
  const auto preset = [&](const Settings& settings) {
    P p = plain.defaults();
    for (const auto& [name, text] : settings) plain.setText(p, name, text);
    return p;
  };
  return ParameterSchema<P>(plain.setName(), plain.parameters(), plain.defaults(),
                            {{"fast", preset(kFast)}, {"standard", preset(kStandard)}});
}

}  // namespace

const ParameterSchema<TrainingParameters>& trainingSchema() {
  static const ParameterSchema<TrainingParameters> schema = makeSchema();
  return schema;
}

}  // namespace hf::forest
