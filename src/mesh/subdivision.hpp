// Subdivision surfaces (Catmull-Clark, Loop) through OpenSubdiv: each ptex
// face of the limit surface is a ParametricSurface, so importance, seeding
// and strokes (paper §2.2, §3) treat it as they treat a NURBS face.
#pragma once

#include <memory>
#include <vector>

#include "mesh/polygon_mesh.hpp"
#include "nurbs/face.hpp"

namespace silimp {

enum class SubdivisionScheme {
  CatmullClark,  // quads; other polygons become one ptex face per corner
  Loop           // triangles only
};

// How open boundaries of the control mesh behave (OpenSubdiv's
// VtxBoundaryInterpolation): EdgeOnly makes boundary edges B-spline curves,
// EdgeAndCorner also keeps corners (boundary vertices with one face) fixed.
enum class SubdivisionBoundary { EdgeOnly, EdgeAndCorner };

struct SubdivisionOptions {
  SubdivisionScheme scheme = SubdivisionScheme::CatmullClark;
  SubdivisionBoundary boundary = SubdivisionBoundary::EdgeAndCorner;  // USD's default
  // Feature-adaptive refinement depth around extraordinary vertices (1..10);
  // what is left unrefined there is an end-cap Gregory patch.
  int isolationLevel = 4;
};

// A point on an edge of a ptex face: edge k, parameter t in [0, 1] from the
// edge's first corner to its second (corners counter-clockwise in (u, v)).
struct PtexEdgePoint {
  int face = -1;  // -1: none (boundary or non-manifold edge)
  int edge = 0;
  double t = 0.0;
};

class SubdivisionSurface {
 public:
  // Refines the control mesh (feature adaptive), builds OpenSubdiv's patch
  // table and patch map, and computes the patches' local points (double
  // precision). Throws InputError naming the problem: an invalid polygon
  // mesh (validatePolygonMesh), a non-triangle under Loop, a bad isolation
  // level, or topology OpenSubdiv rejects.
  explicit SubdivisionSurface(const PolygonMesh& control, const SubdivisionOptions& options = {});

  SubdivisionScheme scheme() const;
  int ptexFaceCount() const;
  // Loop: every ptex face is the triangle u, v >= 0, u + v <= 1 of [0,1]^2.
  bool triangular() const { return scheme() == SubdivisionScheme::Loop; }
  // The control face a ptex face belongs to (an n-gon, n != 4, has n under
  // Catmull-Clark: sub-face q has its corner (0,0) at the polygon's corner q).
  int controlFace(int ptexFace) const;

  // Limit position and derivatives with respect to the ptex face's (u, v)
  // (OpenSubdiv's PatchTable::EvaluateBasis with first and second derivative
  // weights). Outside the ptex domain (the square, or the triangle under
  // Loop) the surface is continued by its second-order Taylor expansion at
  // the nearest domain point, so it is defined and finite everywhere.
  // Accuracy: exact on regular patches; within 2^-isolationLevel of an
  // extraordinary vertex the end caps are Gregory patches, whose position is
  // OpenSubdiv's approximation of the limit (exact at the vertex itself) and
  // whose derivatives are OpenSubdiv's approximate Gregory derivatives (its
  // exact ones need a build option Debian does not set): there S_u x S_v is
  // off by up to about 0.6 degrees from the position's true normal (0.03 at
  // the valence-3 corners of a cube; measured in tests/mesh).
  SurfaceDerivs derivs(int ptexFace, double u, double v, int order = 2) const;
  // Contains the limit surface of the ptex face: the box of the control
  // vertices of the faces around it (subdivision rules are convex
  // combinations, so the exact limit stays in their hull) joined with the
  // control points of its end-cap patches (which approximate the limit).
  Box3 bounds(int ptexFace) const;
  // Catmull-Clark: the patches OpenSubdiv made for the ptex face, over their
  // parts of its domain (the finer ones around extraordinary vertices), and
  // the lines between them. A regular patch is a bicubic polynomial: its box
  // and normal cone come from its Bézier form (sampled and solved for, which
  // also covers boundary patches). An end-cap Gregory patch lies in its
  // control points' box and gets a cone that says nothing. Loop: none (its
  // patches are triangles). Made on the first call for that face (thread-safe).
  const std::vector<PatchBounds>& patches(int ptexFace) const;
  std::vector<double> breaksU(int ptexFace) const;
  std::vector<double> breaksV(int ptexFace) const;

  // One Face per ptex face, in ptex order, sharing this surface's tables
  // read-only (safe across threads). Named "ptex N"; sourceIndex is the
  // control face. Under Loop each Face has a triangle Trim whose curves
  // 0, 1, 2 are the edges below and carry neighborFace/neighborCurve.
  std::vector<Face> faces() const;

  // Ptex adjacency, for tracers that continue across patches. Edges of a
  // square ptex face: 0 is v = 0 (u rising), 1 is u = 1, 2 is v = 1 (u
  // falling), 3 is u = 0; of a triangle: 0 is v = 0, 1 is u + v = 1 (from
  // (1,0) to (0,1)), 2 is u = 0. `across` maps a point on an edge to the same
  // limit point on the neighbouring ptex face (exactly: it goes through the
  // control edge's own parameter, so n-gon sub-faces, which cover half a
  // control edge, and reversed neighbours are handled).
  int edgeCount(int /*ptexFace*/) const { return triangular() ? 3 : 4; }
  PtexEdgePoint across(int ptexFace, int edge, double t) const;
  // The neighbour across the middle of an edge (-1 if none).
  int neighbor(int ptexFace, int edge) const { return across(ptexFace, edge, 0.5).face; }
  // (u, v) of a point on an edge.
  Vec2 edgePoint(int edge, double t) const;

  struct Impl;

 private:
  std::shared_ptr<const Impl> impl_;
};

}  // namespace silimp
