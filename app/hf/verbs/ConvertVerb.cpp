// hf convert SOURCE DATASET: copies the frames of any source into a dataset folder
// (DESIGN.md, "Dataset folder"): colour PNG, depth PNG in millimetres, an all-background
// mask and an empty object list per frame, camera.json from the source's intrinsics.

#include <algorithm>
#include <cstdio>
#include <optional>

#include "ProgressBar.h"
#include "Verb.h"
#include "hf/core/Progress.h"
#include "hf/io/DatasetWriter.h"
#include "hf/io/DepthConversion.h"
#include "hf/io/FrameSource.h"

namespace hf::cli {

void declareConvert(ArgParser& parser) {
  parser.positional("SOURCE", "a TUM, 7-Scenes or dataset folder, an .oni file, or \"openni\"")
      .positional("DATASET", "the dataset folder to write (created if needed)")
      .option({"--frames", "-n"}, "N", "write at most N frames (default: all; required for a live sensor)")
      .option({"--every", "-k"}, "K", "keep every K-th frame of the source", "1")
      .flag({"--append"}, "add the frames to an existing dataset with the same camera")
      .option({"--threads"}, "T", "writer threads (0: one per core)", "0")
      .option({"--png-level"}, "L", "zlib level of the PNGs, 0 (fastest) to 9 (smallest)", "1")
      .option({"--intrinsics"}, "FILE", "intrinsics of a TUM folder: a camera.json or one line `fx fy cx cy`")
      .epilog("Example: hf convert ../shared/data/oni/bin/data/test.oni /tmp/oni-dataset --every 2");
}

int runConvert(const VerbContext& context) {
  const ParsedArgs& args = context.args;
  const std::int64_t maxFrames = args.given("--frames") ? args.integer("--frames", 1) : 0;  // 0: no limit
  const std::int64_t every = args.integer("--every", 1);
  io::DatasetWriter::Options writerOptions;
  writerOptions.threads = int(args.integer("--threads", 0, 1024));
  writerOptions.png.compressionLevel = int(args.integer("--png-level", 0, 9));
  writerOptions.append = args.flag("--append");
  io::SourceOptions sourceOptions;
  if (auto file = args.optionalValue("--intrinsics")) sourceOptions.intrinsicsFile = *file;

  const auto source = io::openFrameSource(args.positional("SOURCE"), sourceOptions);
  const std::optional<std::int64_t> sourceFrames = source->frameCount();
  if (!sourceFrames && maxFrames == 0)
    throw UsageError("a live source has no end: give --frames N, how many frames to record");
  std::int64_t expected = sourceFrames ? (*sourceFrames + every - 1) / every : maxFrames;
  if (maxFrames > 0) expected = std::min(expected, maxFrames);

  const Intrinsics intrinsics = source->intrinsics();
  io::DatasetWriter writer(args.positional("DATASET"), io::DatasetInfo{intrinsics, io::kMillimetre}, writerOptions);

  ProgressBar bar(context.err, context.terminal);
  Progress progress(bar.callback());
  progress.setStage("convert");
  std::int64_t read = 0, written = 0;
  while (maxFrames == 0 || written < maxFrames) {
    std::optional<io::Frame> frame = source->next();
    if (!frame) break;
    if (read++ % every != 0) continue;
    io::DatasetFrame out;
    out.index = written;
    out.depthMm = io::depthImageToMillimetres(frame->depth);
    out.mask = Image<std::uint16_t>(frame->depth.width(), frame->depth.height(), 0);
    out.color = std::move(frame->color);
    writer.write(std::move(out));
    ++written;
    progress.update(expected > 0 ? double(written) / double(expected) : 1.0);
  }
  writer.close();
  progress.finish();
  bar.finish();

  context.out << "wrote " << written << (written == 1 ? " frame" : " frames") << " of " << source->location()
              << " to " << writer.folder().string() << " (" << intrinsics.toString() << ")\n";
  return 0;
}

}  // namespace hf::cli
