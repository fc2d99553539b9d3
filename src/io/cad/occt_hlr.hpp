// OpenCASCADE's hidden-line removal of a STEP or IGES file from a view: the
// independent reference that silimp's outlines (paper §4: silhouettes,
// boundaries, creases after hidden-line removal) are checked against.
#pragma once

#include <string>
#include <vector>

#include "core/vec.hpp"

namespace silimp::occt {

// An orthographic view as OCCT's projector takes it: the projection plane
// through `target` with axes right and up, looking along forward (unit, into
// the scene).
struct HlrView {
  Vec3 target = Vec3::Zero(), right = Vec3::UnitX(), up = Vec3::UnitY(), forward = -Vec3::UnitZ();
};

struct HlrOptions {
  // HLRBRep_Algo on the exact geometry (slow) instead of HLRBRep_PolyAlgo on
  // a BRepMesh triangulation of this chord deflection (in the file's unit).
  bool exact = false;
  double deflection = 1e-3;
  // Faces whose edges coincide within this distance are sewn first
  // (BRepBuilderAPI_Sewing), so that files without shared edges (IRIT's,
  // surface soups) get OCCT's own sharp/smooth classification; 0: no sewing.
  double sewTolerance = 0.0;
  // Edges whose faces meet at an angle below this are smooth joins
  // (measured along the edges on OCCT's own surfaces): as silimp's crease angle.
  double smoothAngleDegrees = 30.0;
};

// The visible lines, as polylines on the projection plane (points in the
// file's unit and frame, which project to the view's picture exactly as
// the 3-D lines would): sharp edges (creases and free boundaries),
// outlines (silhouettes of smooth faces), and smooth edges (G1 joins
// between faces, which a drawing may leave out).
struct HlrLines {
  std::vector<std::vector<Vec3>> sharp, outlines, smooth;
};

// Reads the file (as occt::readDocument does), optionally sews it, and
// removes hidden lines. Polylines are sampled within `chord` on the plane.
// Throws InputError naming the file and the problem.
HlrLines hiddenLines(const std::string& path, const HlrView& view, const HlrOptions& options, double chord);

}  // namespace silimp::occt
