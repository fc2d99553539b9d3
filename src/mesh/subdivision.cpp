#include "mesh/subdivision.hpp"

#include <opensubdiv/far/error.h>
#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTable.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "nurbs/bounds.hpp"

namespace silimp {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

namespace {

// OpenSubdiv prints its errors and warnings to stdout unless told otherwise;
// route them to the constructing thread so they end up in the InputError.
thread_local std::string* t_osdMessages = nullptr;

void osdError(Far::ErrorType, const char* message) {
  if (t_osdMessages) *t_osdMessages += std::string(t_osdMessages->empty() ? "" : "; ") + message;
}
void osdWarning(const char* message) { osdError(Far::FAR_RUNTIME_ERROR, message); }

void installOsdCallbacks() {
  static std::once_flag once;
  std::call_once(once, [] {
    Far::SetErrorCallback(osdError);
    Far::SetWarningCallback(osdWarning);
  });
}

// A point as OpenSubdiv's primvar refiner and stencil tables want it.
struct OsdPoint {
  double x = 0, y = 0, z = 0;
  void Clear(void* = nullptr) { x = y = z = 0.0; }
  void AddWithWeight(const OsdPoint& s, double w) {
    x += w * s.x;
    y += w * s.y;
    z += w * s.z;
  }
};

constexpr int kMaxPatchPoints = 20;  // Gregory basis; B-spline 16, Loop 12, Gregory triangle 18

// One edge of a ptex face as a piece of a control edge: the control edge's
// parameter s (0 at its first vertex, 1 at its second) runs from s0 to s1
// as the ptex edge's t runs from 0 to 1. Edges inside an n-gon join two of
// its sub-faces instead.
struct PtexEdge {
  int controlEdge = -1;
  double s0 = 0, s1 = 1;
  int sibling = -1, siblingEdge = 0;  // inside an n-gon: the other sub-face
};

}  // namespace

struct SubdivisionSurface::Impl {
  SubdivisionScheme scheme = SubdivisionScheme::CatmullClark;
  std::unique_ptr<Far::TopologyRefiner> refiner;
  std::unique_ptr<Far::PatchTable> patches;
  std::unique_ptr<Far::PatchMap> patchMap;
  std::vector<OsdPoint> points;  // every refined vertex, then the local points
  std::vector<int> ptexControlFace;
  std::vector<Box3> ptexBounds;
  std::vector<std::array<PtexEdge, 4>> ptexEdges;
  // Ptex edges lying on each control edge (CSR), for `across`.
  std::vector<int> edgeUserStart;
  std::vector<std::pair<int, int>> edgeUsers;  // (ptex face, edge)
  std::vector<bool> edgeManifold;
  // Per ptex face (Catmull-Clark): its patches, as a CSR of (array, index).
  // Their bounds are made on first request, once per face: building a surface
  // to evaluate it needs no normal cones.
  std::vector<int> patchStart;
  std::vector<std::pair<int, int>> patchOf;
  mutable std::vector<std::vector<PatchBounds>> ptexPatches;
  mutable std::unique_ptr<std::once_flag[]> patchOnce;

  bool triangular() const { return scheme == SubdivisionScheme::Loop; }
  SurfaceDerivs evaluate(int face, double u, double v, int order) const;
  void indexPatches();
  std::vector<double> breaks(int face, bool alongU) const;
  void boundPatches(int face) const;
};

namespace {

std::unique_ptr<Far::TopologyRefiner> makeRefiner(const PolygonMesh& control, const SubdivisionOptions& options) {
  Far::TopologyDescriptor desc;
  desc.numVertices = control.vertexCount();
  desc.numFaces = control.faceCount();
  desc.numVertsPerFace = control.faceSizes.data();
  desc.vertIndicesPerFace = control.faceIndices.data();
  Sdc::Options sdc;
  sdc.SetVtxBoundaryInterpolation(options.boundary == SubdivisionBoundary::EdgeOnly
                                      ? Sdc::Options::VTX_BOUNDARY_EDGE_ONLY
                                      : Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  const Sdc::SchemeType type =
      options.scheme == SubdivisionScheme::Loop ? Sdc::SCHEME_LOOP : Sdc::SCHEME_CATMARK;
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  std::string messages;
  t_osdMessages = &messages;
  std::unique_ptr<Far::TopologyRefiner> refiner(Factory::Create(desc, Factory::Options(type, sdc)));
  t_osdMessages = nullptr;
  if (!refiner)
    throw InputError("subdivision control mesh rejected by OpenSubdiv" + (messages.empty() ? "" : ": " + messages));
  return refiner;
}

// Nearest point of the ptex domain: the unit square, or the triangle
// u, v >= 0, u + v <= 1.
Vec2 clampIntoPatch(double u, double v, bool triangle) {
  u = std::clamp(u, 0.0, 1.0);
  v = std::clamp(v, 0.0, 1.0);
  if (triangle && u + v > 1.0) {
    const double d = 0.5 * (u + v - 1.0);
    u = std::clamp(u - d, 0.0, 1.0);
    v = 1.0 - u;
  }
  return {u, v};
}

}  // namespace

SurfaceDerivs SubdivisionSurface::Impl::evaluate(int face, double u, double v, int order) const {
  const Vec2 c = clampIntoPatch(u, v, triangular());
  const Far::PatchTable::PatchHandle* h = patchMap->FindPatch(face, c.x(), c.y());
  SurfaceDerivs d;
  if (!h) return d;  // every ptex face has patches (no holes are made); kept finite regardless
  double w[6][kMaxPatchPoints];
  patches->EvaluateBasis(*h, c.x(), c.y(), w[0], w[1], w[2], w[3], w[4], w[5]);
  const Far::ConstIndexArray cvs = patches->GetPatchVertices(*h);
  Vec3* out[6] = {&d.p, &d.su, &d.sv, &d.suu, &d.suv, &d.svv};
  for (int i = 0; i < cvs.size(); ++i) {
    const OsdPoint& q = points[cvs[i]];
    const Vec3 p(q.x, q.y, q.z);
    for (int k = 0; k < 6; ++k) *out[k] += w[k][i] * p;
  }
  // Two departures of OpenSubdiv 3.5's derivative weights from d/du, d/dv
  // of the ptex face (found against finite differences, which the tests
  // keep checking): on the sub-faces of a non-quad they are twice (second
  // derivatives four times) too large, and on the rotated middle triangles
  // of Loop patches the second derivatives have the wrong sign.
  const Far::PatchParam param = patches->GetPatchParam(*h);
  if (!triangular() && param.NonQuadRoot()) {
    d.su *= 0.5;
    d.sv *= 0.5;
    d.suu *= 0.25;
    d.suv *= 0.25;
    d.svv *= 0.25;
  }
  if (triangular() && param.IsTriangleRotated()) {
    d.suu = -d.suu;
    d.suv = -d.suv;
    d.svv = -d.svv;
  }
  const double du = u - c.x(), dv = v - c.y();
  if (du != 0.0 || dv != 0.0) {
    // Second-order Taylor continuation beyond the domain.
    d.p += d.su * du + d.sv * dv + 0.5 * (d.suu * du * du + 2.0 * d.suv * du * dv + d.svv * dv * dv);
    d.su += d.suu * du + d.suv * dv;
    d.sv += d.suv * du + d.svv * dv;
  }
  if (order < 2) d.suu = d.suv = d.svv = Vec3::Zero();
  return d;
}

namespace {

// Bernstein basis functions of degree 3 at t.
std::array<double, 4> bernstein3(double t) {
  const double s = 1.0 - t;
  return {s * s * s, 3.0 * s * s * t, 3.0 * s * t * t, t * t * t};
}

// Local parameters of the samples a regular patch's Bézier form is solved
// from: interior points (so that the patch map finds that very patch).
constexpr std::array<double, 4> kSampleAt = {0.125, 0.375, 0.625, 0.875};

// Inverse of the matrix taking the 4 Bézier coefficients of a cubic to its
// values at the samples; the bicubic case is its tensor product.
const Eigen::Matrix4d& bezierFromSamples() {
  static const Eigen::Matrix4d inverse = [] {
    Eigen::Matrix4d m;
    for (int a = 0; a < 4; ++a) {
      const auto b = bernstein3(kSampleAt[a]);
      for (int i = 0; i < 4; ++i) m(a, i) = b[i];
    }
    return Eigen::Matrix4d(m.inverse());
  }();
  return inverse;
}

void addBreak(std::vector<double>& breaks, double x) {
  if (x > 0.0 && x < 1.0) breaks.push_back(x);
}

void sortUnique(std::vector<double>& xs) {
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
}

}  // namespace

void SubdivisionSurface::Impl::indexPatches() {
  const int ptex = patches->GetNumPtexFaces();
  ptexPatches.assign(ptex, {});
  patchStart.assign(static_cast<std::size_t>(ptex) + 1, 0);
  patchOnce = std::make_unique<std::once_flag[]>(static_cast<std::size_t>(ptex));
  if (triangular()) return;
  const Far::PatchTable& table = *patches;
  for (int a = 0; a < table.GetNumPatchArrays(); ++a)
    for (int i = 0; i < table.GetNumPatches(a); ++i) ++patchStart[table.GetPatchParam(a, i).GetFaceId() + 1];
  for (int f = 0; f < ptex; ++f) patchStart[f + 1] += patchStart[f];
  patchOf.resize(static_cast<std::size_t>(patchStart[ptex]));
  std::vector<int> fill(patchStart.begin(), patchStart.end() - 1);
  for (int a = 0; a < table.GetNumPatchArrays(); ++a)
    for (int i = 0; i < table.GetNumPatches(a); ++i) patchOf[fill[table.GetPatchParam(a, i).GetFaceId()]++] = {a, i};
}

std::vector<double> SubdivisionSurface::Impl::breaks(int face, bool alongU) const {
  std::vector<double> xs;
  for (int k = patchStart[face]; k < patchStart[face + 1]; ++k) {
    const Far::PatchParam param = patches->GetPatchParam(patchOf[k].first, patchOf[k].second);
    double u0 = 0.0, v0 = 0.0, u1 = 1.0, v1 = 1.0;
    param.Unnormalize(u0, v0);
    param.Unnormalize(u1, v1);
    addBreak(xs, alongU ? u0 : v0);
    addBreak(xs, alongU ? u1 : v1);
  }
  sortUnique(xs);
  return xs;
}

void SubdivisionSurface::Impl::boundPatches(int face) const {
  const Far::PatchTable& table = *patches;
  std::vector<PatchBounds>& out = ptexPatches[face];
  out.reserve(static_cast<std::size_t>(patchStart[face + 1] - patchStart[face]));
  for (int k = patchStart[face]; k < patchStart[face + 1]; ++k) {
    const auto [a, i] = patchOf[k];
    const Far::PatchParam param = table.GetPatchParam(a, i);
    double u0 = 0.0, v0 = 0.0, u1 = 1.0, v1 = 1.0;
    param.Unnormalize(u0, v0);
    param.Unnormalize(u1, v1);
    PatchBounds pb;
    pb.domain = {u0, u1, v0, v1};
    if (table.GetPatchArrayDescriptor(a).GetType() == Far::PatchDescriptor::REGULAR) {
      std::array<Vec3, 16> samples;  // 4 a + b at (kSampleAt[a], kSampleAt[b])
      for (int sa = 0; sa < 4; ++sa)
        for (int sb = 0; sb < 4; ++sb) {
          const double u = u0 + (u1 - u0) * kSampleAt[sa], v = v0 + (v1 - v0) * kSampleAt[sb];
          samples[4 * sa + sb] = evaluate(face, u, v, 0).p;
        }
      const Eigen::Matrix4d& inv = bezierFromSamples();
      std::vector<Vec3> poles(16, Vec3::Zero());  // 4 i + j, i along u
      for (int pi = 0; pi < 4; ++pi)
        for (int pj = 0; pj < 4; ++pj) {
          for (int sa = 0; sa < 4; ++sa)
            for (int sb = 0; sb < 4; ++sb) poles[4 * pi + pj] += inv(pi, sa) * inv(pj, sb) * samples[4 * sa + sb];
          pb.box.add(poles[4 * pi + pj]);
        }
      pb.cone = normalCone(NurbsSurface(3, 3, {u0, u0, u0, u0, u1, u1, u1, u1}, {v0, v0, v0, v0, v1, v1, v1, v1},
                                        4, 4, poles));
    } else {
      for (const int cv : table.GetPatchVertices(a, i)) pb.box.add(Vec3(points[cv].x, points[cv].y, points[cv].z));
    }
    out.push_back(pb);
  }
}

SubdivisionSurface::SubdivisionSurface(const PolygonMesh& control, const SubdivisionOptions& options) {
  validatePolygonMesh(control);
  if (options.isolationLevel < 1 || options.isolationLevel > 10)
    throw InputError("subdivision isolation level " + std::to_string(options.isolationLevel) +
                     " outside [1, 10]");
  if (options.scheme == SubdivisionScheme::Loop)
    for (int f = 0; f < control.faceCount(); ++f)
      if (control.faceSizes[f] != 3)
        throw InputError("Loop subdivision needs triangles; face " + std::to_string(f) + " has " +
                         std::to_string(control.faceSizes[f]) + " corners");
  installOsdCallbacks();

  auto impl = std::make_shared<Impl>();
  impl->scheme = options.scheme;
  impl->refiner = makeRefiner(control, options);
  Far::TopologyRefiner& refiner = *impl->refiner;

  Far::PatchTableFactory::Options po(static_cast<unsigned>(options.isolationLevel));
  po.SetEndCapType(Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS);
  po.SetPatchPrecision<double>();
  po.useInfSharpPatch = true;
  po.generateVaryingTables = false;
  std::string messages;
  t_osdMessages = &messages;
  refiner.RefineAdaptive(po.GetRefineAdaptiveOptions());
  impl->patches.reset(Far::PatchTableFactory::Create(refiner, po));
  t_osdMessages = nullptr;
  if (!impl->patches) throw InputError("OpenSubdiv could not build patches" + (messages.empty() ? "" : ": " + messages));
  impl->patchMap = std::make_unique<Far::PatchMap>(*impl->patches);

  // Limit-surface control points: every refinement level, then the patches'
  // local (end-cap) points.
  const int refined = refiner.GetNumVerticesTotal();
  impl->points.resize(static_cast<std::size_t>(refined + impl->patches->GetNumLocalPoints()));
  for (int i = 0; i < control.vertexCount(); ++i)
    impl->points[i] = {control.positions[i].x(), control.positions[i].y(), control.positions[i].z()};
  Far::PrimvarRefinerReal<double> primvar(refiner);
  OsdPoint* src = impl->points.data();
  for (int level = 1; level <= refiner.GetMaxLevel(); ++level) {
    OsdPoint* dst = src + refiner.GetLevel(level - 1).GetNumVertices();
    primvar.Interpolate(level, src, dst);
    src = dst;
  }
  // (PatchTable::ComputeLocalPointValues assumes float stencils; ours are
  // double, so go through the typed table.)
  if (impl->patches->GetNumLocalPoints() > 0) {
    if (!impl->patches->LocalPointStencilPrecisionMatchesType<double>())
      throw InputError("OpenSubdiv built single-precision end-cap stencils");
    impl->patches->GetLocalPointStencilTable<double>()->UpdateValues(impl->points.data(),
                                                                     impl->points.data() + refined);
  }

  // Ptex faces and their edges on the control mesh.
  const Far::TopologyLevel& base = refiner.GetLevel(0);
  const bool tri = impl->triangular();
  for (int f = 0; f < base.GetNumFaces(); ++f) {
    const Far::ConstIndexArray fv = base.GetFaceVertices(f), fe = base.GetFaceEdges(f);
    const int n = fv.size();
    // Parameter of vertex fv[i] on control edge e: 0 at its first vertex.
    auto sAt = [&](int e, int i) { return base.GetEdgeVertices(e)[0] == fv[i] ? 0.0 : 1.0; };
    if (tri || n == 4) {
      std::array<PtexEdge, 4> edges;
      for (int i = 0; i < n; ++i) edges[i] = {fe[i], sAt(fe[i], i), sAt(fe[i], (i + 1) % n)};
      impl->ptexEdges.push_back(edges);
      impl->ptexControlFace.push_back(f);
    } else {
      const int first = static_cast<int>(impl->ptexEdges.size());
      for (int q = 0; q < n; ++q) {
        // Sub-face q: corner 0 at fv[q], 1 on edge q's midpoint, 2 at the
        // centre, 3 on the previous edge's midpoint.
        const int prev = (q + n - 1) % n;
        std::array<PtexEdge, 4> edges;
        edges[0] = {fe[q], sAt(fe[q], q), 0.5};
        edges[1] = {-1, 0, 1, first + (q + 1) % n, 2};
        edges[2] = {-1, 0, 1, first + prev, 1};
        edges[3] = {fe[prev], 0.5, sAt(fe[prev], q)};
        impl->ptexEdges.push_back(edges);
        impl->ptexControlFace.push_back(f);
      }
    }
  }
  const int ptex = static_cast<int>(impl->ptexEdges.size());
  if (ptex != impl->patches->GetNumPtexFaces())
    throw InputError("OpenSubdiv made " + std::to_string(impl->patches->GetNumPtexFaces()) + " ptex faces, expected " +
                     std::to_string(ptex));
  const int edgesTotal = base.GetNumEdges();
  impl->edgeUserStart.assign(static_cast<std::size_t>(edgesTotal) + 1, 0);
  for (const auto& edges : impl->ptexEdges)
    for (int k = 0; k < (tri ? 3 : 4); ++k)
      if (edges[k].controlEdge >= 0) ++impl->edgeUserStart[edges[k].controlEdge + 1];
  for (int e = 0; e < edgesTotal; ++e) impl->edgeUserStart[e + 1] += impl->edgeUserStart[e];
  impl->edgeUsers.resize(static_cast<std::size_t>(impl->edgeUserStart[edgesTotal]));
  std::vector<int> fill(impl->edgeUserStart.begin(), impl->edgeUserStart.end() - 1);
  for (int p = 0; p < ptex; ++p)
    for (int k = 0; k < (tri ? 3 : 4); ++k)
      if (impl->ptexEdges[p][k].controlEdge >= 0) impl->edgeUsers[fill[impl->ptexEdges[p][k].controlEdge]++] = {p, k};
  impl->edgeManifold.resize(edgesTotal);
  for (int e = 0; e < edgesTotal; ++e) impl->edgeManifold[e] = base.GetEdgeFaces(e).size() == 2;

  // Bounds: control vertices of the faces around the control face, plus the
  // points of end-cap patches.
  std::vector<Box3> controlBox(static_cast<std::size_t>(base.GetNumFaces()));
  for (int f = 0; f < base.GetNumFaces(); ++f)
    for (const int v : base.GetFaceVertices(f))
      for (const int g : base.GetVertexFaces(v))
        for (const int w : base.GetFaceVertices(g)) controlBox[f].add(control.positions[w]);
  impl->ptexBounds.resize(ptex);
  for (int p = 0; p < ptex; ++p) impl->ptexBounds[p] = controlBox[impl->ptexControlFace[p]];
  const Far::PatchTable& table = *impl->patches;
  for (int a = 0; a < table.GetNumPatchArrays(); ++a) {
    const Far::PatchDescriptor::Type type = table.GetPatchArrayDescriptor(a).GetType();
    if (type == Far::PatchDescriptor::REGULAR || type == Far::PatchDescriptor::LOOP) continue;  // exact limit
    for (int i = 0; i < table.GetNumPatches(a); ++i) {
      const int face = table.GetPatchParam(a, i).GetFaceId();
      for (const int cv : table.GetPatchVertices(a, i)) {
        const OsdPoint& q = impl->points[cv];
        impl->ptexBounds[face].add(Vec3(q.x, q.y, q.z));
      }
    }
  }
  impl->indexPatches();
  impl_ = std::move(impl);
}

SubdivisionScheme SubdivisionSurface::scheme() const { return impl_->scheme; }
int SubdivisionSurface::ptexFaceCount() const { return static_cast<int>(impl_->ptexEdges.size()); }
int SubdivisionSurface::controlFace(int ptexFace) const { return impl_->ptexControlFace[ptexFace]; }

SurfaceDerivs SubdivisionSurface::derivs(int ptexFace, double u, double v, int order) const {
  return impl_->evaluate(ptexFace, u, v, order);
}

Box3 SubdivisionSurface::bounds(int ptexFace) const { return impl_->ptexBounds[ptexFace]; }
const std::vector<PatchBounds>& SubdivisionSurface::patches(int ptexFace) const {
  const Impl& m = *impl_;
  std::call_once(m.patchOnce[ptexFace], [&] { m.boundPatches(ptexFace); });
  return m.ptexPatches[ptexFace];
}
std::vector<double> SubdivisionSurface::breaksU(int ptexFace) const { return impl_->breaks(ptexFace, true); }
std::vector<double> SubdivisionSurface::breaksV(int ptexFace) const { return impl_->breaks(ptexFace, false); }

PtexEdgePoint SubdivisionSurface::across(int ptexFace, int edge, double t) const {
  const Impl& m = *impl_;
  const PtexEdge& pe = m.ptexEdges[ptexFace][edge];
  if (pe.controlEdge < 0) return {pe.sibling, pe.siblingEdge, 1.0 - t};
  if (!m.edgeManifold[pe.controlEdge]) return {};
  const double s = pe.s0 + t * (pe.s1 - pe.s0);
  const int mine = m.ptexControlFace[ptexFace];
  for (int i = m.edgeUserStart[pe.controlEdge]; i < m.edgeUserStart[pe.controlEdge + 1]; ++i) {
    const auto [face, k] = m.edgeUsers[i];
    if (m.ptexControlFace[face] == mine) continue;
    const PtexEdge& other = m.ptexEdges[face][k];
    const double lo = std::min(other.s0, other.s1), hi = std::max(other.s0, other.s1);
    if (s < lo - 1e-12 || s > hi + 1e-12) continue;
    return {face, k, std::clamp((s - other.s0) / (other.s1 - other.s0), 0.0, 1.0)};
  }
  return {};
}

Vec2 SubdivisionSurface::edgePoint(int edge, double t) const {
  if (triangular()) {
    switch (edge) {
      case 0: return {t, 0.0};
      case 1: return {1.0 - t, t};
      default: return {0.0, 1.0 - t};
    }
  }
  switch (edge) {
    case 0: return {t, 0.0};
    case 1: return {1.0, t};
    case 2: return {1.0 - t, 1.0};
    default: return {0.0, 1.0 - t};
  }
}

namespace {

// One ptex face of the limit surface as a ParametricSurface.
class SubdivisionPatch : public ParametricSurface {
 public:
  SubdivisionPatch(SubdivisionSurface surface, int face) : surface_(std::move(surface)), face_(face) {}
  Domain domain() const override { return {}; }
  SurfaceDerivs derivs(double u, double v, int order = 2) const override {
    return surface_.derivs(face_, u, v, order);
  }
  Box3 bounds() const override { return surface_.bounds(face_); }
  std::vector<double> breaksU() const override { return surface_.breaksU(face_); }
  std::vector<double> breaksV() const override { return surface_.breaksV(face_); }
  std::vector<PatchBounds> patches() const override { return surface_.patches(face_); }

 private:
  SubdivisionSurface surface_;  // shares the tables
  int face_;
};

}  // namespace

std::vector<Face> SubdivisionSurface::faces() const {
  std::vector<Face> out;
  out.reserve(static_cast<std::size_t>(ptexFaceCount()));
  for (int p = 0; p < ptexFaceCount(); ++p) {
    Face f;
    f.surface = std::make_shared<const SubdivisionPatch>(*this, p);
    f.name = "ptex " + std::to_string(p);
    f.sourceIndex = controlFace(p);
    if (triangular()) {
      const Vec2 corner[3] = {{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}};
      TrimLoop loop;
      for (int k = 0; k < 3; ++k) {
        TrimCurve c;
        c.curve = NurbsCurve2(1, {0.0, 0.0, 1.0, 1.0}, {corner[k], corner[(k + 1) % 3]});
        const PtexEdgePoint n = across(p, k, 0.5);
        c.neighborFace = n.face;
        c.neighborCurve = n.face >= 0 ? n.edge : -1;
        loop.curves.push_back(std::move(c));
        loop.polyline.push_back(corner[k]);
      }
      f.trim = std::make_shared<const Trim>(std::vector<TrimLoop>{std::move(loop)}, 0.0);
    }
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace silimp
