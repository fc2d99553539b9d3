// Hidden-line removal against ray-cast ground truth: analytic intersections
// with spheres, tori and rectangles, Moller-Trumbore on meshes.
#include <gtest/gtest.h>

#include "render/render_scene.hpp"
#include "render_fixtures.hpp"
#include "strokes/mesh_vertex.hpp"
#include "strokes/silhouette_mesh.hpp"

namespace silimp::test {
namespace {

struct VisCase {
  std::string scene;
  Projection projection;
  bool defaultView;  // else a view from the side, slightly below
};

void PrintTo(const VisCase& c, std::ostream* os) {
  *os << c.scene << (c.projection == Projection::Orthographic ? " orthographic" : " perspective")
      << (c.defaultView ? " default view" : " side view");
}

std::string caseName(const testing::TestParamInfo<VisCase>& info) {
  return info.param.scene + (info.param.projection == Projection::Orthographic ? "_ortho" : "_persp") +
         (info.param.defaultView ? "_default" : "_side");
}

TestScene build(const VisCase& c) {
  for (auto& [name, make] : allScenes())
    if (name == c.scene) {
      TestScene t = make();
      t.scene.width = 400;
      t.scene.height = 320;
      t.scene.camera.projection = c.projection;
      if (!c.defaultView) t.scene.camera.direction = Vec3(-0.3, 1.0, 0.25);
      return t;
    }
  throw std::runtime_error("no scene " + c.scene);
}

// Length of the strokes on the picture (output pixels).
double pictureLength(const std::vector<Stroke>& strokes, const Camera& cam) {
  double total = 0.0;
  for (const Stroke& s : strokes)
    for (std::size_t k = 1; k < s.points.size(); ++k) {
      const ScreenPoint a0 = cam.project(s.points[k - 1].p), a1 = cam.project(s.points[k].p);
      total += std::hypot(a1.x - a0.x, a1.y - a0.y);
    }
  return total;
}

class VisibilityTruth : public testing::TestWithParam<VisCase> {};

TEST_P(VisibilityTruth, AgreesWithRayCasting) {
  TestScene t = build(GetParam());
  RenderOptions opt;
  const PreparedScene prepared = prepareTestScene(t);
  const SceneView view = prepareView(prepared, viewOf(t), opt);
  addIsoLines(t, 12, 12, 400);
  addSphereSilhouettes(t, view.camera, 1000);
  addRectangleBoundaries(t, 200);
  addMeshEdges(t, StrokeKind::Isoparametric);
  ASSERT_FALSE(t.strokes.empty());
  const RenderResult r = renderStrokes(prepared, view, t.strokes, opt);
  const double diag = t.scene.bounds().diagonal();
  const Agreement a = compareWithTruth(t, view.camera, r.pieces, 200, 2e-4 * diag);
  EXPECT_GT(a.truthVisible, 0.0);
  // Something is hidden in each scene, so a "draw everything" renderer fails.
  const double total = pictureLength(t.strokes, view.camera);
  EXPECT_LT(a.truthVisible, 0.9 * total);
  EXPECT_GE(a.fraction(), 0.99) << "visible by truth " << a.truthVisible << ", rendered " << a.rendered
                                << ", disagreeing " << a.disagree;
}

INSTANTIATE_TEST_SUITE_P(Scenes, VisibilityTruth,
                         testing::Values(VisCase{"spheres", Projection::Orthographic, true},
                                         VisCase{"spheres", Projection::Perspective, true},
                                         VisCase{"spheres", Projection::Orthographic, false},
                                         VisCase{"torus", Projection::Orthographic, true},
                                         VisCase{"torus", Projection::Perspective, false},
                                         VisCase{"meshes", Projection::Orthographic, true},
                                         VisCase{"meshes", Projection::Perspective, false},
                                         VisCase{"transparent", Projection::Orthographic, true}),
                         caseName);

// A coarse icosphere (128 triangles) and its smooth silhouette (zeros of
// the interpolated N.(C - P), the stroke stage's mesh silhouettes), partly
// behind a second sphere: another object, or a second icosphere in the same
// mesh. The smooth outline of the convex mesh lies inside its polygonal one,
// behind its own flat facets; the own sheet must not hide it, the sphere in
// front must. Truth casts rays at the sphere in front only.
struct CoarseCase {
  Projection projection;
  bool sameMesh;  // the sphere in front is part of the coarse sphere's mesh
};

std::string coarseName(const testing::TestParamInfo<CoarseCase>& info) {
  return std::string(info.param.projection == Projection::Orthographic ? "ortho" : "persp") +
         (info.param.sameMesh ? "_same_mesh" : "_other_object");
}

class CoarseMeshSilhouette : public testing::TestWithParam<CoarseCase> {};

TEST_P(CoarseMeshSilhouette, OutlineSeenExceptBehindTheOccluder) {
  const CoarseCase c = GetParam();
  const Vec3 dir = Vec3(0.2, -0.3, -1.0).normalized();
  // Across the view from the coarse sphere's centre, so that the occluder
  // covers a stretch of its outline.
  const Vec3 across = dir.cross(Vec3::UnitY()).normalized();
  const Vec3 front = -3.0 * dir + 1.1 * across;
  const double frontR = 0.5;
  TestScene t;
  t.name = "coarse";
  std::shared_ptr<TriMesh> mesh = icosphereMesh(Vec3::Zero(), 1.0, 2);
  const int ownTriangles = mesh->triangleCount();
  if (c.sameMesh) {
    const auto other = icosphereMesh(front, frontR, 2);
    const int base = mesh->vertexCount();
    for (const Vec3& p : other->positions) mesh->positions.push_back(p);
    for (const auto& tri : other->triangles) mesh->triangles.push_back(tri + Eigen::Vector3i::Constant(base));
    addMesh(t, mesh);
    // Truth: the sphere in front's facets, as part of the same object.
    t.occluders.back().mesh = other;
  } else {
    addMesh(t, mesh);
    t.occluders.pop_back();  // the coarse sphere's outline is not hidden by itself (convex)
    addSphere(t, front, frontR);
  }
  t.scene.width = 400;
  t.scene.height = 320;
  t.scene.camera.projection = c.projection;
  t.scene.camera.direction = dir;
  RenderOptions opt;
  const PreparedScene prepared = prepareTestScene(t);
  const SceneView view = prepareView(prepared, viewOf(t), opt);
  const MeshData md = prepareMesh(*mesh, nullptr, nullptr, false);
  for (auto& line : meshSmoothSilhouettes(md, view.camera.view(), {})) {
    if (line.empty() || line.front().mesh.triangle >= ownTriangles) continue;  // the coarse sphere's only
    Stroke s;
    s.kind = StrokeKind::Silhouette;
    s.part = partOfObject(0);
    s.points = std::move(line);
    t.strokes.push_back(std::move(s));
    t.ownTriangles.emplace_back();
  }
  ASSERT_FALSE(t.strokes.empty());
  const RenderResult r = renderStrokes(prepared, view, t.strokes, opt);
  const Agreement a = compareWithTruth(t, view.camera, r.pieces, 2000, 1e-6);
  // The occluder hides a real part of the outline.
  const double total = pictureLength(t.strokes, view.camera);
  EXPECT_LT(a.truthVisible, 0.95 * total);
  EXPECT_GT(a.truthVisible, 0.5 * total);
  EXPECT_GE(a.fraction(), 0.99) << "visible by truth " << a.truthVisible << ", rendered " << a.rendered
                                << ", disagreeing " << a.disagree << " of " << total;
}

INSTANTIATE_TEST_SUITE_P(Spheres, CoarseMeshSilhouette,
                         testing::Values(CoarseCase{Projection::Orthographic, false},
                                         CoarseCase{Projection::Perspective, false},
                                         CoarseCase{Projection::Orthographic, true},
                                         CoarseCase{Projection::Perspective, true}),
                         coarseName);

}  // namespace
}  // namespace silimp::test
