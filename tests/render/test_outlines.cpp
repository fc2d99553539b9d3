// Outlines on files nobody here modelled (every shared CAD file): the
// visible silhouettes, boundaries and creases against OpenCASCADE's
// hidden-line removal of the same views (recall and precision within 2 px
// at 600 px), every number of the SVG and the lines JSON finite from
// several views with every stroke kind, and the points of silhouettes and
// isoclines, piece ends included, on their equations.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>

#include "core/error.hpp"
#include "io/load.hpp"
#include "outline_check.hpp"
#include "render/lines_json.hpp"
#include "render/svg_writer.hpp"
#include "render_fixtures.hpp"
#include "support/test_support.hpp"

namespace silimp::test {
namespace {

const std::vector<std::string> kCadFiles = {
    "cad/step/screw.step",         "cad/step/linkrods.step",      "cad/step/trj2_io1-ca-214.stp",
    "cad/step/bug27693_cornetta-step.stp", "cad/iges/bearing.iges", "cad/iges/hammer.iges",
    "cad/iges/sunglasses_lens.igs", "cad/iges/ship_kcs.igs",      "cad/iges/marsCapsule.igs",
    "cad/irit/ai_b58.step",        "cad/irit/ai_b58.igs",         "cad/irit/ai_wiggl.step",
    "cad/irit/ih_pawns.step",      "cad/irit/il_dish.step",       "cad/irit/ir_wdgls.step",
    "cad/irit/ir_pawn.step",       "cad/irit/ir_ornge.step"};

std::string caseName(const std::string& f) { return std::regex_replace(f, std::regex("[^A-Za-z0-9]"), "_"); }

// Views where the agreement is known to fall short of the target, each
// with the floor it must still reach and why (docs/rendering.md, "Outlines
// checked against OpenCASCADE").
const std::map<std::pair<std::string, int>, Shortfall> kShortfalls = {
    {{"cad/irit/ai_b58.step", 1}, {0.97, 0.95, "silhouette pieces of the pylons beside the nacelles' smooth joins"}},
    {{"cad/irit/ai_b58.igs", 1}, {0.97, 0.95, "silhouette pieces of the pylons beside the nacelles' smooth joins"}},
    {{"cad/irit/ai_b58.step", 2}, {0.97, 0.95, "short silhouette pieces where the wing meets the fuselage"}},
    {{"cad/irit/ai_b58.igs", 2}, {0.97, 0.95, "short silhouette pieces where the wing meets the fuselage"}},
    {{"cad/irit/ai_b58.step", 3}, {0.97, 0.78, "the thin wing seen almost edge-on: silimp draws its silhouettes"}},
    {{"cad/irit/ai_b58.igs", 3}, {0.97, 0.78, "the thin wing seen almost edge-on: silimp draws its silhouettes"}},
    {{"cad/irit/ai_b58.step", 5}, {0.97, 0.93, "silhouette pieces of the pylons beside the nacelles' smooth joins"}},
    {{"cad/irit/ai_b58.igs", 5}, {0.97, 0.93, "silhouette pieces of the pylons beside the nacelles' smooth joins"}},
    {{"cad/irit/il_dish.step", 2}, {0.97, 0.90, "the rim's inner silhouette, grazing, behind the near rim"}},
    {{"cad/step/screw.step", 2}, {0.97, 0.95, "the slot's hidden floor edges, behind its walls at a glancing angle, in pieces"}},
};

class Outlines : public testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { SILIMP_NEED_SHARED_DATA(); }
};

TEST_P(Outlines, AgreeWithOpenCascadesHiddenLineRemoval) {
  const std::string path = sharedData(GetParam());
  const SceneRenderer renderer = outlineRenderer(loadScene(path));
  OutlineOptions o;
  o.size = 600;
  const std::vector<Vec3> views = outlineViews(6);
  if (GetParam() == "cad/iges/marsCapsule.igs") {
    // OpenCASCADE's polygonal HLR raises on this file (a range error in its
    // own arrays), so there is no reference to hold the drawing to; should
    // that change, this file joins the others.
    EXPECT_THROW(checkOutlines(path, renderer, views[0], o), InputError);
    return;
  }
  for (int k = 0; k < static_cast<int>(views.size()); ++k) {
    const auto it = kShortfalls.find({GetParam(), k});
    const double recall = it == kShortfalls.end() ? 0.97 : it->second.recall;
    const double precision = it == kShortfalls.end() ? 0.97 : it->second.precision;
    // The polygonal reference, and the exact one where silimp falls short of
    // it (ai_wiggl: the polygonal one drops the hidden end of a fold's
    // outline; the exact one drops whole faces' lines on ai_b58 and ship_kcs).
    const OutlineCheck c = checkOutlinesEitherReference(path, renderer, views[k], o, std::min(recall, precision));
    ASSERT_GT(c.agreement.referenceLength, 100.0) << "view " << k;
    EXPECT_GE(c.agreement.recall, recall) << "view " << k << " " << views[k].transpose();
    EXPECT_GE(c.agreement.precision, precision)
        << "view " << k << " " << views[k].transpose() << (it == kShortfalls.end() ? "" : it->second.why);
  }
}

INSTANTIATE_TEST_SUITE_P(SharedFiles, Outlines, testing::ValuesIn(kCadFiles),
                         [](const auto& info) { return caseName(info.param); });

// Every shared input, every stroke kind, three views: nothing non-finite in
// either output, and nothing cut for it at visibility.
class FiniteOutput : public testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { SILIMP_NEED_SHARED_DATA(); }
};

TEST_P(FiniteOutput, EveryNumberOfThePictureAndTheLinesIsFinite) {
  Scene scene = loadScene(sharedData(GetParam()));
  Style& s = scene.style;
  s.isoclines = s.orthoclines = 1500;
  s.curvatureLines = 300;
  s.isoparametric = 60;
  const SceneRenderer renderer(scene);
  const std::regex bad("nan|inf|null", std::regex::icase);
  for (const Vec3& d : outlineViews(3)) {
    ViewRequest v{scene.camera, 400, 400};
    v.camera.direction = d;
    const RenderResult r = renderer.render(v);
    EXPECT_EQ(r.strokesCut, 0) << d.transpose();
    const std::string svg = svgDocument(r.drawing), lines = linesJson(r.camera, renderer.prepared(), r.strokes, r.pieces);
    EXPECT_FALSE(std::regex_search(svg, bad)) << "SVG, view " << d.transpose();
    EXPECT_FALSE(std::regex_search(lines, bad)) << "lines JSON, view " << d.transpose();
    for (const Stroke& st : r.strokes)
      for (const StrokeVertex& x : st.points) ASSERT_TRUE(x.p.allFinite() && x.n.allFinite() && x.uv.allFinite());
  }
}

std::vector<std::string> everyInput() {
  std::vector<std::string> all = kCadFiles;
  for (const char* f : {"cad/irit/ai_b58.itd", "cad/irit/ih_trim.itd", "cad/irit/ir_wdgls.itd", "mesh/cow.obj",
                        "mesh/fandisk.off", "mesh/bob/bob_tri.obj", "bezier/newell_teaset/teapot",
                        "bezier/newell_teaset/teacup"})
    all.push_back(f);
  return all;
}

INSTANTIATE_TEST_SUITE_P(SharedFiles, FiniteOutput, testing::ValuesIn(everyInput()),
                         [](const auto& info) { return caseName(info.param); });

// Silhouettes lie on N.d = 0 and isoclines keep N.d along them, at every
// point of the lines JSON, the ends that visibility cuts included.
TEST(LinesOnTheirEquations, SilhouettesAndIsoclinesToTheEnds) {
  TestScene t;
  addSphere(t, Vec3(0, 0, 0), 1.0);
  addTorus(t, Vec3(0.6, 0.5, 0.4), 1.0, 0.3);  // hides parts of the sphere and of itself
  addSphere(t, Vec3(2.6, 0, 0), 0.8);
  Scene scene = t.scene;
  scene.width = scene.height = 500;
  scene.style.isoclines = 800;
  scene.style.orthoclines = 0;
  scene.camera.direction = Vec3(0.3, 1.0, -0.4).normalized();
  const SceneRenderer renderer(scene);
  const RenderResult r = renderer.render();
  const Vec3 d = r.camera.view().direction;
  int cutEnds = 0;
  double worstSilhouette = 0.0, worstIsocline = 0.0;
  for (const StrokePiece& p : r.pieces) {
    if (!p.visible) continue;
    const Stroke& s = r.strokes[p.stroke];
    if (s.kind != StrokeKind::Silhouette && s.kind != StrokeKind::Isocline) continue;
    const Face& f = *renderer.prepared().surface(s.part).face;
    std::vector<double> g;
    for (const StrokeVertex& v : p.points) g.push_back(f.surface->evaluate(v.uv.x(), v.uv.y()).f.n.dot(d));
    // The piece's ends are cuts when they are not vertices of the stroke.
    for (const StrokeVertex* end : {&p.points.front(), &p.points.back()}) {
      bool vertex = false;
      for (const StrokeVertex& q : s.points) vertex = vertex || (q.p - end->p).norm() == 0.0;
      cutEnds += !vertex;
    }
    if (s.kind == StrokeKind::Silhouette) {
      for (double x : g) worstSilhouette = std::max(worstSilhouette, std::abs(x));
    } else {
      const double f0 = f.surface->evaluate(s.points[0].uv.x(), s.points[0].uv.y()).f.n.dot(d);
      for (double x : g) worstIsocline = std::max(worstIsocline, std::abs(x - f0));
    }
  }
  EXPECT_GT(cutEnds, 20);
  EXPECT_LT(worstSilhouette, 1e-9);
  EXPECT_LT(worstIsocline, 2e-8);  // the tracer holds N.d to 1e-8
}

}  // namespace
}  // namespace silimp::test
