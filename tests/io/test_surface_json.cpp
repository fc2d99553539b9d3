// The native surface file: what is written reads back as the same surface,
// and every kind of bad data is refused with a message naming the problem.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/surface_json.hpp"
#include "nurbs/construct.hpp"

namespace silimp {
namespace {

using json = nlohmann::json;

std::string errorOf(const std::string& text) {
  try {
    parseSurfaceFile(text, "t.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kPatch = R"({"faces": [{"degree": [1, 1], "knots": [[0, 0, 1, 1], [0, 0, 1, 1]],
  "poles": [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]]}]})";

TEST(SurfaceJson, BilinearPatchEvaluatesAsWritten) {
  const SurfaceFile f = parseSurfaceFile(kPatch, "t.json");
  ASSERT_EQ(f.faces.size(), 1u);
  const auto& s = *f.faces[0].surface;
  // S(u, v) = (u, v, u v) for this bilinear patch.
  for (double u : {0.0, 0.3, 1.0})
    for (double v : {0.0, 0.7, 1.0}) {
      const Vec3 p = s.point(u, v);
      EXPECT_NEAR(p.x(), u, 1e-15);
      EXPECT_NEAR(p.y(), v, 1e-15);
      EXPECT_NEAR(p.z(), u * v, 1e-15);
    }
}

TEST(SurfaceJson, RoundTripKeepsRationalSurfacesAndTrims) {
  Face face;
  face.surface = std::make_shared<NurbsSurface>(torus(Vec3(1, 2, 3), 2.0, 0.5));
  face.name = "ring";
  face.reversed = true;
  SurfaceFile f;
  f.faces.push_back(face);
  json j = json::parse(surfaceFileToJson(f));
  j["faces"][0]["trim"] = json::array({json{{"polygon", {{0.5, 0.5}, {5.5, 0.5}, {3.0, 5.0}}}}});
  const SurfaceFile g = parseSurfaceFile(j.dump(), "t.json");
  ASSERT_EQ(g.faces.size(), 1u);
  EXPECT_EQ(g.faces[0].name, "ring");
  EXPECT_TRUE(g.faces[0].reversed);
  const auto* a = face.nurbs();
  const auto* b = g.faces[0].nurbs();
  ASSERT_TRUE(b && b->rational());
  EXPECT_EQ(a->periodicU(), b->periodicU());
  for (double u : {0.1, 1.7, 4.0})
    for (double v : {0.2, 3.1, 6.0}) {
      const SurfaceDerivs da = a->derivs(u, v), db = b->derivs(u, v);
      EXPECT_LT((da.p - db.p).norm(), 1e-14);
      EXPECT_LT((da.suv - db.suv).norm(), 1e-12);
    }
  ASSERT_TRUE(g.faces[0].trim);
  EXPECT_TRUE(g.faces[0].inside(3.0, 2.0));
  EXPECT_FALSE(g.faces[0].inside(0.2, 4.0));
  // The outer loop is made counter-clockwise.
  EXPECT_GT(signedArea(g.faces[0].trim->loops()[0].polyline), 0.0);
}

TEST(SurfaceJson, HolesAreClockwiseAndClassifiedOut) {
  json j = json::parse(kPatch);
  j["faces"][0]["trim"] = json::array({json{{"polygon", {{0.1, 0.1}, {0.9, 0.1}, {0.9, 0.9}, {0.1, 0.9}}}},
                                       json{{"polygon", {{0.4, 0.4}, {0.6, 0.4}, {0.6, 0.6}, {0.4, 0.6}}}}});
  const SurfaceFile f = parseSurfaceFile(j.dump(), "t.json");
  const Face& face = f.faces[0];
  EXPECT_LT(signedArea(face.trim->loops()[1].polyline), 0.0);
  EXPECT_TRUE(face.inside(0.2, 0.2));
  EXPECT_FALSE(face.inside(0.5, 0.5));
  EXPECT_FALSE(face.inside(0.95, 0.5));
}

TEST(SurfaceJson, BuiltinShapes) {
  const SurfaceFile f = parseSurfaceFile(
      R"({"faces": [{"type": "sphere", "center": [1, 0, 0], "radius": 2}, {"type": "plane", "width": 4}]})", "t.json");
  ASSERT_EQ(f.faces.size(), 2u);
  const auto& s = *f.faces[0].surface;
  const Domain d = s.domain();
  for (double t : {0.1, 0.5, 0.9}) {
    const Vec3 p = s.point(d.u0 + t * d.width(), d.v0 + t * d.height());
    EXPECT_NEAR((p - Vec3(1, 0, 0)).norm(), 2.0, 1e-12);
  }
  EXPECT_EQ(f.faces[1].sourceIndex, 1);
}

struct BadCase {
  const char* name;
  const char* text;
  const char* expect;  // a fragment of the message
};

class SurfaceJsonErrors : public ::testing::TestWithParam<BadCase> {};

TEST_P(SurfaceJsonErrors, NameTheProblem) {
  const std::string msg = errorOf(GetParam().text);
  EXPECT_NE(msg.find("t.json"), std::string::npos) << msg;
  EXPECT_NE(msg.find(GetParam().expect), std::string::npos) << msg;
}

INSTANTIATE_TEST_SUITE_P(
    All, SurfaceJsonErrors,
    ::testing::Values(
        BadCase{"syntax", R"({"faces": [)", "invalid JSON"},
        BadCase{"nofaces", R"({"unit": "mm"})", "missing \"faces\""},
        BadCase{"knotcount", R"({"faces": [{"degree": [1, 1], "knots": [[0, 1, 1], [0, 0, 1, 1]],
          "poles": [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]]}]})", "knot count"},
        BadCase{"decreasing", R"({"faces": [{"degree": [1, 1], "knots": [[0, 0, 1, 0.5], [0, 0, 1, 1]],
          "poles": [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]]}]})", "decrease"},
        BadCase{"weight", R"({"faces": [{"degree": [1, 1], "knots": [[0, 0, 1, 1], [0, 0, 1, 1]],
          "poles": [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]], "weights": [[1, 1], [1, -2]]}]})", "weight"},
        BadCase{"ragged", R"({"faces": [{"degree": [1, 1], "knots": [[0, 0, 1, 1], [0, 0, 1, 1]],
          "poles": [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0]]]}]})", "face 0"},
        BadCase{"coords", R"({"faces": [{"degree": [1, 1], "knots": [[0, 0, 1, 1], [0, 0, 1, 1]],
          "poles": [[[0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]]}]})", "3 coordinates"},
        BadCase{"degree", R"({"faces": [{"degree": [16, 1], "knots": [[0, 0, 1, 1], [0, 0, 1, 1]],
          "poles": [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]]}]})", "degree"},
        BadCase{"type", R"({"faces": [{"type": "klein bottle"}]})", "unknown surface type"},
        BadCase{"radius", R"({"faces": [{"type": "sphere", "radius": -1}]})", "positive"},
        BadCase{"trim", R"({"faces": [{"type": "plane", "trim": [{"polygon": [[0, 0], [1, 1]]}]}]})", "at least 3"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace silimp
