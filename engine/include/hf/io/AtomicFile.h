#pragma once
// Atomic file writes: data goes to a temporary file beside the target, is flushed, and
// is renamed over the target only when complete, so a crash or a full disk never
// leaves a half-written file under the final name.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hf::io {

/// Writes `bytes` to `path` atomically; throws hf::Error naming the file and the
/// system's reason (e.g. "No space left on device"), leaving no temporary behind.
void writeFileAtomic(const std::filesystem::path& path, std::span<const std::uint8_t> bytes);
void writeFileAtomic(const std::filesystem::path& path, std::string_view text);

/// Reads a whole file; throws hf::Error naming the file when it cannot be read.
std::vector<std::uint8_t> readFileBytes(const std::filesystem::path& path);
std::string readFileText(const std::filesystem::path& path);

}  // namespace hf::io
