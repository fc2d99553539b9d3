// One OCCT face to a native Face: its B-spline surface in world coordinates
// with NurbsConvert's parameters, and trimming loops from its edges'
// pcurves (outer counter-clockwise, holes clockwise). Paper §2.2 input.
#pragma once

#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>

#include <string>
#include <vector>

#include "io/cad/face_surface.hpp"
#include "nurbs/face.hpp"

namespace silimp::occt {

struct ConvertOptions {
  bool alwaysNurbsConvert = false;   // take BRepBuilderAPI_NurbsConvert for every face (tests)
  double relativeTolerance = 1e-4;   // trim polylines' 3-D chord error / face box diagonal
};

struct ConvertedFace {
  Face face;  // surface, trim, orientation (name, colour, index: the caller's)
  // The file's edge behind each trim curve, by Trim::flatIndex.
  std::vector<TopoDS_Edge> edges;
  // face.trim (null with it), writable: the caller links neighbours in
  // place instead of copying the trim.
  std::shared_ptr<Trim> trim;
  SurfaceRoute route = SurfaceRoute::BSpline;
  std::string warning;  // converted, but with a caveat (empty: none)
};

// `face` as TopExp_Explorer gives it (location and orientation composed).
// Throws (Standard_Failure, InputError) when it cannot be converted.
ConvertedFace convertFace(const TopoDS_Face& face, const ConvertOptions& options = {});

}  // namespace silimp::occt
