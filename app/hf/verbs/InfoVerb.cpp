// hf info SOURCE: what a source holds — kind, frame count, resolution, intrinsics, the
// depth range of its first frame and whether it has ground-truth camera poses.

#include <cstdio>
#include <filesystem>
#include <string>

#include "Verb.h"
#include "hf/io/Json.h"
#include "hf/session/Sources.h"

namespace hf::cli {
namespace {

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

void printText(const session::SourceInfo& info, std::ostream& out) {
  const Intrinsics& k = info.intrinsics;
  auto row = [&out](const char* key, const std::string& value) {
    out << key << std::string(14 - std::string(key).size(), ' ') << value << "\n";
  };
  row("source", info.location);
  row("kind", io::toString(info.kind));
  row("frames", info.frames ? std::to_string(*info.frames) : std::string("live"));
  row("resolution", std::to_string(k.width) + "x" + std::to_string(k.height));
  row("intrinsics", "fx=" + fixed(k.fx, 3) + " fy=" + fixed(k.fy, 3) + " cx=" + fixed(k.cx, 3) + " cy=" +
                        fixed(k.cy, 3) + (info.intrinsicsOrigin.empty() ? "" : " (" + info.intrinsicsOrigin + ")"));
  if (!info.first) {
    row("depth", "no frames");
  } else if (info.depth.validPixels == 0) {
    row("depth", "frame " + std::to_string(info.first->index) + ": no valid depth");
  } else {
    const io::DepthSummary& d = info.depth;
    row("depth", "frame " + std::to_string(info.first->index) + ": min " + fixed(d.minMetres, 3) + " m, median " +
                     fixed(d.medianMetres, 3) + " m, max " + fixed(d.maxMetres, 3) + " m, " +
                     fixed(100.0 * d.validFraction, 1) + "% valid");
  }
  row("ground truth", info.groundTruth ? "yes" : "no");
}

void printJson(const session::SourceInfo& info, std::ostream& out) {
  const Intrinsics& k = info.intrinsics;
  io::JsonWriter json;
  auto field = [&json](const char* key, const auto& value) { json.field(key, value); };
  json.beginObject();
  field("source", info.location);
  field("kind", io::toString(info.kind));
  json.key("frames");
  if (info.frames)
    json.value(*info.frames);
  else
    json.valueNull();
  field("live", !info.frames.has_value());
  field("width", k.width);
  field("height", k.height);
  json.key("intrinsics");
  json.beginObject();
  field("fx", k.fx);
  field("fy", k.fy);
  field("cx", k.cx);
  field("cy", k.cy);
  if (!info.intrinsicsOrigin.empty()) field("origin", info.intrinsicsOrigin);
  json.endObject();
  json.key("first_frame");
  if (!info.first) {
    json.valueNull();
  } else {
    const io::DepthSummary& d = info.depth;
    json.beginObject();
    field("index", info.first->index);
    field("timestamp", info.first->timestamp);
    field("valid_fraction", d.validFraction);
    field("depth_min_m", float(d.minMetres));
    field("depth_median_m", float(d.medianMetres));
    field("depth_max_m", float(d.maxMetres));
    json.endObject();
  }
  field("ground_truth", info.groundTruth);
  json.endObject();
  out << json.text() << "\n";
}

int printFolderOfSources(const std::string& location, const std::vector<std::filesystem::path>& sources,
                         bool asJson, std::ostream& out) {
  io::JsonWriter json;
  if (asJson) {
    json.beginObject();
    json.field("folder", location);
    json.key("sources");
    json.beginArray();
  } else {
    out << "folder        " << location << "\n" << "sources       " << sources.size() << "\n";
  }
  for (const std::filesystem::path& path : sources) {
    const auto source = session::openSource(path.string());
    const session::SourceInfo info = session::describeSource(*source, false);
    const Intrinsics& k = info.intrinsics;
    const std::string relative = std::filesystem::relative(path, location).string();
    if (asJson) {
      json.beginObject();
      json.field("source", relative);
      json.field("kind", io::toString(info.kind));
      json.key("frames");
      if (info.frames)
        json.value(*info.frames);
      else
        json.valueNull();
      json.field("width", k.width);
      json.field("height", k.height);
      json.field("ground_truth", info.groundTruth);
      json.endObject();
    } else {
      char line[512];
      std::snprintf(line, sizeof line, "  %-8s %6s frames  %dx%d  %s%s\n", io::toString(info.kind).c_str(),
                    info.frames ? std::to_string(*info.frames).c_str() : "live", k.width, k.height,
                    relative.c_str(), info.groundTruth ? "  (ground truth)" : "");
      out << line;
    }
  }
  if (asJson) {
    json.endArray();
    json.endObject();
    out << json.text() << "\n";
  }
  return 0;
}

}  // namespace

void declareInfo(ArgParser& parser) {
  parser
      .positional("SOURCE", "a TUM, 7-Scenes or dataset folder, an .oni file, \"openni\" or \"openni:URI\" (a live "
                            "sensor), \"synth:PRESET[/SEQUENCE]\" or a scene file .json (rendered on the fly)")
      .flag({"--json"}, "print one JSON object instead of text")
      .option({"--intrinsics"}, "FILE", "intrinsics of a TUM folder: a camera.json or one line `fx fy cx cy`")
      .epilog("Depth statistics are of the first frame, in metres; valid pixels have depth > 0.\n"
              "A folder that holds sources (such as the output of hf synth) lists them, two levels deep.\n"
              "synth:PRESET renders, frame by frame, the sensor frames hf synth --preset PRESET writes to\n"
              "tum/SEQUENCE (SEQUENCE: a folder name such as tiny-walk, a sequence name or an index; default\n"
              "the first).\n"
              "Examples: hf info ../shared/data/oni/bin/data/test.oni --json\n"
              "          hf info synth:tiny/tiny-walk");
}

int runInfo(const VerbContext& context) {
  session::SourceOptions options;
  if (auto file = context.args.optionalValue("--intrinsics")) options.intrinsicsFile = *file;
  const std::string location = context.args.positional("SOURCE");
  std::error_code ec;
  if (std::filesystem::is_directory(location, ec)) {
    bool isSource = true;
    try {
      session::detectSourceKind(location);
    } catch (const Error&) {
      isSource = false;
    }
    if (!isSource) {
      const std::vector<std::filesystem::path> sources = session::findSources(location, 2);
      if (sources.empty()) session::detectSourceKind(location);  // rethrows the reason it is none
      return printFolderOfSources(location, sources, context.args.flag("--json"), context.out);
    }
  }
  const session::SourceInfo info = session::describeSource(location, options);
  if (context.args.flag("--json"))
    printJson(info, context.out);
  else
    printText(info, context.out);
  return 0;
}

}  // namespace hf::cli
