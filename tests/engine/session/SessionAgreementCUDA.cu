// Engine sessions on a CUDA device: an annotation session gives the CPU's poses and
// (within a few pixels of TSDF round-off) its masks, and an annotation session and a
// detection session run side by side on one GPU from two threads give exactly what
// each gives alone — each thread has its own default stream, and nothing one session
// does may reach into the other's buffers. Skipped without a GPU; built only in CUDA
// builds.

#include <gtest/gtest.h>

#include <exception>
#include <thread>
#include <vector>

#include "../detect/DetectTestSupport.h"
#include "TestSupport.h"
#include "hf/session/AnnotationSession.h"
#include "hf/session/DetectionSession.h"
#include "hf/synth/SyntheticSource.h"

namespace hf::session {
namespace {

// The tiny preset's orbit at 160x120, 12 frames, rendered on the fly with ground truth.
std::unique_ptr<synth::SyntheticSource> orbit() {
  synth::PresetOptions options;
  options.width = 160;
  options.height = 120;
  options.frames = 12;
  return synth::SyntheticSource::fromPreset("tiny", options, "orbit");
}

annotate::AnnotationProject projectFor(const synth::SyntheticSource& source) {
  annotate::AnnotationProject project;
  project.source = source.location();
  project.useGroundTruthPoses = true;
  project.volume.size = 3.0f;
  project.volume.voxels = 128;
  for (const annotate::WorldBox& box : source.worldBoxes()) project.setBox(0, box);
  return project;
}

struct AnnotationRunResult {
  std::vector<Image<std::uint16_t>> masks;
  std::vector<std::vector<io::ObjectAnnotation>> objects;
};

AnnotationRunResult annotateAll(const Device& device) {
  auto source = orbit();
  const annotate::AnnotationProject project = projectFor(*source);
  AnnotationSessionOptions options;
  options.modelParts = fusion::ModelViewPart::Depth;
  AnnotationSession session(std::move(source), project, device, options);
  AnnotationRunResult result;
  while (auto snapshot = session.step()) {
    result.masks.push_back(snapshot->mask.mask);
    result.objects.push_back(snapshot->objects);
  }
  return result;
}

std::vector<detect::FrameDetections> detectAll(const Device& device) {
  std::vector<forest::Tree> trees;
  for (int t = 0; t < 3; ++t) trees.push_back(detect::test::randomTree(t, 12));
  DetectionSession session(orbit(), std::move(trees), device);
  std::vector<detect::FrameDetections> found;
  while (auto snapshot = session.step()) found.push_back(snapshot->found);
  return found;
}

std::int64_t differingPixels(const Image<std::uint16_t>& a, const Image<std::uint16_t>& b) {
  std::int64_t n = 0;
  for (std::int64_t i = 0; i < a.pixelCount(); ++i) n += a.data()[i] != b.data()[i];
  return n;
}

void expectSameObjects(const std::vector<io::ObjectAnnotation>& a, const std::vector<io::ObjectAnnotation>& b,
                       float tolerance) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);
    EXPECT_EQ(a[i].classId, b[i].classId);
    EXPECT_TRUE(a[i].cameraFromObject.matrix().isApprox(b[i].cameraFromObject.matrix(), tolerance));
  }
}

void expectIdentical(const std::vector<detect::FrameDetections>& a, const std::vector<detect::FrameDetections>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t f = 0; f < a.size(); ++f) {
    EXPECT_EQ(a[f].validPixels, b[f].validPixels) << "frame " << f;
    EXPECT_EQ(a[f].totalVotes, b[f].totalVotes) << "frame " << f;
    ASSERT_EQ(a[f].detections.size(), b[f].detections.size()) << "frame " << f;
    for (std::size_t d = 0; d < a[f].detections.size(); ++d) {
      EXPECT_EQ(a[f].detections[d].centre, b[f].detections[d].centre) << "frame " << f;
      EXPECT_EQ(a[f].detections[d].score, b[f].detections[d].score) << "frame " << f;
      EXPECT_EQ(a[f].detections[d].classId, b[f].detections[d].classId) << "frame " << f;
    }
  }
}

TEST(SessionAgreementCuda, AnnotationSessionGivesTheCpusPosesAndMasks) {
  HF_REQUIRE_CUDA();
  const AnnotationRunResult cpu = annotateAll(Device::cpu());
  const AnnotationRunResult cuda = annotateAll(Device::cuda(0));
  ASSERT_EQ(cpu.masks.size(), 12u);
  ASSERT_EQ(cuda.masks.size(), cpu.masks.size());
  for (std::size_t f = 0; f < cpu.masks.size(); ++f) {
    // Ground-truth poses: the objects' poses are the same numbers; the model's float
    // round-off may move a silhouette pixel.
    expectSameObjects(cpu.objects[f], cuda.objects[f], 1e-6f);
    EXPECT_LE(differingPixels(cpu.masks[f], cuda.masks[f]), cpu.masks[f].pixelCount() / 200) << "frame " << f;
  }
}

TEST(SessionAgreementCuda, TwoSessionsOnTwoThreadsGiveWhatEachGivesAlone) {
  HF_REQUIRE_CUDA();
  const Device gpu = Device::cuda(0);
  const AnnotationRunResult annotatedAlone = annotateAll(gpu);
  const std::vector<detect::FrameDetections> detectedAlone = detectAll(gpu);

  AnnotationRunResult annotated;
  std::vector<detect::FrameDetections> detected;
  std::exception_ptr failure;
  std::thread detector([&] {
    try {
      detected = detectAll(gpu);
    } catch (...) {
      failure = std::current_exception();
    }
  });
  annotated = annotateAll(gpu);
  detector.join();
  if (failure) std::rethrow_exception(failure);

  expectIdentical(detectedAlone, detected);
  ASSERT_EQ(annotated.masks.size(), annotatedAlone.masks.size());
  for (std::size_t f = 0; f < annotated.masks.size(); ++f) {
    EXPECT_EQ(differingPixels(annotated.masks[f], annotatedAlone.masks[f]), 0) << "frame " << f;
    expectSameObjects(annotated.objects[f], annotatedAlone.objects[f], 0.0f);
  }
}

}  // namespace
}  // namespace hf::session
