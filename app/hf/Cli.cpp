#include "Cli.h"

#include <algorithm>
#include <cctype>

#include "ArgParser.h"
#include "Verb.h"
#include "hf/Config.h"
#include "hf/core/Error.h"

namespace hf::cli {
namespace {

constexpr const char* kDeviceHelp = "where to compute: cpu, cuda, cuda:N or auto";
constexpr const char* kSources =
    "A SOURCE is a TUM RGB-D folder (rgb.txt), a 7-Scenes folder (frame-*.pose.txt), a dataset\n"
    "folder (camera.json + frame-*.json), an .oni recording, or \"openni\" for the first live sensor.";

// Engine messages are meant to be one line; a stray newline must not break that promise.
std::string oneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

std::vector<std::string> verbNames() {
  std::vector<std::string> names;
  for (const Verb& verb : verbTable()) names.emplace_back(verb.name);
  return names;
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

int runVerb(const Verb& verb, const std::vector<std::string>& rest, const std::string& globalDevice,
            std::ostream& out, std::ostream& err, bool terminal) {
  ArgParser parser("hf " + std::string(verb.name), std::string(verb.summary));
  verb.declare(parser);
  parser.group("Global options").option({"--device"}, "D", kDeviceHelp, "auto");
  const ParsedArgs args = parser.parse(rest);
  if (args.helpRequested()) {
    out << parser.help();
    return kExitOk;
  }
  const Device device = parseDeviceOption(args.given("--device") ? args.value("--device") : globalDevice);
  return verb.run(VerbContext{args, device, out, err, terminal});
}

}  // namespace

Device parseDeviceOption(const std::string& text) {
  const bool wellFormed = text == "cpu" || text == "cuda" || text == "auto" ||
                          (text.rfind("cuda:", 0) == 0 && text.size() > 5 &&
                           std::all_of(text.begin() + 5, text.end(), [](unsigned char c) { return std::isdigit(c); }));
  if (!wellFormed) throw UsageError("--device: '" + text + "' is not a device; use cpu, cuda, cuda:N or auto");
  return Device::parse(text);
}

std::string versionText() {
  std::string text = "hf " HF_VERSION " (HoughFusion)\nbackends: CUDA ";
  if (HF_HAVE_CUDA) {
    const int gpus = cudaDeviceCount();
    text += "yes (" + std::to_string(gpus) + (gpus == 1 ? " GPU)" : " GPUs)");
  } else {
    text += "no";
  }
  text += std::string(", OpenNI2 ") + (HF_HAVE_OPENNI2 ? "yes" : "no");
  text += std::string(", JPEG ") + (HF_HAVE_JPEG ? "yes" : "no");
  return text + "\n";
}

std::string mainHelp() {
  std::string text =
      "Usage: hf [--device D] VERB [arguments] [options]\n"
      "       hf VERB --help\n\n"
      "HoughFusion " HF_VERSION ": RGB-D capture, KinectFusion annotation and Hough-forest detection.\n\n"
      "Verbs:\n";
  std::size_t width = 0;
  for (const Verb& verb : verbTable()) width = std::max(width, verb.name.size());
  for (const Verb& verb : verbTable())
    text += "  " + std::string(verb.name) + std::string(width + 3 - verb.name.size(), ' ') +
            std::string(verb.summary) + "\n";
  text +=
      "\nGlobal options:\n"
      "  --device D     " + std::string(kDeviceHelp) + " (default: auto)\n"
      "  -h, --help     show this help and exit\n"
      "  --version      show the version and the backends of this build\n\n" +
      std::string(kSources) + "\n";
  return text;
}

int runCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err, bool terminal) {
  std::string prefix = "hf";
  try {
    std::string device = "auto";
    std::size_t i = 0;
    for (; i < args.size() && args[i].size() > 1 && args[i][0] == '-'; ++i) {
      const std::string& arg = args[i];
      if (arg == "-h" || arg == "--help") {
        out << mainHelp();
        return kExitOk;
      }
      if (arg == "--version") {
        out << versionText();
        return kExitOk;
      }
      if (arg == "--device") {
        if (i + 1 >= args.size()) throw UsageError("option --device needs a value (D)");
        device = args[++i];
      } else if (arg.rfind("--device=", 0) == 0) {
        device = arg.substr(9);
      } else {
        const std::vector<std::string> globals{"--device", "--help", "-h", "--version"};
        const std::string suggestion = closestMatch(arg, globals);
        throw UsageError("unknown option '" + arg + "'" +
                         (suggestion.empty() ? std::string() : " (did you mean " + suggestion + "?)") +
                         "; valid options before the verb: " + joined(globals));
      }
    }
    if (i >= args.size()) {
      err << mainHelp();
      return kExitUsage;
    }
    const Verb* verb = findVerb(args[i]);
    if (!verb) {
      const std::string suggestion = closestMatch(args[i], verbNames());
      throw UsageError("unknown verb '" + args[i] + "'" +
                       (suggestion.empty() ? std::string() : " (did you mean " + suggestion + "?)") +
                       "; verbs: " + joined(verbNames()));
    }
    prefix = "hf " + std::string(verb->name);
    return runVerb(*verb, std::vector<std::string>(args.begin() + std::ptrdiff_t(i) + 1, args.end()), device, out,
                   err, terminal);
  } catch (const UsageError& error) {
    err << prefix << ": " << oneLine(error.what()) << " (see '" << prefix << " --help')\n";
    return kExitUsage;
  } catch (const Cancelled&) {
    err << prefix << ": cancelled\n";
    return kExitFailure;
  } catch (const Error& error) {
    // The engine speaks its own terms; the CLI adds what its user can do about the kind.
    err << prefix << ": " << oneLine(error.what());
    if (error.kind() == ErrorKind::Device) err << " (a device error: --device cpu runs on the CPU)";
    err << "\n";
    return kExitFailure;
  } catch (const std::exception& error) {
    err << prefix << ": " << oneLine(error.what()) << "\n";
    return kExitFailure;
  }
}

}  // namespace hf::cli
