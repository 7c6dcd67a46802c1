#pragma once
// hf::Error: the engine's exceptions, with a message a user can act on (what failed, on
// which file or frame, and why) and a kind, so that a caller can tell bad input from a
// failed read or write, a device fault and a cancelled job without parsing the text:
//
//   try { job.run(); }
//   catch (const hf::Error& e) {
//     switch (e.kind()) { case hf::ErrorKind::BadInput: ...; case hf::ErrorKind::Io: ...; }
//   }
//
// Messages speak the engine's terms (a "ground-truth pose", a "volume size"), never a
// command-line flag: the CLI and the window each map them to their own controls.

#include <stdexcept>
#include <string>

namespace hf {

enum class ErrorKind {
  BadInput,   ///< a file, option or value that makes no sense (fix the input and retry)
  Io,         ///< reading or writing failed (missing file, full disk, permissions)
  Device,     ///< the compute device failed or is absent (CUDA error, out of device memory)
  Cancelled,  ///< the caller asked the work to stop
};

/// "bad input", "i/o", "device" or "cancelled".
const char* toString(ErrorKind kind);

/// An error a user can act on. Thrown as is for bad input; the subclasses mark the
/// other kinds.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message, ErrorKind kind = ErrorKind::BadInput)
      : std::runtime_error(message), kind_(kind) {}
  ErrorKind kind() const noexcept { return kind_; }

 private:
  ErrorKind kind_;
};

/// A read or write that failed for a reason outside the data (ErrorKind::Io).
class IoError : public Error {
 public:
  explicit IoError(const std::string& message) : Error(message, ErrorKind::Io) {}
};

/// A compute-device failure: a CUDA error, no such device, out of device memory
/// (ErrorKind::Device).
class DeviceError : public Error {
 public:
  explicit DeviceError(const std::string& message) : Error(message, ErrorKind::Device) {}
};

/// Thrown by Progress::throwIfCancelled() when the caller asked long work to stop.
class Cancelled : public Error {
 public:
  Cancelled() : Error("cancelled", ErrorKind::Cancelled) {}
};

inline const char* toString(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::BadInput: return "bad input";
    case ErrorKind::Io: return "i/o";
    case ErrorKind::Device: return "device";
    case ErrorKind::Cancelled: return "cancelled";
  }
  return "unknown";
}

}  // namespace hf

/// Throws hf::Error (bad input) with the message when the condition does not hold.
#define HF_REQUIRE(condition, message)              \
  do {                                              \
    if (!(condition)) throw ::hf::Error(message);   \
  } while (0)
