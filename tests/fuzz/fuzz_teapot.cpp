// Newell's teapot format: a count of patches, their 16 indices, the vertices.
#include "core/error.hpp"
#include "fuzz_support.hpp"
#include "io/teapot_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace silimp;
  try {
    fuzz::checkFaces(readTeapot(fuzz::inputFile("input.teapot", fuzz::text(data, size))));
  } catch (const InputError&) {
  }
  return 0;
}
