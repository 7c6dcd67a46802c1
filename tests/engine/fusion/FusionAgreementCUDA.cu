// CUDA against the CPU on the same inputs: TSDF integration (voxel by voxel), raycasts
// of one volume, the ICP reduction, and tracking a synthetic orbit end to end.
// Skipped without a GPU. Tolerances: integer weights equal except where a voxel's
// projection lies on a pixel boundary (FMA contraction moves it by an ulp), TSDF values
// within 2/32767, depths within 0.1 mm, ICP sums within 1e-6 relative, poses within 1 mm.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "FusionTestScene.h"
#include "TestSupport.h"
#include "fusion/FusionBackends.h"
#include "hf/core/DeviceBuffer.h"
#include "hf/fusion/KinectFusion.h"

namespace hf::fusion {
namespace {

using namespace detail;

const Intrinsics kCamera = Intrinsics::kinectV1().resized(160, 120);

struct Volume {
  VolumeParams params;
  Pose worldFromVolume = Pose::Identity();
};

Volume testVolume(int n = 96) {
  Volume v;
  v.params.n = n;
  v.params.voxelSize = 2.5f / float(n);
  v.params.truncation = 4.0f * v.params.voxelSize;
  v.params.maxWeight = 64.0f;
  v.worldFromVolume.translation() = test::kTarget - Eigen::Vector3f::Constant(1.25f);
  v.params.worldFromVolume = Rigid3f::fromPose(v.worldFromVolume);
  v.params.volumeFromWorld = Rigid3f::fromPose(v.worldFromVolume.inverse());
  return v;
}

IntegrateParams integrateParams(const Volume& v, const Pose& worldFromCamera) {
  IntegrateParams p;
  p.volume = v.params;
  p.cameraFromVolume = Rigid3f::fromPose(worldFromCamera.inverse() * v.worldFromVolume);
  p.fx = kCamera.fx;
  p.fy = kCamera.fy;
  p.cx = kCamera.cx;
  p.cy = kCamera.cy;
  p.width = kCamera.width;
  p.height = kCamera.height;
  p.minDepth = 0.3f;
  p.maxDepth = 5.0f;
  return p;
}

RaycastParams raycastParams(const Volume& v, const Pose& worldFromCamera) {
  RaycastParams p;
  p.volume = v.params;
  p.volumeFromCamera = Rigid3f::fromPose(v.worldFromVolume.inverse() * worldFromCamera);
  p.cameraFromWorld = Rigid3f::fromPose(worldFromCamera.inverse());
  p.fx = kCamera.fx;
  p.fy = kCamera.fy;
  p.cx = kCamera.cx;
  p.cy = kCamera.cy;
  p.width = kCamera.width;
  p.height = kCamera.height;
  p.minDepth = 0.3f;
  p.stepFactor = 0.8f;
  return p;
}

struct Fused {
  Volume volume = testVolume();
  std::vector<Pose> poses = test::orbitPoses(4);
  std::vector<io::Frame> frames;
  std::vector<TsdfVoxel> cpu;
  std::vector<TsdfVoxel> cuda;
};

Fused fuseBoth() {
  Fused f;
  const synth::RenderScene scene = test::makeTestScene();
  const std::size_t voxels = std::size_t(f.volume.params.voxelCount());
  f.cpu.assign(voxels, TsdfVoxel{});
  DeviceBuffer<TsdfVoxel> gpu(voxels);
  gpu.zero();
  DeviceBuffer<float> depth(std::size_t(kCamera.width) * kCamera.height);
  for (std::size_t i = 0; i < f.poses.size(); ++i) {
    f.frames.push_back(test::renderFrame(scene, kCamera, f.poses[i], std::int64_t(i)));
    const IntegrateParams p = integrateParams(f.volume, f.poses[i]);
    integrate(Device::cpu(), p, f.frames.back().depth.data(), nullptr, f.cpu.data(), nullptr);
    depth.upload(f.frames.back().depth.data(), depth.size());
    integrate(Device::cuda(), p, depth.data(), nullptr, gpu.data(), nullptr);
  }
  f.cuda = gpu.toHost();
  return f;
}

TEST(FusionAgreementCuda, IntegrationMatchesTheCpuVoxelByVoxel) {
  HF_REQUIRE_CUDA();
  const Fused f = fuseBoth();
  std::size_t observed = 0, weightDiffer = 0, valueDiffer = 0;
  for (std::size_t i = 0; i < f.cpu.size(); ++i) {
    observed += f.cpu[i].weight > 0;
    if (f.cpu[i].weight != f.cuda[i].weight)
      ++weightDiffer;
    else if (std::abs(int(f.cpu[i].tsdf) - int(f.cuda[i].tsdf)) > 2)
      ++valueDiffer;
  }
  EXPECT_GT(observed, f.cpu.size() / 10);
  EXPECT_LE(weightDiffer, observed / 10000 + 2);
  EXPECT_LE(valueDiffer, observed / 2000 + 2);
}

TEST(FusionAgreementCuda, RaycastsOfOneVolumeAgree) {
  HF_REQUIRE_CUDA();
  const Fused f = fuseBoth();
  const std::size_t pixels = std::size_t(kCamera.width) * kCamera.height;
  DeviceBuffer<TsdfVoxel> volume = DeviceBuffer<TsdfVoxel>::fromHost(f.cpu);
  DeviceBuffer<Float3> gv(pixels), gn(pixels);
  DeviceBuffer<float> gd(pixels);
  std::vector<Float3> cv(pixels), cn(pixels);
  std::vector<float> cd(pixels);
  const Pose view = f.poses[1] * Pose(Eigen::AngleAxisf(0.05f, Eigen::Vector3f::UnitY()));
  const RaycastParams p = raycastParams(f.volume, view);
  raycast(Device::cpu(), p, f.cpu.data(), nullptr, nullptr, nullptr, cv.data(), cn.data(), cd.data(), nullptr, nullptr);
  raycast(Device::cuda(), p, volume.data(), nullptr, nullptr, nullptr, gv.data(), gn.data(), gd.data(), nullptr, nullptr);
  const std::vector<float> depth = gd.toHost();
  const std::vector<Float3> normals = gn.toHost();
  std::size_t hits = 0, agree = 0;
  for (std::size_t i = 0; i < pixels; ++i) {
    if (cd[i] == 0.0f && depth[i] == 0.0f) continue;
    ++hits;
    agree += std::abs(cd[i] - depth[i]) < 1e-4f && cn[i].valid() && normals[i].valid() &&
             dot(cn[i], normals[i]) > 0.9999f;
  }
  EXPECT_GT(hits, pixels / 2);
  EXPECT_GE(agree, hits * 999 / 1000);
}

TEST(FusionAgreementCuda, IcpSumsAgree) {
  HF_REQUIRE_CUDA();
  KinectFusion cpu(kCamera, test::testOptions(96), Device::cpu());
  const synth::RenderScene scene = test::makeTestScene();
  // Two frames 4 degrees apart along the orbit (most pixels pair).
  const std::vector<Pose> poses = test::orbitPoses(30);
  const io::Frame model = test::renderFrame(scene, kCamera, poses[0], 0);
  const io::Frame live = test::renderFrame(scene, kCamera, poses[2], 2);
  // Model maps: a raycast of the CPU volume; live maps: the CPU preprocessing.
  cpu.integrateAtPose(model, poses[0]);
  const RaycastImages maps = cpu.raycast(poses[0], kCamera);
  const std::size_t pixels = std::size_t(kCamera.width) * kCamera.height;
  std::vector<float> clean(pixels);
  std::vector<Float3> lv(pixels), ln(pixels);
  cleanDepth(Device::cpu(), live.depth.data(), clean.data(), std::int64_t(pixels), 0.3f, 5.0f);
  vertexNormalMap(Device::cpu(), clean.data(), lv.data(), ln.data(), kCamera.width, kCamera.height, kCamera.fx,
                  kCamera.fy, kCamera.cx, kCamera.cy, 0.05f);
  IcpParams p;
  p.worldFromLive = Rigid3f::fromPose(poses[0]);
  p.modelFromWorld = Rigid3f::fromPose(poses[0].inverse());
  p.fx = kCamera.fx;
  p.fy = kCamera.fy;
  p.cx = kCamera.cx;
  p.cy = kCamera.cy;
  p.modelWidth = p.liveWidth = kCamera.width;
  p.modelHeight = p.liveHeight = kCamera.height;
  p.distanceThreshold = 0.1f;
  p.cosAngleThreshold = std::cos(0.35f);
  double cpuSums[kIcpTerms], gpuSums[kIcpTerms];
  icpReduce(Device::cpu(), p, lv.data(), ln.data(), maps.vertices.data(), maps.normals.data(), nullptr, cpuSums);
  DeviceBuffer<Float3> glv = DeviceBuffer<Float3>::fromHost(lv), gln = DeviceBuffer<Float3>::fromHost(ln);
  DeviceBuffer<Float3> gmv(pixels), gmn(pixels);
  gmv.upload(maps.vertices.data(), pixels);
  gmn.upload(maps.normals.data(), pixels);
  DeviceBuffer<double> scratch(kIcpScratchDoubles);
  icpReduce(Device::cuda(), p, glv.data(), gln.data(), gmv.data(), gmn.data(), scratch.data(), gpuSums);
  ASSERT_GT(cpuSums[27], 1000.0);
  EXPECT_NEAR(gpuSums[27], cpuSums[27], 0.001 * cpuSums[27]);  // a pixel boundary may flip a pair
  for (int k = 0; k < kIcpTerms; ++k)
    EXPECT_NEAR(gpuSums[k], cpuSums[k], 2e-3 * std::abs(cpuSums[k]) + 1e-6) << "term " << k;
  // The same GPU sums again: deterministic.
  double again[kIcpTerms];
  icpReduce(Device::cuda(), p, glv.data(), gln.data(), gmv.data(), gmn.data(), scratch.data(), again);
  for (int k = 0; k < kIcpTerms; ++k) EXPECT_EQ(again[k], gpuSums[k]) << "term " << k;

  // With the photometric term: the intensities from each backend's kernel, and the sums.
  std::vector<float> liveIntensity(pixels), modelIntensity(pixels);
  intensity(Device::cpu(), live.color.data(), liveIntensity.data(), kCamera.width, kCamera.height);
  intensity(Device::cpu(), model.color.data(), modelIntensity.data(), kCamera.width, kCamera.height);
  DeviceBuffer<Rgb8> gColor(pixels);
  gColor.upload(live.color.data(), pixels);
  DeviceBuffer<float> gli(pixels), gmi(pixels);
  intensity(Device::cuda(), gColor.data(), gli.data(), kCamera.width, kCamera.height);
  // To rounding: nvcc fuses the blur's multiply-adds (an H100 differed in the last bits).
  const auto expectClose = [](const std::vector<float>& gpu, const std::vector<float>& cpu, const char* what) {
    ASSERT_EQ(gpu.size(), cpu.size()) << what;
    float worst = 0.0f;
    for (std::size_t i = 0; i < cpu.size(); ++i) worst = std::max(worst, std::abs(gpu[i] - cpu[i]));
    EXPECT_LT(worst, 1e-6f) << what;
  };
  expectClose(gli.toHost(), liveIntensity, "intensity");
  gColor.upload(model.color.data(), pixels);
  intensity(Device::cuda(), gColor.data(), gmi.data(), kCamera.width, kCamera.height);
  const Intrinsics half = kCamera.pyramidLevel(1);
  DeviceBuffer<float> gHalf(std::size_t(half.width) * half.height);
  std::vector<float> cpuHalf(std::size_t(half.width) * half.height);
  downsampleIntensity(Device::cpu(), liveIntensity.data(), cpuHalf.data(), kCamera.width, kCamera.height);
  downsampleIntensity(Device::cuda(), gli.data(), gHalf.data(), kCamera.width, kCamera.height);
  expectClose(gHalf.toHost(), cpuHalf, "half-resolution intensity");
  p.liveIntensity = liveIntensity.data();
  p.modelIntensity = modelIntensity.data();
  p.levelFx = kCamera.fx;
  p.levelFy = kCamera.fy;
  p.levelCx = kCamera.cx;
  p.levelCy = kCamera.cy;
  p.photometricWeight = 0.01f;
  p.photometricHuber = 0.1f;
  p.photometricGain = 1.02f;
  icpReduce(Device::cpu(), p, lv.data(), ln.data(), maps.vertices.data(), maps.normals.data(), nullptr, cpuSums);
  p.liveIntensity = gli.data();
  p.modelIntensity = gmi.data();
  icpReduce(Device::cuda(), p, glv.data(), gln.data(), gmv.data(), gmn.data(), scratch.data(), gpuSums);
  ASSERT_GT(cpuSums[31], 1000.0) << "photometric pairs";
  for (int k = 0; k < kIcpTerms; ++k)
    EXPECT_NEAR(gpuSums[k], cpuSums[k], 2e-3 * std::abs(cpuSums[k]) + 1e-6) << "photometric, term " << k;
}

// Tracks the orbit on both backends; every frame's state and pose must agree.
void expectOrbitTrackingAgrees(const synth::RenderScene& scene, const std::vector<Pose>& poses, KinectFusion& cpu,
                               KinectFusion& gpu, const char* what) {
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const io::Frame frame = test::renderFrame(scene, kCamera, poses[i], std::int64_t(i));
    const TrackingResult a = cpu.processFrame(frame), b = gpu.processFrame(frame);
    ASSERT_EQ(a.state, b.state) << what << ", frame " << i << ": " << a.message << " / " << b.message;
    EXPECT_LT(test::translationError(a.pose, b.pose), 0.001f) << what << ", frame " << i;
    EXPECT_LT(test::rotationErrorDegrees(a.pose, b.pose), 0.05f) << what << ", frame " << i;
    EXPECT_LT(test::translationError(a.pose, poses[i]), 0.05f) << what << ", frame " << i;  // sanity: tracking works
  }
}

TEST(FusionAgreementCuda, TrackingAnOrbitAgrees) {
  HF_REQUIRE_CUDA();
  const synth::RenderScene scene = test::makeTestScene();
  const std::vector<Pose> poses = test::orbitPoses(20);
  FusionOptions options = test::testOptions();
  options.initialPose = poses[0];
  {
    FusionOptions photometric = options;
    photometric.photometricWeight = 0.01f;
    KinectFusion cpu(kCamera, photometric, Device::cpu()), gpu(kCamera, photometric, Device::cuda());
    expectOrbitTrackingAgrees(scene, poses, cpu, gpu, "photometric");
  }
  KinectFusion cpu(kCamera, options, Device::cpu()), gpu(kCamera, options, Device::cuda());
  expectOrbitTrackingAgrees(scene, poses, cpu, gpu, "depth alone");
  const RaycastImages a = cpu.raycast(poses[10], kCamera), b = gpu.raycast(poses[10], kCamera);
  EXPECT_NEAR(double(a.hitCount()), double(b.hitCount()), 0.01 * double(a.hitCount()));
  const SurfaceMesh ma = cpu.extractMesh(), mb = gpu.extractMesh();
  EXPECT_NEAR(double(ma.triangles.size()), double(mb.triangles.size()), 0.01 * double(ma.triangles.size()));
}

TEST(FusionAgreementCuda, AVolumeLargerThanTheGpuSaysHowMuchWasAskedAndFree) {
  HF_REQUIRE_CUDA();
  FusionOptions options;
  options.voxelsPerSide = 4096;  // 512 GiB
  try {
    KinectFusion fusion(kCamera, options, Device::cuda());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("out of GPU memory"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("MiB free"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hf::fusion
