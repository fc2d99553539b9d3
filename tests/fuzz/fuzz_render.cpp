// A fuzzed tiny scene (scene JSON with inline surfaces) rendered end to end
// at 64x64 with few strokes: every stroke vertex and drawn point finite.
#include <algorithm>

#include "core/error.hpp"
#include "fuzz_support.hpp"
#include "io/scene_json.hpp"
#include "render/render_scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace silimp;
  Scene scene;
  try {
    scene = parseScene(std::string(fuzz::text(data, size)), fuzz::emptyFolder() + "/scene.json");
  } catch (const InputError&) {
    return 0;
  }
  if (scene.faceCount() > 8) return 0;
  scene.width = scene.height = 64;
  Style& s = scene.style;
  s.isoclines = std::min(s.isoclines, 60);
  s.orthoclines = std::min(s.orthoclines, 60);
  s.curvatureLines = std::min(s.curvatureLines, 30);
  s.isoparametric = std::min(s.isoparametric, 20);
  try {
    const RenderResult r = renderScene(scene);
    if (r.strokesCut != 0) fuzz::fail("strokes cut at non-finite points");
    for (const Stroke& st : r.strokes)
      for (const StrokeVertex& v : st.points)
        if (!v.p.allFinite() || !v.n.allFinite()) fuzz::fail("non-finite stroke vertex");
  } catch (const InputError&) {
  }
  return 0;
}
