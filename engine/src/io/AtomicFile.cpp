#include "hf/io/AtomicFile.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "hf/core/Error.h"

namespace hf::io {
namespace {

std::string systemReason(int error) { return std::strerror(error); }

// Unique within the process and across processes, so concurrent writers of different
// files in one folder never share a temporary.
std::filesystem::path temporaryBeside(const std::filesystem::path& path) {
  static std::atomic<unsigned long> counter{0};
  std::string name(1, '.');
  name.append(path.filename().string());
  name.append(".tmp-");
  name.append(std::to_string(::getpid()));
  name.push_back('-');
  name.append(std::to_string(counter++));
  return path.parent_path() / name;
}

}  // namespace

void writeFileAtomic(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
  const std::filesystem::path temporary = temporaryBeside(path);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw IoError("cannot write " + path.string() + ": " + systemReason(errno));
  auto fail = [&](const char* what) {
    const int error = errno;
    ::close(fd);
    ::unlink(temporary.c_str());
    throw IoError(std::string("cannot write ") + path.string() + " (" + what + "): " + systemReason(error));
  };
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write");
    }
    written += std::size_t(n);
  }
  // No fsync: the rename gives atomicity against crashes of this process, which is what
  // a dataset writer needs at 150 frames/s; power loss may still lose recent frames.
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    throw IoError("cannot write " + path.string() + " (close): " + systemReason(error));
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    throw IoError("cannot write " + path.string() + " (rename): " + systemReason(error));
  }
}

void writeFileAtomic(const std::filesystem::path& path, std::string_view text) {
  writeFileAtomic(path, std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

std::vector<std::uint8_t> readFileBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw IoError("cannot read " + path.string() + ": file does not exist");
    throw IoError("cannot read " + path.string() + ": " + systemReason(errno));
  }
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw IoError("cannot read " + path.string() + ": it is a folder");
  std::vector<std::uint8_t> bytes;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (size > 0) {
    bytes.resize(std::size_t(size));
    in.read(reinterpret_cast<char*>(bytes.data()), size);
  }
  if (!in && !in.eof()) throw IoError("cannot read " + path.string() + ": read error");
  return bytes;
}

std::string readFileText(const std::filesystem::path& path) {
  const std::vector<std::uint8_t> bytes = readFileBytes(path);
  return std::string(bytes.begin(), bytes.end());
}

}  // namespace hf::io
