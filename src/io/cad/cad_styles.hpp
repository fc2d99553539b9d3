// Names and colours that a STEP or IGES file gives its faces, read from the
// XDE document (XCAFDoc_ShapeTool / XCAFDoc_ColorTool). Plumbing for
// drawing styles.
#pragma once

#include <NCollection_DataMap.hxx>
#include <TDocStd_Document.hxx>
#include <TopTools_ShapeMapHasher.hxx>
#include <TopoDS_Shape.hxx>

#include <optional>
#include <string>

#include "core/vec.hpp"

namespace silimp::occt {

struct FaceStyle {
  std::string name;
  std::optional<Vec3> color;  // sRGB in [0, 1]
  bool empty() const { return name.empty() && !color; }
};

// Per face of the document's shape, the most specific name and colour:
// the face's own, then a sub-shape containing it (shell, solid), then the
// assembly instance, then the part, then enclosing assemblies.
class FaceStyles {
 public:
  static FaceStyles collect(const Handle(TDocStd_Document)& doc);
  // The face as the reader's shape holds it (location included).
  const FaceStyle* find(const TopoDS_Shape& face) const { return map_.Seek(face); }
  int size() const { return map_.Extent(); }

 private:
  NCollection_DataMap<TopoDS_Shape, FaceStyle, TopTools_ShapeMapHasher> map_;
};

}  // namespace silimp::occt
