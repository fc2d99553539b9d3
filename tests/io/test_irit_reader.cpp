// The IRIT (.itd) reader against independent truth: the same surfaces as
// OpenCASCADE converted them to STEP (read through the CAD reader), the
// points written in the files, the trimming curves evaluated directly and
// areas known in closed form; sniffing; hostile input.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "io/irit_hostile_inputs.hpp"
#include "io/irit_reader.hpp"
#include "io/load.hpp"
#include "nurbs/surface.hpp"
#include "support/test_support.hpp"

namespace silimp {
namespace {

const char* const kConverted[] = {"ai_b58", "ih_pawns", "il_dish", "ir_wdgls", "ir_pawn", "ai_wiggl", "ir_ornge"};

std::string iritFile(const std::string& stem, const std::string& ext) {
  return test::sharedData("cad/irit/" + stem + ext);
}

double netScale(const NurbsSurface& s) {
  double m = 0.0;
  for (int i = 0; i < s.nU(); ++i)
    for (int j = 0; j < s.nV(); ++j) m = std::max(m, s.pole(i, j).cwiseAbs().maxCoeff());
  return std::max(m, 1e-300);
}

double smallestSpan(const std::vector<double>& knots) {
  double m = knots.back() - knots.front();
  for (std::size_t k = 1; k < knots.size(); ++k)
    if (knots[k] > knots[k - 1]) m = std::min(m, knots[k] - knots[k - 1]);
  return m;
}

// Relative 1e-12: points and poles to the net's largest coordinate; S_u
// (S_v) to the largest the net allows (that coordinate times the degree over
// the smallest knot span) or meets on the grid; knots to the domain's width.
// The STEP text carries 12 decimals, so its poles are off by up to 5e-13:
// against a thin part's own |S_u|, such as the B-58's antenna, that is 4e-11.
// OCCT kept IRIT's parameters: the domains are the same (checked exactly),
// so (u, v) need no change between the two.
void expectSameSurface(const NurbsSurface& irit, const NurbsSurface& step, const std::string& what) {
  SCOPED_TRACE(what);
  constexpr double kRel = 1e-12;
  const Domain di = irit.domain(), ds = step.domain();
  EXPECT_EQ(di.u0, ds.u0);
  EXPECT_EQ(di.u1, ds.u1);
  EXPECT_EQ(di.v0, ds.v0);
  EXPECT_EQ(di.v1, ds.v1);
  const int n = 13;
  std::vector<SurfaceDerivs> a, b;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = di.u0 + di.width() * i / (n - 1), v = di.v0 + di.height() * j / (n - 1);
      a.push_back(irit.derivs(u, v, 1));
      b.push_back(step.derivs(u, v, 1));
    }
  const double scale = netScale(irit);
  double suMax = scale * irit.degreeU() / smallestSpan(irit.knotsU()),
         svMax = scale * irit.degreeV() / smallestSpan(irit.knotsV());
  for (const SurfaceDerivs& d : a) suMax = std::max(suMax, d.su.norm()), svMax = std::max(svMax, d.sv.norm());
  double ep = 0, eu = 0, ev = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ep = std::max(ep, (a[k].p - b[k].p).norm() / scale);
    eu = std::max(eu, (a[k].su - b[k].su).norm() / suMax);
    ev = std::max(ev, (a[k].sv - b[k].sv).norm() / svMax);
  }
  EXPECT_LE(ep, kRel);
  EXPECT_LE(eu, kRel);
  EXPECT_LE(ev, kRel);

  ASSERT_EQ(irit.degreeU(), step.degreeU());
  ASSERT_EQ(irit.degreeV(), step.degreeV());
  ASSERT_EQ(irit.nU(), step.nU());
  ASSERT_EQ(irit.nV(), step.nV());
  EXPECT_EQ(irit.rational(), step.rational());
  // The first and last knot do not enter the basis on the domain (the STEP
  // face's surface, as the CAD reader hands it over, has others there).
  ASSERT_EQ(irit.knotsU().size(), step.knotsU().size());
  ASSERT_EQ(irit.knotsV().size(), step.knotsV().size());
  for (std::size_t k = 1; k + 1 < irit.knotsU().size(); ++k)
    EXPECT_NEAR(irit.knotsU()[k], step.knotsU()[k], kRel * ds.width()) << "u knot " << k;
  for (std::size_t k = 1; k + 1 < irit.knotsV().size(); ++k)
    EXPECT_NEAR(irit.knotsV()[k], step.knotsV()[k], kRel * ds.height()) << "v knot " << k;
  double pole = 0, weight = 0;
  for (int i = 0; i < irit.nU(); ++i)
    for (int j = 0; j < irit.nV(); ++j) {
      pole = std::max(pole, (irit.pole(i, j) - step.pole(i, j)).norm() / scale);
      weight = std::max(weight, std::abs(irit.weight(i, j) - step.weight(i, j)) / std::abs(step.weight(i, j)));
    }
  EXPECT_LE(pole, kRel);
  EXPECT_LE(weight, kRel);
}

class IritAgainstStep : public ::testing::TestWithParam<const char*> {};

TEST_P(IritAgainstStep, SameSurfacesAsTheConversion) {
  SILIMP_NEED_SHARED_DATA();
  const IritModel irit = readIrit(iritFile(GetParam(), ".itd"));
  const SceneObject step = loadGeometry(iritFile(GetParam(), ".step"));
  ASSERT_EQ(irit.faces.size(), step.faces.size());
  EXPECT_EQ(irit.surfaceCount, static_cast<int>(irit.faces.size()));
  EXPECT_FALSE(irit.mesh);
  for (std::size_t k = 0; k < irit.faces.size(); ++k) {
    const NurbsSurface* a = irit.faces[k].nurbs();
    const NurbsSurface* b = step.faces[k].nurbs();
    ASSERT_TRUE(a && b);
    EXPECT_EQ(irit.faces[k].sourceIndex, static_cast<int>(k));
    EXPECT_FALSE(irit.faces[k].trim);
    EXPECT_FALSE(irit.faces[k].reversed);
    expectSameSurface(*a, *b, std::string(GetParam()) + " surface " + std::to_string(k) + " " + irit.faces[k].name);
  }
}

INSTANTIATE_TEST_SUITE_P(Shared, IritAgainstStep, ::testing::ValuesIn(kConverted),
                         [](const auto& info) { return std::string(info.param); });

TEST(IritReader, TheB58AsTheFileDescribesIt) {
  SILIMP_NEED_SHARED_DATA();
  const IritModel m = readIrit(iritFile("ai_b58", ".itd"));
  ASSERT_EQ(m.faces.size(), 26u);
  int rational = 0;
  for (const Face& f : m.faces) rational += f.nurbs()->rational();
  EXPECT_EQ(rational, 11);
  EXPECT_EQ(m.faces[0].name, "FUSEFRONT");
  ASSERT_TRUE(m.faces[0].color);
  EXPECT_EQ(*m.faces[0].color, Vec3(10, 10, 10) / 255.0);
  EXPECT_EQ(m.faces[7].name, "VTAIL1");
  EXPECT_EQ(*m.faces[7].color, Vec3(1, 0, 0));
  // ENGINE3's parts are named "_": they take the enclosing object's name.
  EXPECT_EQ(m.faces[16].name, "ENGINE3");
  EXPECT_EQ(m.faces[18].name, "ENGINE4");
  // The cockpit's u knots run over [1.3, 2.7], as written.
  EXPECT_EQ(m.faces[2].name, "COCKPIT");
  EXPECT_EQ(m.faces[2].surface->domain().u0, 1.3);
  EXPECT_EQ(m.faces[2].surface->domain().u1, 2.7);
  EXPECT_TRUE(m.warnings.empty());
}

// u runs fastest in the file: ai_wiggl's corners are its points 1, 3, 13 and 15.
TEST(IritReader, PointsRunWithUFastest) {
  SILIMP_NEED_SHARED_DATA();
  const IritModel m = readIrit(iritFile("ai_wiggl", ".itd"));
  ASSERT_EQ(m.faces.size(), 1u);
  const ParametricSurface& s = *m.faces[0].surface;
  const Domain d = s.domain();
  EXPECT_EQ(d.u1, 1.0);
  EXPECT_EQ(d.v1, 3.0);
  EXPECT_LE((s.point(d.u0, d.v0) - Vec3(0.013501, 0.46333, -1.01136)).norm(), 1e-15);
  EXPECT_LE((s.point(d.u1, d.v0) - Vec3(0.699477, 0.071974, -0.381915)).norm(), 1e-15);
  EXPECT_LE((s.point(d.u0, d.v1) - Vec3(-0.600543, -0.099258, 0.542596)).norm(), 1e-15);
  EXPECT_LE((s.point(d.u1, d.v1) - Vec3(0.085433, -0.490614, 1.17204)).norm(), 1e-15);
  EXPECT_FALSE(s.periodicU() || s.periodicV());
}

// A P3 point is [w, w x, w y, w z]; the pawn's full turn in u closes with a
// smooth seam (periodic), its profile in v does not; the apex row is a
// pole, kept as it is.
TEST(IritReader, RationalPointsSeamsAndPoles) {
  SILIMP_NEED_SHARED_DATA();
  const IritModel m = readIrit(iritFile("ir_pawn", ".itd"));
  const NurbsSurface& s = *m.faces[0].nurbs();
  EXPECT_EQ(s.weight(1, 0), 0.707107);
  EXPECT_LE((s.pole(1, 1) - Vec3(-0.176777, -0.176777, 0.141421) / 0.707107).norm(), 1e-15);
  EXPECT_TRUE(s.periodicU());
  EXPECT_FALSE(s.periodicV());
  for (int i = 0; i < s.nU(); ++i) EXPECT_LE((s.pole(i, s.nV() - 1) - Vec3(0, 0, 0.89)).norm(), 1e-15) << i;
  EXPECT_EQ(m.faces[0].color, Vec3(244, 164, 96) / 255.0);
  const IritModel dish = readIrit(iritFile("il_dish", ".itd"));
  EXPECT_EQ(dish.faces[0].color, Vec3(200, 0, 200) / 255.0);  // [RGB 200,0,200], unquoted
  EXPECT_EQ(dish.faces[0].name, "DISH");
}

// Even-odd point classification against polygons through the trimming
// curves evaluated densely here (not through the reader's polylines).
bool insideCurves(const std::vector<std::vector<Vec2>>& loops, const Vec2& p) {
  bool in = false;
  for (const auto& poly : loops)
    for (std::size_t k = 0, n = poly.size(); k < n; ++k) {
      const Vec2 &a = poly[k], &b = poly[(k + 1) % n];
      if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
        in = !in;
    }
  return in;
}

TEST(IritReader, TrimmedSurfaceOfIhTrim) {
  SILIMP_NEED_SHARED_DATA();
  const IritModel m = readIrit(iritFile("ih_trim", ".itd"));
  ASSERT_EQ(m.faces.size(), 1u);
  const Face& f = m.faces[0];
  ASSERT_TRUE(f.trim);
  EXPECT_EQ(f.name, "TSRF");
  EXPECT_EQ(f.color, Vec3(200, 100, 100) / 255.0);
  const Domain d = f.surface->domain();
  EXPECT_EQ(d.u0, 0.0);
  EXPECT_EQ(d.u1, 1.0);
  EXPECT_EQ(d.v1, 3.0);
  const auto& loops = f.trim->loops();
  ASSERT_EQ(loops.size(), 4u);
  std::vector<std::vector<Vec2>> dense;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    SCOPED_TRACE("loop " + std::to_string(l));
    ASSERT_EQ(loops[l].curves.size(), 1u);
    const NurbsCurve2& c = loops[l].curves[0].curve;
    const auto [t0, t1] = c.domain();
    EXPECT_LE((c.point(t0) - c.point(t1)).norm(), 1e-15) << "closed";
    std::vector<Vec2> poly;
    for (int k = 0; k < 2000; ++k) {
      const Vec2 p = c.point(t0 + (t1 - t0) * k / 2000);
      EXPECT_TRUE(d.contains(d.clamp(p).x(), d.clamp(p).y()) && (d.clamp(p) - p).norm() <= 1e-12) << p.transpose();
      poly.push_back(p);
    }
    dense.push_back(poly);
    EXPECT_EQ(signedArea(loops[l].polyline) > 0, l == 0) << "outer loop counter-clockwise, holes clockwise";
  }
  // The periodic (KVP) quadratic over a square's corners starts at the
  // midpoint of its first side: (0.5, 2.3).
  const NurbsCurve2& rounded = loops[3].curves[0].curve;
  EXPECT_LE((rounded.point(rounded.domain().first) - Vec2(0.5, 2.3)).norm(), 1e-15);

  // The kept area in (u, v): the 1 x 3 domain less a 0.4 x 0.4 square, a
  // circle of radius 0.25 (its weights are 0.707107, not sqrt(1/2): 1e-6
  // off), and the quadratic's rounded square (half the 0.4 square plus four
  // parabolic segments, 2/3 of their 0.02 triangles each).
  const double expected = 3.0 - 0.16 - M_PI * 0.0625 - (0.08 + 4 * 0.02 * 2.0 / 3.0);
  const int nu = 400, nv = 1200;
  int kept = 0, disagree = 0, checked = 0;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const Vec2 p(d.u0 + d.width() * (i + 0.5) / nu, d.v0 + d.height() * (j + 0.5) / nv);
      const bool in = f.inside(p.x(), p.y());
      kept += in;
      if (i % 5 == 0 && j % 5 == 0 && f.trim->distanceToBoundary(p) > 1e-3) {
        disagree += in != insideCurves(dense, p);
        ++checked;
      }
    }
  EXPECT_EQ(disagree, 0);
  EXPECT_GT(checked, 15000);
  EXPECT_NEAR(kept * d.width() * d.height() / (nu * nv), expected, 2e-3);
}

IritModel parseText(const std::string& text) { return parseIrit(text, "test.itd"); }

// [SURFACE BEZIER nu nv Pt ...]: clamped on [0, 1]; a bilinear patch's
// centre is the mean of its corners.
TEST(IritReader, BezierSurface) {
  const IritModel m = parseText("[OBJECT B [SURFACE BEZIER 2 2 E3 [0 0 0] [2 0 0] [0 2 0] [2 2 4]]]");
  const NurbsSurface& s = *m.faces[0].nurbs();
  EXPECT_TRUE(s.isBezier());
  EXPECT_EQ(s.domain().u0, 0.0);
  EXPECT_EQ(s.domain().v1, 1.0);
  EXPECT_LE((s.point(0.5, 0.5) - Vec3(1, 1, 1)).norm(), 1e-15);
  EXPECT_LE((s.point(1, 0) - Vec3(2, 0, 0)).norm(), 1e-15);
}

// IRIT's periodic form: KVP holds n + 2 order - 1 knots and the first
// order - 1 points come round again. The same surface written out as a
// plain KV surface with those points repeated evaluates the same, and it
// is marked periodic in u only when its knot spacing repeats.
TEST(IritReader, PeriodicKnotVectors) {
  const std::string rows[2] = {"[0 0 0] [1 0 0] [1 1 0] [0 1 0]", "[0 0 1] [1 0 1] [1 1 1] [0 1 1]"};
  const std::string repeated[2] = {rows[0] + " [0 0 0] [1 0 0]", rows[1] + " [0 0 1] [1 0 1]"};
  const IritModel periodic =
      parseText("[SURFACE BSPLINE 4 2 3 2 E3 [KVP 0 1 2 3 4 5 6 7 8] [KV 0 0 1 1] " + rows[0] + " " + rows[1] + "]");
  const IritModel plain = parseText("[SURFACE BSPLINE 6 2 3 2 E3 [KV 0 1 2 3 4 5 6 7 8] [KV 0 0 1 1] " + repeated[0] +
                                    " " + repeated[1] + "]");
  const NurbsSurface &a = *periodic.faces[0].nurbs(), &b = *plain.faces[0].nurbs();
  EXPECT_TRUE(a.periodicU());
  EXPECT_FALSE(a.periodicV());
  EXPECT_FALSE(b.periodicU());  // KV: its ends do not meet
  EXPECT_EQ(a.domain().u0, 2.0);
  EXPECT_EQ(a.domain().u1, 6.0);
  for (double u : {2.0, 2.7, 4.0, 5.5, 6.0})
    for (double v : {0.0, 0.4, 1.0}) EXPECT_LE((a.point(u, v) - b.point(u, v)).norm(), 1e-15) << u << " " << v;
  EXPECT_LE((a.point(2, 0.3) - a.point(6, 0.3)).norm(), 1e-15);
  const IritModel uneven =
      parseText("[SURFACE BSPLINE 4 2 3 2 E3 [KVP 0 1 2 3 4 5 7 8 9] [KV 0 0 1 1] " + rows[0] + " " + rows[1] + "]");
  EXPECT_FALSE(uneven.faces[0].nurbs()->periodicU());
}

TEST(IritReader, PolygonsBecomeOneWeldedMesh) {
  const IritModel m = parseText(
      "[OBJECT BOX [POLYGON [PLANE 0 0 1 0] 4 [0 0 0] [1 0 0] [1 1 0] [0 1 0]]\n"
      "  [POLYGON 3 [[NORMAL 0 0 1] 1 0 0] [2 0 0] [1 1 0]]]");
  ASSERT_TRUE(m.mesh);
  EXPECT_TRUE(m.faces.empty());
  EXPECT_EQ(m.mesh->vertexCount(), 5);
  EXPECT_EQ(m.mesh->triangleCount(), 3);
  EXPECT_EQ(m.mesh->polygonSizes, (std::vector<int>{4, 3}));
  const Vec3 n = (m.mesh->positions[m.mesh->triangles[0][1]] - m.mesh->positions[m.mesh->triangles[0][0]])
                     .cross(m.mesh->positions[m.mesh->triangles[0][2]] - m.mesh->positions[m.mesh->triangles[0][0]]);
  EXPECT_GT(n.z(), 0.0);  // the file's vertex order is kept
}

TEST(IritReader, WhatIsNotGeometryIsSkippedWithANote) {
  const IritModel m = parseText(
      "Free text before the objects, as IRIT writes it.\n"
      "# a comment [with brackets]\n"
      "[OBJECT MATRICES [OBJECT VIEW_MAT [MATRIX 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1]]]\n"
      "[OBJECT CRV [CURVE BSPLINE 3 3 E3 [KV 0 0 0 1 1 1] [0 0 0] [1 0 0] [1 1 0]]]\n"
      "[OBJECT PL [POLYLINE 2 [0 0 0] [1 1 1]]]\n"
      "[OBJECT PW [SURFACE POWER 2 2 E3 [0 0 0] [1 0 0] [0 1 0] [1 1 0]]]\n" +
      test::iritPatch());
  ASSERT_EQ(m.faces.size(), 1u);
  EXPECT_EQ(m.surfaceCount, 2);
  EXPECT_EQ(m.faces[0].sourceIndex, 1);  // the skipped power-basis surface was number 0
  EXPECT_EQ(m.faces[0].name, "PATCH");
  ASSERT_EQ(m.warnings.size(), 3u);
  EXPECT_NE(m.warnings[0].find("surface 0 (PW)"), std::string::npos) << m.warnings[0];
  EXPECT_NE(m.warnings[1].find("1 CURVE"), std::string::npos) << m.warnings[1];
  EXPECT_NE(m.warnings[2].find("1 POLYLINE"), std::string::npos) << m.warnings[2];
}

TEST(IritReader, Sniffing) {
  EXPECT_TRUE(looksLikeIrit("[OBJECT A"));
  EXPECT_TRUE(looksLikeIrit("Irit Version 4.0, (C) Copyright\n#\n[ object x"));
  EXPECT_FALSE(looksLikeIrit("[SURFACE BSPLINE"));
  EXPECT_FALSE(looksLikeIrit("v 0 0 0\nf 1 2 3\n"));
  EXPECT_FALSE(looksLikeIrit("] [OBJECT"));
  test::TempDir t;
  EXPECT_EQ(detectFileFormat(t.write("a.txt", test::iritPatch())), FileFormat::Irit);  // by content
  EXPECT_EQ(detectFileFormat(t.write("b.itd", "[SURFACE BEZIER")), FileFormat::Irit);  // by name
  EXPECT_EQ(detectFileFormat(t.write("b.txt", "[SURFACE BEZIER")), FileFormat::Unknown);
  EXPECT_STREQ(fileFormatName(FileFormat::Irit), "IRIT");
  if (test::haveSharedData()) {
    for (const char* stem : kConverted) EXPECT_EQ(detectFileFormat(iritFile(stem, ".itd")), FileFormat::Irit);
  }
}

TEST(IritReader, LoadedAsASceneObject) {
  test::TempDir t;
  const std::string path = t.write("patch.itd", test::iritPatch());
  const SceneObject o = loadGeometry(path);
  EXPECT_EQ(o.faces.size(), 1u);
  EXPECT_EQ(o.metersPerUnit, 0.0);  // IRIT states no unit
  EXPECT_EQ(o.name, "patch");
  EXPECT_EQ(loadScene(path).objects.size(), 1u);
}

class IritHostile : public ::testing::TestWithParam<test::HostileIrit> {};

TEST_P(IritHostile, OneLineNamingTheFile) {
  test::TempDir t;
  const std::string path = t.write("bad.itd", GetParam().text);
  try {
    loadGeometry(path);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_NE(msg.find(GetParam().expect), std::string::npos) << msg;
    EXPECT_LT(msg.size(), 400u) << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(All, IritHostile, ::testing::ValuesIn(test::hostileIritInputs()),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace silimp
