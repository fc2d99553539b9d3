// The two halves of occt::readCad: OCCT's reading of a STEP/IGES file into
// one shape (with the file's unit, names and colours), and that shape's
// faces converted to native faces. Split so that tests and benchmarks can
// hold OCCT's own result beside ours. Paper §2.2 input.
#pragma once

#include <IGESCAFControl_Reader.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <TopoDS_Shape.hxx>

#include <string>
#include <vector>

#include "io/cad/cad_styles.hpp"
#include "io/cad/face_convert.hpp"
#include "io/cad/occt_units.hpp"
#include "io/cad_model.hpp"

namespace silimp::occt {

struct CadDocument {
  FileFormat format = FileFormat::Step;  // Step or Iges
  // The document's free shapes in label order: the shape itself when there
  // is one, else a compound of them. Faces are numbered in the order
  // TopExp_Explorer(shape, TopAbs_FACE) visits it. In the file's unit.
  TopoDS_Shape shape;
  LengthUnit unit;
  FaceStyles styles;
  std::vector<std::string> warnings;  // passed on to CadModel::warnings
  // What the file declares, to tell a partial read (convertDocument warns):
  // the entities its text holds (STEP instances, IGES directory entries),
  // those OCCT parsed and those its checks failed, and the faces among them
  // (-1: not counted).
  int declaredEntities = 0;
  int entities = 0;
  int faultyEntities = 0;
  int declaredFaces = -1;
  bool cutShort = false;  // the file lacks its end (truncated)
};

// Recognises the format by content (then by extension), reads and
// transfers with the XDE readers. When OCCT fails on the names and colours
// of a damaged file, reads it again without them (and warns). Throws
// InputError "<file>: <problem>".
CadDocument readDocument(const std::string& path);

// The XDE reader settings readDocument uses: names and colours when
// `attributes`, nothing else (layers, properties, GD&T, views, materials).
void configureReader(STEPCAFControl_Reader& r, bool attributes);
void configureReader(IGESCAFControl_Reader& r, bool attributes);

// Converts every face (in parallel; the result does not depend on the
// thread count). Faces that fail are skipped with a warning ("face N:
// skipped (why)"); a repeated face (the same face twice in the shape, as
// IGES groups can make) is drawn once, with a warning naming both. Throws
// InputError "<file>: no faces" when none is left.
CadModel convertDocument(const std::string& path, const CadDocument& doc, const ConvertOptions& options = {});

}  // namespace silimp::occt
