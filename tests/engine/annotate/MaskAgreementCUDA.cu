// CPU vs CUDA object masks: the same kernel on both backends gives bit-identical masks
// and identical integer counts (so identical visible fractions), on the tiny synthetic
// scene from several viewpoints, with and without live-depth agreement and live points,
// with live-depth holes and surfaces behind the model (the live-depth checks),
// from a vertex map and from a model depth with holes (the gap fill). A renderer built for
// cuda:1 runs there when called with cuda:0 current, and leaves cuda:0 current (skipped
// with fewer than 2 GPUs). Skipped without a GPU.

#include <cuda_runtime_api.h>
#include <gtest/gtest.h>

#include "AnnotateTestScene.h"
#include "TestSupport.h"
#include "hf/core/CudaCheck.h"
#include "hf/core/DeviceGuard.h"

namespace hf::annotate {
namespace {

TEST(MaskAgreementCuda, CudaMasksEqualCpuMasks) {
  HF_REQUIRE_CUDA();
  const test::TinyScene scene(320, 240);
  for (float tolerance : {0.0f, 0.02f}) {
    MaskOptions options;
    options.depthTolerance = tolerance;
    options.labelLivePoints = tolerance > 0.0f;
    MaskRenderer cpu(Device::cpu(), options), gpu(Device::cuda(0), options);
    for (float azimuth : {-20.0f, 40.0f, 100.0f, 200.0f}) {
      const Pose pose = test::TinyScene::viewFrom(azimuth, 1.6f);
      const synth::RenderResult truth = scene.render(pose);
      const auto vertices = backProjectToWorld(truth.depth, scene.camera(), pose);
      Image<float> live = truth.depth;
      for (int v = 0; v < live.height(); v += 3)
        for (int u = 0; u < live.width(); u += 5) live(u, v) *= 0.9f;  // disagreeing live depth here and there
      for (int v = 1; v < live.height(); v += 4)
        for (int u = 1; u < live.width(); u += 3) live(u, v) = (u + v) % 2 ? 0.0f : live(u, v) * 1.1f;  // holes, surfaces behind
      Image<float> model = truth.depth;  // the model as fusion's model view gives it, with holes
      for (int v = 1; v < model.height(); v += 7)
        for (int u = 2; u < model.width(); u += 11) model(u, v) = 0.0f;
      const std::pair<MaskResult, MaskResult> pairs[] = {
          {cpu.render(vertices, live, scene.camera(), pose, scene.boxes),
           gpu.render(vertices, live, scene.camera(), pose, scene.boxes)},
          {cpu.renderFromDepth(model, live, scene.camera(), pose, scene.boxes),
           gpu.renderFromDepth(model, live, scene.camera(), pose, scene.boxes)}};
      for (const auto& [a, b] : pairs) {
        EXPECT_EQ(a.mask, b.mask) << "azimuth " << azimuth << " tolerance " << tolerance;
        ASSERT_EQ(a.objects.size(), b.objects.size());
        for (std::size_t i = 0; i < a.objects.size(); ++i) {
          EXPECT_EQ(a.objects[i].maskPixels, b.objects[i].maskPixels);
          EXPECT_EQ(a.objects[i].silhouettePixels, b.objects[i].silhouettePixels);
          EXPECT_EQ(a.objects[i].occludedPixels, b.objects[i].occludedPixels);
          EXPECT_EQ(a.objects[i].visibleFraction, b.objects[i].visibleFraction);
        }
      }
    }
  }
}

TEST(MaskAgreementCuda, RendererKeepsWorkingWhenTheFrameSizeChanges) {
  HF_REQUIRE_CUDA();
  MaskRenderer gpu(Device::cuda(0));
  for (int width : {80, 160, 80}) {
    const test::TinyScene scene(width, width * 3 / 4);
    const Pose pose = test::TinyScene::viewFrom(30.0f);
    const synth::RenderResult truth = scene.render(pose);
    const auto vertices = backProjectToWorld(truth.depth, scene.camera(), pose);
    EXPECT_EQ(gpu.render(vertices, truth.depth, scene.camera(), pose, scene.boxes).mask,
              renderMask(Device::cpu(), vertices, truth.depth, scene.camera(), pose, scene.boxes).mask);
  }
}

TEST(MaskAgreementCuda, RendererRunsOnTheDeviceItWasBuiltForAndKeepsTheCallersDevice) {
  HF_REQUIRE_CUDA();
  if (cudaDeviceCount() < 2)
    GTEST_SKIP() << "needs 2 GPUs (a renderer on cuda:1 called with cuda:0 current); " << cudaDeviceCount()
                 << " present";
  const test::TinyScene scene(320, 240);
  const Pose pose = test::TinyScene::viewFrom(40.0f, 1.6f);
  const synth::RenderResult truth = scene.render(pose);
  const auto vertices = backProjectToWorld(truth.depth, scene.camera(), pose);
  const MaskResult expected = renderMask(Device::cpu(), vertices, truth.depth, scene.camera(), pose, scene.boxes);
  HF_CUDA_CHECK(cudaSetDevice(0));
  {
    MaskRenderer gpu(Device::cuda(1));
    EXPECT_EQ(currentCudaDevice(), 0) << "after construction";
    for (int k = 0; k < 2; ++k) {  // the second call reuses the buffers made on cuda:1
      EXPECT_EQ(gpu.render(vertices, truth.depth, scene.camera(), pose, scene.boxes).mask, expected.mask);
      EXPECT_EQ(currentCudaDevice(), 0) << "after render " << k;
      EXPECT_EQ(gpu.renderFromDepth(truth.depth, truth.depth, scene.camera(), pose, scene.boxes).objects.size(),
                expected.objects.size());
      EXPECT_EQ(currentCudaDevice(), 0) << "after renderFromDepth " << k;
    }
    MaskRenderer other(Device::cuda(0));
    other.render(vertices, truth.depth, scene.camera(), pose, scene.boxes);
    other = std::move(gpu);  // frees cuda:0's buffers, takes cuda:1's
    EXPECT_EQ(currentCudaDevice(), 0) << "after move assignment";
    EXPECT_EQ(other.render(vertices, truth.depth, scene.camera(), pose, scene.boxes).mask, expected.mask);
  }
  EXPECT_EQ(currentCudaDevice(), 0) << "after destruction";
}

}  // namespace
}  // namespace hf::annotate
