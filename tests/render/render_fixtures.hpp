// Test scenes for the render tests: analytic occluders (spheres, tori,
// rectangles) and meshes with independent ray-cast ground truth, and
// strokes made here (iso-parametric lines, analytic sphere silhouettes,
// rectangle boundaries, mesh edges) so the tests do not depend on the
// stroke stage.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "render/camera.hpp"
#include "render/render_scene.hpp"
#include "render/visibility.hpp"
#include "scene/scene.hpp"
#include "strokes/stroke.hpp"

namespace silimp::test {

// Exact ray intersection of one object, for ground truth.
struct Occluder {
  enum Kind { Sphere, Torus, Rectangle, Mesh } kind = Sphere;
  int object = -1;
  Vec3 c = Vec3::Zero();       // sphere / torus centre, rectangle corner
  double R = 1.0, r = 0.5;     // sphere radius R; torus radii R > r
  Vec3 e1 = Vec3::UnitX(), e2 = Vec3::UnitY();  // rectangle edges from its corner
  std::shared_ptr<const TriMesh> mesh;
  // First hit of o + t d with t in (tmin, tmax); `skipTriangle(t)` excludes
  // mesh triangles (the stroke's own).
  bool hit(const Vec3& o, const Vec3& d, double tmin, double tmax,
           const std::function<bool(int)>& skipTriangle = {}) const;
  // The nearest point of the object's surface (meshes: p itself), so that
  // ground truth starts on the surface, not on a stroke's chord.
  Vec3 snap(const Vec3& p) const;
};

// Every test object is one part (a face or a mesh): its part is its number.
inline PartId partOfObject(int object) { return PartId{object}; }

struct TestScene {
  std::string name;
  Scene scene;
  std::vector<Occluder> occluders;
  std::vector<Stroke> strokes;
  // Mesh strokes: per stroke, the triangles that contain it (skipped in
  // the ground truth); empty for surface strokes.
  std::vector<std::vector<int>> ownTriangles;
};

// The test scene prepared for rendering (no importance: the render tests
// bring their own strokes), and its own camera and picture size.
PreparedScene prepareTestScene(const TestScene& t);
ViewRequest viewOf(const TestScene& t);

// Objects: each adds a face (or mesh) to the scene and an occluder.
void addSphere(TestScene& t, const Vec3& c, double r, bool transparent = false);
void addTorus(TestScene& t, const Vec3& c, double R, double r, bool transparent = false);
void addRectangle(TestScene& t, const Vec3& corner, const Vec3& e1, const Vec3& e2);
// A sphere mesh (octahedron subdivided `levels` times, projected) and a box.
std::shared_ptr<TriMesh> icosphereMesh(const Vec3& c, double r, int levels);
std::shared_ptr<TriMesh> boxMesh(const Vec3& lo, const Vec3& hi);
void addMesh(TestScene& t, std::shared_ptr<TriMesh> mesh);

// Strokes: nu + nv iso-parametric lines on every face of the scene (samples
// points each), the exact silhouette circle of every sphere for the camera,
// every rectangle's four sides (boundary strokes), every mesh edge.
void addIsoLines(TestScene& t, int nu, int nv, int samples);
void addSphereSilhouettes(TestScene& t, const Camera& cam, int samples);
void addRectangleBoundaries(TestScene& t, int samples);
void addMeshEdges(TestScene& t, StrokeKind kind);

// Ground truth of one point of stroke s: no opaque occluder between it and
// the viewer (the own surface skipped within `selfEps` of the point).
bool truthVisible(const TestScene& t, const Camera& cam, int stroke, const Vec3& p, double selfEps);

struct Agreement {
  // Lengths on the picture (output pixels): what the ground truth sees, what
  // is drawn, and where the two differ.
  double truthVisible = 0.0, rendered = 0.0, disagree = 0.0;
  double fraction() const { return truthVisible > 0 ? 1.0 - disagree / truthVisible : 0.0; }
};

// Samples every stroke at `samplesPerStroke` points evenly by 3-D length,
// weights each by the picture length it stands for, and compares the
// pieces' visible arc ranges with the ground truth.
Agreement compareWithTruth(const TestScene& t, const Camera& cam, const std::vector<StrokePiece>& pieces,
                           int samplesPerStroke, double selfEps);

// Named scenes for the parameterised tests.
TestScene sceneSpheres();         // two spheres, one in front of the other, and a back wall
TestScene sceneTorusAndSphere();  // a torus hiding parts of itself, a sphere through its hole
TestScene sceneMeshes();          // an icosphere mesh in front of a box mesh
TestScene sceneTransparent();     // a transparent sphere in front of an opaque one
std::vector<std::pair<std::string, std::function<TestScene()>>> allScenes();

// A view of an outline check known to fall short of the target: the floors
// it must still reach, and why.
struct Shortfall {
  double recall, precision;
  const char* why;
};

}  // namespace silimp::test
