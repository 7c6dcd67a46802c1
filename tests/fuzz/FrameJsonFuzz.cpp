// libFuzzer target: the per-frame object list (frame-NNNNNN.json). Any text must give
// objects or hf::Error, never a crash; objects it accepts must write and re-parse to
// the same list (the writer refuses nothing the reader accepts).

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "hf/core/Error.h"
#include "hf/io/ObjectAnnotationJson.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<hf::io::ObjectAnnotation> objects;
  try {
    objects = hf::io::parseObjectAnnotations(text, "fuzz.json");
  } catch (const hf::Error&) {
    return 0;
  }
  // Outside the try: an hf::Error here is a bug and must crash the fuzzer.
  const std::string written = hf::io::objectAnnotationsToJson(objects);
  const auto again = hf::io::parseObjectAnnotations(written, "rewritten.json");
  if (again.size() != objects.size()) std::abort();
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (again[i].id != objects[i].id || again[i].classId != objects[i].classId || again[i].size != objects[i].size)
      std::abort();
  return 0;
}
