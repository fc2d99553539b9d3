// The prepared scene: its parts in order, and what each holds checked
// against the same things made directly (importance, patch bounds, mesh
// adjacency and reach, face adjacency) and against the surfaces themselves
// (framing triangles on the surface, within their tolerance).
#include <gtest/gtest.h>

#include "mesh/mesh_fixtures.hpp"
#include "nurbs/construct.hpp"
#include "prepared/prepared_scene.hpp"

namespace silimp {
namespace {

Face faceOf(NurbsSurface s) {
  Face f;
  f.surface = std::make_shared<NurbsSurface>(std::move(s));
  return f;
}

// Objects: two faces; a mesh; nothing; a transparent face and mesh without importance.
Scene testScene() {
  Scene s;
  SceneObject a;
  a.name = "pair";
  a.faces = {faceOf(sphere(Vec3(0, 0, 0), 1.0)), faceOf(torus(Vec3(3, 0, 0), 1.0, 0.3))};
  SceneObject b;
  b.name = "ball";
  b.mesh = std::make_shared<const TriMesh>(test::icosphere(2, 0.8));
  SceneObject empty;
  empty.name = "empty";
  SceneObject c;
  c.name = "glass";
  c.transparent = true;
  c.importance = false;
  c.faces = {faceOf(cylinder(Vec3(0, 3, 0), 0.5, 0.0, 1.0))};
  auto m = std::make_shared<TriMesh>(test::icosphere(1, 0.5));
  for (Vec3& p : m->positions) p += Vec3(0, -3, 0);
  c.mesh = m;
  s.objects = {a, b, empty, c};
  return s;
}

TEST(PreparedScene, PartsComeInObjectOrderFacesThenMesh) {
  const PreparedScene p(testScene());
  ASSERT_EQ(p.partCount(), 5);
  const PartKind expected[] = {PartKind::Surface, PartKind::Surface, PartKind::Mesh, PartKind::Surface,
                               PartKind::Mesh};
  const int objects[] = {0, 0, 1, 3, 3};
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(p.kind(PartId{k}), expected[k]) << k;
    EXPECT_EQ(p.objectOf(PartId{k}), objects[k]) << k;
    EXPECT_EQ(p.transparent(PartId{k}), objects[k] == 3) << k;
  }
  ASSERT_EQ(p.surfaces().size(), 3u);
  ASSERT_EQ(p.meshes().size(), 2u);
  for (const SurfacePart& s : p.surfaces()) {
    EXPECT_EQ(p.surfacePart(s.object, s.faceIndex), s.id);
    EXPECT_EQ(&p.surface(s.id), &s);
    EXPECT_EQ(s.face, &p.scene().objects[s.object].faces[s.faceIndex]);
  }
  for (const MeshPart& m : p.meshes()) {
    EXPECT_EQ(p.meshPart(m.object), m.id);
    EXPECT_EQ(&p.mesh(m.id), &m);
    EXPECT_EQ(m.data.mesh, p.scene().objects[m.object].mesh.get());
  }
  EXPECT_FALSE(p.meshPart(0));
  EXPECT_FALSE(p.meshPart(2));
}

TEST(PreparedScene, ImportanceIsTheScenesOwn) {
  const Scene scene = testScene();
  const PreparedScene p(scene);
  const SceneImportance direct = computeImportance(scene);
  for (const SurfacePart& s : p.surfaces()) {
    if (!scene.objects[s.object].importance) {
      EXPECT_EQ(s.importance, nullptr);
      continue;
    }
    ASSERT_NE(s.importance, nullptr);
    EXPECT_EQ(s.importance, &p.importance().objects[s.object].faces[s.faceIndex]);
    const FaceImportance& d = direct.objects[s.object].faces[s.faceIndex];
    ASSERT_EQ(s.importance->width, d.width);
    ASSERT_EQ(s.importance->height, d.height);
    for (std::size_t i = 0; i < d.normalized.size(); ++i) ASSERT_EQ(s.importance->normalized[i], d.normalized[i]);
  }
  for (const MeshPart& m : p.meshes()) {
    if (!scene.objects[m.object].importance) {
      EXPECT_EQ(m.importance, nullptr);
      continue;
    }
    ASSERT_NE(m.importance, nullptr);
    EXPECT_EQ(m.importance->edge, direct.objects[m.object].mesh->edge);
    // One adjacency for importance and strokes.
    EXPECT_EQ(m.data.topology, m.importance->topology);
  }
}

TEST(PreparedScene, PatchesAndFramingTrianglesBelongToTheirFaces) {
  const PreparedScene p(testScene());
  const double tol = p.diagonal() / 256.0;
  for (const SurfacePart& s : p.surfaces()) {
    const ParametricSurface& S = *s.face->surface;
    const std::vector<PatchBounds> patches = S.patches();
    ASSERT_EQ(s.patches.size(), patches.size());
    for (std::size_t k = 0; k < patches.size(); ++k) {
      EXPECT_EQ(s.patches[k].domain.u0, patches[k].domain.u0);
      EXPECT_EQ(s.patches[k].cone.halfAngle, patches[k].cone.halfAngle);
    }
    ASSERT_TRUE(s.framing);
    const FaceTessellation& t = *s.framing;
    ASSERT_GT(t.triangleCount(), 0);
    for (int i = 0; i < t.vertexCount(); ++i) ASSERT_LT((t.positions[i] - S.point(t.uv[i].x(), t.uv[i].y())).norm(), 1e-12);
    // Coarse: chords within a 256th of the diagonal, at most 64 cells a side.
    EXPECT_LE(t.cellsU, 64);
    EXPECT_LE(t.cellsV, 64);
    double worst = 0.0;
    for (const Eigen::Vector3i& tri : t.triangles) {
      const Vec2 uv = (t.uv[tri[0]] + t.uv[tri[1]] + t.uv[tri[2]]) / 3.0;
      const Vec3 flat = (t.positions[tri[0]] + t.positions[tri[1]] + t.positions[tri[2]]) / 3.0;
      worst = std::max(worst, (flat - S.point(uv.x(), uv.y())).norm());
    }
    EXPECT_LT(worst, 1.5 * tol);
  }
}

TEST(PreparedScene, MeshDataAndReachAreTheMeshs) {
  const PreparedScene p(testScene());
  for (const MeshPart& m : p.meshes()) {
    const TriMesh& mesh = *m.data.mesh;
    const MeshTopology topo = buildTopology(mesh);
    EXPECT_EQ(m.data.topology->edgeCount(), topo.edgeCount());
    ASSERT_EQ(m.data.vertexNormals.size(), mesh.positions.size());
    for (const Vec3& n : m.data.vertexNormals) EXPECT_NEAR(n.norm(), 1.0, 1e-12);
    // An icosphere's vertex normals point away from its centre.
    Vec3 c = Vec3::Zero();
    for (const Vec3& q : mesh.positions) c += q / double(mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v)
      EXPECT_GT(m.data.vertexNormals[v].dot((mesh.positions[v] - c).normalized()), 0.99);
    const MeshReach reach(mesh);
    for (int t = 0; t < mesh.triangleCount(); t += 7) EXPECT_EQ(m.reach.of(t), reach.of(t));
    EXPECT_FALSE(m.data.curvature);  // the style draws no lines of curvature
  }
  Scene curvy = testScene();
  curvy.style.curvatureLines = 10;
  const PreparedScene q(curvy);
  EXPECT_TRUE(q.mesh(*q.meshPart(1)).data.curvature);
  EXPECT_FALSE(q.mesh(*q.meshPart(3)).data.curvature);  // no importance, no importance strokes
}

TEST(PreparedScene, EdgesAreWhatFaceAdjacencyFinds) {
  const Scene scene = testScene();
  const PreparedScene p(scene);
  EXPECT_NEAR(p.lineTolerance(), 1e-4 * scene.bounds().diagonal(), 1e-15);
  for (int o = 0; o < static_cast<int>(scene.objects.size()); ++o) {
    const std::vector<FaceEdge> direct =
        scene.objects[o].faces.empty() ? std::vector<FaceEdge>{} : faceEdges(scene.objects[o].faces, p.lineTolerance());
    const auto kept = p.edges(o);
    ASSERT_EQ(kept.size(), direct.size()) << o;
    for (std::size_t e = 0; e < direct.size(); ++e) {
      EXPECT_EQ(kept[e].face, direct[e].face);
      EXPECT_EQ(kept[e].uv, direct[e].uv);
      ASSERT_EQ(kept[e].across.size(), direct[e].across.size());
    }
  }
}

TEST(PreparedScene, MovedPartsStillPointIntoTheScene) {
  PreparedScene a(testScene());
  const PreparedScene b(std::move(a));
  for (const SurfacePart& s : b.surfaces()) {
    EXPECT_EQ(s.face, &b.scene().objects[s.object].faces[s.faceIndex]);
    if (s.importance) {
      EXPECT_EQ(s.importance, &b.importance().objects[s.object].faces[s.faceIndex]);
    }
  }
  for (const MeshPart& m : b.meshes()) EXPECT_EQ(m.data.mesh, b.scene().objects[m.object].mesh.get());
}

TEST(PreparedScene, EmptyAndFlatScenes) {
  const PreparedScene none{Scene{}};
  EXPECT_EQ(none.partCount(), 0);
  // A single point has no extent: parts, but nothing sized by the extent.
  Scene dot;
  SceneObject o;
  auto m = std::make_shared<TriMesh>();
  m->positions = {Vec3(1, 1, 1), Vec3(1, 1, 1), Vec3(1, 1, 1)};
  m->triangles = {Eigen::Vector3i(0, 1, 2)};
  o.mesh = m;
  dot.objects = {o};
  const PreparedScene p(dot);
  EXPECT_EQ(p.partCount(), 1);
  EXPECT_EQ(p.diagonal(), 0.0);
}

}  // namespace
}  // namespace silimp
