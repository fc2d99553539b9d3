// Shapes, importance maps and scenes the stroke tests build by hand (no
// dependence on the importance stage's own numbers). Plumbing.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "importance/scene_importance.hpp"
#include "mesh/trimesh.hpp"
#include "nurbs/face.hpp"
#include "scene/scene.hpp"
#include "strokes/stroke.hpp"

namespace silimp::test {

// A named surface for value-parameterised suites.
struct SurfaceCase {
  std::string name;
  std::function<Face()> make;
};
std::vector<SurfaceCase> surfaceCases();  // sphere, torus, cylinder, three random rational bicubics
inline void PrintTo(const SurfaceCase& c, std::ostream* os) { *os << c.name; }

// A random rational bicubic surface over [0,1]^2 (7 x 7 poles: a wavy
// jittered grid, weights in [0.5, 2]).
NurbsSurface randomRationalSurface(std::uint64_t seed);

Face makeFace(NurbsSurface s, bool reversed = false);

// The 3-D length of polylines, and the distance from p to the nearest of their chords.
double totalLength(const std::vector<std::vector<StrokeVertex>>& lines);
double distanceToLines(const Vec3& p, const std::vector<std::vector<StrokeVertex>>& lines);

// A trim from loops of curves (polylines to 1e-7 on the face's surface).
std::shared_ptr<Trim> makeTrim(const Face& face, const std::vector<std::vector<NurbsCurve2>>& loops);
// The unit square z = 0 over [0,1]^2 with a round hole of `radius` about (0.5, 0.5).
Face squareWithHole(double radius);

// A texel map of a face with normalized = value(u, v) (clamped to [0, 1]),
// coverage 1 (or 0 where the texel centre is outside the trim), area =
// |S_u x S_v| du dv at the centre, seedWeight = normalized x area x coverage.
FaceImportance handMadeMap(const Face& face, int width, int height, const std::function<double(double, double)>& value);

// Meshes: a UV sphere (n rings, 2n segments), an open cylinder (no caps), a cube.
TriMesh sphereMesh(const Vec3& c, double r, int n);
TriMesh openCylinderMesh(double r, double h, int segments, int rings);
TriMesh cubeMesh(double side);

// A scene of the given objects with one light; importance maps made by
// handMadeMap with value = 0.5 + 0.5 sin(3u) cos(2v) at 32 x 32 texels for
// objects with importance (meshes: per-triangle values 0.5 + 0.5 sin(x)).
Scene sceneOf(std::vector<SceneObject> objects);
SceneImportance handMadeImportance(const Scene& scene);

}  // namespace silimp::test
