#include "strokes/feature_lines.hpp"

#include <algorithm>
#include <cmath>

#include "core/parallel.hpp"
#include "nurbs/curvature_derivatives.hpp"
#include "strokes/mesh_zero_set.hpp"
#include "strokes/zero_set.hpp"

namespace silimp {
namespace {

// Default thresholds, in units of the scene's diagonal: suggestive contours
// where D_w k_r / |w| >= this / diagonal^2, ridges and valleys where the
// dominant curvature >= this / diagonal (a radius of at most a tenth of it).
constexpr double kSuggestiveThreshold = 4.0;
constexpr double kRidgeThreshold = 10.0;
// How sharp a ridge's extremum must be: D_tt k >= this |k|^3 (dimensionless).
constexpr double kRidgeSharpness = 0.5;

// Principal curvatures against the outward normal, larger first, with their
// derivatives along their own directions.
struct Principal {
  double kmax = 0, kmin = 0, dmax = 0, dmin = 0;
  Vec2 dirMax = Vec2::Zero(), dirMin = Vec2::Zero();  // in (u, v), unit in 3-D
  Vec3 tMax = Vec3::Zero(), tMin = Vec3::Zero();
  bool valid = false;
};

Principal outwardPrincipal(const Face& face, const SurfaceJet3& j) {
  const CurvatureDerivatives cd = curvatureDerivatives(j);
  const Curvature& c = cd.c;
  if (!face.reversed) return {c.k1, c.k2, cd.dk1, cd.dk2, c.dir1, c.dir2, c.t1, c.t2, cd.valid};
  // Against -N every curvature changes sign, and so does their order.
  return {-c.k2, -c.k1, -cd.dk2, -cd.dk1, c.dir2, c.dir1, c.t2, c.t1, cd.valid};
}

// The extrema of one principal curvature along its own lines: D_t k = 0,
// a field without a sign of its own (t has none).
class RidgeField : public FaceField {
 public:
  RidgeField(const Face& face, bool valleys, const FeatureOptions& o) : face_(face), valleys_(valleys), o_(o) {}

  FieldValue at(const Vec2& uv, const SurfacePoint&) const override {
    const Followed c = followed(uv);
    if (!c.valid) return {0.0, Vec3::Zero(), false};
    // Near points the filter keeps: the right sign, dominant and strong, with slack.
    const bool mayKeep = (valleys_ ? c.k > 0.0 : c.k < 0.0) && std::abs(c.k) >= 0.5 * std::abs(c.other) &&
                         std::abs(c.k) >= 0.5 * o_.ridgeThreshold;
    return {c.dk, c.t, true, mayKeep};
  }
  int cells(const PatchBounds& pb) const override { return cellsByTurning(pb); }
  double tolerance() const override { return 1e-11 / (o_.size * o_.size); }
  bool filters() const override { return true; }

  // Dominant (valleys: concave, kmax > |kmin|; ridges: convex, -kmin >
  // |kmax|), strong enough, and a maximum (valleys) or minimum (ridges)
  // along the line: the field's slope along t, differenced.
  bool keep(const Vec2& uv, const SurfacePoint&) const override {
    const Followed c = followed(uv);
    if (!c.valid) return false;
    const double k = c.k;
    if (!(std::abs(k) > std::abs(c.other)) || (valleys_ ? k <= 0.0 : k >= 0.0)) return false;
    if (std::abs(k) < o_.ridgeThreshold) return false;
    const double h = std::min(1e-4 * o_.size, 1e-2 / std::abs(k));  // 3-D step
    const Domain dom = face_.surface->domain();
    const Followed ca = followed(dom.clamp(uv + h * c.dir)), cb = followed(dom.clamp(uv - h * c.dir));
    if (!ca.valid || !cb.valid) return false;
    const FieldValue fa{ca.dk, ca.t}, fb{cb.dk, cb.t};
    const Vec3& t = c.t;
    // D_tt k, signed so that an extremum of the right kind is positive. A
    // line of constant curvature (a cylinder, a fillet) has D_t k = 0
    // everywhere and D_tt k = 0: its zero set is noise, so the extremum
    // must be sharp against the curvature itself, D_tt k >= c |k|^3.
    const double bend = (valleys_ ? -1.0 : 1.0) * (alignedValue(fa, t) - alignedValue(fb, t)) / (2.0 * h);
    return bend >= kRidgeSharpness * std::abs(k * k * k);
  }

 private:
  // The principal curvature the lines follow (kmax for valleys, kmin for
  // ridges), the other one, and the followed one's derivative and direction.
  struct Followed {
    double k = 0, other = 0, dk = 0;
    Vec2 dir = Vec2::Zero();
    Vec3 t = Vec3::Zero();
    bool valid = false;
  };
  Followed followed(const Vec2& uv) const {
    const Principal p = outwardPrincipal(face_, face_.surface->jet3(uv.x(), uv.y()));
    return valleys_ ? Followed{p.kmax, p.kmin, p.dmax, p.dirMax, p.tMax, p.valid}
                    : Followed{p.kmin, p.kmax, p.dmin, p.dirMin, p.tMin, p.valid};
  }

  const Face& face_;
  bool valleys_;
  const FeatureOptions& o_;
};

// The radial curvature in DeCarlo's sign (convex positive: minus ours
// against the outward normal).
class SuggestiveField : public FaceField {
 public:
  SuggestiveField(const Face& face, const ViewSpec& view, const FeatureOptions& o)
      : face_(face),
        view_(view),
        o_(o),
        sign_(face.reversed ? 1.0 : -1.0),
        cosAngle_(std::cos(o.suggestiveAngleDegrees * M_PI / 180.0)) {}

  FieldValue at(const Vec2& uv, const SurfacePoint&) const override { return valueOf(radial(uv)); }

  // The nodes need k_r alone, which takes second derivatives only: from the
  // grid evaluator.
  void row(const ParametricSurface& s, std::span<const double> us, double v, std::span<FieldValue> out) const override {
    std::vector<SurfaceDerivs> d(us.size());
    s.derivsGrid(us, std::span<const double>(&v, 1), d, 2);
    for (std::size_t a = 0; a < us.size(); ++a) out[a] = valueOf(radial(SurfaceJet3{d[a]}));
  }

  Inclination partials(const ParametricSurface&, const Vec2& uv, const SurfacePoint&, const Vec3&) const override {
    const RadialCurvature r = radial(uv);
    return {sign_ * r.kr, sign_ * r.gradKr.x(), sign_ * r.gradKr.y()};
  }
  int cells(const PatchBounds& pb) const override { return cellsByTurning(pb); }
  double tolerance() const override { return 1e-11 / o_.size; }
  bool filters() const override { return true; }

  // Front-facing, at least the angle from facing the viewer, and growing
  // strongly enough towards the contour.
  bool keep(const Vec2& uv, const SurfacePoint&) const override {
    const RadialCurvature r = radial(uv);
    if (!r.valid) return false;
    const double facing = -sign_ * r.nDotV;  // outward N . towards the viewer
    if (!(facing > 0.0) || facing > cosAngle_) return false;
    const double growth = sign_ * r.dwkr / r.wNorm;
    return growth > 0.0 && growth >= o_.suggestiveThreshold;
  }

  // Patches whose normals all face away, or all lie within the angle of
  // facing the viewer, hold none (in perspective the cone is widened by the
  // angle the patch's box subtends from the eye).
  bool mayHold(const PatchBounds& pb) const override {
    if (!(pb.cone.halfAngle < 0.5 * M_PI)) return true;
    Vec3 towards = -view_.direction;
    double widen = 0.0;
    if (view_.projection == Projection::Perspective) {
      const Vec3 c = pb.box.center();
      const double radius = 0.5 * (pb.box.hi - pb.box.lo).norm(), dist = (view_.eye - c).norm();
      if (!(dist > radius)) return true;
      towards = (view_.eye - c) / dist;
      widen = std::asin(radius / dist);
    }
    const Vec3 axis = face_.reversed ? Vec3(-pb.cone.axis) : pb.cone.axis;
    const double angle = std::acos(std::clamp(axis.dot(towards), -1.0, 1.0));
    const double spread = pb.cone.halfAngle + widen;
    const double theta = o_.suggestiveAngleDegrees * M_PI / 180.0;
    return angle - spread < 0.5 * M_PI && angle + spread > theta;
  }

 private:
  RadialCurvature radial(const SurfaceJet3& j) const {
    const std::optional<Vec3> eye =
        view_.projection == Projection::Perspective ? std::optional<Vec3>(view_.eye) : std::nullopt;
    return radialCurvature(j, -view_.direction, eye);
  }
  RadialCurvature radial(const Vec2& uv) const { return radial(face_.surface->jet3(uv.x(), uv.y())); }

  FieldValue valueOf(const RadialCurvature& r) const {
    if (!r.valid) return {0.0, Vec3::Zero(), false};
    // Near points the filter keeps: facing the viewer, or nearly.
    return {sign_ * r.kr, Vec3::Zero(), true, -sign_ * r.nDotV > -0.2};
  }

  const Face& face_;
  const ViewSpec& view_;
  const FeatureOptions& o_;
  double sign_, cosAngle_;
};

ZeroSetOptions zeroSetOptions(const FeatureOptions& o) {
  ZeroSetOptions z;
  z.chordTol = o.chordTol;
  return z;
}

}  // namespace

std::vector<std::vector<StrokeVertex>> surfaceSuggestiveContours(const Face& face, std::span<const PatchBounds> patches,
                                                                 const ViewSpec& view, const FeatureOptions& options) {
  return zeroSet(face, patches, SuggestiveField(face, view, options), zeroSetOptions(options));
}

std::vector<std::vector<StrokeVertex>> meshSuggestiveContours(const MeshData& m, const ViewSpec& view,
                                                              const FeatureOptions& o,
                                                              std::span<const float> vertexImportance) {
  if (!m.curvature) return {};
  const TriMesh& mesh = *m.mesh;
  const MeshCurvature& c = *m.curvature;
  const int nv = mesh.vertexCount();
  // w at vertex i, the unit vector towards the viewer in its tangent plane
  // (unnormalised), and N . that vector.
  const auto tangentView = [&](int i, double& facing) {
    const Vec3& n = m.vertexNormals[i];
    const Vec3 v = view.toViewer(mesh.positions[i]);
    facing = n.dot(v);
    return Vec3(v - facing * n);
  };
  // Per vertex: k_r in DeCarlo's sign (NaN where the view is along N).
  std::vector<double> kr(nv);
  parallelFor(std::size_t(nv), 4096, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) {
      double facing;
      const Vec3 w = tangentView(int(i), facing);
      const double w2 = w.squaredNorm();
      const double a = w.dot(c.dir1[i]), b = w.dot(c.dir2[i]);
      kr[i] = w2 > 1e-18 ? -(c.k1[i] * a * a + c.k2[i] * b * b) / w2 : NAN;
    }
  });
  const double cosAngle = std::cos(o.suggestiveAngleDegrees * M_PI / 180.0);
  std::vector<char> kept(mesh.triangleCount(), 0);
  parallelFor(std::size_t(mesh.triangleCount()), 4096, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t t = lo; t < hi; ++t) {
      const Eigen::Vector3i& tri = mesh.triangles[t];
      const double k0 = kr[tri[0]], k1 = kr[tri[1]], k2 = kr[tri[2]];
      const bool s0 = k0 >= 0.0;
      if (s0 == (k1 >= 0.0) && s0 == (k2 >= 0.0)) continue;  // no zero here
      if (!std::isfinite(k0) || !std::isfinite(k1) || !std::isfinite(k2)) continue;
      double f[3];
      Vec3 wt = Vec3::Zero();
      for (int j = 0; j < 3; ++j) wt += tangentView(tri[j], f[j]) / 3.0;
      const double facing = (f[0] + f[1] + f[2]) / 3.0;
      if (!(facing > 0.0) || facing > cosAngle) continue;
      // The gradient of the linear k_r over the triangle: sum of k_i n x e_i / (2A),
      // e_i the edge opposite corner i, anticlockwise about n.
      const Vec3 p0 = mesh.positions[tri[0]], p1 = mesh.positions[tri[1]], p2 = mesh.positions[tri[2]];
      const Vec3 cr = (p1 - p0).cross(p2 - p0);
      const double area2 = cr.norm();
      if (!(area2 > 0.0)) continue;
      const Vec3 n = cr / area2;
      const Vec3 grad = (k0 * n.cross(p2 - p1) + k1 * n.cross(p0 - p2) + k2 * n.cross(p1 - p0)) / area2;
      const double wn = wt.norm();
      if (!(wn > 0.0)) continue;
      const double growth = grad.dot(wt) / wn;
      kept[t] = growth > 0.0 && growth >= o.suggestiveThreshold;
    }
  });
  return meshZeroSet(m, kr, kept, vertexImportance);
}

std::vector<std::vector<StrokeVertex>> surfaceRidges(const Face& face, std::span<const PatchBounds> patches,
                                                     const FeatureOptions& options, StrokeKind kind) {
  return zeroSet(face, patches, RidgeField(face, kind == StrokeKind::Valley, options), zeroSetOptions(options));
}

FeatureDefaults featureDefaults(double diagonal) {
  const double d = diagonal > 0.0 ? diagonal : 1.0;
  return {kSuggestiveThreshold / (d * d), kRidgeThreshold / d};
}

}  // namespace silimp
