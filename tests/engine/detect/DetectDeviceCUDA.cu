// A Detector runs on the device it was built for, whichever device the calling thread
// has current, and leaves the caller's current device as it was (core/DeviceGuard.h);
// setOptions re-derives the walk on the device without another tree upload; the
// device-side Hough projections and cells are the CPU's, bit for bit. The multi-GPU
// cases skip on a machine with one GPU. Built only in CUDA builds.

#include <cuda_runtime_api.h>
#include <gtest/gtest.h>

#include <thread>

#include "DetectTestSupport.h"
#include "TestSupport.h"
#include "hf/core/CudaCheck.h"
#include "hf/core/DeviceGuard.h"
#include "hf/detect/Detector.h"

namespace hf::detect {
namespace {

struct Scene {
  Image<Rgb8> color;
  Image<float> depth;
  std::vector<forest::Tree> trees{test::randomTree(0, 7), test::randomTree(1, 7)};
  Scene() { test::patchFrame({{100, 100, 220, 200, 1.5f}, {300, 250, 420, 400, 2.5f}}, color, depth); }
};

DetectorOptions lowThreshold(int depth = 0) {
  DetectorOptions options;
  options.meanShift.threshold = 0.0f;
  options.depth = depth;
  return options;
}

void expectSameVotes(Detector& cpu, Detector& gpu) {
  EXPECT_EQ(cpu.houghSpace().mass, gpu.houghSpace().mass);
  for (HoughView view : {HoughView::AlongZ, HoughView::AlongY})
    EXPECT_EQ(cpu.houghProjection(view).mass, gpu.houghProjection(view).mass);  // integer sums, one rounding
  std::int64_t cpuAbove = 0, gpuAbove = 0;
  const std::vector<HoughCell> a = cpu.houghCellsAbove(1e-5f, 5000, &cpuAbove);
  const std::vector<HoughCell> b = gpu.houghCellsAbove(1e-5f, 5000, &gpuAbove);
  EXPECT_EQ(cpuAbove, gpuAbove);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].ix, b[k].ix);
    EXPECT_EQ(a[k].iy, b[k].iy);
    EXPECT_EQ(a[k].iz, b[k].iz);
    EXPECT_EQ(a[k].mass, b[k].mass);
  }
}

TEST(DetectDeviceCuda, ProjectionsCellsAndDepthChangesAgreeWithTheCpu) {
  HF_REQUIRE_CUDA();
  const Scene scene;
  Detector cpu(scene.trees, lowThreshold(), Device::cpu());
  Detector gpu(scene.trees, lowThreshold(), Device::cuda(0));
  for (int depth : {0, 3, 7, 1}) {
    cpu.setOptions(lowThreshold(depth));
    gpu.setOptions(lowThreshold(depth));
    const FrameDetections a = cpu.detect(scene.color, scene.depth, Intrinsics::kinectV1());
    const FrameDetections b = gpu.detect(scene.color, scene.depth, Intrinsics::kinectV1());
    EXPECT_EQ(a.totalVotes, b.totalVotes) << "depth " << depth;
    EXPECT_EQ(a.detections.size(), b.detections.size()) << "depth " << depth;
    expectSameVotes(cpu, gpu);
    // The same as a detector built for that depth.
    Detector fresh(scene.trees, lowThreshold(depth), Device::cuda(0));
    fresh.detect(scene.color, scene.depth, Intrinsics::kinectV1());
    EXPECT_EQ(fresh.houghSpace().mass, gpu.houghSpace().mass) << "depth " << depth;
  }
  EXPECT_EQ(gpu.treeUploads(), 1);
}

TEST(DetectDeviceCuda, DetectorRunsOnTheDeviceItWasBuiltForAndKeepsTheCallersDevice) {
  HF_REQUIRE_CUDA();
  if (cudaDeviceCount() < 2)
    GTEST_SKIP() << "needs 2 GPUs (a detector on cuda:1 called with cuda:0 current); " << cudaDeviceCount()
                 << " present";
  const Scene scene;
  Detector cpu(scene.trees, lowThreshold(), Device::cpu());
  cpu.detect(scene.color, scene.depth, Intrinsics::kinectV1());
  HF_CUDA_CHECK(cudaSetDevice(0));
  {
    Detector gpu(scene.trees, lowThreshold(), Device::cuda(1));
    EXPECT_EQ(currentCudaDevice(), 0) << "after construction";
    const FrameDetections b = gpu.detect(scene.color, scene.depth, Intrinsics::kinectV1());
    EXPECT_EQ(currentCudaDevice(), 0) << "after detect";
    EXPECT_EQ(cpu.detect(scene.color, scene.depth, Intrinsics::kinectV1()).totalVotes, b.totalVotes);
    expectSameVotes(cpu, gpu);
    EXPECT_EQ(currentCudaDevice(), 0) << "after the Hough queries";
    HoughRegion sphere;
    sphere.centre = {0.0f, 0.0f, 2.0f};
    EXPECT_EQ(cpu.retrieve({sphere})[0].classScores, gpu.retrieve({sphere})[0].classScores);
    EXPECT_EQ(cpu.evaluationBlocks().size(), gpu.evaluationBlocks().size());
    EXPECT_EQ(currentCudaDevice(), 0) << "after retrieve and evaluationBlocks";
    gpu.setOptions(lowThreshold(4));
    EXPECT_EQ(currentCudaDevice(), 0) << "after setOptions";
    // From another thread, whose current device is cuda:0 too.
    std::thread worker([&] {
      HF_CUDA_CHECK(cudaSetDevice(0));
      gpu.detect(scene.color, scene.depth, Intrinsics::kinectV1());
      EXPECT_EQ(currentCudaDevice(), 0) << "on the worker";
    });
    worker.join();
    cpu.setOptions(lowThreshold(4));
    cpu.detect(scene.color, scene.depth, Intrinsics::kinectV1());
    expectSameVotes(cpu, gpu);
  }
  EXPECT_EQ(currentCudaDevice(), 0) << "after destruction";
}

}  // namespace
}  // namespace hf::detect
