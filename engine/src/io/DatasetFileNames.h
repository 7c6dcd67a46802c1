#pragma once
// File names of a dataset folder (docs/architecture.md): frame-NNNNNN.{color.png,depth.png,mask.png,json}.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace hf::io::detail {

inline constexpr const char* kCameraFileName = "camera.json";

/// "frame-000042" for index 42 (at least six digits).
inline std::string frameStem(std::int64_t index) {
  char text[32];
  std::snprintf(text, sizeof text, "frame-%06lld", static_cast<long long>(index));
  return text;
}

/// The NNNNNN of "frame-NNNNNN<suffix>", or nullopt for any other name.
inline std::optional<std::int64_t> frameIndexOf(std::string_view name, std::string_view suffix) {
  constexpr std::string_view prefix = "frame-";
  if (name.size() <= prefix.size() + suffix.size() || name.substr(0, prefix.size()) != prefix ||
      name.substr(name.size() - suffix.size()) != suffix)
    return std::nullopt;
  const std::string_view digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if (digits.size() > 12) return std::nullopt;
  std::int64_t index = 0;
  for (char c : digits) {
    if (c < '0' || c > '9') return std::nullopt;
    index = index * 10 + (c - '0');
  }
  return index;
}

}  // namespace hf::io::detail
