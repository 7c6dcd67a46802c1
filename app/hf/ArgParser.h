#pragma once
// ArgParser: the options and positional arguments of one `hf` verb.
//
// Options have one or more names, each typed exactly as the user types it: long GNU
// names (`--frames`), and the one-dash, multi-letter names of the thesis tools (`-if`,
// `-wtd`, `-ms`), which are whole names, never bundles of one-letter flags. Values are
// given as `--name value` or `--name=value`; a list option (`-ifo TREE...`) takes every
// following argument up to the next option, so a shell glob works. `--` ends the
// options. `-h` and `--help` are always there. An option given twice keeps the last value.
//
// Mistakes in the command line throw UsageError, whose message names the option and,
// for an unknown one, suggests the closest name and lists the valid ones.

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace hf::cli {

/// A mistake in the command line: the process exits with code 2, not 1.
class UsageError : public std::runtime_error {
 public:
  explicit UsageError(const std::string& message) : std::runtime_error(message) {}
};

enum class Arity {
  Flag,  ///< no value: present or not (`--json`, or `--json=false`)
  One,   ///< exactly one value
  Many,  ///< one or more values, up to the next option
};

struct OptionSpec {
  std::vector<std::string> names;  ///< as typed, e.g. {"--input-file", "-if"}
  std::string key;                 ///< the first long name without dashes ("input-file")
  Arity arity = Arity::One;
  std::string valueName;     ///< shown in help, e.g. "DIR"
  std::string defaultValue;  ///< returned when absent; empty: no default
  std::string help;
  std::string group;  ///< help section; empty: "Options"
  bool required = false;
};

struct PositionalSpec {
  std::string name;  ///< e.g. "SOURCE"
  std::string help;
  bool required = true;
  bool many = false;  ///< takes all remaining arguments (only the last one)
};

class ArgParser;

/// The result of parsing: values by option key or by any of the option's names.
class ParsedArgs {
 public:
  /// True when -h or --help was given; nothing else was checked then.
  bool helpRequested() const { return help_; }

  /// True when the option was given on the command line.
  bool given(const std::string& name) const;
  /// A flag's state: false when absent, true when given (or its `=value` as a boolean).
  bool flag(const std::string& name) const;
  /// The option's value, else its default; throws UsageError when it has neither.
  std::string value(const std::string& name) const;
  /// The option's value or default, nullopt when it has neither.
  std::optional<std::string> optionalValue(const std::string& name) const;
  /// Every value of a list option (empty when absent).
  std::vector<std::string> values(const std::string& name) const;
  /// The value as a whole number in [lo, hi]; throws UsageError naming the option otherwise.
  std::int64_t integer(const std::string& name, std::int64_t lo = INT64_MIN, std::int64_t hi = INT64_MAX) const;
  /// The value as a finite number in [lo, hi]; throws UsageError naming the option otherwise.
  double number(const std::string& name, double lo = -1e300, double hi = 1e300) const;
  /// The value as true/false (also 1/0, yes/no, on/off), as CURFIL's `--useCIELab false`.
  bool boolean(const std::string& name) const;

  /// A single positional argument by its name ("SOURCE"); empty when optional and absent.
  std::string positional(const std::string& name) const;
  /// All arguments of a list positional.
  std::vector<std::string> positionals(const std::string& name) const;

 private:
  friend class ArgParser;
  const OptionSpec& spec(const std::string& name) const;

  std::vector<OptionSpec> options_;
  std::map<std::string, std::vector<std::string>> values_;  // by key, in command-line order
  std::map<std::string, std::vector<std::string>> positionals_;
  bool help_ = false;
};

class ArgParser {
 public:
  /// `command` is how messages and help name it ("hf convert"); `summary` is one line.
  ArgParser(std::string command, std::string summary);

  /// Declares an option taking one value; `defaultValue` is used when it is absent.
  ArgParser& option(std::vector<std::string> names, std::string valueName, std::string help,
                    std::string defaultValue = {});
  /// Declares an option that must be given, taking one value.
  ArgParser& requiredOption(std::vector<std::string> names, std::string valueName, std::string help);
  /// Declares a flag (no value).
  ArgParser& flag(std::vector<std::string> names, std::string help);
  /// Declares an option taking one or more values.
  ArgParser& list(std::vector<std::string> names, std::string valueName, std::string help);
  /// Declares the next positional argument.
  ArgParser& positional(std::string name, std::string help, bool required = true);
  /// Declares a last positional taking all remaining arguments (at least one when required).
  ArgParser& positionalList(std::string name, std::string help, bool required = true);
  /// Options declared after this call are listed under `title` in help.
  ArgParser& group(std::string title);
  /// Text shown at the end of help (examples, notes).
  ArgParser& epilog(std::string text);

  /// Parses the arguments after the verb; throws UsageError for any mistake.
  ParsedArgs parse(const std::vector<std::string>& args) const;
  /// The help text: usage line, summary, arguments and options with defaults.
  std::string help() const;
  /// The usage line, e.g. "hf convert SOURCE DATASET [options]".
  std::string usage() const;
  /// Every option name, as typed, in declaration order (with -h and --help).
  std::vector<std::string> optionNames() const;
  /// The command as messages name it, e.g. "hf convert".
  const std::string& command() const { return command_; }
  /// The declared options, in declaration order.
  const std::vector<OptionSpec>& options() const { return options_; }

 private:
  ArgParser& add(OptionSpec spec);
  const OptionSpec* find(const std::string& name) const;
  [[noreturn]] void failUnknown(const std::string& name) const;

  std::string command_;
  std::string summary_;
  std::string epilog_;
  std::string currentGroup_;
  std::vector<OptionSpec> options_;
  std::vector<PositionalSpec> positionals_;
};

/// The candidate closest to `typed` by edit distance, or empty when none is close enough
/// to be what the user meant.
std::string closestMatch(const std::string& typed, const std::vector<std::string>& candidates);

}  // namespace hf::cli
