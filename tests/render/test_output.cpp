// The render output writers against independent readers: the SVG parsed as
// XML (one group per stroke kind, paths within 0.1 px of the visible
// pieces), rasterised by rsvg-convert; the PDF by pdftoppm; the PNG read
// back; and the lines JSON against a projection fitted to its own points
// and the surfaces (loaded again from the file) evaluated at its (u, v).
#include <gtest/gtest.h>

#include <cairo.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <set>

#include "io/load.hpp"
#include "render/cairo_output.hpp"
#include "render/lines_json.hpp"
#include "render/render_scene.hpp"
#include "render/svg_writer.hpp"
#include "render_files.hpp"
#include "xml_check.hpp"

namespace silimp::test {
namespace {

using nlohmann::json;

constexpr int W = 240, H = 180;
const std::vector<std::string> kKinds{"silhouette", "boundary",  "crease",       "isocline",
                                      "orthocline", "curvature", "isoparametric"};

// Surfaces (sphere, torus, a floor plane with four boundaries) and a box
// mesh (creases), in separate files as a user would have them.
const char* kShapes = R"({"faces": [
  {"type": "sphere", "radius": 1},
  {"type": "torus", "center": [2.6, 0.3, -0.2], "major": 0.9, "minor": 0.3},
  {"type": "plane", "center": [0.3, 0.5, -1.2], "width": 7.5, "depth": 4}]})";
const char* kBox = R"(v -2.6 -0.5 -1.2
v -1.6 -0.5 -1.2
v -1.6 0.5 -1.2
v -2.6 0.5 -1.2
v -2.6 -0.5 -0.2
v -1.6 -0.5 -0.2
v -1.6 0.5 -0.2
v -2.6 0.5 -0.2
f 1 4 3 2
f 5 6 7 8
f 1 2 6 5
f 2 3 7 6
f 3 4 8 7
f 4 1 5 8
)";
const Vec3 kBoxLo(-2.6, -0.5, -1.2), kBoxHi(-1.6, 0.5, -0.2);

std::string sceneText(bool perspective, bool dashed) {
  json cam = perspective ? json{{"projection", "perspective"},
                                {"eye", {2.0, -9.0, 4.5}},
                                {"target", {0.2, 0.2, -0.4}},
                                {"up", {0, 0, 1}},
                                {"fov", 30}}
                         : json{{"projection", "orthographic"}, {"direction", {0.35, 1.0, -0.55}}, {"up", {0, 0, 1}}};
  // Silhouettes 4 px at 1024, so 1 px in this small picture (style.hpp's pictureWidthScale).
  json style{{"isoclines", 150},   {"orthoclines", 150}, {"curvature", 40},
             {"isoparametric", 6}, {"seed", 5},          {"silhouette_width", 4}};
  if (dashed) style["hidden"] = "dashed";
  json j{{"objects", {{{"file", "shapes.json"}, {"name", "shapes"}}, {{"file", "box.obj"}, {"name", "box"}}}},
         {"camera", cam},
         {"style", style},
         {"output", {{"width", W}, {"height", H}}}};
  return j.dump();
}

// One render of the test scene, shared by the tests of one parameter.
struct Rendered {
  TempDir dir;
  Scene scene;
  std::unique_ptr<SceneRenderer> renderer;
  RenderResult result;
  std::string svg;
};

struct Case {
  const char* name;
  bool perspective, dashed;
};

const Rendered& rendered(const Case& c) {
  static std::map<std::string, std::unique_ptr<Rendered>> cache;
  auto& slot = cache[c.name];
  if (!slot) {
    slot = std::make_unique<Rendered>();
    slot->dir.write("shapes.json", kShapes);
    slot->dir.write("box.obj", kBox);
    slot->scene = loadScene(slot->dir.write("scene.json", sceneText(c.perspective, c.dashed)));
    slot->renderer = std::make_unique<SceneRenderer>(slot->scene);
    slot->result = slot->renderer->render();
    slot->svg = svgDocument(slot->result.drawing);
  }
  return *slot;
}

// Paths of one group, read from the SVG text.
struct SvgGroup {
  std::string id;
  std::map<std::string, std::string> attributes;
  std::vector<PathData> paths;
};

std::vector<SvgGroup> svgGroups(const XmlElement& root) {
  std::vector<SvgGroup> out;
  for (const XmlElement& e : root.children) {
    if (e.name != "g") continue;
    SvgGroup g{e.attr("id"), e.attributes, {}};
    for (const XmlElement& p : e.children) g.paths.push_back(parsePathData(p.attr("d")));
    out.push_back(std::move(g));
  }
  return out;
}

// Distance from points to a set of segments, through a grid of 2-px cells.
class SegmentIndex {
 public:
  explicit SegmentIndex(double reach) : reach_(reach) {}
  void add(const Vec2& a, const Vec2& b) {
    const int i = static_cast<int>(segs_.size());
    segs_.push_back({a, b});
    const Vec2 lo = a.cwiseMin(b).array() - reach_, hi = a.cwiseMax(b).array() + reach_;
    for (int y = cell(lo.y()); y <= cell(hi.y()); ++y)
      for (int x = cell(lo.x()); x <= cell(hi.x()); ++x) grid_[{x, y}].push_back(i);
  }
  // Nearest distance, or reach when farther.
  double distance(const Vec2& p) const {
    auto it = grid_.find({cell(p.x()), cell(p.y())});
    double best = reach_;
    if (it == grid_.end()) return best;
    for (int i : it->second) {
      const auto& [a, b] = segs_[i];
      const Vec2 ab = b - a;
      const double L2 = ab.squaredNorm();
      const double t = L2 > 0 ? std::clamp((p - a).dot(ab) / L2, 0.0, 1.0) : 0.0;
      best = std::min(best, (a + t * ab - p).norm());
    }
    return best;
  }

 private:
  static int cell(double v) { return static_cast<int>(std::floor(v / 2.0)); }
  double reach_;
  std::vector<std::pair<Vec2, Vec2>> segs_;
  std::map<std::pair<int, int>, std::vector<int>> grid_;
};

// Screen points of the visible pieces of one kind.
std::vector<std::vector<Vec2>> visiblePieces(const RenderResult& r, const std::string& kind) {
  std::vector<std::vector<Vec2>> out;
  for (const StrokePiece& p : r.pieces) {
    if (!p.visible || std::string(strokeKindName(r.strokes[p.stroke].kind)) != kind) continue;
    std::vector<Vec2> pts;
    for (const ScreenPoint& s : p.screen) pts.emplace_back(s.x, s.y);
    out.push_back(std::move(pts));
  }
  return out;
}

class RenderOutput : public ::testing::TestWithParam<Case> {};

TEST_P(RenderOutput, SvgIsWellFormedWithOneGroupPerKind) {
  const Rendered& R = rendered(GetParam());
  XmlElement root;
  ASSERT_NO_THROW(root = parseXml(R.svg));
  EXPECT_EQ(root.name, "svg");
  EXPECT_EQ(root.attr("xmlns"), "http://www.w3.org/2000/svg");
  EXPECT_EQ(root.attr("width"), std::to_string(W));
  EXPECT_EQ(root.attr("height"), std::to_string(H));
  EXPECT_EQ(root.attr("viewBox"), "0 0 " + std::to_string(W) + " " + std::to_string(H));
  std::vector<SvgGroup> groups;
  ASSERT_NO_THROW(groups = svgGroups(root));

  std::multiset<std::string> ids, expected(kKinds.begin(), kKinds.end());
  if (GetParam().dashed)
    for (const char* k : {"hidden-silhouette", "hidden-boundary", "hidden-crease"}) expected.insert(k);
  for (const SvgGroup& g : groups) ids.insert(g.id);
  EXPECT_EQ(ids, expected);
  // Besides the groups, only the background.
  for (const XmlElement& e : root.children) EXPECT_TRUE(e.name == "g" || e.name == "rect") << e.name;

  bool seenVisible = false;
  for (const SvgGroup& g : groups) {
    const bool hidden = g.id.rfind("hidden-", 0) == 0;
    if (hidden) {
      EXPECT_FALSE(seenVisible) << g.id << ": hidden lines are drawn below the visible ones";
      EXPECT_FALSE(g.attributes.at("stroke-dasharray").empty()) << g.id;
    }
    seenVisible = seenVisible || !hidden;
    const bool filled = g.attributes.at("stroke") == "none";
    for (const PathData& p : g.paths) {
      EXPECT_GE(p.points.size(), 2u) << g.id;
      EXPECT_EQ(p.closed, filled) << g.id << ": variable-width strokes are closed outlines, others open lines";
      for (const Vec2& q : p.points) ASSERT_TRUE(q.allFinite()) << g.id;
    }
  }
  // The scene has all of these in sight.
  std::map<std::string, std::size_t> count;
  for (const SvgGroup& g : groups) count[g.id] = g.paths.size();
  for (const char* k : {"silhouette", "boundary", "crease", "isocline", "orthocline", "curvature", "isoparametric"})
    EXPECT_GT(count[k], 0u) << k;
  if (GetParam().dashed) {
    EXPECT_GT(count["hidden-boundary"] + count["hidden-silhouette"], 0u);
  }
}

// Every point of a visible piece is within the simplification tolerance
// (0.1 px, plus the 0.005 px rounding of the text) of the drawn line, and
// every drawn vertex is one of the piece's points.
TEST_P(RenderOutput, LinesFollowTheVisiblePiecesWithinATenthOfAPixel) {
  const Rendered& R = rendered(GetParam());
  const std::vector<SvgGroup> groups = svgGroups(parseXml(R.svg));
  for (const char* kind : {"silhouette", "boundary", "crease"}) {
    SCOPED_TRACE(kind);
    const auto it = std::find_if(groups.begin(), groups.end(), [&](const SvgGroup& g) { return g.id == kind; });
    ASSERT_NE(it, groups.end());
    SegmentIndex drawn(1.0);
    std::size_t drawnPoints = 0;
    for (const PathData& p : it->paths) {
      drawnPoints += p.points.size();
      for (std::size_t i = 1; i < p.points.size(); ++i) drawn.add(p.points[i - 1], p.points[i]);
    }
    SegmentIndex source(1.0);
    std::size_t sourcePoints = 0;
    double worst = 0.0;
    for (const auto& piece : visiblePieces(R.result, kind)) {
      sourcePoints += piece.size();
      for (std::size_t i = 0; i < piece.size(); ++i) {
        worst = std::max(worst, drawn.distance(piece[i]));
        // A degenerate segment marks the vertex itself.
        source.add(piece[i], piece[i]);
      }
    }
    ASSERT_GT(sourcePoints, 0u);
    EXPECT_LE(worst, 0.1 + 0.0071);
    double worstVertex = 0.0;
    for (const PathData& p : it->paths)
      for (const Vec2& q : p.points) worstVertex = std::max(worstVertex, source.distance(q));
    EXPECT_LE(worstVertex, 0.0071);
    // The tolerance is used: fewer vertices are drawn than traced (the
    // box's creases are straight two-point pieces already).
    if (std::string(kind) == "silhouette") {
      EXPECT_LT(drawnPoints, sourcePoints);
    }
  }
}

// Pixels: dark along the drawn paths, white away from all of them.
void expectShowsTheLines(const GrayImage& img, const std::vector<SvgGroup>& groups, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(img.width, W);
  ASSERT_EQ(img.height, H);
  // Away from everything: pixels beyond 3 px of any drawn segment (no pen is
  // over 2 px wide) are background.
  std::vector<char> near(static_cast<std::size_t>(W) * H, 0);
  auto mark = [&](const Vec2& q) {
    for (int y = int(std::floor(q.y() - 3)); y <= int(std::ceil(q.y() + 3)); ++y)
      for (int x = int(std::floor(q.x() - 3)); x <= int(std::ceil(q.x() + 3)); ++x)
        if (x >= 0 && y >= 0 && x < W && y < H) near[static_cast<std::size_t>(y) * W + x] = 1;
  };
  for (const SvgGroup& g : groups)
    for (const PathData& p : g.paths)
      for (std::size_t i = 1; i < p.points.size(); ++i) {
        const Vec2 a = p.points[i - 1], b = p.points[i];
        const int steps = 1 + static_cast<int>((b - a).norm() / 0.5);
        for (int s = 0; s <= steps; ++s) mark(a + (b - a) * (double(s) / steps));
      }
  int away = 0, awayDark = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      if (!near[static_cast<std::size_t>(y) * W + x]) {
        ++away;
        awayDark += img.at(x, y) < 230;
      }
  EXPECT_GT(away, W * H / 4);
  EXPECT_LE(awayDark, away / 500) << "of " << away << " pixels away from every line";
  // On the silhouettes (black, 1 px): the darkest pixel of the 3 x 3 block
  // around each drawn vertex inside the picture.
  int on = 0, onDark = 0;
  for (const SvgGroup& g : groups) {
    if (g.id != "silhouette") continue;
    for (const PathData& p : g.paths)
      for (const Vec2& q : p.points) {
        const int cx = int(std::floor(q.x())), cy = int(std::floor(q.y()));
        if (cx < 1 || cy < 1 || cx >= W - 1 || cy >= H - 1) continue;
        int darkest = 255;
        for (int y = cy - 1; y <= cy + 1; ++y)
          for (int x = cx - 1; x <= cx + 1; ++x) darkest = std::min(darkest, img.at(x, y));
        ++on;
        onDark += darkest < 100;
      }
  }
  ASSERT_GT(on, 20);
  EXPECT_GE(onDark, on * 95 / 100) << "of " << on << " silhouette vertices";
}

TEST_P(RenderOutput, SvgFileRendersWithRsvgConvert) {
  SILIMP_NEED_TOOL("rsvg-convert");
  const Rendered& R = rendered(GetParam());
  const std::string svg = R.dir.file("picture.svg"), png = R.dir.file("picture.svg.png");
  writeDrawing(R.result.drawing, svg);
  EXPECT_EQ(readFile(svg), R.svg);
  ASSERT_TRUE(rasteriseSvg(svg, png));
  EXPECT_EQ(pngSize(png), std::make_pair(W, H));
  expectShowsTheLines(readPng(png), svgGroups(parseXml(R.svg)), "rsvg-convert");
}

TEST_P(RenderOutput, PdfOpensWithPdftoppmAtThePictureSize) {
  SILIMP_NEED_TOOL("pdftoppm");
  const Rendered& R = rendered(GetParam());
  const std::string pdf = R.dir.file("picture.pdf"), png = R.dir.file("picture.pdf.png");
  writeDrawing(R.result.drawing, pdf);
  const std::string bytes = readFile(pdf);
  ASSERT_EQ(bytes.rfind("%PDF-", 0), 0u);
  // One page, one point per pixel.
  EXPECT_NE(bytes.find("/MediaBox [ 0 0 " + std::to_string(W) + " " + std::to_string(H) + " ]"), std::string::npos);
  ASSERT_TRUE(rasterisePdf(pdf, png));
  EXPECT_EQ(pngSize(png), std::make_pair(W, H));
  expectShowsTheLines(readPng(png), svgGroups(parseXml(R.svg)), "pdftoppm");
  // Same drawing, same bytes (fixed creation date).
  writePdf(R.result.drawing, R.dir.file("again.pdf"));
  EXPECT_TRUE(readFile(R.dir.file("again.pdf")) == bytes);
}

TEST_P(RenderOutput, PngHasTheAskedSizeAndShowsTheLines) {
  const Rendered& R = rendered(GetParam());
  const std::string png = R.dir.file("picture.png");
  writeDrawing(R.result.drawing, png);
  EXPECT_EQ(pngSize(png), std::make_pair(W, H));  // from the IHDR bytes
  expectShowsTheLines(readPng(png), svgGroups(parseXml(R.svg)), "PNG writer");
}

// --- lines JSON ------------------------------------------------------------

json linesOf(const Rendered& R) {
  return json::parse(linesJson(R.result.camera, R.renderer->prepared(), R.result.strokes, R.result.pieces));
}

std::set<std::string> keysOf(const json& j) {
  std::set<std::string> k;
  for (auto it = j.begin(); it != j.end(); ++it) k.insert(it.key());
  return k;
}

Vec3 vec3Of(const json& a) { return {a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>()}; }

TEST_P(RenderOutput, LinesJsonHasTheDocumentedKeys) {
  const Rendered& R = rendered(GetParam());
  const json j = linesOf(R);
  EXPECT_EQ(keysOf(j), (std::set<std::string>{"view", "strokes"}));
  EXPECT_EQ(keysOf(j.at("view")), (std::set<std::string>{"projection", "direction", "eye", "width", "height"}));
  EXPECT_EQ(j["view"]["projection"], GetParam().perspective ? "perspective" : "orthographic");
  EXPECT_EQ(j["view"]["width"], R.result.camera.width());
  EXPECT_EQ(j["view"]["height"], R.result.camera.height());
  EXPECT_NEAR(vec3Of(j["view"]["direction"]).norm(), 1.0, 1e-12);
  const std::set<std::string> surfaceKeys{"type", "part", "object", "face", "points3d", "uv", "points2d"},
      meshKeys{"type", "part", "object", "triangle", "barycentric", "points3d", "points2d"};
  const PreparedScene& prepared = R.renderer->prepared();
  std::set<std::string> types;
  std::size_t visible = 0;
  for (const StrokePiece& p : R.result.pieces) visible += p.visible;
  ASSERT_EQ(j["strokes"].size(), visible) << "one entry per visible piece, hidden ones left out";
  ASSERT_GT(visible, 50u);
  if (GetParam().dashed) {
    EXPECT_LT(visible, R.result.pieces.size());
  }
  for (const json& s : j["strokes"]) {
    const int object = s.at("object");
    ASSERT_TRUE(object == 0 || object == 1) << object;
    std::set<std::string> keys = keysOf(s);
    keys.erase("line");  // only on strokes that run on across parts
    EXPECT_EQ(keys, object == 0 ? surfaceKeys : meshKeys);
    const PartId part{s.at("part").get<int>()};
    ASSERT_GE(part.index, 0);
    ASSERT_LT(part.index, prepared.partCount());
    EXPECT_EQ(prepared.objectOf(part), object);
    EXPECT_EQ(prepared.kind(part), object == 0 ? PartKind::Surface : PartKind::Mesh);
    types.insert(s.at("type").get<std::string>());
    const std::size_t n = s["points3d"].size();
    EXPECT_GE(n, 2u);
    EXPECT_EQ(s["points2d"].size(), n);
    if (object == 0) {
      EXPECT_EQ(s["uv"].size(), n);
      EXPECT_EQ(s["face"], prepared.surface(part).faceIndex);
    } else {
      EXPECT_EQ(s["triangle"].size(), n);
      EXPECT_EQ(s["barycentric"].size(), n);
    }
  }
  EXPECT_EQ(types, std::set<std::string>(kKinds.begin(), kKinds.end()));
}

// points2d are the view's projection of points3d: fit the projection's
// free parameters (scale, roll, picture centre; the view fixes direction
// and eye) to all points and find it exact, square-pixelled, not mirrored.
TEST_P(RenderOutput, LinesJsonPointsProjectThroughTheView) {
  const Rendered& R = rendered(GetParam());
  const json j = linesOf(R);
  const Vec3 d = vec3Of(j["view"]["direction"]), e = vec3Of(j["view"]["eye"]);
  const bool persp = GetParam().perspective;
  std::vector<Vec3> P;
  std::vector<Vec2> X;
  for (const json& s : j["strokes"])
    for (std::size_t i = 0; i < s["points3d"].size(); ++i) {
      P.push_back(vec3Of(s["points3d"][i]));
      X.emplace_back(s["points2d"][i][0].get<double>(), s["points2d"][i][1].get<double>());
    }
  const int n = static_cast<int>(P.size());
  ASSERT_GT(n, 100);
  // Orthographic: x = a.p + a0. Perspective: x = (a.(p - e)) / depth with
  // depth = (p - e).d, i.e. x depth = a.(p - e) (a holds focal, roll and
  // centre). Least squares by normal equations (fixed size; the points are
  // taken about their mean for conditioning).
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : P) mean += p / n;
  auto row = [&](int i) {
    Eigen::Vector4d a;
    if (persp)
      a << P[i] - e, 0.0;
    else
      a << P[i] - mean, 1.0;
    return a;
  };
  auto weight = [&](int i) { return persp ? (P[i] - e).dot(d) : 1.0; };
  Eigen::Matrix4d N = Eigen::Matrix4d::Zero();
  Eigen::Matrix<double, 4, 2> rhs = Eigen::Matrix<double, 4, 2>::Zero();
  for (int i = 0; i < n; ++i) {
    ASSERT_GT((P[i] - e).dot(d), 0.0) << "points lie in front of the eye";
    const Eigen::Vector4d a = row(i);
    N += a * a.transpose();
    rhs += a * (X[i].transpose() * weight(i));
  }
  if (persp) N(3, 3) = 1.0;                                    // no constant term
  const Eigen::Matrix<double, 4, 2> coef = N.inverse() * rhs;  // 4 x 4, well conditioned
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec2 fit = (row(i).transpose() * coef).transpose() / weight(i);
    worst = std::max(worst, (fit - X[i]).norm());
  }
  EXPECT_LT(worst, 1e-6) << "pixels off the fitted projection";
  // The screen axes: the parts of the fitted rows across the view direction.
  Vec3 ax = coef.col(0).head<3>(), ay = coef.col(1).head<3>();
  if (persp) {
    ax -= ax.dot(d) * d;
    ay -= ay.dot(d) * d;
  }
  const double s = ax.norm();
  EXPECT_NEAR(ax.dot(d) / s, 0.0, 1e-9);
  EXPECT_NEAR(ay.dot(d) / s, 0.0, 1e-9);
  EXPECT_NEAR(ay.norm() / s, 1.0, 1e-9) << "square pixels";
  EXPECT_NEAR(ax.dot(ay) / (s * s), 0.0, 1e-9);
  // x right, y down, looking along d: right x down = forward.
  EXPECT_GT(ax.cross(ay).normalized().dot(d), 1.0 - 1e-9) << "picture mirrored";
  // Automatic framing (orthographic here: the perspective case sets eye
  // and target) keeps everything inside the picture.
  if (persp) return;
  for (const Vec2& x : X) {
    EXPECT_GE(x.x(), 0.0);
    EXPECT_LE(x.x(), W);
    EXPECT_GE(x.y(), 0.0);
    EXPECT_LE(x.y(), H);
  }
}

// Surface strokes: the face of the file (loaded again here), (u, v) in its
// domain, and the surface there is the stroke's 3-D point. Mesh strokes lie
// on the box, at their triangle's barycentric point.
TEST_P(RenderOutput, LinesJsonPointsLieOnTheirSurfaces) {
  const Rendered& R = rendered(GetParam());
  const json j = linesOf(R);
  const SceneObject shapes = loadGeometry(R.dir.file("shapes.json"));
  ASSERT_EQ(shapes.faces.size(), 3u);
  const SceneObject box = loadGeometry(R.dir.file("box.obj"));
  std::vector<int> perFace(3, 0);
  double worst = 0.0, worstBox = 0.0, worstBary = 0.0;
  for (const json& s : j["strokes"]) {
    if (s["object"] == 1) {
      for (std::size_t i = 0; i < s["points3d"].size(); ++i) {
        const Vec3 q = vec3Of(s["points3d"][i]);
        // Distance to the box's surface: outside distance, or inside depth.
        const Vec3 out = (q - kBoxHi).cwiseMax(kBoxLo - q).cwiseMax(0.0);
        const double inside = std::min((q - kBoxLo).minCoeff(), (kBoxHi - q).minCoeff());
        worstBox = std::max(worstBox, out.norm() > 0 ? out.norm() : inside);
        const int t = s["triangle"][i];
        ASSERT_GE(t, 0);
        ASSERT_LT(t, box.mesh->triangleCount());
        const double b1 = s["barycentric"][i][0], b2 = s["barycentric"][i][1];
        EXPECT_GE(std::min({b1, b2, 1.0 - b1 - b2}), -1e-9);
        const Eigen::Vector3i& tri = box.mesh->triangles[t];
        const Vec3 at = (1.0 - b1 - b2) * box.mesh->positions[tri[0]] + b1 * box.mesh->positions[tri[1]] +
                        b2 * box.mesh->positions[tri[2]];
        worstBary = std::max(worstBary, (at - q).norm());
      }
      continue;
    }
    const int f = s.at("face");
    ASSERT_GE(f, 0);
    ASSERT_LT(f, 3);
    ++perFace[f];
    const ParametricSurface& S = *shapes.faces[f].surface;
    const Domain D = S.domain();
    for (std::size_t i = 0; i < s["uv"].size(); ++i) {
      const double u = s["uv"][i][0], v = s["uv"][i][1];
      const double tu = 1e-12 * D.width(), tv = 1e-12 * D.height();
      ASSERT_TRUE(u >= D.u0 - tu && u <= D.u1 + tu && v >= D.v0 - tv && v <= D.v1 + tv)
          << s["type"] << " on face " << f << ": (" << u << ", " << v << ") outside [" << D.u0 << ", " << D.u1
          << "] x [" << D.v0 << ", " << D.v1 << "]";
      worst = std::max(worst, (S.point(u, v) - vec3Of(s["points3d"][i])).norm());
    }
  }
  for (int f = 0; f < 3; ++f) EXPECT_GT(perFace[f], 0) << "face " << f;
  // Scene size ~7 (a pixel ~0.03): rounding only; meshes keep float vertices.
  EXPECT_LT(worst, 1e-9) << "points3d != S(uv)";
  EXPECT_LT(worstBox, 1e-6) << "mesh stroke points off the box";
  EXPECT_LT(worstBary, 1e-9) << "mesh stroke points off their triangle's barycentric point";
}

INSTANTIATE_TEST_SUITE_P(All, RenderOutput,
                         ::testing::Values(Case{"orthographic", false, false}, Case{"perspective", true, false},
                                           Case{"dashed", false, true}),
                         [](const auto& info) { return std::string(info.param.name); });

// Colours as the writers put them: no background at all when it is clear
// (the PNG's corner has alpha 0, the SVG no <rect>), a path's own colour
// over its group's, read back by Cairo's PNG decoder and the XML reader.
TEST(DrawingColours, ClearBackgroundAndPathColours) {
  Drawing d;
  d.width = 40;
  d.height = 30;
  d.clearBackground = true;
  DrawGroup fill;
  fill.id = "isocline";
  fill.filled = true;
  fill.color = {0.5, 0.5, 0.5};
  fill.paths.push_back({{{10, 10}, {20, 10}, {20, 20}, {10, 20}}, 0.0, Rgb{1.0, 0.0, 0.0}});
  fill.paths.push_back({{{25, 10}, {35, 10}, {35, 20}, {25, 20}}, 0.0, std::nullopt});
  d.groups.push_back(fill);
  TempDir t;
  const std::string png = t.file("c.png"), svg = t.file("c.svg");
  writePng(d, png);
  cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
  ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  ASSERT_EQ(cairo_image_surface_get_format(s), CAIRO_FORMAT_ARGB32);
  cairo_surface_flush(s);
  const auto pixel = [&](int x, int y) {
    std::uint32_t px;
    std::memcpy(&px, cairo_image_surface_get_data(s) + y * cairo_image_surface_get_stride(s) + 4 * x, 4);
    return px;  // premultiplied ARGB
  };
  EXPECT_EQ(pixel(1, 1) >> 24, 0u) << "the corner is not transparent";
  EXPECT_EQ(pixel(15, 15), 0xffff0000u) << std::hex << pixel(15, 15);  // the path's red
  EXPECT_EQ(pixel(30, 15), 0xff808080u) << std::hex << pixel(30, 15);  // the group's grey
  cairo_surface_destroy(s);

  writeSvg(d, svg);
  const XmlElement root = parseXml(readFile(svg));
  for (const XmlElement& e : root.children) EXPECT_NE(e.name, "rect");
  ASSERT_EQ(root.children.size(), 1u);
  const XmlElement& g = root.children[0];
  EXPECT_EQ(g.attr("fill"), "#808080");
  ASSERT_EQ(g.children.size(), 2u);
  EXPECT_EQ(g.children[0].attr("fill"), "#ff0000");
  EXPECT_EQ(g.children[1].attr("fill"), "");

  d.clearBackground = false;
  d.background = {16 / 255.0, 32 / 255.0, 48 / 255.0};
  writeSvg(d, svg);
  const XmlElement opaque = parseXml(readFile(svg));
  ASSERT_FALSE(opaque.children.empty());
  EXPECT_EQ(opaque.children[0].name, "rect");
  EXPECT_EQ(opaque.children[0].attr("fill"), "#102030");
}

// The checkers themselves: broken documents are rejected by the XML reader
// and by rsvg-convert (so either catches a malformed SVG).
TEST(SvgCheckers, RejectMalformedDocuments) {
  SILIMP_NEED_TOOL("rsvg-convert");
  const std::string head = R"(<?xml version="1.0"?><svg xmlns="http://www.w3.org/2000/svg" width="20" height="20">)";
  const std::vector<std::string> bad{head + "<g id=\"a\"><path d=\"M0 0L5 5\"/></svg>",  // unclosed g
                                     head + "<g id=a></g></svg>",                        // unquoted
                                     head + "<g id=\"a\" id=\"b\"></g></svg>",           // repeated
                                     head + "<path d=\"M0 0L5 5\"/></g></svg>",          // stray end tag
                                     head + "<g id=\"a & b\"></g></svg>",                // bare &
                                     head + "</svg><svg></svg>"};                        // two roots
  TempDir t;
  for (std::size_t i = 0; i < bad.size(); ++i) {
    EXPECT_THROW(parseXml(bad[i]), std::runtime_error) << bad[i];
    const std::string f = t.write("bad" + std::to_string(i) + ".svg", bad[i]);
    EXPECT_FALSE(rasteriseSvg(f, f + ".png")) << bad[i];
  }
  const std::string good = head + "<!-- c --><g id=\"a &amp; b\"><path d=\"M0 0L5 5 6 7\"/></g></svg>\n";
  XmlElement root;
  ASSERT_NO_THROW(root = parseXml(good));
  ASSERT_EQ(root.children.size(), 1u);
  EXPECT_EQ(root.children[0].attr("id"), "a & b");
  EXPECT_EQ(parsePathData(root.children[0].children[0].attr("d")).points.size(), 3u);
  const std::string f = t.write("good.svg", good);
  EXPECT_TRUE(rasteriseSvg(f, f + ".png"));
}

}  // namespace
}  // namespace silimp::test
