// Synthetic frame throughput at 640x480: a room with three chairs and five clutter
// objects (~50k triangles), rendered and passed through the Kinect noise model. The
// frames/s counter is the figure of the issue (>= 20 on a 2-core machine). Procedural
// models are used so the number does not depend on ../shared/data; the *RealModels
// variants use the shared models when present.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

#include "hf/synth/FrameSynthesizer.h"
#include "hf/synth/MeshLoader.h"
#include "hf/synth/Presets.h"
#include "hf/synth/SceneBuilder.h"
#include "hf/synth/Trajectory.h"

namespace hf::bench {
namespace {

using namespace hf::synth;

// Three chairs, five clutter objects and two wall props in a lounge; `detail` sets the
// facets of round parts so the procedural scene has about 50k triangles.
SceneSet benchmarkScene(bool realModels) {
  PresetOptions options;
  options.frames = 1;
  if (realModels) {
    const std::filesystem::path models = std::filesystem::path(HF_SHARED_DATA) / "models";
    if (std::filesystem::is_directory(models)) options.modelsFolder = models;
  }
  SceneSet set = makePreset("chairs-train", options);
  Scene scene = set.scenes.front();
  scene.name = "bench";
  scene.objects.clear();
  const char* chairs[3] = {"chair-dining", "chair-office", "chair-upholstered"};
  for (int i = 0; i < 3; ++i) {
    ObjectSpec chair;
    chair.id = i + 1;
    chair.classId = i + 1;
    chair.model = chairs[i];
    chair.placement.position = Eigen::Vector2f(-0.9f + 0.9f * float(i), 0.3f * float(i % 2));
    chair.placement.yawDegrees = 40.0f * float(i);
    scene.objects.push_back(chair);
  }
  scene.props.resize(2);  // bookcase and sofa at the walls
  const char* clutter[5] = {"table", "box", "bin", "ball", "stool"};
  for (int i = 0; i < 5; ++i) {
    PropSpec prop;
    prop.name = std::string("clutter") + std::to_string(i);
    prop.model = clutter[i];
    prop.placement.position = Eigen::Vector2f(-1.6f + 0.8f * float(i), 1.3f);
    scene.props.push_back(prop);
  }
  if (!realModels)
    for (auto& [name, model] : set.models) {
      model.detail = 96;  // ~50k triangles in all
    }
  set.scenes = {scene};
  return set;
}

struct Fixture {
  explicit Fixture(bool realModels) : set(benchmarkScene(realModels)), models(set) {
    built = std::make_unique<BuiltScene>(buildScene(set, set.scenes.front(), models));
    OrbitTrajectory orbit;
    orbit.target = {0.0f, 0.4f, 0.45f};
    orbit.azimuthDegrees = {-30.0f, 30.0f};
    orbit.distanceMetres = {2.6f};
    orbit.heightMetres = {1.4f};
    poses = generateTrajectory(orbit, 16, 4.0, 1);
  }
  SceneSet set;
  ModelLibrary models;
  std::unique_ptr<BuiltScene> built;
  std::vector<Pose> poses;
};

Fixture& fixture(bool realModels) {
  static Fixture procedural(false);
  if (!realModels) return procedural;
  static Fixture real(true);
  return real;
}

void reportScene(benchmark::State& state, const Fixture& f) {
  state.counters["triangles"] = double(f.built->geometry.triangleCount());
  state.counters["frames/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_SynthFrame(benchmark::State& state) {
  Fixture& f = fixture(state.range(0) != 0);
  const KinectNoiseModel noise(f.set.noise, 7);
  SyntheticFrame frame;
  std::int64_t i = 0;
  for (auto _ : state) {
    synthesizeFrame(*f.built, f.set.camera, noise, f.poses[std::size_t(i % 16)], i, 0.1 * double(i), frame);
    benchmark::DoNotOptimize(frame.sensorDepth.data());
    ++i;
  }
  reportScene(state, f);
}
BENCHMARK(BM_SynthFrame)->ArgName("realModels")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Render(benchmark::State& state) {
  Fixture& f = fixture(false);
  RenderResult result;
  std::int64_t i = 0;
  for (auto _ : state) {
    render(f.built->geometry, f.set.camera, f.poses[std::size_t(i++ % 16)], result);
    benchmark::DoNotOptimize(result.depth.data());
  }
  reportScene(state, f);
  state.counters["Mrays/s"] = benchmark::Counter(double(state.iterations()) * 640 * 480 * 1e-6, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Render)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_DepthNoise(benchmark::State& state) {
  Fixture& f = fixture(false);
  const RenderResult clean = render(f.built->geometry, f.set.camera, f.poses[0]);
  const KinectNoiseModel noise(f.set.noise, 7);
  Image<float> depth;
  std::int64_t i = 0;
  for (auto _ : state) {
    noise.applyDepth(clean, f.set.camera, i++, depth);
    benchmark::DoNotOptimize(depth.data());
  }
  state.counters["frames/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DepthNoise)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ColourNoise(benchmark::State& state) {
  Fixture& f = fixture(false);
  const RenderResult clean = render(f.built->geometry, f.set.camera, f.poses[0]);
  const KinectNoiseModel noise(f.set.noise, 7);
  Image<Rgb8> colour;
  std::int64_t i = 0;
  for (auto _ : state) {
    noise.applyColour(clean.radiance, i, 0.1 * double(i), colour);
    ++i;
    benchmark::DoNotOptimize(colour.data());
  }
  state.counters["frames/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ColourNoise)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_BuildScene(benchmark::State& state) {
  const SceneSet set = benchmarkScene(false);
  for (auto _ : state) {
    ModelLibrary models(set);
    BuiltScene built = buildScene(set, set.scenes.front(), models);
    benchmark::DoNotOptimize(built.geometry.triangleCount());
  }
}
BENCHMARK(BM_BuildScene)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace hf::bench
