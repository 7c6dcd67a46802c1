// libFuzzer target: the PNG decoders must reject any byte string with hf::Error, never crash.

#include <cstddef>
#include <cstdint>

#include "hf/core/Error.h"
#include "hf/io/Png.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  try {
    (void)hf::io::decodePngRgb(bytes, "fuzz.png");
  } catch (const hf::Error&) {
  }
  try {
    (void)hf::io::decodePngGray16(bytes, "fuzz.png");
  } catch (const hf::Error&) {
  }
  return 0;
}
