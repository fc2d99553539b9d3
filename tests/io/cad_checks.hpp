// Checks of native faces against OpenCASCADE's own view of the same faces,
// shared by the CAD tests: OCCT is the independent reference.
#pragma once

#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>

#include <cstdint>
#include <string>
#include <vector>

#include "nurbs/face.hpp"

namespace silimp::test {

// The face as BRepBuilderAPI_NurbsConvert makes it (FORWARD): its surface
// is the B-spline whose (u, v) the native face must share.
TopoDS_Face occtConverted(const TopoDS_Face& face);

struct EvalError {
  double point = 0, derivative = 0, normal = 0;  // worst relative errors (normal: radians)
  int samples = 0;
};
// Native S, S_u, S_v, N against Geom_Surface::D1 of the converted face on
// an n x n grid over the trim's extent; point errors relative to `scale`,
// derivative errors to max(|S_u|, |S_v|).
EvalError compareEvaluation(const TopoDS_Face& converted, const Face& native, double scale, int n = 6);

struct ThirdDerivError {
  double worst = 0;     // worst relative error of S_uuu, S_uuv, S_uvv, S_vvv
  double u = 0, v = 0;  // where
  int samples = 0;
};
// Native jet3 against Geom_Surface::D3 of the converted face on compareEvaluation's
// grid, each sample moved off the knots of either surface by 1e-6 of the grid's
// extent (third derivatives jump there, and each side picks its own). Errors
// relative to the largest third derivative, at least the largest second one
// and 1e-3 `scale` (the face's size): on nearly flat faces both fall to the
// rounding that either evaluator makes in its sums of poles.
ThirdDerivError compareThirdDerivatives(const TopoDS_Face& converted, const Face& native, double scale, int n = 6);

struct ClassifyResult {
  int checked = 0, skipped = 0, disagree = 0;
  std::string first;  // the first disagreement, for the failure message
};
// Trim::inside against BRepTopAdaptor_FClass2d on the converted face at n
// random (u, v) over the trim's extent (5 % larger, within the surface's
// domain), skipping points nearer
// to the boundary than band3d (in 3-D, to first order).
ClassifyResult compareClassification(const TopoDS_Face& converted, const Face& native, double band3d, int n,
                                     std::uint64_t seed);

// Area of the trimmed faces and (1/3) sum of the integral of x . n_out dA
// (the enclosed volume for a closed shell with outward normals): rows in v
// (Gauss), exact spans in u from Trim::spans (Gauss on each).
struct Integrals {
  double area = 0, volume = 0;
};
Integrals integrate(const std::vector<Face>& faces, int rows = 160);

// A native face's size: diagonal of the box of points sampled over its trim.
double faceDiagonal(const Face& f);

// Every COLOUR_RGB(...) triple written in a STEP file's text.
std::vector<std::vector<double>> stepFileColours(const std::string& path);

}  // namespace silimp::test
