// hf info SOURCE: what a source holds — kind, frame count, resolution, intrinsics, the
// depth range of its first frame and whether it has ground-truth camera poses.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "DepthSummary.h"
#include "Verb.h"
#include "hf/io/FrameSource.h"
#include "hf/io/Json.h"
#include "hf/io/TumSource.h"

namespace hf::cli {
namespace {

struct SourceInfo {
  std::string location;
  std::string kind;
  std::optional<std::int64_t> frames;  ///< nullopt: live
  Intrinsics intrinsics;
  std::string intrinsicsOrigin;  ///< empty when the source does not say
  bool groundTruth = false;
  std::optional<io::Frame> first;
  DepthSummary depth;
};

SourceInfo inspect(const std::string& location, const io::SourceOptions& options) {
  const auto source = io::openFrameSource(location, options);
  SourceInfo info;
  info.location = source->location();
  info.kind = io::toString(source->kind());
  info.frames = source->frameCount();
  info.intrinsics = source->intrinsics();
  info.groundTruth = source->hasGroundTruth();
  if (const auto* tum = dynamic_cast<const io::TumSource*>(source.get()))
    info.intrinsicsOrigin = io::toString(tum->intrinsicsOrigin());
  info.first = source->next();
  if (info.first) info.depth = summarizeDepth(info.first->depth);
  return info;
}

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

void printText(const SourceInfo& info, std::ostream& out) {
  const Intrinsics& k = info.intrinsics;
  auto row = [&out](const char* key, const std::string& value) {
    out << key << std::string(14 - std::string(key).size(), ' ') << value << "\n";
  };
  row("source", info.location);
  row("kind", info.kind);
  row("frames", info.frames ? std::to_string(*info.frames) : std::string("live"));
  row("resolution", std::to_string(k.width) + "x" + std::to_string(k.height));
  row("intrinsics", "fx=" + fixed(k.fx, 3) + " fy=" + fixed(k.fy, 3) + " cx=" + fixed(k.cx, 3) + " cy=" +
                        fixed(k.cy, 3) + (info.intrinsicsOrigin.empty() ? "" : " (" + info.intrinsicsOrigin + ")"));
  if (!info.first) {
    row("depth", "no frames");
  } else if (info.depth.validPixels == 0) {
    row("depth", "frame " + std::to_string(info.first->index) + ": no valid depth");
  } else {
    const DepthSummary& d = info.depth;
    row("depth", "frame " + std::to_string(info.first->index) + ": min " + fixed(d.minMetres, 3) + " m, median " +
                     fixed(d.medianMetres, 3) + " m, max " + fixed(d.maxMetres, 3) + " m, " +
                     fixed(100.0 * d.validFraction, 1) + "% valid");
  }
  row("ground truth", info.groundTruth ? "yes" : "no");
}

void printJson(const SourceInfo& info, std::ostream& out) {
  const Intrinsics& k = info.intrinsics;
  io::JsonWriter json;
  auto field = [&json](const char* key, const auto& value) { json.field(key, value); };
  json.beginObject();
  field("source", info.location);
  field("kind", info.kind);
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
    const DepthSummary& d = info.depth;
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

// Sources below a folder that is not one itself (such as the output of `hf synth`,
// which holds dataset/ and tum/<sequence>/), searched `levels` deep, in name order.
void findSources(const std::filesystem::path& folder, int levels, std::vector<std::string>& found) {
  std::vector<std::filesystem::path> children;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_directory(ec)) children.push_back(it->path());
  std::sort(children.begin(), children.end());
  for (const auto& child : children) {
    try {
      io::detectSourceKind(child.string());
      found.push_back(child.string());
    } catch (const Error&) {
      if (levels > 1) findSources(child, levels - 1, found);
    }
  }
}

int printFolderOfSources(const std::string& location, const std::vector<std::string>& sources, bool asJson,
                         std::ostream& out) {
  io::JsonWriter json;
  if (asJson) {
    json.beginObject();
    json.field("folder", location);
    json.key("sources");
    json.beginArray();
  } else {
    out << "folder        " << location << "\n" << "sources       " << sources.size() << "\n";
  }
  for (const std::string& path : sources) {
    const auto source = io::openFrameSource(path);
    const auto frames = source->frameCount();
    const Intrinsics k = source->intrinsics();
    const std::string relative = std::filesystem::relative(path, location).string();
    if (asJson) {
      json.beginObject();
      json.field("source", relative);
      json.field("kind", io::toString(source->kind()));
      json.key("frames");
      if (frames)
        json.value(*frames);
      else
        json.valueNull();
      json.field("width", k.width);
      json.field("height", k.height);
      json.field("ground_truth", source->hasGroundTruth());
      json.endObject();
    } else {
      char line[512];
      std::snprintf(line, sizeof line, "  %-8s %6s frames  %dx%d  %s%s\n", io::toString(source->kind()).c_str(),
                    frames ? std::to_string(*frames).c_str() : "live", k.width, k.height, relative.c_str(),
                    source->hasGroundTruth() ? "  (ground truth)" : "");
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
  parser.positional("SOURCE", "a TUM, 7-Scenes or dataset folder, an .oni file, or \"openni\"")
      .flag({"--json"}, "print one JSON object instead of text")
      .option({"--intrinsics"}, "FILE", "intrinsics of a TUM folder: a camera.json or one line `fx fy cx cy`")
      .epilog("Depth statistics are of the first frame, in metres; valid pixels have depth > 0.\n"
              "A folder that holds sources (such as the output of hf synth) lists them, two levels deep.\n"
              "Example: hf info ../shared/data/oni/bin/data/test.oni --json");
}

int runInfo(const VerbContext& context) {
  io::SourceOptions options;
  if (auto file = context.args.optionalValue("--intrinsics")) options.intrinsicsFile = *file;
  const std::string location = context.args.positional("SOURCE");
  std::error_code ec;
  if (std::filesystem::is_directory(location, ec)) {
    bool isSource = true;
    try {
      io::detectSourceKind(location);
    } catch (const Error&) {
      isSource = false;
    }
    if (!isSource) {
      std::vector<std::string> sources;
      findSources(location, 2, sources);
      if (sources.empty()) io::detectSourceKind(location);  // rethrows the reason it is none
      return printFolderOfSources(location, sources, context.args.flag("--json"), context.out);
    }
  }
  const SourceInfo info = inspect(location, options);
  if (context.args.flag("--json"))
    printJson(info, context.out);
  else
    printText(info, context.out);
  return 0;
}

}  // namespace hf::cli
