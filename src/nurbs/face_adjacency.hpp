// Which faces meet along which parts of their edges: the edges of a set of
// faces, sampled, with what lies across each piece (paper §3: boundaries and
// creases are drawn where faces end or meet at an angle).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "nurbs/face.hpp"

namespace silimp {

// What lies across one piece of an edge: another edge of the set and the
// (u, v) on that edge's face facing the piece's midpoint.
struct EdgeAcross {
  int edge = 0;  // index into the same list of edges
  Vec2 uv = Vec2::Zero();
};

enum class FaceEdgeKind {
  TrimCurve,   // a curve of the face's trim
  DomainSide,  // a side of an untrimmed face's domain
  Kink         // a line inside the face where the surface is only C0 (ParametricSurface::kinksU/V)
};

// One edge of a face, sampled to a chord tolerance.
struct FaceEdge {
  int face = 0;  // index into the faces given
  FaceEdgeKind kind = FaceEdgeKind::TrimCurve;
  // TrimCurve: the flat curve index; DomainSide: 0 v=v0, 1 u=u1, 2 v=v1,
  // 3 u=u0; Kink: its number among kinksU() then kinksV().
  int index = 0;
  std::vector<Vec2> uv;  // samples on the face
  std::vector<Vec3> p;   // S(uv)
  // Per piece between consecutive samples: what is across, if anything. A
  // kink has its own face across (the same edge, the same (u, v)); its two
  // sides are at uv -/+ kinkStep.
  std::vector<std::optional<EdgeAcross>> across;
  Vec2 kinkStep = Vec2::Zero();
};

// The edges of a set of faces (one object's) and what is across each piece.
// A face's edges are its trim curves (degenerate ones left out; seams kept:
// the face is across them, and a seam where the surface is only C0 is a
// crease like any other), or, untrimmed, the sides of its domain (the two
// sides of a periodic seam face each other), and its kink lines inside the
// trim; edges that collapse to a point (poles) are left out. Each piece
// between samples is judged at its midpoint (so that edges merely touching
// at a corner do not count): across it is the declared neighbour
// (TrimCurve::neighborFace / neighborCurve, at its nearest point), or, for
// edges without one, the nearest piece of any other such edge within
// 2 chordTol + 1e-6 of the set's size (+ the largest trim tolerance) running
// parallel to it (so untrimmed patch sets like Newell's teapot, and files
// whose faces share no edges, find their neighbours).
std::vector<FaceEdge> faceEdges(std::span<const Face> faces, double chordTol);

}  // namespace silimp
