#pragma once
// A verb of `hf` (`hf info`, `hf convert`, ...): its name, one-line summary, the options
// it declares and the function that runs it. All verbs are listed in one table,
// verbTable() in VerbTable.cpp; each lives in its own file under verbs/.

#include <ostream>
#include <string_view>
#include <vector>

#include "ArgParser.h"
#include "hf/core/Device.h"

namespace hf::cli {

/// What a verb gets to run with.
struct VerbContext {
  const ParsedArgs& args;
  Device device;      ///< from --device, checked to exist
  std::ostream& out;  ///< results (stdout)
  std::ostream& err;  ///< progress and diagnostics (stderr)
  bool terminal;      ///< err is a terminal: draw a redrawn progress bar
};

struct Verb {
  std::string_view name;
  std::string_view summary;  ///< one line, shown by `hf --help`
  /// Declares the verb's arguments and options (--device and --help are added for it).
  void (*declare)(ArgParser& parser);
  /// Runs the verb; returns the exit code (0 on success). Throws hf::Error for a failure
  /// and UsageError for a mistake in the command line.
  int (*run)(const VerbContext& context);
};

/// Every verb, in the order `hf --help` lists them.
const std::vector<Verb>& verbTable();
/// The verb called `name`, or null.
const Verb* findVerb(std::string_view name);

}  // namespace hf::cli
