// Trimming loops of a face in its surface's (u,v) domain and fast
// point-in-trim classification: only the trimmed part of a face has
// importance (paper §2.2), seeds and strokes.
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "nurbs/curve.hpp"
#include "nurbs/parametric.hpp"

namespace silimp {

// One edge of a face as a curve in the face's parameter space.
struct TrimCurve {
  NurbsCurve2 curve;
  int neighborFace = -1;   // the other face sharing this edge in 3-D, -1: none
  int neighborCurve = -1;  // that face's flat curve index (Trim::flatIndex)
  bool seam = false;       // both sides belong to this face (periodic seam)
  bool degenerate = false; // collapses to a point in 3-D (a pole)
};

// A closed loop of curves joined head to tail. Outer loops run
// counter-clockwise in (u,v), holes clockwise.
struct TrimLoop {
  std::vector<TrimCurve> curves;
  std::vector<Vec2> polyline;  // closed; the first point is not repeated
};

class ParametricSurface;

// Closed polygon through the curves with 3-D chord error <= tol3d on the
// surface (at most 2^maxDepth pieces per curve).
std::vector<Vec2> loopPolyline(const std::vector<TrimCurve>& curves, const ParametricSurface& s, double tol3d,
                               int maxDepth = 12);

// Signed area of a closed polygon (> 0 counter-clockwise).
double signedArea(const std::vector<Vec2>& polygon);

// The trimmed region of a face: the set of points inside an odd number of
// loops (even-odd rule, so orientation errors in files do no harm).
// Classification uses horizontal slabs: each query looks only at the
// polyline segments crossing its slab.
class Trim {
 public:
  Trim() = default;
  // `tolerance`: the polylines' stated accuracy in 3-D (for reports).
  Trim(std::vector<TrimLoop> loops, double tolerance);

  const std::vector<TrimLoop>& loops() const { return loops_; }
  double tolerance() const { return tolerance_; }
  bool empty() const { return loops_.empty(); }
  // Bounding rectangle of the loops in (u,v).
  Domain extent() const { return extent_; }
  int curveCount() const;
  // Flat index of a curve over all loops (loop-major) and back.
  int flatIndex(int loop, int curve) const;
  std::pair<int, int> loopAndCurve(int flat) const;
  TrimCurve& curveAt(int flat);
  const TrimCurve& curveAt(int flat) const;

  // Inside the trimmed region (points on a loop may go either way).
  bool inside(double u, double v) const;
  bool inside(const Vec2& p) const { return inside(p.x(), p.y()); }
  // Parameter intervals [a_k, b_k] of the line v = const inside the region,
  // sorted, appended to `out` (cleared first).
  void spans(double v, std::vector<std::pair<double, double>>& out) const;
  // Distance in (u,v) from p to the nearest loop.
  double distanceToBoundary(const Vec2& p) const;

 private:
  struct Segment {
    Vec2 a, b;  // a.y() < b.y() after normalisation (horizontal ones dropped)
  };
  void buildIndex();
  int slabOf(double v) const;

  std::vector<TrimLoop> loops_;
  double tolerance_ = 0.0;
  Domain extent_;
  std::vector<Segment> segments_;
  std::vector<int> slabStart_;  // CSR: segments of slab k in slabItems_[slabStart_[k] .. slabStart_[k+1])
  std::vector<int> slabItems_;
  double slabV0_ = 0.0, slabInvH_ = 0.0;
  int slabCount_ = 0;
};

}  // namespace silimp
