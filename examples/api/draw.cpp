// Draws a file from three views with one prepared scene, and reads back
// what the library knows of it: the public API in brief (docs/api.md).
//   draw INPUT OUT_PREFIX
#include <silimp/silimp.hpp>

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: draw INPUT OUT_PREFIX\n");
    return 2;
  }
  try {
    namespace api = silimp::api;
    const api::Scene scene = api::Scene::load(argv[1]);
    std::printf("silimp %s: %s, %zu objects, %d faces\n", api::version(), scene.path().c_str(), scene.objects().size(),
                scene.faceCount());

    const api::Renderer renderer(scene);  // importance and fixed strokes, once
    const api::Vec3 views[] = {{-1, -1, -1}, {0, -1, -0.3}, {1, 0.5, -1}};
    for (int k = 0; k < 3; ++k) {
      api::Camera camera = scene.camera();
      camera.direction = views[k];
      camera.width = 400;
      camera.height = 300;
      const api::Drawing drawing = renderer.render(camera);
      const std::string out = std::string(argv[2]) + std::to_string(k) + ".svg";
      drawing.save(out);
      std::printf("%s: %zu visible lines, %d strokes, %.0f ms\n", out.c_str(), drawing.lines().size(),
                  drawing.stats().strokes, drawing.stats().milliseconds);
    }
    const auto maps = renderer.importanceMaps();
    std::printf("importance maps: %zu\n", maps.size());
  } catch (const silimp::api::Error& e) {
    std::fprintf(stderr, "draw: %s\n", e.what());
    return e.status();
  }
  return 0;
}
