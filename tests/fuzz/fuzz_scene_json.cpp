// The scene JSON schema (docs/scene-format.md): objects with inline surfaces,
// camera, lights, style. File references resolve in an empty folder.
#include "core/error.hpp"
#include "fuzz_support.hpp"
#include "io/scene_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace silimp;
  try {
    const Scene scene = parseScene(std::string(fuzz::text(data, size)), fuzz::emptyFolder() + "/scene.json");
    for (const SceneObject& o : scene.objects) {
      fuzz::checkFaces(o.faces);
      if (o.mesh) fuzz::checkMesh(*o.mesh);
    }
  } catch (const InputError&) {
  }
  return 0;
}
