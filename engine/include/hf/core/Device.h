#pragma once
// Device: where an algorithm runs. Parsing accepts "cpu", "cuda", "cuda:N" and "auto";
// asking for CUDA where it is not built or no GPU is present is an error, never a
// silent fallback to the CPU.

#include <string>

namespace hf {

class Device {
 public:
  enum class Type { Cpu, Cuda };

  /// The CPU (all cores, OpenMP).
  Device() = default;
  static Device cpu() { return Device(Type::Cpu, 0); }
  /// CUDA GPU number `index`; throws when the build has no CUDA or the GPU is absent.
  static Device cuda(int index = 0);
  /// The first GPU when one is present and CUDA is built, else the CPU.
  static Device autoSelect();
  /// Parses "cpu", "cuda", "cuda:N" or "auto" and checks that the device exists.
  static Device parse(const std::string& text);

  Type type() const { return type_; }
  int index() const { return index_; }
  bool isCpu() const { return type_ == Type::Cpu; }
  bool isCuda() const { return type_ == Type::Cuda; }

  /// "cpu" or "cuda:N", the form parse() accepts.
  std::string toString() const;
  /// A human-readable line: the GPU's name and memory, or the CPU's thread count.
  std::string describe() const;

  friend bool operator==(const Device&, const Device&) = default;

 private:
  Device(Type type, int index) : type_(type), index_(index) {}
  Type type_ = Type::Cpu;
  int index_ = 0;
};

/// True when this build of the engine has the CUDA backend.
bool cudaBuilt();
/// Number of usable CUDA GPUs; 0 without CUDA, without a driver or without a GPU.
int cudaDeviceCount();

}  // namespace hf
