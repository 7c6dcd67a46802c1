// The fusion run on the tiny synthetic preset as `hf fuse` drives it: the counts and the
// trajectory that `hf fuse` printed and wrote for the same input, renders and meshes
// mid-run, snapshots, the frame limit and cancelling.

#include "hf/session/FusionRun.h"

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "hf/core/Error.h"
#include "hf/io/TumTrajectory.h"
#include "hf/synth/Presets.h"
#include "hf/synth/SyntheticSequenceWriter.h"

namespace hf::session {
namespace {

namespace fs = std::filesystem;

// What `hf synth --preset tiny --procedural --frames 60 --width 160 --height 120` writes,
// once per process.
const fs::path& syntheticFolder() {
  static const fs::path folder = [] {
    const fs::path out = hf::test::processTempDir("fusion-run-synth");
    fs::remove_all(out);
    synth::PresetOptions options;
    options.width = 160;
    options.height = 120;
    options.frames = 60;
    synth::SynthOutputOptions output;
    output.writerThreads = 1;
    synth::writeSyntheticDataset(synth::makePreset("tiny", options), out, output, Progress());
    return out;
  }();
  return folder;
}

// hf fuse tiny-walk --volume-size 3 --voxels 64 --reset-after 2 --start-at-ground-truth
fusion::FusionOptions walkOptions() {
  fusion::FusionOptions options;
  options.volumeSize = 3.0f;
  options.voxelsPerSide = 64;
  options.resetAfterLostFrames = 2;
  options.icpAngleThreshold = float(20.0 * 3.14159265358979323846 / 180.0);  // hf fuse's --icp-angle 20
  return options;
}

TEST(FusionRun, CountsAndTrajectoryAreWhatHfFuseGaveForTheSameInput) {
  FusionRunOptions runOptions;
  runOptions.startAtGroundTruth = true;
  FusionRun run(io::openFrameSource((syntheticFolder() / "tum" / "tiny-walk").string()), walkOptions(), Device::cpu(),
                runOptions);
  std::vector<std::int64_t> lostFrames, resetFrames;
  const FusionCounts counts = run.run(Progress(), [&](const FusionSnapshot& s) {
    if (s.tracking.state == fusion::TrackingState::Lost) lostFrames.push_back(s.frameIndex);
    if (s.tracking.state == fusion::TrackingState::Reset) resetFrames.push_back(s.frameIndex);
    EXPECT_EQ(s.counts.processed, s.frameIndex + 1);
  });
  // hf fuse printed "60 frames: 45 tracked, 7 lost, 7 resets" and wrote 53 poses.
  EXPECT_EQ(counts.processed, 60);
  EXPECT_EQ(counts.tracked, 45);
  EXPECT_EQ(counts.lost, 7);
  EXPECT_EQ(counts.resets, 7);
  EXPECT_EQ(lostFrames, (std::vector<std::int64_t>{46, 48, 50, 52, 54, 56, 58}));
  EXPECT_EQ(resetFrames, (std::vector<std::int64_t>{47, 49, 51, 53, 55, 57, 59}));
  ASSERT_EQ(run.trajectory().size(), 53u);
  // Lines 1, 21, 44 and 53 of the trajectory hf fuse wrote.
  const io::TumTrajectory expected = io::parseTumTrajectory(
      "0.000000 1.61452639 -1.48679566 1.41038811 -0.764389753 -0.34196648 0.224466354 0.498379558\n"
      "0.333333 1.61598027 -0.502265692 1.33401632 -0.694184005 -0.500223398 0.3089872 0.415225327\n"
      "0.716667 1.62119055 0.531946719 1.25785172 -0.505326569 -0.679557383 0.428294867 0.315293998\n"
      "0.983333 1.62412643 0.608140051 1.2503264 -0.489261001 -0.68609786 0.440743476 0.309255034\n",
      "hf fuse trajectory");
  const std::size_t rows[] = {0, 20, 43, 52};
  for (std::size_t i = 0; i < 4; ++i) {
    const io::TimedPose& ours = run.trajectory()[rows[i]];
    EXPECT_NEAR(ours.timestamp, expected[i].timestamp, 1e-6) << "row " << rows[i];
    EXPECT_LT((ours.pose.translation() - expected[i].pose.translation()).norm(), 1e-4f) << "row " << rows[i];
    EXPECT_TRUE(ours.pose.linear().isApprox(expected[i].pose.linear(), 1e-4f)) << "row " << rows[i];
  }
  ASSERT_TRUE(run.firstPose());
  EXPECT_TRUE(run.firstPose()->isApprox(run.trajectory()[0].pose));
  EXPECT_FALSE(run.step()) << "the source is at its end";
}

TEST(FusionRun, RendersMeshesAndModelViewsMidRun) {
  fusion::FusionOptions options;
  options.volumeSize = 3.0f;
  options.voxelsPerSide = 64;
  FusionRunOptions runOptions;
  runOptions.modelParts = fusion::ModelViewPart::Depth;
  FusionRun run(io::openFrameSource((syntheticFolder() / "tum" / "tiny-orbit").string()), options, Device::cpu(),
                runOptions);
  EXPECT_EQ(run.expectedFrames(), 60);
  for (int i = 0; i < 5; ++i) {
    const FusionSnapshot s = *run.step();
    EXPECT_EQ(s.frameIndex, i);
    EXPECT_EQ(s.frameCount, 60);
    EXPECT_FALSE(s.color.empty());
    EXPECT_FALSE(s.depth.empty());
    EXPECT_FALSE(s.model.depth.empty());
    EXPECT_TRUE(s.model.vertices.empty()) << "only the parts asked for";
  }
  const fusion::RaycastImages view = run.render(*run.firstPose(), run.source().intrinsics());
  EXPECT_GT(view.hitCount(), 1000);
  EXPECT_GT(run.mesh().triangles.size(), 1000u);
  run.reset();
  const FusionSnapshot restarted = *run.step();
  EXPECT_EQ(restarted.tracking.state, fusion::TrackingState::First);
  EXPECT_EQ(restarted.counts.processed, 6) << "counts survive a reset";
  EXPECT_GT(run.seconds(), 0.0);
}

TEST(FusionRun, StopsAtTheFrameLimitAndOnCancel) {
  fusion::FusionOptions options;
  options.volumeSize = 3.0f;
  options.voxelsPerSide = 64;
  FusionRunOptions runOptions;
  runOptions.maxFrames = 4;
  runOptions.copyFrame = false;
  const std::string source = (syntheticFolder() / "tum" / "tiny-orbit").string();
  FusionRun limited(io::openFrameSource(source), options, Device::cpu(), runOptions);
  EXPECT_EQ(limited.expectedFrames(), 4);
  std::vector<double> fractions;
  Progress progress([&](const ProgressReport& r) { fractions.push_back(r.fraction); });
  EXPECT_EQ(limited.run(progress).processed, 4);
  EXPECT_EQ(limited.source().position(), 4) << "no frame is read beyond the limit";
  ASSERT_FALSE(fractions.empty());
  EXPECT_DOUBLE_EQ(fractions.back(), 1.0);

  runOptions.maxFrames = 0;
  FusionRun cancelled(io::openFrameSource(source), options, Device::cpu(), runOptions);
  Progress stop;
  EXPECT_THROW(cancelled.run(stop, [&](const FusionSnapshot& s) {
    EXPECT_TRUE(s.color.empty());
    if (s.counts.processed == 3) stop.cancel();
  }),
               Cancelled);
  EXPECT_EQ(cancelled.counts().processed, 3);
  EXPECT_EQ(cancelled.trajectory().size(), 3u);
}

TEST(FusionRun, AGroundTruthStartNeedsAPose) {
  // A dataset folder has no camera poses.
  FusionRunOptions runOptions;
  runOptions.startAtGroundTruth = true;
  fusion::FusionOptions options;
  options.voxelsPerSide = 32;
  try {
    FusionRun run(io::openFrameSource((syntheticFolder() / "dataset" / "tiny-orbit").string()), options, Device::cpu(),
                  runOptions);
    FAIL() << "the first frame has no ground-truth pose";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no ground-truth pose"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hf::session
