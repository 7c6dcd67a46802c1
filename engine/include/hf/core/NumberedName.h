#pragma once
// File names of the form <prefix><decimal number><suffix> ("tree-3.json.gz",
// "frame-000012.pose.txt"), matched without std::regex: GCC 12's <regex> trips
// -Wmaybe-uninitialized inside libstdc++ under the sanitizer build, and a folder scan
// needs nothing more than this.

#include <charconv>
#include <optional>
#include <string_view>

namespace hf {

/// The number in `name` when it is exactly prefix + one or more decimal digits + suffix;
/// nullopt otherwise, also when the number does not fit a long long.
inline std::optional<long long> numberInName(std::string_view name, std::string_view prefix, std::string_view suffix) {
  if (name.size() <= prefix.size() + suffix.size() || !name.starts_with(prefix) || !name.ends_with(suffix))
    return std::nullopt;
  const std::string_view digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  for (const char c : digits)
    if (c < '0' || c > '9') return std::nullopt;
  long long value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error != std::errc() || end != digits.data() + digits.size()) return std::nullopt;
  return value;
}

}  // namespace hf
