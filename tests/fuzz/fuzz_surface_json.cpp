// The native surface JSON (docs/formats.md): NURBS, analytic primitives, trims.
#include "core/error.hpp"
#include "fuzz_support.hpp"
#include "io/surface_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace silimp;
  try {
    const SurfaceFile file = parseSurfaceFile(std::string(fuzz::text(data, size)), "fuzz.json");
    fuzz::checkFaces(file.faces);
  } catch (const InputError&) {
  }
  return 0;
}
