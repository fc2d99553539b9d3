// The public API (include/silimp/), used as a program outside the project
// would: against closed forms (a sphere written by OCCT), Monte Carlo
// (Theorem 1), the program's own output for the same view, and the file
// formats' own headers.
#include <gtest/gtest.h>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Writer.hxx>

#include <silimp/silimp.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/test_support.hpp"

namespace api = silimp::api;
using silimp::test::binaryPath;
using silimp::test::runSilimp;
using silimp::test::sourcePath;

namespace {

double dist(const api::Vec3& a, const api::Vec3& b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }
double norm(const api::Vec3& a) { return std::hypot(a[0], a[1], a[2]); }
api::Vec3 scaled(const api::Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const api::Vec3 kCentre{1.0, 2.0, 3.0};
constexpr double kRadius = 2.0;

// A sphere as OCCT writes it (an analytic surface the reader converts).
std::string sphereStep() {
  const std::string path = binaryPath("tests/api_sphere.step");
  BRepPrimAPI_MakeSphere sphere(gp_Pnt(kCentre[0], kCentre[1], kCentre[2]), kRadius);
  STEPControl_Writer writer;
  Interface_Static::SetCVal("write.step.unit", "MM");
  EXPECT_EQ(writer.Transfer(sphere.Shape(), STEPControl_AsIs), IFSelect_RetDone);
  EXPECT_EQ(writer.Write(path.c_str()), IFSelect_RetDone);
  return path;
}

api::Camera camera(const api::Scene& scene, api::Vec3 direction, int w, int h) {
  api::Camera c = scene.camera();
  c.direction = direction;
  c.width = w;
  c.height = h;
  return c;
}

}  // namespace

TEST(Api, ProbeOnASphereIsItsClosedForm) {
  const api::Scene scene = api::Scene::load(sphereStep());
  ASSERT_EQ(scene.objects().size(), 1u);
  ASSERT_GE(scene.faceCount(), 1);
  int checked = 0;
  for (int face = 0; face < scene.objects()[0].faces; ++face) {
    const auto d = api::faceDomain(scene, 0, face);
    for (int i = 0; i <= 8; ++i)
      for (int j = 0; j <= 8; ++j) {
        const double u = d[0] + (d[1] - d[0]) * i / 8.0, v = d[2] + (d[3] - d[2]) * j / 8.0;
        const api::SurfaceSample s = api::probe(scene, 0, face, u, v);
        EXPECT_NEAR(dist(s.p, kCentre), kRadius, 1e-9);
        if (s.degenerate) continue;
        // N = +-(S - c) / r, so N_u = +-S_u / r, and both curvatures are -+1 / r.
        const double sign =
            (s.n[0] * (s.p[0] - kCentre[0]) + s.n[1] * (s.p[1] - kCentre[1]) + s.n[2] * (s.p[2] - kCentre[2])) > 0
                ? 1.0
                : -1.0;
        const api::Vec3 radial =
            scaled({s.p[0] - kCentre[0], s.p[1] - kCentre[1], s.p[2] - kCentre[2]}, sign / kRadius);
        EXPECT_LT(dist(s.n, radial), 1e-9);
        const double scale = std::max(norm(s.su), norm(s.sv)) / kRadius;
        EXPECT_LT(dist(s.nu, scaled(s.su, sign / kRadius)), 1e-8 * scale);
        EXPECT_LT(dist(s.nv, scaled(s.sv, sign / kRadius)), 1e-8 * scale);
        EXPECT_NEAR(s.k1, -sign / kRadius, 1e-8);
        EXPECT_NEAR(s.k2, -sign / kRadius, 1e-8);
        ++checked;
      }
  }
  EXPECT_GT(checked, 60);
}

TEST(Api, TheoremOneAgreesWithMonteCarloThroughTheLibrary) {
  const auto names = api::builtinSurfaces();
  ASSERT_NE(std::find(names.begin(), names.end(), "torus"), names.end());
  const auto levels = api::compare("torus", {8, 16, 32}, 20000, 5);
  ASSERT_EQ(levels.size(), 3u);
  for (const api::CompareLevel& l : levels) {
    ASSERT_TRUE(l.edgeMaxZ && l.edgeMeanZ);
    EXPECT_LT(*l.edgeMaxZ, 4.5);  // the largest |z| of a few hundred standard normals
  }
  // The analytic side converges to Theorem 1's value (docs/importance.md: order 1 or better).
  ASSERT_TRUE(levels[2].order);
  EXPECT_GT(*levels[2].order, 0.8);
  EXPECT_LT(levels[2].meanError, levels[0].meanError);
}

TEST(Api, ADrawingIsTheProgramsForTheSameView) {
  const std::string step = sourcePath("scenes/dinner/dinner.step");
  api::Scene scene = api::Scene::load(step);
  scene.setStyle(R"({"seed": 3, "preset": "illustration"})");
  const api::Renderer renderer(scene);
  const api::Drawing d = renderer.render(camera(scene, {-1, -0.5, -0.8}, 320, 200));
  EXPECT_EQ(d.width(), 320);
  EXPECT_EQ(d.height(), 200);

  const std::string svg = binaryPath("tests/api_program.svg"), lines = binaryPath("tests/api_program.json");
  const auto run = runSilimp({"render", step, "-o", svg, "--lines-json", lines, "--width", "320", "--height", "200",
                              "--dir", "-1,-0.5,-0.8", "--seed", "3", "--style", "illustration", "--quiet"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(d.svg(), readFile(svg));
  EXPECT_EQ(d.linesJson(), readFile(lines));

  // Each visible line lies in the picture, and its points on the geometry.
  const auto box = scene.bounds();
  const double slack = 1e-6 * dist(box[0], box[1]);
  std::size_t points = 0;
  for (const api::Line& l : d.lines()) {
    ASSERT_EQ(l.points.size(), l.points3d.size());
    for (std::size_t i = 0; i < l.points.size(); ++i) {
      EXPECT_TRUE(l.points[i][0] >= -1 && l.points[i][0] <= 321 && l.points[i][1] >= -1 && l.points[i][1] <= 201);
      for (int k = 0; k < 3; ++k)
        EXPECT_TRUE(l.points3d[i][k] >= box[0][k] - slack && l.points3d[i][k] <= box[1][k] + slack);
    }
    points += l.points.size();
  }
  EXPECT_GT(points, 1000u);
}

TEST(Api, OneRendererDrawsAlikeOnAnyThreadCount) {
  const api::Scene scene = api::Scene::load(sourcePath("scenes/dinner/dinner.step"));
  const api::Camera c = camera(scene, {1, -1, -0.6}, 256, 256);
  const std::string one = api::Renderer(scene, {.threads = 1}).render(c).svg();
  EXPECT_EQ(one, api::Renderer(scene, {.threads = 2}).render(c).svg());
}

TEST(Api, PngAndPdfInMemoryAreThoseFiles) {
  const auto s = api::Scene::load(sourcePath("scenes/dinner/dinner.step"));
  const api::Drawing d = api::render(s, camera(s, {0, -1, -0.4}, 200, 120));
  const std::string png = d.png();
  ASSERT_GT(png.size(), 33u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) | (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  EXPECT_EQ(be32(16), 200u);  // IHDR width and height
  EXPECT_EQ(be32(20), 120u);
  EXPECT_EQ(d.pdf().substr(0, 5), "%PDF-");
  const std::string path = binaryPath("tests/api_saved.png");
  d.save(path);
  EXPECT_EQ(readFile(path), png);
}

TEST(Api, AMeshFromArraysDrawsItsOutline) {
  // The unit cube, seen along z: its outline is the square [-1, 1]^2.
  const std::vector<double> v{-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1, -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1, 1};
  const std::vector<std::int32_t> f{0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                                    1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7};
  const api::Scene cube = api::Scene::fromMesh(v, f, "cube");
  ASSERT_EQ(cube.objects()[0].triangles, 12);
  const api::Renderer renderer(cube);
  const api::Drawing d = renderer.render(camera(cube, {0, 0, -1}, 256, 256));
  double lo = 1e9, hi = -1e9;
  for (const api::Line& l : d.lines())
    for (const api::Vec3& p : l.points3d) {
      EXPECT_NEAR(std::max({std::abs(p[0]), std::abs(p[1]), std::abs(p[2])}), 1.0, 1e-9);  // on the cube
      lo = std::min({lo, p[0], p[1]});
      hi = std::max({hi, p[0], p[1]});
    }
  EXPECT_NEAR(lo, -1.0, 1e-9);
  EXPECT_NEAR(hi, 1.0, 1e-9);
  // Every edge of a cube turns by a right angle: alpha / pi = 1/2 on each, the same on every triangle.
  const auto m = renderer.meshImportance(0);
  ASSERT_EQ(m.size(), 12u);
  for (float t : m) EXPECT_NEAR(t, m[0], 1e-6);
}

TEST(Api, CopiesKeepTheirOwnStyle) {
  const api::Scene a = api::Scene::load(sourcePath("scenes/dinner/dinner.step"));
  api::Scene b = a;
  b.setStyle(R"({"silhouettes": false, "boundaries": false, "creases": false, "isoclines": 0, "orthoclines": 0,
                 "curvature": 0})");
  const api::Camera c = camera(a, {-1, -1, -1}, 128, 128);
  EXPECT_GT(api::render(a, c).lines().size(), 10u);
  EXPECT_EQ(api::render(b, c).lines().size(), 0u);
}

TEST(Api, BadInputIsAnErrorOfStatusTwoNamingIt) {
  const auto status = [](auto&& f, const std::string& named) {
    try {
      f();
    } catch (const api::Error& e) {
      EXPECT_NE(std::string(e.what()).find(named), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
      return e.status();
    }
    return 0;
  };
  EXPECT_EQ(status([] { api::Scene::load("/nonexistent/part.step"); }, "part.step"), 2);
  EXPECT_EQ(status([] { api::Scene::fromJson("{\"objects\": 3}", "s.json"); }, "s.json"), 2);
  EXPECT_EQ(status(
                [] {
                  api::Scene::fromMesh(std::vector<double>{0, 0, 0}, std::vector<std::int32_t>{0, 0, 1}, "m");
                },
                "m"),
            2);
  api::Scene s = api::Scene::load(sourcePath("scenes/dinner/dinner.step"));
  EXPECT_EQ(status([&] { s.setStyle(R"({"tone": "dark"})"); }, "style"), 2);
  EXPECT_EQ(status([&] { s.setStyle(R"({"no_such_key": 1})"); }, "no_such_key"), 2);
  EXPECT_EQ(status([&] { api::probe(s, 0, 100000, 0, 0); }, "no face"), 2);
  const auto d = api::faceDomain(s, 0, 0);
  EXPECT_EQ(status([&] { api::probe(s, 0, 0, d[1] + 10 * (d[1] - d[0]) + 1, d[2]); }, "outside"), 2);
  const api::Renderer r(s);
  api::Camera c = s.camera();
  c.width = 0;
  c.height = 0;
  EXPECT_EQ(status([&] { (void)r.render(c); }, "pixels"), 2);
  c = s.camera();
  c.width = 64;
  c.height = 64;
  EXPECT_EQ(status([&] { r.render(c, binaryPath("tests/api_bad.bmp")); }, "api_bad.bmp"), 2);
  EXPECT_FALSE(std::filesystem::exists(binaryPath("tests/api_bad.bmp")));
  EXPECT_EQ(status([&] { r.render(c, "/nonexistent/folder/x.svg"); }, "x.svg"), 2);
  EXPECT_EQ(status([] { api::compare("klein bottle", {8}); }, "klein bottle"), 2);
  // A good style still applies after a bad one changed nothing.
  s.setStyle(R"({"seed": 9})");
}
