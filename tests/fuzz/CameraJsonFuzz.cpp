// libFuzzer target: camera.json. Any text must give validated intrinsics or hf::Error,
// never a crash; what it accepts must write and re-parse to exactly the same values.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "hf/core/Error.h"
#include "hf/io/CameraFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  hf::io::DatasetInfo info;
  try {
    info = hf::io::parseCameraJson(text, "camera.json");
  } catch (const hf::Error&) {
    return 0;
  }
  if (!(hf::io::parseCameraJson(hf::io::cameraJson(info), "rewritten.json") == info)) std::abort();
  return 0;
}
