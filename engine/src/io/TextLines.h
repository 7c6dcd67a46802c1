#pragma once
// Splitting the plain-text formats (TUM lists and trajectories, 7-Scenes matrices)
// into lines and whitespace-separated tokens, and parsing numbers without locale.

#include <charconv>
#include <cstddef>
#include <string_view>
#include <vector>

namespace hf::io::detail {

/// Calls f(lineNumber from 1, line without '\r' and '\n') for every line of `text`.
template <class F>
void forEachLine(std::string_view text, F&& f) {
  std::size_t lineNumber = 0;
  while (!text.empty()) {
    ++lineNumber;
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    f(lineNumber, line);
  }
}

inline bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

/// The whitespace-separated tokens of `text`.
inline std::vector<std::string_view> tokens(std::string_view text) {
  std::vector<std::string_view> result;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && isSpace(text[i])) ++i;
    const std::size_t start = i;
    while (i < text.size() && !isSpace(text[i])) ++i;
    if (i > start) result.push_back(text.substr(start, i - start));
  }
  return result;
}

/// True for an empty, blank or '#' comment line.
inline bool isBlankOrComment(std::string_view line) {
  std::size_t i = 0;
  while (i < line.size() && isSpace(line[i])) ++i;
  return i == line.size() || line[i] == '#';
}

/// Parses the whole token as a double ("inf" and "nan" included, a leading '+' allowed).
inline bool parseDouble(std::string_view token, double& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const auto result = std::from_chars(token.data(), token.data() + token.size(), value);
  return result.ec == std::errc() && result.ptr == token.data() + token.size();
}

}  // namespace hf::io::detail
