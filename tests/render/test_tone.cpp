// Tone (render/seed_density.hpp): flat faces hatched by their tone, seeds
// per object by the closed form, and tone-aware density (Style::kFollowTone): the same scene drawn at 256,
// 512, 1024 and 4096 pixels inks the same share of the area it covers on
// screen, within 20 % of the share at 1024, on shared files nobody here
// modelled. The ink is measured on the PNG as Cairo draws it: the mean
// darkness over the pixels the depth buffer covers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <regex>

#include "io/load.hpp"
#include "io/scene_json.hpp"
#include "render/cairo_output.hpp"
#include "render/render_scene.hpp"
#include "render/seed_density.hpp"
#include "render_files.hpp"
#include "strokes/hatching.hpp"
#include "strokes/shading.hpp"
#include "support/test_support.hpp"

namespace silimp::test {
namespace {

struct Coverage {
  double ink = 0.0;  // ink over covered area
  int seeds = 0;
};

Coverage coverageAt(const SceneRenderer& renderer, int size, const std::string& png) {
  RenderOptions ro;
  ro.bufferScale = 1;
  const ViewRequest request{renderer.prepared().scene().camera, size, size};
  const SceneView view = prepareView(renderer.prepared(), request, ro);
  long covered = 0;
  for (int y = 0; y < view.buffer->height(); ++y)
    for (int x = 0; x < view.buffer->width(); ++x) covered += view.buffer->primitive(x, y) >= 0;
  const RenderResult r = renderer.render(request);
  writePng(r.drawing, png);
  const GrayImage g = readPng(png);
  EXPECT_EQ(g.width, size);
  double ink = 0.0;
  for (std::uint8_t v : g.v) ink += (255.0 - v) / 255.0;
  return {covered > 0 ? ink / static_cast<double>(covered) : 0.0, r.isoclineSeeds + r.orthoclineSeeds};
}

// Two spheres, radii 1 and 3, side by side in an orthographic view: each
// gets the seeds of the closed form, k (tone - f) P / (L w), with P its
// disc's area pi r^2 and f its circle's ink 2 pi r s over P (s the
// silhouette width), all in pixels.
TEST(ToneSeeds, EachObjectGetsWhatItsAreaOnScreenCallsFor) {
  Scene scene = parseScene(R"({"objects": [
      {"surface": {"type": "sphere", "radius": 1}, "transform": {"translate": [-4, 0, 0]}},
      {"surface": {"type": "sphere", "radius": 3}, "transform": {"translate": [2, 0, 0]}}],
      "camera": {"projection": "orthographic", "direction": [0, 0, -1]}})",
                           "spheres.json");
  const PreparedScene prepared(std::move(scene));
  const SceneView view = prepareView(prepared, ViewRequest{prepared.scene().camera, 1024, 1024}, RenderOptions{});
  const ToneSeeds tone = toneSeeds(prepared, view);
  const Style& style = prepared.scene().style;
  const double pixel = view.camera.orthoScale(), length = seededStrokeLength(prepared) / pixel;
  ASSERT_EQ(tone.seeds.size(), 2u);
  for (int o = 0; o < 2; ++o) {
    const double r = (o == 0 ? 1.0 : 3.0) / pixel;
    const double disc = std::numbers::pi * r * r, inked = 2.0 * std::numbers::pi * r * style.silhouetteWidth / disc;
    const double expected = kSeedsPerInk * (style.tone - inked) * disc / (length * style.lineWidth);
    EXPECT_NEAR(tone.seeds[o] / expected, 1.0, 0.05) << "sphere " << o << ": " << tone.seeds[o] << " seeds";
    EXPECT_NEAR(tone.area[o], 4.0 * std::numbers::pi * std::pow(o == 0 ? 1.0 : 3.0, 2), 0.01 * tone.area[o]);
  }
}

// Counts given as numbers are used as they are, whatever the picture.
TEST(ToneSeeds, GivenCountsAreKeptAtEverySize) {
  Scene scene = parseScene(R"({"objects": [{"surface": {"type": "torus"}}],
      "style": {"isoclines": 300, "orthoclines": "auto"}})",
                           "torus.json");
  const SceneRenderer renderer(std::move(scene));
  const RenderResult small = renderer.render(ViewRequest{{}, 256, 256});
  const RenderResult large = renderer.render(ViewRequest{{}, 2048, 2048});
  EXPECT_EQ(small.isoclineSeeds, 300);
  EXPECT_EQ(large.isoclineSeeds, 300);
  // The shading strokes follow the picture: above 1024 px, where widths stop
  // scaling, about twice as many at twice the size.
  const RenderResult middle = renderer.render(ViewRequest{{}, 1024, 1024});
  EXPECT_NEAR(double(large.orthoclineSeeds) / middle.orthoclineSeeds, 2.0, 0.3);
}

// thinToTone on strokes of known ink: 400 seeds with one stroke of 10 px
// and 100 whose line runs over two strokes of 10 px, 6,000 px of ink, held
// to 3,000. About half the seeds go, each whole; the kept ink is within
// three standard deviations of 3,000 (a Bernoulli draw per seed); outlines,
// and the strokes of a family whose count was given, stay; pieces follow
// their strokes. With the tone above the ink, nothing goes.
TEST(ThinToTone, DropsWholeSeedsUntilTheirInkIsTheTones) {
  const PreparedScene prepared(parseScene(R"({"objects": [{"surface": {"type": "sphere"}}]})", "sphere.json"));
  const PartId part = prepared.surfaces()[0].id;
  StrokeStyle drawn;
  for (KindStyle& k : drawn.kinds) k = KindStyle{};  // 1 px, fixed width
  std::vector<Stroke> strokes;
  std::vector<StrokePiece> pieces;
  auto add = [&](StrokeKind kind, std::optional<Stroke::SeedTag> tag) {
    Stroke s{kind, part, {StrokeVertex{}, StrokeVertex{}}};
    s.seed = tag;
    // The stroke's number, to follow it through the thinning.
    s.points[0].p.x() = static_cast<double>(strokes.size());
    strokes.push_back(s);
    pieces.push_back({static_cast<int>(strokes.size()) - 1, true, s.points, {{0, 0, 0}, {10, 0, 0}}, {0.0, 1.0}});
  };
  for (int i = 0; i < 500; ++i) {
    add(StrokeKind::Isocline, Stroke::SeedTag{kIsoclineSeeds, i});
    if (i >= 400) add(StrokeKind::Isocline, Stroke::SeedTag{kIsoclineSeeds, i});
  }
  for (int i = 0; i < 50; ++i) add(StrokeKind::Silhouette, std::nullopt);
  for (int i = 0; i < 50; ++i) add(StrokeKind::Orthocline, Stroke::SeedTag{kShadingSeeds, i});
  const std::array<std::vector<int>, 2> toned{std::vector<int>(500, 0), std::vector<int>{}};
  ToneSeeds tone;
  tone.ink = {3000.0};

  std::vector<Stroke> kept = strokes;
  std::vector<StrokePiece> keptPieces = pieces;
  const std::array<int, 2> seeds = thinToTone(prepared, tone, toned, drawn, kept, keptPieces);
  std::map<int, int> strokesOfSeed;
  double ink = 0.0;
  int outlines = 0, shading = 0;
  for (const Stroke& s : kept) {
    if (s.kind == StrokeKind::Silhouette) ++outlines;
    if (s.kind == StrokeKind::Orthocline) ++shading;
    if (s.kind != StrokeKind::Isocline) continue;
    ++strokesOfSeed[s.seed->index];
    ink += 10.0;
  }
  EXPECT_EQ(outlines, 50);
  EXPECT_EQ(shading, 50);
  for (const auto& [seed, count] : strokesOfSeed) EXPECT_EQ(count, seed >= 400 ? 2 : 1) << "seed " << seed;
  EXPECT_EQ(seeds[0], static_cast<int>(strokesOfSeed.size()));
  const double sigma = std::sqrt(0.25 * (400 * 100.0 + 100 * 400.0));
  EXPECT_NEAR(ink, 3000.0, 3.0 * sigma);
  ASSERT_EQ(keptPieces.size(), kept.size());
  for (const StrokePiece& p : keptPieces) EXPECT_EQ(p.points[0].p.x(), kept[p.stroke].points[0].p.x());

  tone.ink = {7000.0};
  std::vector<Stroke> all = strokes;
  std::vector<StrokePiece> allPieces = pieces;
  EXPECT_EQ(thinToTone(prepared, tone, toned, drawn, all, allPieces)[0], 500);
  EXPECT_EQ(all.size(), strokes.size());
  EXPECT_EQ(allPieces.size(), pieces.size());
}

// Flat faces of shared CAD parts are hatched by their tone: each flat face
// whose tone calls for five lines or more carries hatching whose 3-D length
// is its area x tone / spacing (the area integrated over the trimmed domain,
// the spacing the view's ToneSeeds), within 30 %.
class FlatFaces : public testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { SILIMP_NEED_SHARED_DATA(); }
};

double trimmedArea(const Face& face) {
  const Domain d = face.surface->domain();
  constexpr int n = 96;
  const double du = (d.u1 - d.u0) / n, dv = (d.v1 - d.v0) / n;
  double area = 0.0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double u = d.u0 + (i + 0.5) * du, v = d.v0 + (j + 0.5) * dv;
      if (!face.inside(u, v)) continue;
      const SurfaceDerivs s = face.surface->derivs(u, v, 1);
      area += s.su.cross(s.sv).norm() * du * dv;
    }
  return area;
}

TEST_P(FlatFaces, AreHatchedByTheirTone) {
  const SceneRenderer renderer(loadScene(sharedData(GetParam())));
  const PreparedScene& prepared = renderer.prepared();
  const ViewRequest request{prepared.scene().camera, 700, 700};
  const ToneSeeds tone = toneSeeds(prepared, prepareView(prepared, request, RenderOptions{}));
  const RenderResult r = renderer.render(request);
  std::vector<double> length(prepared.partCount(), 0.0);
  for (const Stroke& s : r.strokes)
    if (s.kind == StrokeKind::Orthocline)
      for (std::size_t i = 1; i < s.points.size(); ++i)
        length[s.part.index] += (s.points[i].p - s.points[i - 1].p).norm();
  int checked = 0;
  for (const SurfacePart& p : prepared.surfaces()) {
    const std::optional<Vec3>& n = p.flat;
    if (!n) continue;
    const double t = shadingTone(*n, prepared.scene().lights), area = trimmedArea(*p.face);
    const double expected = area * t / tone.hatchSpacing[p.object];
    if (!(expected >= 5.0 * std::sqrt(area))) continue;
    ++checked;
    EXPECT_NEAR(length[p.id.index] / expected, 1.0, 0.3) << "face " << p.faceIndex << ", tone " << t;
  }
  EXPECT_GT(checked, 0) << "no flat face dark enough to check";
}

INSTANTIATE_TEST_SUITE_P(SharedFiles, FlatFaces,
                         testing::Values("cad/iges/bearing.iges", "cad/step/trj2_io1-ca-214.stp",
                                         "cad/step/linkrods.step", "cad/step/bug27693_cornetta-step.stp"),
                         [](const testing::TestParamInfo<std::string>& i) {
                           return std::regex_replace(i.param, std::regex("[^A-Za-z0-9]"), "_");
                         });

// The flat regions of a shared mesh (fandisk, a CAD part as triangles) are
// hatched the same way: each region whose tone calls for five lines or more
// carries hatching (the shading strokes with the region's normal on its
// triangles) of 3-D length its area x tone / spacing, within 30 %.
TEST(FlatMeshRegions, AreHatchedByTheirTone) {
  SILIMP_NEED_SHARED_DATA();
  const SceneRenderer renderer(loadScene(sharedData("mesh/fandisk.off")));
  const PreparedScene& prepared = renderer.prepared();
  const ViewRequest request{prepared.scene().camera, 700, 700};
  const ToneSeeds tone = toneSeeds(prepared, prepareView(prepared, request, RenderOptions{}));
  const RenderResult r = renderer.render(request);
  ASSERT_EQ(prepared.meshes().size(), 1u);
  const MeshPart& m = prepared.meshes()[0];
  const std::vector<FlatRegion>& regions = m.flat;
  ASSERT_GE(regions.size(), 5u);
  int checked = 0;
  for (const FlatRegion& region : regions) {
    const double t = shadingTone(region.normal, prepared.scene().lights);
    const double expected = region.area * t / tone.hatchSpacing[m.object];
    if (!(expected >= 5.0 * std::sqrt(region.area))) continue;
    double length = 0.0;
    for (const Stroke& s : r.strokes) {
      if (s.kind != StrokeKind::Orthocline || s.points.front().n != region.normal) continue;
      if (!std::binary_search(region.triangles.begin(), region.triangles.end(), s.points.front().mesh.triangle))
        continue;
      for (std::size_t i = 1; i < s.points.size(); ++i) length += (s.points[i].p - s.points[i - 1].p).norm();
    }
    ++checked;
    EXPECT_NEAR(length / expected, 1.0, 0.3) << "region of " << region.triangles.size() << " triangles, tone " << t;
  }
  EXPECT_GE(checked, 3);
}

class InkCoverage : public testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { SILIMP_NEED_SHARED_DATA(); }
};

TEST_P(InkCoverage, StaysWithinAFifthOfItsValueAt1024AcrossPictureSizes) {
  const SceneRenderer renderer(loadScene(sharedData(GetParam())));
  const std::string dir = scratchDir("ink_" + std::regex_replace(GetParam(), std::regex("[^A-Za-z0-9]"), "_"));
  const Coverage at1024 = coverageAt(renderer, 1024, dir + "/1024.png");
  ASSERT_GT(at1024.ink, 0.02) << "hardly any ink at 1024";
  for (int size : {256, 512, 4096}) {
    const Coverage c = coverageAt(renderer, size, dir + "/" + std::to_string(size) + ".png");
    std::printf("%d px: %.3f of the ink at 1024\n", size, c.ink / at1024.ink);
    EXPECT_NEAR(c.ink / at1024.ink, 1.0, 0.2) << size << " px: " << c.ink << " against " << at1024.ink << " at 1024 ("
                                              << c.seeds << " against " << at1024.seeds << " seeds)";
  }
}

INSTANTIATE_TEST_SUITE_P(SharedFiles, InkCoverage,
                         testing::Values("cad/step/screw.step", "cad/step/linkrods.step",
                                         "cad/step/trj2_io1-ca-214.stp", "cad/iges/bearing.iges",
                                         "cad/iges/sunglasses_lens.igs", "cad/iges/ship_kcs.igs",
                                         "cad/irit/ai_b58.step", "cad/irit/ih_pawns.step", "mesh/cow.obj",
                                         "mesh/stanford-bunny.obj", "mesh/armadillo.obj", "mesh/face.obj"),
                         [](const testing::TestParamInfo<std::string>& i) {
                           return std::regex_replace(i.param, std::regex("[^A-Za-z0-9]"), "_");
                         });

}  // namespace
}  // namespace silimp::test
