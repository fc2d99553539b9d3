// What a STEP or IGES file holds once converted to native faces: the input of
// the freeform path of the paper (§2.2, Fig. 12). No OCCT types here.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "io/cad_sniff.hpp"  // looksLikeStep, looksLikeIges, cadFormat
#include "io/file_format.hpp"
#include "io/read_warnings.hpp"  // isSkippedFaceWarning, isPartialReadWarning
#include "nurbs/face.hpp"

namespace silimp {

struct CadModel {
  FileFormat format = FileFormat::Step;  // Step or Iges
  // Faces in the order TopExp_Explorer(shape, TopAbs_FACE) visits the shape
  // the reader returns; Face::sourceIndex is that visiting index (skipped
  // faces leave gaps). Trim curves' neighborFace/neighborCurve index into
  // this vector and that face's Trim::flatIndex.
  std::vector<Face> faces;
  // One line per skipped face, repeated face or repair, naming the face
  // first ("face N ('name'): ..."); see isSkippedFaceWarning.
  std::vector<std::string> warnings;
  std::string unit = "mm";            // the scene's single length unit
  double metersPerUnit = 0.001;
  int sourceFaceCount = 0;            // faces in the file, converted or not
};

// Reads a STEP or IGES file (recognised by content) through the CAD module,
// which is opened on first use. Throws InputError naming the file and the
// problem when the file cannot be read or holds no faces.
CadModel loadCad(const std::string& path);

}  // namespace silimp
