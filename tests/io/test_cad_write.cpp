// occt::writeCad (STEP and IGES): native faces (exact constructions, a trimmed
// plane with a hole, reversed and named faces) written and read back with
// readCad keep their geometry, parameters, trims, orientation, names,
// colours and unit; a failed write leaves nothing behind.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "io/cad/cad_reader.hpp"
#include "nurbs/construct.hpp"
#include "nurbs/transformed_surface.hpp"

namespace silimp {
namespace {

namespace fs = std::filesystem;

Face face(NurbsSurface s, const std::string& name = "", std::optional<Vec3> color = {}, bool reversed = false) {
  Face f;
  f.surface = std::make_shared<NurbsSurface>(std::move(s));
  f.name = name;
  f.color = color;
  f.reversed = reversed;
  return f;
}

TrimLoop loop(std::vector<NurbsCurve2> curves, const ParametricSurface& s, double tol) {
  TrimLoop l;
  for (auto& c : curves) l.curves.push_back(TrimCurve{std::move(c)});
  l.polyline = loopPolyline(l.curves, s, tol);
  return l;
}

// The unit square of a plane with a round hole of radius 0.2.
Face holedPlate() {
  Face f = face(bilinear(Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 1, 0), Vec3(2, 1, 0.5)), "plate", Vec3(0.9, 0.1, 0.2));
  const double tol = 1e-5;
  const Vec2 a(0, 0), b(1, 0), c(1, 1), d(0, 1);
  std::vector<TrimLoop> loops;
  loops.push_back(loop({lineSegment2(a, b), lineSegment2(b, c), lineSegment2(c, d), lineSegment2(d, a)}, *f.surface, tol));
  loops.push_back(loop({circularArc2(Vec2(0.5, 0.5), 0.2, 0.0, 2.0 * M_PI).reversed()}, *f.surface, tol));
  f.trim = std::make_shared<Trim>(std::move(loops), tol);
  return f;
}

std::vector<Face> scene() {
  std::vector<Face> faces;
  faces.push_back(face(saddle(0.5), "saddle", Vec3(0.2, 0.4, 0.6)));
  faces.push_back(holedPlate());
  faces.push_back(face(sphere(Vec3(3, 0, 0), 0.75), "ball"));
  faces.push_back(face(cylinder(Vec3(-3, 0, 0), 0.5, 0.0, 2.0), "", std::nullopt, true));
  faces.push_back(face(torus(Vec3(0, 4, 0), 1.0, 0.25), "ring", Vec3(0, 0.5, 1)));
  return faces;
}

struct Format {
  const char* name;
  FileFormat format;
  const char* ext;
  // IGES faces have no orientation flag: a reversed face comes back as a
  // forward face on the u-reversed surface (same outward normal).
  bool flipsReversedFaces;
};

class CadWrite : public ::testing::TestWithParam<Format> {
 protected:
  fs::path dir = fs::temp_directory_path() / (std::string("silimp_cad_write_") + GetParam().name);
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
  static void write(const std::string& path, const std::vector<Face>& faces, const std::string& unit) {
    occt::writeCad(path, faces, GetParam().format, unit);
  }
};

TEST_P(CadWrite, RoundTripKeepsGeometryAndParameters) {
  const std::vector<Face> in = scene();
  const std::string path = (dir / (std::string("scene") + GetParam().ext)).string();
  write(path, in, "mm");
  const CadModel out = occt::readCad(path);
  ASSERT_EQ(out.faces.size(), in.size());
  EXPECT_EQ(out.unit, "mm");
  EXPECT_TRUE(out.warnings.empty()) << out.warnings.front();
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Face& a = in[i];
    const Face& b = out.faces[i];
    EXPECT_EQ(b.sourceIndex, static_cast<int>(i));
    const bool flipped = a.reversed && GetParam().flipsReversedFaces;
    EXPECT_EQ(b.reversed, a.reversed && !flipped) << "face " << i;
    const Domain d = a.surface->domain();
    const Domain e = b.surface->domain();
    // Files keep 10 to 12 significant digits.
    const double tol = 1e-9 * (1.0 + std::max(std::abs(d.u1), std::abs(d.v1)));
    EXPECT_NEAR(e.u0, d.u0, tol);
    EXPECT_NEAR(e.u1, d.u1, tol);
    EXPECT_NEAR(e.v0, d.v0, tol);
    EXPECT_NEAR(e.v1, d.v1, tol);
    for (int k = 0; k <= 6; ++k)
      for (int l = 0; l <= 6; ++l) {
        const double u = d.u0 + d.width() * (k + 0.1) / 6.2, v = d.v0 + d.height() * (l + 0.1) / 6.2;
        const double ub = flipped ? d.u0 + d.u1 - u : u;
        const SurfaceDerivs p = a.surface->derivs(u, v, 1), q = b.surface->derivs(ub, v, 1);
        EXPECT_LE((p.p - q.p).norm(), 1e-9 * (1 + p.p.norm())) << "face " << i;
        EXPECT_LE(((flipped ? -p.su : p.su) - q.su).norm(), 1e-9 * (1 + p.su.norm())) << "face " << i;
        EXPECT_LE((p.sv - q.sv).norm(), 1e-9 * (1 + p.sv.norm())) << "face " << i;
        const Vec3 na = a.outward(a.surface->evaluate(u, v).f.n), nb = b.outward(b.surface->evaluate(ub, v).f.n);
        EXPECT_GT(na.dot(nb), 1.0 - 1e-9) << "face " << i;
      }
    if (!a.name.empty()) {
      EXPECT_EQ(b.name, a.name) << "face " << i;
    }
    if (a.color) {
      ASSERT_TRUE(b.color) << "face " << i;
      EXPECT_LE((*b.color - *a.color).norm(), 1e-3) << "face " << i;
    }
  }
}

TEST_P(CadWrite, TrimsSurviveTheRoundTrip) {
  const std::vector<Face> in{holedPlate()};
  const std::string path = (dir / (std::string("plate") + GetParam().ext)).string();
  write(path, in, "mm");
  const CadModel out = occt::readCad(path);
  ASSERT_EQ(out.faces.size(), 1u);
  const Face& b = out.faces[0];
  ASSERT_TRUE(b.trim);
  ASSERT_EQ(b.trim->loops().size(), 2u);
  EXPECT_GT(signedArea(b.trim->loops()[0].polyline), 0.0);
  EXPECT_LT(signedArea(b.trim->loops()[1].polyline), 0.0);
  // The region in (u, v): the unit square less the disc, to the polylines'
  // accuracy.
  EXPECT_NEAR(signedArea(b.trim->loops()[0].polyline) + signedArea(b.trim->loops()[1].polyline),
              1.0 - M_PI * 0.04, 1e-3);
  Rng rng(5);
  int checked = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec2 p(rng.uniform(-0.1, 1.1), rng.uniform(-0.1, 1.1));
    if (in[0].trim->distanceToBoundary(p) < 1e-3) continue;
    ++checked;
    const bool truth = p.x() > 0 && p.x() < 1 && p.y() > 0 && p.y() < 1 && (p - Vec2(0.5, 0.5)).norm() > 0.2;
    EXPECT_EQ(b.inside(p.x(), p.y()), truth) << p.transpose();
  }
  EXPECT_GT(checked, 1800);
}

TEST_P(CadWrite, FileUnitIsKept) {
  const std::vector<Face> in{face(saddle(0.25))};
  const std::string path = (dir / (std::string("inches") + GetParam().ext)).string();
  write(path, in, "in");
  const CadModel out = occt::readCad(path);
  EXPECT_EQ(out.unit, "in");
  EXPECT_NEAR(out.metersPerUnit, 0.0254, 1e-15);
  ASSERT_EQ(out.faces.size(), 1u);
  EXPECT_LE((out.faces[0].surface->point(0.3, -0.2) - in[0].surface->point(0.3, -0.2)).norm(), 1e-9);
  EXPECT_LE((out.faces[0].surface->point(1.0, 1.0) - Vec3(1.0, 1.0, 0.0)).norm(), 1e-9);
}

TEST_P(CadWrite, FailedWriteLeavesNothing) {
  std::vector<Face> in = scene();
  Face odd;  // not a NURBS surface: cannot be written
  odd.surface = std::make_shared<TransformedSurface>(in[0].surface, Eigen::Affine3d(Eigen::Translation3d(1, 2, 3)));
  in.push_back(odd);
  const std::string path = (dir / (std::string("bad") + GetParam().ext)).string();
  try {
    write(path, in, "mm");
    ADD_FAILURE() << "written";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("face 5"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_empty(dir));
  EXPECT_THROW(write(path, scene(), "furlong"), InputError);
  EXPECT_TRUE(fs::is_empty(dir));
}

INSTANTIATE_TEST_SUITE_P(Formats, CadWrite,
                         ::testing::Values(Format{"STEP", FileFormat::Step, ".step", false},
                                           Format{"IGES", FileFormat::Iges, ".igs", true}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace silimp
