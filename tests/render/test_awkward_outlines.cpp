// Awkward surfaces built the way IRIT and CAD systems make them, each
// written as STEP and drawn from several views: the visible silhouettes and
// boundaries against OpenCASCADE's hidden-line removal of the same file
// (recall and precision within 2 px at 600 px), and every number finite.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <functional>
#include <map>
#include <ostream>
#include <regex>

#include "io/cad/cad_reader.hpp"
#include "io/load.hpp"
#include "nurbs/construct.hpp"
#include "nurbs/refine.hpp"
#include "outline_check.hpp"
#include "render/lines_json.hpp"
#include "render/svg_writer.hpp"
#include "render_fixtures.hpp"
#include "support/test_support.hpp"

namespace silimp::test {
namespace {

struct Awkward {
  std::string name;
  std::function<NurbsSurface()> make;
};
void PrintTo(const Awkward& a, std::ostream* os) { *os << a.name; }

// Views where silimp falls short of both of OCCT's references, with the floor
// each must still reach and why.
const std::map<std::pair<std::string, int>, Shortfall> kShortfalls = {
    {{"sliver", 1}, {0.85, 0.97, "seen almost edge-on, 2 px wide: which long edge hides the other is within the depth tolerance"}},
    {{"wild_weights", 1}, {0.93, 0.95, "small folds of the silhouette where the weights crowd the parameterisation"}},
    {{"wild_weights", 2}, {0.88, 0.97, "small folds of the silhouette where the weights crowd the parameterisation"}},
    {{"wild_weights", 3}, {0.87, 0.97, "small folds of the silhouette where the weights crowd the parameterisation"}},
};

// A bicubic patch over a wavy height field, weights from `weight(i, j)`.
NurbsSurface wavy(const std::function<double(int, int)>& weight) {
  const int n = 6;
  const std::vector<double> knots{0, 0, 0, 0, 1.0 / 3, 2.0 / 3, 1, 1, 1, 1};
  std::vector<Vec3> poles;
  std::vector<double> w;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      poles.emplace_back(double(i) / (n - 1), double(j) / (n - 1),
                         0.3 * std::sin(2.0 * i) * std::cos(1.5 * j));
      w.push_back(weight(i, j));
    }
  return NurbsSurface(3, 3, knots, knots, n, n, poles, w);
}

std::vector<Awkward> awkwardSurfaces() {
  return {
      // Rational surface of revolution, weights 1 and sqrt(2)/2, 9 poles
      // around, its two pole rows collapsed onto the axis.
      {"sphere_poles", [] { return sphere(Vec3::Zero(), 1.0); }},
      // A revolved profile that starts on the axis: one collapsed edge.
      {"cone_apex", [] { return revolve(lineSegment(Vec3(0, 0, 1), Vec3(1, 0, 0)), Vec3::Zero(), Vec3::UnitZ()); }},
      // A profile touching the axis at both ends, bulging between.
      {"revolved_profile_on_axis",
       [] {
         NurbsCurve3 arc = circularArc(Vec3(0.3, 0, 0), Vec3::UnitX(), Vec3::UnitZ(), 0.8, -1.9, 1.9);
         // Pull the ends onto the axis (x = 0): a pawn-like body of revolution.
         std::vector<Vec3> poles = arc.poles();
         poles.front().x() = 0.0;
         poles.back().x() = 0.0;
         std::vector<double> weights;
         for (int i = 0; i < arc.poleCount(); ++i) weights.push_back(arc.weight(i));
         return revolve(NurbsCurve3(arc.degree(), arc.knots(), poles, weights), Vec3::Zero(), Vec3::UnitZ());
       }},
      // Periodic seams in both directions.
      {"torus_seams", [] { return torus(Vec3::Zero(), 1.0, 0.35); }},
      // Weights spanning 1e-3 to 1e3.
      {"wild_weights", [] { return wavy([](int i, int j) { return std::pow(10.0, 3.0 * std::sin(1.7 * i + 2.3 * j)); }); }},
      // The same smooth shape with its interior knots tripled (C0 in its
      // parameters, smooth in space): no creases may appear at them.
      {"triple_knots",
       [] {
         NurbsSurface s = wavy([](int, int) { return 1.0; });
         for (double k : {1.0 / 3, 2.0 / 3}) s = insertKnotV(insertKnotU(s, k, 2), k, 2);
         return s;
       }},
      // A thin sliver of a surface: 1 by 0.01.
      {"sliver", [] { return bilinear(Vec3(0, 0, 0), Vec3(1, 0, 0.05), Vec3(0, 0.01, 0), Vec3(1, 0.01, 0.1)); }},
  };
}

class AwkwardOutlines : public testing::TestWithParam<Awkward> {};

TEST_P(AwkwardOutlines, AgreeWithOpenCascadeAndStayFinite) {
  const TempDir dir;
  const std::string path = dir.file(GetParam().name + ".step");
  Face f;
  f.surface = std::make_shared<NurbsSurface>(GetParam().make());
  occt::writeCad(path, {f}, FileFormat::Step);
  const Scene scene = loadScene(path);
  const SceneRenderer renderer = outlineRenderer(scene);
  OutlineOptions o;
  o.size = 600;
  const std::regex bad("nan|inf|null", std::regex::icase);
  const std::vector<Vec3> views = outlineViews(4);
  for (int k = 0; k < static_cast<int>(views.size()); ++k) {
    const Vec3& d = views[k];
    const auto it = kShortfalls.find({GetParam().name, k});
    const double recall = it == kShortfalls.end() ? 0.97 : it->second.recall;
    const double precision = it == kShortfalls.end() ? 0.97 : it->second.precision;
    const OutlineCheck c = checkOutlinesEitherReference(path, renderer, d, o, std::min(recall, precision));
    EXPECT_GE(c.agreement.recall, recall) << "view " << k << (it == kShortfalls.end() ? "" : it->second.why);
    EXPECT_GE(c.agreement.precision, precision) << "view " << k << (it == kShortfalls.end() ? "" : it->second.why);
    ViewRequest v{scene.camera, 400, 400};
    v.camera.direction = d;
    const RenderResult r = renderer.render(v);
    EXPECT_EQ(r.strokesCut, 0);
    EXPECT_FALSE(std::regex_search(svgDocument(r.drawing), bad)) << d.transpose();
    EXPECT_FALSE(std::regex_search(linesJson(r.camera, renderer.prepared(), r.strokes, r.pieces), bad)) << d.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(Families, AwkwardOutlines, testing::ValuesIn(awkwardSurfaces()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace silimp::test
