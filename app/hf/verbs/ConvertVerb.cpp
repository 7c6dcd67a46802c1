// hf convert SOURCE DATASET: copies the frames of any source into a dataset folder
// (session::Recorder): colour PNG, depth PNG in millimetres, an all-background mask and
// an empty object list per frame, camera.json from the source's intrinsics.

#include "ProgressBar.h"
#include "Verb.h"
#include "hf/core/Progress.h"
#include "hf/session/Recorder.h"
#include "hf/session/Sources.h"

namespace hf::cli {

void declareConvert(ArgParser& parser) {
  parser.positional("SOURCE", "a TUM, 7-Scenes or dataset folder, an .oni file, \"openni\" or \"openni:URI\", "
                              "\"synth:PRESET[/SEQUENCE]\" or a scene file .json")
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
  session::RecorderOptions options;
  options.maxFrames = args.given("--frames") ? args.integer("--frames", 1) : 0;  // 0: no limit
  options.every = args.integer("--every", 1);
  options.writer.threads = int(args.integer("--threads", 0, 1024));
  options.writer.png.compressionLevel = int(args.integer("--png-level", 0, 9));
  options.writer.append = args.flag("--append");
  session::SourceOptions sourceOptions;
  if (auto file = args.optionalValue("--intrinsics")) sourceOptions.intrinsicsFile = *file;

  auto source = session::openSource(args.positional("SOURCE"), sourceOptions);
  if (!source->frameCount() && options.maxFrames == 0)
    throw UsageError("a live source has no end: give --frames N, how many frames to record");
  session::Recorder recorder(std::move(source), args.positional("DATASET"), options);

  ProgressBar bar(context.err, context.terminal);
  Progress progress(bar.callback());
  progress.setStage("convert");
  const session::RecorderStatus status = recorder.run(progress);
  bar.finish();

  const std::int64_t written = status.framesWritten;
  context.out << "wrote " << written << (written == 1 ? " frame" : " frames") << " of " << recorder.source().location()
              << " to " << recorder.folder().string() << " (" << recorder.intrinsics().toString() << ")\n";
  return 0;
}

}  // namespace hf::cli
