// Named styles (scene/style_preset.hpp) and the sketch style's wobble.
// technical: on a shared CAD part, no importance strokes, shading strokes
// only on flat faces (hatching), hidden lines dashed. The wobble: within its
// amplitude of the line, and keyed to the stroke itself, so the same stroke
// wobbles the same way whatever else is drawn.
#include <gtest/gtest.h>

#include <regex>

#include "core/error.hpp"
#include "io/load.hpp"
#include "render/render_scene.hpp"
#include "render/style.hpp"
#include "scene/style_preset.hpp"
#include "strokes/hatching.hpp"
#include "support/test_support.hpp"

namespace silimp::test {
namespace {

TEST(StylePreset, TechnicalDrawsOutlinesAndHatchingWithHiddenLinesDashed) {
  SILIMP_NEED_SHARED_DATA();
  Scene scene = loadScene(sharedData("cad/step/bug27693_cornetta-step.stp"));
  applyStylePreset("technical", scene.style);
  const SceneRenderer renderer(std::move(scene));
  const RenderResult r = renderer.render(ViewRequest{renderer.prepared().scene().camera, 600, 0});
  int hatching = 0;
  for (const Stroke& s : r.strokes) {
    EXPECT_NE(s.kind, StrokeKind::Isocline);
    if (s.kind != StrokeKind::Orthocline) continue;
    ++hatching;
    const SurfacePart& p = renderer.prepared().surface(s.part);
    EXPECT_TRUE(p.flat) << "a shading stroke on curved face " << p.faceIndex;
  }
  EXPECT_GT(hatching, 10);
  bool dashed = false;
  for (const DrawGroup& g : r.drawing.groups) dashed = dashed || (g.id.rfind("hidden-", 0) == 0 && !g.paths.empty());
  EXPECT_TRUE(dashed) << "no hidden line drawn dashed";
}

TEST(StylePreset, UnknownNamesAreRefusedWithTheChoices) {
  Style s;
  try {
    applyStylePreset("watercolour", s);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("illustration, technical, sketch"), std::string::npos) << e.what();
  }
}

// A straight piece of stroke `stroke` from (100, 500) to (300, 500).
StrokePiece straight(int stroke) {
  StrokePiece p;
  p.stroke = stroke;
  for (int i = 0; i <= 200; ++i) {
    const double t = i / 200.0;
    p.points.push_back(StrokeVertex{});
    p.screen.push_back({100 + 200 * t, 500, 1});
    p.arc.push_back(t);
  }
  return p;
}

// A silhouette 2 units long in 3-D from `start`.
Stroke line(const Vec3& start) {
  Stroke s;
  s.kind = StrokeKind::Silhouette;
  for (int i = 0; i <= 200; ++i) s.points.push_back(StrokeVertex{start + Vec3(2.0 * i / 200.0, 0, 0)});
  return s;
}

TEST(Wobble, StaysWithinItsAmplitudeAndIsKeyedToTheStroke) {
  StrokeStyle st;
  st.simplify = 0.0;
  st.jitter = 1.5;
  st.jitterWavelength = 0.5;  // four waves along the line
  const std::vector<Stroke> alone{line(Vec3(0, 0, 0))};
  const Drawing a = drawStrokes({straight(0)}, alone, st, 400, 1000);
  // The same stroke after another one: a different index, the same wobble.
  const std::vector<Stroke> after{line(Vec3(5, 5, 5)), line(Vec3(0, 0, 0))};
  const Drawing b = drawStrokes({straight(0), straight(1)}, after, st, 400, 1000);
  auto silhouettes = [](const Drawing& d) {
    for (const DrawGroup& g : d.groups)
      if (g.id == "silhouette") return g.paths;
    return std::vector<DrawPath>{};
  };
  const auto pa = silhouettes(a), pb = silhouettes(b);
  ASSERT_EQ(pa.size(), 1u);
  ASSERT_EQ(pb.size(), 2u);
  double most = 0.0, crossings = 0;
  for (std::size_t i = 0; i < pa[0].points.size(); ++i) {
    const double off = pa[0].points[i].y() - 500.0;
    EXPECT_LE(std::abs(off), st.jitter + 1e-9);
    most = std::max(most, std::abs(off));
    if (i > 0 && (pa[0].points[i - 1].y() - 500.0) * off < 0.0) ++crossings;
    EXPECT_NEAR(pa[0].points[i].x(), pb[1].points[i].x(), 1e-12);
    EXPECT_NEAR(pa[0].points[i].y(), pb[1].points[i].y(), 1e-12);
  }
  EXPECT_GT(most, 0.5 * st.jitter);
  EXPECT_GE(crossings, 6);  // about four waves: eight sign changes
  // Another stroke wobbles otherwise.
  double apart = 0.0;
  for (std::size_t i = 0; i < pa[0].points.size(); ++i)
    apart = std::max(apart, std::abs(pa[0].points[i].y() - pb[0].points[i].y()));
  EXPECT_GT(apart, 0.1);
}

}  // namespace
}  // namespace silimp::test
