// KinectFusion speed at 640x480: whole frames (preprocess + track + integrate +
// raycast) over the first frames of the 7-Scenes redkitchen sequence when present, else
// a synthetic orbit, with a 256^3 and a 512^3 volume, on the CPU (and CUDA when built
// and present). Counters: per-stage and total ms/frame (the figures of the issue).

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <vector>

#include "hf/core/Device.h"
#include "hf/fusion/KinectFusion.h"
#include "hf/io/FrameSource.h"
#include "hf/synth/ProceduralMeshes.h"
#include "hf/synth/Renderer.h"
#include "hf/synth/Trajectory.h"

namespace hf::bench {
namespace {

constexpr int kFrames = 20;

struct Sequence {
  Intrinsics intrinsics;
  std::vector<io::Frame> frames;
  bool real = false;
};

Sequence synthetic() {
  Sequence sequence;
  sequence.intrinsics = Intrinsics::kinectV1();
  synth::RenderScene scene;
  scene.setRoom(synth::Room{});
  synth::Material material;
  scene.addMesh(synth::makeBox({0.3f, -0.4f, 0.0f}, {0.8f, 0.1f, 0.7f}, material), Eigen::Affine3f::Identity(), 1, 1);
  scene.addMesh(synth::makeSphere({-0.3f, 0.4f, 0.4f}, 0.35f, 48, material), Eigen::Affine3f::Identity(), 2, 1);
  scene.build();
  synth::OrbitTrajectory orbit;
  orbit.target = Eigen::Vector3f(0.0f, 0.0f, 0.5f);
  orbit.azimuthDegrees = {0.0f, 10.0f};
  const std::vector<Pose> poses = synth::generateTrajectory(orbit, kFrames, kFrames / 30.0, 1);
  for (int i = 0; i < kFrames; ++i) {
    const synth::RenderResult r = synth::render(scene, sequence.intrinsics, poses[std::size_t(i)]);
    io::Frame frame;
    frame.index = i;
    frame.timestamp = i / 30.0;
    frame.depth = r.depth;
    frame.color = Image<Rgb8>(r.depth.width(), r.depth.height(), Rgb8{128, 128, 128});
    sequence.frames.push_back(std::move(frame));
  }
  return sequence;
}

const Sequence& sequence() {
  static const Sequence cached = [] {
    const std::filesystem::path folder =
        std::filesystem::path(HF_SHARED_DATA) / "7scenes-redkitchen-000-299" / "data";
    if (!std::filesystem::is_directory(folder)) return synthetic();
    Sequence s;
    s.real = true;
    auto source = io::openFrameSource(folder.string());
    s.intrinsics = source->intrinsics();
    for (int i = 0; i < kFrames; ++i) s.frames.push_back(*source->next());
    return s;
  }();
  return cached;
}

// Frames are fed forwards then backwards, so the motion stays continuous over any
// number of iterations.
void fuseFrames(benchmark::State& state, const Device& device) {
  const Sequence& seq = sequence();
  fusion::FusionOptions options;
  options.voxelsPerSide = int(state.range(0));
  options.volumeSize = seq.real ? 4.0f : 3.0f;
  options.volumeNearDistance = seq.real ? -1.0f : 0.2f;
  options.profile = true;
  fusion::KinectFusion fusion(seq.intrinsics, options, device);
  fusion.processFrame(seq.frames[0]);
  fusion.processFrame(seq.frames[1]);
  const_cast<StageTimings&>(fusion.timings()).clear();
  int index = 1, direction = 1;
  std::int64_t processed = 0, lost = 0;
  for (auto _ : state) {
    if (index + direction < 0 || index + direction >= kFrames) direction = -direction;
    index += direction;
    const fusion::TrackingResult result = fusion.processFrame(seq.frames[std::size_t(index)]);
    lost += result.state == fusion::TrackingState::Lost;
    ++processed;
  }
  double total = 0.0;
  for (const StageTiming& stage : fusion.timings().stages()) {
    state.counters[stage.name + "_ms"] = 1e3 * stage.totalSeconds / double(processed);
    total += stage.totalSeconds;
  }
  state.counters["total_ms"] = 1e3 * total / double(processed);
  state.counters["lost"] = double(lost);
  state.counters["real_data"] = seq.real ? 1.0 : 0.0;
  state.SetLabel(device.toString() + (seq.real ? " 7scenes" : " synthetic"));
}

void BM_FusionFrameCpu(benchmark::State& state) { fuseFrames(state, Device::cpu()); }
BENCHMARK(BM_FusionFrameCpu)->Arg(256)->Arg(512)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

void BM_FusionFrameCuda(benchmark::State& state) {
  if (cudaDeviceCount() == 0) {
    state.SkipWithError("no CUDA GPU present");
    return;
  }
  fuseFrames(state, Device::cuda(0));
}
BENCHMARK(BM_FusionFrameCuda)->Arg(256)->Arg(512)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

}  // namespace
}  // namespace hf::bench
