// STEP and IGES through OCCT's readers and the conversion to faces (the code
// the CAD module wraps). The reader tells the two apart by content; what is
// neither is read as STEP (the file is named .stp). Small inputs.
#include "core/error.hpp"
#include "fuzz_support.hpp"
#include "io/cad/cad_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace silimp;
  if (size > 1024 * 1024) return 0;
  const std::string path = fuzz::inputFile("input.stp", fuzz::text(data, size));
  try {
    fuzz::checkFaces(occt::readCad(path).faces);
  } catch (const InputError&) {
  }
  return 0;
}
