#pragma once
// Shared set-up of the window's tests: temporary folders, a tiny synthetic benchmark
// written to disk (TUM folders with boxes.json and ground truth, and the generator's own
// dataset with exact masks), and waiting on the engine worker.

#include <QSignalSpy>
#include <QString>
#include <QtTest>
#include <filesystem>
#include <string>

#include "hf/core/Progress.h"
#include "hf/synth/Presets.h"
#include "hf/synth/SyntheticSequenceWriter.h"

namespace hf::ui::test {

/// An empty folder HF_TEST_TMP/<name>, made afresh.
inline std::filesystem::path freshTempDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(HF_TEST_TMP) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

struct TinySynthetic {
  std::filesystem::path tum;      ///< OUT/tum/<sequence>: noisy frames, groundtruth.txt, boxes.json
  std::filesystem::path dataset;  ///< OUT/dataset/<sequence>: the generator's masks
};

/// The `tiny` preset's first sequence written with `frames` frames at width x height
/// under HF_TEST_TMP/<name>.
inline TinySynthetic writeTinySynthetic(const std::string& name, int frames, int width, int height) {
  const std::filesystem::path root = freshTempDir(name) / "synth";
  synth::PresetOptions preset;
  preset.frames = frames;
  preset.width = width;
  preset.height = height;
  synth::SynthOutputOptions output;
  output.writerThreads = 1;
  synth::writeSyntheticDataset(synth::makePreset("tiny", preset), root, output, Progress());
  TinySynthetic result;
  for (const auto& entry : std::filesystem::directory_iterator(root / "tum")) {
    if (!entry.is_directory()) continue;
    if (result.tum.empty() || entry.path() < result.tum) result.tum = entry.path();
  }
  result.dataset = root / "dataset" / result.tum.filename();
  return result;
}

/// Waits until `spy` has at least `count` signals, at most `timeoutMs`.
inline bool waitForCount(QSignalSpy& spy, int count, int timeoutMs = 120000) {
  QElapsedTimer clock;
  clock.start();
  while (spy.count() < count && clock.elapsed() < timeoutMs)
    spy.wait(std::max<int>(1, timeoutMs - int(clock.elapsed())));
  return spy.count() >= count;
}

}  // namespace hf::ui::test
