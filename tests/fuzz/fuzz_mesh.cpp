// Meshes through the project's own path (content sniffing, PLY header
// checks, Assimp, welding): the first byte picks the file's extension.
#include "core/error.hpp"
#include "fuzz_support.hpp"
#include "io/mesh_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace silimp;
  if (size == 0) return 0;
  static const char* const kExtensions[] = {"obj", "ply", "stl", "off"};
  const std::string path = fuzz::inputFile(std::string("input.") + kExtensions[data[0] % 4], fuzz::text(data + 1, size - 1));
  try {
    std::vector<std::string> warnings;
    fuzz::checkMesh(readMesh(path, &warnings));
  } catch (const InputError&) {
  }
  return 0;
}
