#pragma once
// hf::Error: the one exception type of the engine, with a message a user can act on.

#include <stdexcept>
#include <string>

namespace hf {

/// An error a user can act on: what failed, on which file or frame, and why.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// Thrown by Progress::throwIfCancelled() when the caller asked long work to stop.
class Cancelled : public Error {
 public:
  Cancelled() : Error("cancelled") {}
};

}  // namespace hf

/// Throws hf::Error with the message when the condition does not hold.
#define HF_REQUIRE(condition, message)              \
  do {                                              \
    if (!(condition)) throw ::hf::Error(message);   \
  } while (0)
