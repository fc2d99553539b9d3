// IRIT's text format (.itd): surfaces, trimmed surfaces, polygons.
#include "core/error.hpp"
#include "fuzz_support.hpp"
#include "io/irit_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace silimp;
  try {
    const IritModel model = parseIrit(fuzz::text(data, size), "fuzz.itd");
    fuzz::checkFaces(model.faces);
    if (model.mesh) fuzz::checkMesh(*model.mesh);
  } catch (const InputError&) {
  }
  return 0;
}
