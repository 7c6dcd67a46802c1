#include "ArgParser.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

namespace hf::cli {
namespace {

bool isHelp(const std::string& arg) { return arg == "-h" || arg == "--help"; }

bool looksLikeNumber(const std::string& arg) {
  double value = 0;
  const char* end = arg.data() + arg.size();
  const auto result = std::from_chars(arg.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}

// "-3" and "-0.5" are values; "-" alone is the usual name for standard input.
bool isOptionLike(const std::string& arg) { return arg.size() > 1 && arg[0] == '-' && !looksLikeNumber(arg); }

std::string stripDashes(const std::string& name) {
  const std::size_t first = name.find_first_not_of('-');
  return first == std::string::npos ? std::string() : name.substr(first);
}

std::string joinNames(const std::vector<std::string>& names, const char* separator = ", ") {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : separator) + name;
  return text;
}

std::string lower(std::string text) {
  for (char& c : text) c = char(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string optionLabel(const OptionSpec& spec) {
  // Short names first, as in "-if, --input-file FILE".
  std::vector<std::string> names = spec.names;
  std::stable_sort(names.begin(), names.end(), [](const std::string& a, const std::string& b) {
    return (a.rfind("--", 0) != 0) > (b.rfind("--", 0) != 0);
  });
  std::string label = joinNames(names);
  if (spec.arity == Arity::One) label += " " + spec.valueName;
  if (spec.arity == Arity::Many) label += " " + spec.valueName + "...";
  return label;
}

void appendRow(std::ostringstream& text, const std::string& label, const std::string& help) {
  constexpr std::size_t kColumn = 28;
  text << "  " << label;
  if (label.size() + 2 < kColumn) {
    text << std::string(kColumn - label.size() - 2, ' ');
  } else {
    text << "\n" << std::string(kColumn, ' ');
  }
  text << help << "\n";
}

}  // namespace

std::string closestMatch(const std::string& typed, const std::vector<std::string>& candidates) {
  const std::string typedLower = lower(typed), typedBare = lower(stripDashes(typed));
  std::string best;
  std::size_t bestDistance = SIZE_MAX;
  for (const std::string& candidate : candidates) {
    // Dashes count as one edit at most: "-frames" for "--frames" is a near miss.
    const std::size_t distance = std::min(editDistance(typedLower, lower(candidate)),
                                          editDistance(typedBare, lower(stripDashes(candidate))) + 1);
    if (distance < bestDistance) bestDistance = distance, best = candidate;
  }
  const std::size_t allowed = std::max<std::size_t>(2, typedBare.size() / 3);
  return bestDistance <= allowed ? best : std::string();
}

// ---------------------------------------------------------------------------------------
// ParsedArgs

const OptionSpec& ParsedArgs::spec(const std::string& name) const {
  for (const OptionSpec& option : options_) {
    if (option.key == name) return option;
    if (std::find(option.names.begin(), option.names.end(), name) != option.names.end()) return option;
  }
  // A verb asking for an option it never declared is a bug in the verb, not the user's.
  throw std::logic_error("ParsedArgs: no option '" + name + "' was declared");
}

bool ParsedArgs::given(const std::string& name) const { return values_.count(spec(name).key) != 0; }

bool ParsedArgs::flag(const std::string& name) const {
  const OptionSpec& option = spec(name);
  const auto it = values_.find(option.key);
  if (it == values_.end()) return false;
  return it->second.back().empty() ? true : boolean(name);
}

std::optional<std::string> ParsedArgs::optionalValue(const std::string& name) const {
  const OptionSpec& option = spec(name);
  const auto it = values_.find(option.key);
  if (it != values_.end()) return it->second.back();
  if (!option.defaultValue.empty()) return option.defaultValue;
  return std::nullopt;
}

std::string ParsedArgs::value(const std::string& name) const {
  if (auto text = optionalValue(name)) return *text;
  throw UsageError("missing option " + spec(name).names.front());
}

std::vector<std::string> ParsedArgs::values(const std::string& name) const {
  const auto it = values_.find(spec(name).key);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

std::int64_t ParsedArgs::integer(const std::string& name, std::int64_t lo, std::int64_t hi) const {
  const std::string text = value(name);
  const std::string& shown = spec(name).names.front();
  std::int64_t result = 0;
  const char* end = text.data() + text.size();
  const auto parsed = std::from_chars(text.data(), end, result);
  if (parsed.ec == std::errc::result_out_of_range)
    throw UsageError(shown + ": '" + text + "' is out of range");
  if (parsed.ec != std::errc() || parsed.ptr != end || text.empty())
    throw UsageError(shown + ": '" + text + "' is not a whole number");
  if (result < lo || result > hi) {
    std::string range = lo == INT64_MIN ? "at most " + std::to_string(hi)
                        : hi == INT64_MAX ? "at least " + std::to_string(lo)
                                          : "between " + std::to_string(lo) + " and " + std::to_string(hi);
    throw UsageError(shown + " must be " + range + ", got " + text);
  }
  return result;
}

double ParsedArgs::number(const std::string& name, double lo, double hi) const {
  const std::string text = value(name);
  const std::string& shown = spec(name).names.front();
  double result = 0;
  const char* end = text.data() + text.size();
  const auto parsed = std::from_chars(text.data(), end, result);
  if (parsed.ec != std::errc() || parsed.ptr != end || text.empty() || !std::isfinite(result))
    throw UsageError(shown + ": '" + text + "' is not a number");
  if (result < lo || result > hi) {
    std::ostringstream range;
    range << "between " << lo << " and " << hi;
    throw UsageError(shown + " must be " + range.str() + ", got " + text);
  }
  return result;
}

bool ParsedArgs::boolean(const std::string& name) const {
  const std::string text = lower(value(name));
  if (text == "true" || text == "1" || text == "yes" || text == "on") return true;
  if (text == "false" || text == "0" || text == "no" || text == "off") return false;
  throw UsageError(spec(name).names.front() + ": '" + value(name) + "' is not true or false");
}

std::string ParsedArgs::positional(const std::string& name) const {
  const auto it = positionals_.find(name);
  if (it == positionals_.end()) throw std::logic_error("ParsedArgs: no positional '" + name + "' was declared");
  return it->second.empty() ? std::string() : it->second.front();
}

std::vector<std::string> ParsedArgs::positionals(const std::string& name) const {
  const auto it = positionals_.find(name);
  if (it == positionals_.end()) throw std::logic_error("ParsedArgs: no positional '" + name + "' was declared");
  return it->second;
}

// ---------------------------------------------------------------------------------------
// ArgParser

ArgParser::ArgParser(std::string command, std::string summary)
    : command_(std::move(command)), summary_(std::move(summary)) {}

ArgParser& ArgParser::add(OptionSpec spec) {
  if (spec.names.empty()) throw std::logic_error(command_ + ": an option needs a name");
  for (const std::string& name : spec.names) {
    if (name.size() < 2 || name[0] != '-' || name == "--" || name.find('=') != std::string::npos ||
        looksLikeNumber(name))
      throw std::logic_error(command_ + ": bad option name '" + name + "'");
    if (find(name) || isHelp(name)) throw std::logic_error(command_ + ": option '" + name + "' declared twice");
  }
  const auto longName = std::find_if(spec.names.begin(), spec.names.end(),
                                     [](const std::string& name) { return name.rfind("--", 0) == 0; });
  spec.key = stripDashes(longName != spec.names.end() ? *longName : spec.names.front());
  spec.group = currentGroup_;
  options_.push_back(std::move(spec));
  return *this;
}

ArgParser& ArgParser::option(std::vector<std::string> names, std::string valueName, std::string help,
                             std::string defaultValue) {
  return add(OptionSpec{std::move(names), {}, Arity::One, std::move(valueName), std::move(defaultValue),
                        std::move(help), {}, false});
}

ArgParser& ArgParser::requiredOption(std::vector<std::string> names, std::string valueName, std::string help) {
  return add(OptionSpec{std::move(names), {}, Arity::One, std::move(valueName), {}, std::move(help), {}, true});
}

ArgParser& ArgParser::flag(std::vector<std::string> names, std::string help) {
  return add(OptionSpec{std::move(names), {}, Arity::Flag, {}, {}, std::move(help), {}, false});
}

ArgParser& ArgParser::list(std::vector<std::string> names, std::string valueName, std::string help) {
  return add(OptionSpec{std::move(names), {}, Arity::Many, std::move(valueName), {}, std::move(help), {}, false});
}

ArgParser& ArgParser::positional(std::string name, std::string help, bool required) {
  if (!positionals_.empty() && positionals_.back().many)
    throw std::logic_error(command_ + ": no positional may follow the list " + positionals_.back().name);
  if (required && !positionals_.empty() && !positionals_.back().required)
    throw std::logic_error(command_ + ": required " + name + " after an optional positional");
  positionals_.push_back(PositionalSpec{std::move(name), std::move(help), required, false});
  return *this;
}

ArgParser& ArgParser::positionalList(std::string name, std::string help, bool required) {
  positional(std::move(name), std::move(help), required);
  positionals_.back().many = true;
  return *this;
}

ArgParser& ArgParser::group(std::string title) {
  currentGroup_ = std::move(title);
  return *this;
}

ArgParser& ArgParser::epilog(std::string text) {
  epilog_ = std::move(text);
  return *this;
}

const OptionSpec* ArgParser::find(const std::string& name) const {
  for (const OptionSpec& option : options_)
    if (std::find(option.names.begin(), option.names.end(), name) != option.names.end()) return &option;
  return nullptr;
}

std::vector<std::string> ArgParser::optionNames() const {
  std::vector<std::string> names;
  for (const OptionSpec& option : options_) names.insert(names.end(), option.names.begin(), option.names.end());
  names.push_back("-h");
  names.push_back("--help");
  return names;
}

void ArgParser::failUnknown(const std::string& name) const {
  const std::vector<std::string> names = optionNames();
  const std::string suggestion = closestMatch(name, names);
  std::string message = "unknown option '" + name + "'";
  if (!suggestion.empty()) message += " (did you mean " + suggestion + "?)";
  message += "; valid options: " + joinNames(names);
  throw UsageError(message);
}

ParsedArgs ArgParser::parse(const std::vector<std::string>& args) const {
  ParsedArgs result;
  result.options_ = options_;
  for (const PositionalSpec& spec : positionals_) result.positionals_[spec.name];

  // Help wins over every other mistake on the line, so `hf VERB --bad --help` still helps.
  for (const std::string& arg : args) {
    if (arg == "--") break;
    if (isHelp(arg)) {
      result.help_ = true;
      return result;
    }
  }

  std::vector<std::string> loose;
  bool optionsEnded = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (optionsEnded || !isOptionLike(arg)) {
      loose.push_back(arg);
      continue;
    }
    if (arg == "--") {
      optionsEnded = true;
      continue;
    }
    const std::size_t equals = arg.find('=');
    const std::string name = arg.substr(0, equals);
    const std::optional<std::string> inlineValue =
        equals == std::string::npos ? std::nullopt : std::optional<std::string>(arg.substr(equals + 1));
    const OptionSpec* spec = find(name);
    if (!spec) failUnknown(name);
    std::vector<std::string>& slot = result.values_[spec->key];

    switch (spec->arity) {
      case Arity::Flag:
        slot.assign(1, inlineValue.value_or(""));
        if (inlineValue) (void)result.flag(spec->key);  // rejects --json=maybe now, not later
        break;
      case Arity::One:
        if (inlineValue) {
          slot.assign(1, *inlineValue);
        } else if (i + 1 < args.size() && !isOptionLike(args[i + 1])) {
          slot.assign(1, args[++i]);
        } else {
          throw UsageError("option " + name + " needs a value (" + spec->valueName + ")" +
                           (i + 1 < args.size() ? ", got option " + args[i + 1] : std::string()));
        }
        break;
      case Arity::Many:
        slot.clear();
        if (inlineValue) slot.push_back(*inlineValue);
        while (i + 1 < args.size() && !isOptionLike(args[i + 1])) slot.push_back(args[++i]);
        if (slot.empty()) throw UsageError("option " + name + " needs at least one value (" + spec->valueName + ")");
        break;
    }
  }

  for (const OptionSpec& option : options_)
    if (option.required && !result.values_.count(option.key))
      throw UsageError("missing option " + joinNames(option.names, " or ") + " " + option.valueName);

  std::size_t next = 0;
  for (const PositionalSpec& spec : positionals_) {
    std::vector<std::string>& slot = result.positionals_[spec.name];
    if (spec.many) {
      slot.assign(loose.begin() + std::ptrdiff_t(std::min(next, loose.size())), loose.end());
      next = loose.size();
    } else if (next < loose.size()) {
      slot.push_back(loose[next++]);
    }
    if (spec.required && slot.empty()) throw UsageError("missing " + spec.name + "; usage: " + usage());
  }
  if (next < loose.size()) {
    const std::string& extra = loose[next];
    throw UsageError("unexpected argument '" + extra + "'; usage: " + usage());
  }
  return result;
}

std::string ArgParser::usage() const {
  std::string text = command_;
  for (const PositionalSpec& spec : positionals_) {
    const std::string name = spec.many ? spec.name + "..." : spec.name;
    text += " " + (spec.required ? name : "[" + name + "]");
  }
  for (const OptionSpec& option : options_)
    if (option.required) text += " " + option.names.front() + " " + option.valueName;
  return text + " [options]";
}

std::string ArgParser::help() const {
  std::ostringstream text;
  text << "Usage: " << usage() << "\n\n" << summary_ << "\n";
  if (!positionals_.empty()) {
    text << "\nArguments:\n";
    for (const PositionalSpec& spec : positionals_) appendRow(text, spec.many ? spec.name + "..." : spec.name, spec.help);
  }
  std::vector<std::string> groups;
  for (const OptionSpec& option : options_)
    if (std::find(groups.begin(), groups.end(), option.group) == groups.end()) groups.push_back(option.group);
  if (std::find(groups.begin(), groups.end(), std::string()) == groups.end()) groups.insert(groups.begin(), "");
  for (const std::string& title : groups) {
    text << "\n" << (title.empty() ? "Options" : title) << ":\n";
    for (const OptionSpec& option : options_) {
      if (option.group != title) continue;
      std::string help = option.help;
      if (option.required) help += " (required)";
      if (!option.defaultValue.empty()) help += " (default: " + option.defaultValue + ")";
      appendRow(text, optionLabel(option), help);
    }
    if (title.empty()) appendRow(text, "-h, --help", "show this help and exit");
  }
  if (!epilog_.empty()) text << "\n" << epilog_ << (epilog_.back() == '\n' ? "" : "\n");
  return text.str();
}

}  // namespace hf::cli
