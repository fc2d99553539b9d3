// occt::readCad on every CAD file in ../shared/data/cad against OCCT's own
// reading of the same shape: face counts and boxes, evaluation, trims
// (BRepTopAdaptor_FClass2d), areas and enclosed volumes (BRepGProp),
// adjacency, names and colours, units, third derivatives.
#include <BRepBndLib.hxx>
#include <BRepTools.hxx>
#include <BndLib_AddSurface.hxx>
#include <GeomAdaptor_Surface.hxx>
#include <BRepGProp.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <ShapeAnalysis_Edge.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopExp.hxx>
#include <TopoDS.hxx>
#include <gtest/gtest.h>

#include <map>

#include "cad_checks.hpp"
#include "core/parallel.hpp"
#include "io/cad/cad_document.hpp"
#include "io/cad/cad_reader.hpp"
#include "support/test_support.hpp"

namespace silimp {
namespace {

struct CadFile {
  const char* path;  // under ../shared/data
  const char* unit;
};

const CadFile kFiles[] = {
    {"cad/step/screw.step", "mm"},           {"cad/step/linkrods.step", "mm"},
    {"cad/step/trj2_io1-ca-214.stp", "mm"},  {"cad/step/bug27693_cornetta-step.stp", "mm"},
    {"cad/iges/bearing.iges", "mm"},         {"cad/iges/hammer.iges", "mm"},
    {"cad/iges/sunglasses_lens.igs", "in"},  {"cad/iges/ship_kcs.igs", "mm"},
    {"cad/iges/marsCapsule.igs", "mm"},
};

// One reading per file for all tests (OCCT's shape beside ours).
struct Loaded {
  occt::CadDocument doc;
  CadModel model;
  std::vector<TopoDS_Face> faces;  // the explorer's faces, by source index
  // BRepBuilderAPI_NurbsConvert's version of each, made on first use.
  mutable std::map<int, TopoDS_Face> converted;
  const TopoDS_Face& occtConverted(int sourceIndex) const {
    auto it = converted.find(sourceIndex);
    if (it == converted.end()) it = converted.emplace(sourceIndex, test::occtConverted(faces[sourceIndex])).first;
    return it->second;
  }
};

const Loaded& load(const std::string& rel) {
  static std::map<std::string, Loaded> cache;
  auto it = cache.find(rel);
  if (it != cache.end()) return it->second;
  const std::string path = test::sharedData(rel);
  Loaded l;
  l.doc = occt::readDocument(path);
  l.model = occt::convertDocument(path, l.doc);
  for (TopExp_Explorer ex(l.doc.shape, TopAbs_FACE); ex.More(); ex.Next()) l.faces.push_back(TopoDS::Face(ex.Current()));
  return cache.emplace(rel, std::move(l)).first->second;
}

class CadRead : public ::testing::TestWithParam<CadFile> {
 protected:
  void SetUp() override { SILIMP_NEED_SHARED_DATA(); }
  const Loaded& file() const { return load(GetParam().path); }
};

void checkFaceCounts(const Loaded& l, const CadFile& param) {
  SCOPED_TRACE("FaceCountsMatchOcct");
  TopTools_IndexedMapOfShape distinct;
  TopExp::MapShapes(l.doc.shape, TopAbs_FACE, distinct);
  EXPECT_EQ(l.model.sourceFaceCount, static_cast<int>(l.faces.size()));
  // Every distinct face converts; repeats are reported, not drawn twice.
  EXPECT_EQ(static_cast<int>(l.model.faces.size()), distinct.Extent());
  const int repeats = static_cast<int>(l.faces.size()) - distinct.Extent();
  EXPECT_EQ(static_cast<int>(l.model.warnings.size()), repeats);
  for (const std::string& w : l.model.warnings) EXPECT_NE(w.find("the same face as face"), std::string::npos) << w;
  int last = -1;
  for (const Face& f : l.model.faces) {
    EXPECT_GT(f.sourceIndex, last);
    last = f.sourceIndex;
    ASSERT_NE(f.nurbs(), nullptr);
  }
  EXPECT_EQ(l.model.unit, param.unit);
}

// OCCT's box of a shape without tolerances, as (lo, hi).
std::pair<Vec3, Vec3> occtBox(const TopoDS_Shape& s) {
  Bnd_Box b;
  BRepBndLib::AddOptimal(s, b, Standard_False, Standard_False);
  double x0, y0, z0, x1, y1, z1;
  b.Get(x0, y0, z0, x1, y1, z1);
  return {Vec3(x0, y0, z0), Vec3(x1, y1, z1)};
}

// A face's box lies between the box of its edges (its boundary) and the
// box of its surface over the face's (u, v) bounds (OCCT's optimal boxes;
// the upper one may be larger than the trimmed face). Files' pcurves may
// stray from their 3-D edges further than the edges' tolerances say
// (ship_kcs.igs: 0.09 against 0.002): the trim follows the pcurves, so the
// upper bound is taken in (u, v) and the lower one allows for the stray.
void checkBoundingBoxes(const Loaded& l) {
  SCOPED_TRACE("BoundingBoxesMatchOcct");
  Box3 ours, edgesAll, facesAll;
  for (const Face& f : l.model.faces) {
    Box3 fb;  // boundary polylines, and the inside on a grid
    for (const TrimLoop& loop : f.trim->loops())
      for (const Vec2& p : loop.polyline) fb.add(f.surface->point(p.x(), p.y()));
    const Domain e = f.trim->extent();
    for (int i = 0; i <= 40; ++i)
      for (int j = 0; j <= 40; ++j) {
        const double u = e.u0 + e.width() * i / 40, v = e.v0 + e.height() * j / 40;
        if (f.inside(u, v)) fb.add(f.surface->point(u, v));
      }
    const TopoDS_Face& face = l.faces[f.sourceIndex];
    const TopoDS_Face& conv = l.occtConverted(f.sourceIndex);
    double u0, u1, v0, v1;
    BRepTools::UVBounds(conv, u0, u1, v0, v1);
    Bnd_Box sb;
    BndLib_AddSurface::AddOptimal(GeomAdaptor_Surface(BRep_Tool::Surface(conv)), u0, u1, v0, v1, 0.0, sb);
    double x0, y0, z0, x1, y1, z1;
    sb.Get(x0, y0, z0, x1, y1, z1);
    const Vec3 flo(x0, y0, z0), fhi(x1, y1, z1);
    Box3 eb;
    double stray = 0.0;
    for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More(); ex.Next()) {
      const TopoDS_Edge& edge = TopoDS::Edge(ex.Current());
      if (BRep_Tool::Degenerated(edge)) continue;
      const auto [lo, hi] = occtBox(edge);
      eb.add(lo);
      eb.add(hi);
      double dev = 0.0;
      ShapeAnalysis_Edge().CheckSameParameter(edge, face, dev, 101);
      stray = std::max(stray, dev);
    }
    const double slack = 2.0 * f.trim->tolerance() + 2.0 * BRep_Tool::MaxTolerance(face, TopAbs_EDGE);
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(fb.lo[k], flo[k] - slack) << "face " << f.sourceIndex << " axis " << k;
      EXPECT_LE(fb.hi[k], fhi[k] + slack) << "face " << f.sourceIndex << " axis " << k;
      EXPECT_LE(fb.lo[k], eb.lo[k] + slack + stray) << "face " << f.sourceIndex << " axis " << k;
      EXPECT_GE(fb.hi[k], eb.hi[k] - slack - stray) << "face " << f.sourceIndex << " axis " << k;
    }
    ours.add(fb);
    edgesAll.add(eb);
    facesAll.add(flo);
    facesAll.add(fhi);
  }
  const double diag = facesAll.diagonal();
  for (int k = 0; k < 3; ++k) {
    EXPECT_GE(ours.lo[k], facesAll.lo[k] - 1e-3 * diag) << "axis " << k;
    EXPECT_LE(ours.hi[k], facesAll.hi[k] + 1e-3 * diag) << "axis " << k;
    EXPECT_LE(ours.lo[k], edgesAll.lo[k] + 1e-3 * diag) << "axis " << k;
    EXPECT_GE(ours.hi[k], edgesAll.hi[k] - 1e-3 * diag) << "axis " << k;
  }
}

void checkEvaluation(const Loaded& l) {
  SCOPED_TRACE("EvaluationMatchesOcctConvertedFaces");
  for (const Face& f : l.model.faces) {
    const TopoDS_Face& conv = l.occtConverted(f.sourceIndex);
    const test::EvalError e = test::compareEvaluation(conv, f, test::faceDiagonal(f));
    EXPECT_LE(e.point, 1e-9) << "face " << f.sourceIndex;
    EXPECT_LE(e.derivative, 1e-9) << "face " << f.sourceIndex;
    EXPECT_LE(e.normal, 1e-7) << "face " << f.sourceIndex;
  }
}

void checkTrimsClassify(const Loaded& l) {
  SCOPED_TRACE("TrimsClassifyLikeOcct");
  int checked = 0;
  for (const Face& f : l.model.faces) {
    const TopoDS_Face& conv = l.occtConverted(f.sourceIndex);
    const double band = 2.0 * f.trim->tolerance() + 2.0 * BRep_Tool::MaxTolerance(conv, TopAbs_EDGE);
    const test::ClassifyResult r = test::compareClassification(conv, f, band, 400, 1000 + f.sourceIndex);
    EXPECT_EQ(r.disagree, 0) << "face " << f.sourceIndex << ": " << r.disagree << " of " << r.checked << ", first "
                             << r.first;
    checked += r.checked;
  }
  EXPECT_GT(checked, 100 * static_cast<int>(l.model.faces.size()));
}

void checkTrimmedAreaAndVolume(const Loaded& l) {
  SCOPED_TRACE("TrimmedAreaAndVolumeMatchOcct");
  const test::Integrals ours = test::integrate(l.model.faces);
  // Repeated faces count once for us: compare per distinct face.
  double occtArea = 0.0;
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(l.doc.shape, TopAbs_FACE, faces);
  for (int i = 1; i <= faces.Extent(); ++i) {
    GProp_GProps g;
    BRepGProp::SurfaceProperties(faces(i), g, 1e-6);
    occtArea += g.Mass();
  }
  EXPECT_NEAR(ours.area, occtArea, 2e-3 * occtArea);
  if (TopExp_Explorer(l.doc.shape, TopAbs_SOLID).More()) {
    // Closed solids: outward normals (Face::reversed) and trims together.
    GProp_GProps vol;
    BRepGProp::VolumeProperties(l.doc.shape, vol, 1e-6);
    EXPECT_GT(ours.volume, 0.0);
    EXPECT_NEAR(ours.volume, vol.Mass(), 3e-3 * std::abs(vol.Mass()));
  }
}

void checkTrimLoopsAreOrientedAndClosed(const Loaded& l) {
  SCOPED_TRACE("TrimLoopsAreOrientedAndClosed");
  for (const Face& f : l.model.faces) {
    ASSERT_TRUE(f.trim) << "face " << f.sourceIndex;
    const auto& loops = f.trim->loops();
    ASSERT_FALSE(loops.empty());
    EXPECT_GT(signedArea(loops[0].polyline), 0.0) << "outer loop of face " << f.sourceIndex;
    for (std::size_t k = 1; k < loops.size(); ++k)
      EXPECT_LT(signedArea(loops[k].polyline), 0.0) << "hole " << k << " of face " << f.sourceIndex;
    // Head to tail in 3-D: each curve ends where the next starts.
    const double tol = 10.0 * f.trim->tolerance() + 2.0 * BRep_Tool::MaxTolerance(l.faces[f.sourceIndex], TopAbs_EDGE);
    for (const TrimLoop& loop : loops)
      for (std::size_t c = 0; c < loop.curves.size(); ++c) {
        const NurbsCurve2& a = loop.curves[c].curve;
        const NurbsCurve2& b = loop.curves[(c + 1) % loop.curves.size()].curve;
        const Vec2 pa = a.point(a.domain().second), pb = b.point(b.domain().first);
        EXPECT_LE((f.surface->point(pa.x(), pa.y()) - f.surface->point(pb.x(), pb.y())).norm(), tol)
            << "face " << f.sourceIndex << " curve " << c;
      }
  }
}

void checkNeighboursShareTheirEdges(const Loaded& l) {
  SCOPED_TRACE("NeighboursShareTheirEdges");
  for (int fi = 0; fi < static_cast<int>(l.model.faces.size()); ++fi) {
    const Face& f = l.model.faces[fi];
    for (int c = 0; c < f.trim->curveCount(); ++c) {
      const TrimCurve& tc = f.trim->curveAt(c);
      if (tc.neighborFace < 0 || tc.degenerate) continue;
      ASSERT_LT(tc.neighborFace, static_cast<int>(l.model.faces.size()));
      const Face& g = l.model.faces[tc.neighborFace];
      ASSERT_LT(tc.neighborCurve, g.trim->curveCount());
      const TrimCurve& back = g.trim->curveAt(tc.neighborCurve);
      EXPECT_EQ(back.neighborFace, fi) << "face " << f.sourceIndex << " curve " << c;
      EXPECT_EQ(tc.seam, tc.neighborFace == fi);
      // The same edge in 3-D: this curve's midpoint lies on the other one.
      const auto [a, b] = tc.curve.domain();
      const Vec2 m = tc.curve.point(0.5 * (a + b));
      const Vec3 p = f.surface->point(m.x(), m.y());
      double best = 1e300;
      const auto [c0, c1] = back.curve.domain();
      for (int k = 0; k <= 400; ++k) {
        const Vec2 q = back.curve.point(c0 + (c1 - c0) * k / 400);
        best = std::min(best, (g.surface->point(q.x(), q.y()) - p).norm());
      }
      const double tol = 4.0 * std::max(f.trim->tolerance(), g.trim->tolerance()) +
                         2.0 * BRep_Tool::MaxTolerance(l.faces[f.sourceIndex], TopAbs_EDGE) +
                         0.01 * test::faceDiagonal(g) / 400;
      EXPECT_LE(best, tol) << "face " << f.sourceIndex << " curve " << c;
    }
  }
}

void checkColoursAreTheFilesOwn(const Loaded& l, const CadFile& param) {
  SCOPED_TRACE("ColoursAreTheFilesOwn");
  const std::string path = test::sharedData(param.path);
  if (l.doc.format != FileFormat::Step) {
    for (const Face& f : l.model.faces)
      if (f.color) {
        EXPECT_TRUE(((f.color->array() >= 0.0) && (f.color->array() <= 1.0)).all());
      }
    return;
  }
  const auto colours = test::stepFileColours(path);
  int coloured = 0;
  for (const Face& f : l.model.faces) {
    if (!f.color) continue;
    ++coloured;
    bool found = false;
    for (const auto& c : colours) found |= (*f.color - Vec3(c[0], c[1], c[2])).norm() < 1e-6;
    EXPECT_TRUE(found) << "face " << f.sourceIndex << " colour " << f.color->transpose();
  }
  EXPECT_EQ(coloured > 0, !colours.empty());
}

// Each test case runs in its own process under CTest: three cases per file,
// so that the file is read three times, not once per check.
TEST_P(CadRead, GeometryMatchesOcct) {
  const Loaded& l = file();
  checkFaceCounts(l, GetParam());
  checkBoundingBoxes(l);
  checkEvaluation(l);
  checkTrimsClassify(l);
  checkTrimmedAreaAndVolume(l);
}

TEST_P(CadRead, TopologyAndAttributes) {
  const Loaded& l = file();
  checkTrimLoopsAreOrientedAndClosed(l);
  checkNeighboursShareTheirEdges(l);
  checkColoursAreTheFilesOwn(l, GetParam());
}

// Third derivatives (the curvature derivatives' input) against OCCT's D3 of
// the converted faces.
TEST_P(CadRead, ThirdDerivativesMatchOcct) {
  const Loaded& l = file();
  for (const Face& f : l.model.faces) {
    const test::ThirdDerivError e =
        test::compareThirdDerivatives(l.occtConverted(f.sourceIndex), f, test::faceDiagonal(f));
    EXPECT_LE(e.worst, 1e-9) << "face " << f.sourceIndex << " at (" << e.u << ", " << e.v << ")";
  }
}

std::string fileName(const ::testing::TestParamInfo<CadFile>& info) {
  std::string s = info.param.path;
  s = s.substr(s.find_last_of('/') + 1);
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(SharedFiles, CadRead, ::testing::ValuesIn(kFiles), fileName);

}  // namespace
}  // namespace silimp

namespace silimp {
namespace {

// Faces are converted in parallel: one thread or two give the same model.
TEST(CadReadThreads, SameModelOnOneAndTwoThreads) {
  SILIMP_NEED_SHARED_DATA();
  const std::string path = test::sharedData("cad/step/linkrods.step");
  const occt::CadDocument doc = occt::readDocument(path);
  const auto convert = [&](int threads) {
    ThreadLimit limit(threads);
    return occt::convertDocument(path, doc);
  };
  const CadModel a = convert(1), b = convert(2);
  ASSERT_EQ(a.faces.size(), b.faces.size());
  for (std::size_t i = 0; i < a.faces.size(); ++i) {
    EXPECT_EQ(a.faces[i].nurbs()->homogeneousPoles(), b.faces[i].nurbs()->homogeneousPoles());
    ASSERT_EQ(a.faces[i].trim->curveCount(), b.faces[i].trim->curveCount());
    for (std::size_t l = 0; l < a.faces[i].trim->loops().size(); ++l)
      EXPECT_EQ(a.faces[i].trim->loops()[l].polyline, b.faces[i].trim->loops()[l].polyline);
    for (int c = 0; c < a.faces[i].trim->curveCount(); ++c) {
      EXPECT_EQ(a.faces[i].trim->curveAt(c).neighborFace, b.faces[i].trim->curveAt(c).neighborFace);
      EXPECT_EQ(a.faces[i].trim->curveAt(c).neighborCurve, b.faces[i].trim->curveAt(c).neighborCurve);
    }
  }
}

}  // namespace
}  // namespace silimp
