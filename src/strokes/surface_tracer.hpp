// Grows a stroke from a seed along a direction field on a smooth face
// (paper §3: "line strokes are grown by marching on the surface along
// prescribed directions"), in parameter space with 3-D step control.
#pragma once

#include <optional>
#include <vector>

#include "importance/scene_importance.hpp"
#include "nurbs/face.hpp"
#include "strokes/fields.hpp"
#include "strokes/stroke.hpp"

namespace silimp {

struct TraceOptions {
  double length = 1.0;      // whole stroke's 3-D length: half of it each way from the seed
  double chordTol = 1e-4;   // 3-D distance allowed between the polyline and the curve
  double maxStep = 0.0;     // longest 3-D step; 0: length / 4
  const FaceImportance* importance = nullptr;  // vertex importance and the threshold stop
  double threshold = -1.0;  // stop where importance < threshold (< 0: never)
  int maxSteps = 4000;      // per direction (guards against spirals into singular points)
};

// Where a direction of a stroke left its face through the face's boundary
// with length still to go: the last point's (u, v), the 3-D direction of
// travel there, and the length left.
struct TraceExit {
  Vec2 uv = Vec2::Zero();
  Vec3 tangent = Vec3::UnitX();
  double remaining = 0.0;
};

// A polyline on the face: vertices carry p, outward n, uv and importance
// (tone is left for the caller). points[seedIndex] is the seed. The exits,
// where a direction ended at the face's boundary (not at a singular point,
// the threshold or its length): first the one before the seed (at
// points.front()), then the one after it (at points.back()).
struct TracedStroke {
  std::vector<StrokeVertex> points;
  int seedIndex = 0;
  std::optional<TraceExit> exitBefore, exitAfter;
};

// Traces both ways from seedUv. Heun steps in (u, v) of 3-D length h: a step
// is accepted when its chord's estimated distance from the curve,
// (h/8)|T2 - T1| with T1, T2 the unit 3-D tangents at the step's start and
// at the Euler predictor, is <= chordTol, and the step then grows by at
// most 2. Isoclines are pulled back onto their level set f = f0 (f0 at
// the seed) by Newton steps along the surface gradient after every step, so
// N.d stays at f0 to 1e-9. Curvature lines and the rest keep their 3-D
// direction from step to step (no flips). A direction ends at the face's
// boundary (the step cut where it leaves the domain or the trim, found on
// the chord and then pulled onto the level set), continues across periodic
// seams (u, v wrapped), and stops at singular points, where the importance
// falls below the threshold, at maxSteps, or when its half length is used.
// Empty when the seed is outside the face or singular.
TracedStroke traceOnSurface(const Face& face, const Vec2& seedUv, const DirectionField& field,
                            const TraceOptions& options);

// One direction only, from a point on the face's boundary into the face
// (a stroke continued from a neighbouring face): the field oriented along
// `tangent`, for `length` (options.length is ignored), isoclines on the
// level N.d at `start`. points.front() is the start; exitAfter as above.
TracedStroke continueOnSurface(const Face& face, const Vec2& start, const Vec3& tangent, double length,
                               const DirectionField& field, const TraceOptions& options);

}  // namespace silimp
