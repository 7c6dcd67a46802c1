#pragma once
// The `hf` command line as a function, so tests run it in-process:
//
//   hf [--device D] VERB [arguments] [options]      hf --help | hf VERB --help | hf --version
//
// Exit codes: 0 success, 1 the work failed (hf::Error: bad file, missing device, ...),
// 2 a mistake in the command line. A failure prints one line, `hf VERB: reason`, on err.

#include <ostream>
#include <string>
#include <vector>

#include "hf/core/Device.h"

namespace hf::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

/// Runs `hf` on the arguments after the program name and returns the exit code.
/// `terminal` says whether err is a terminal (a redrawn progress bar) or not (plain lines).
int runCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err, bool terminal);

/// `hf --version`: the version and which optional backends this build has.
std::string versionText();
/// `hf --help`: usage, the verbs with their summaries, the global options.
std::string mainHelp();
/// The device named by --device: UsageError unless it is cpu, cuda, cuda:N or auto;
/// hf::Error when it is well formed but not present in this build or on this machine.
Device parseDeviceOption(const std::string& text);

}  // namespace hf::cli
