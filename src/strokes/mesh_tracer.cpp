#include "strokes/mesh_tracer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace silimp {
namespace {

constexpr double kConstantField = 1e-6;

class MeshWalker {
 public:
  MeshWalker(const MeshData& m, const DirectionField& field, const MeshTraceOptions& o)
      : m_(m), field_(field.kind), d_(field.d), o_(o) {}

  TracedStroke run(int t, const Vec2& uv) {
    TracedStroke out;
    if (t < 0 || t >= m_.mesh->triangleCount()) return out;
    const Vec3 b(1.0 - uv.x() - uv.y(), uv.x(), uv.y());
    f0_ = 0.0;
    for (int k = 0; k < 3; ++k) f0_ += b[k] * f(vertex(t, k));
    std::vector<StrokeVertex> back, fwd;
    march(t, b, -1.0, back);
    march(t, b, 1.0, fwd);
    out.points.assign(back.rbegin(), back.rend());
    out.seedIndex = static_cast<int>(out.points.size());
    out.points.push_back(meshVertex(m_, t, b, o_.vertexImportance));
    out.points.insert(out.points.end(), fwd.begin(), fwd.end());
    if (out.points.size() < 2) out.points.clear();
    return out;
  }

 private:
  int vertex(int t, int k) const { return m_.mesh->triangles[t][k]; }
  double f(int v) const { return m_.vertexNormals[v].dot(d_); }
  const Vec3& pos(int t, int k) const { return m_.mesh->positions[vertex(t, k)]; }

  // Gradients of the barycentric coordinates: grad b_i = n x e_i / (2 area),
  // e_i the edge opposite corner i, counter-clockwise.
  bool baryGradients(int t, std::array<Vec3, 3>& g) const {
    const Vec3& n = m_.faces->normals[t];
    const double twiceArea = 2.0 * m_.faces->areas[t];
    if (!(twiceArea > 0.0) || n.squaredNorm() == 0.0) return false;
    const Vec3 &A = pos(t, 0), &B = pos(t, 1), &C = pos(t, 2);
    g[0] = n.cross(C - B) / twiceArea;
    g[1] = n.cross(A - C) / twiceArea;
    g[2] = n.cross(B - A) / twiceArea;
    return true;
  }

  // Unit direction of the field in t at b (not yet oriented for isoclines),
  // zero at singular triangles.
  Vec3 direction(int t, const Vec3& b, const std::array<Vec3, 3>& g, const Vec3& ref) const {
    const Vec3& n = m_.faces->normals[t];
    if (field_ == FieldKind::Isocline || field_ == FieldKind::Orthocline) {
      double lo = 1e300, hi = -1e300;
      Vec3 grad = Vec3::Zero();
      for (int k = 0; k < 3; ++k) {
        const double fk = f(vertex(t, k));
        grad += fk * g[k];
        lo = std::min(lo, fk);
        hi = std::max(hi, fk);
      }
      // f constant here: no level line, no gradient. Normals that differ by
      // less than a micro-radian are one normal written in single precision
      // (or filtered from such), and would give a direction from noise.
      if (!(hi - lo > kConstantField)) return Vec3::Zero();
      const Vec3 w = field_ == FieldKind::Orthocline ? grad : Vec3(n.cross(grad));
      const double len = w.norm();
      return len > 0.0 ? Vec3(w / len) : Vec3::Zero();
    }
    const MeshCurvature& c = *m_.curvature;
    const bool first = field_ == FieldKind::Curvature1;
    Vec3 w = Vec3::Zero();
    int umbilics = 0;
    for (int k = 0; k < 3; ++k) {
      const int v = vertex(t, k);
      const double spread = std::max(std::abs(c.k1[v]), std::abs(c.k2[v]));
      if (!(c.k1[v] - c.k2[v] > 1e-6 * spread) || spread == 0.0) ++umbilics;
      Vec3 dk = first ? c.dir1[v] : c.dir2[v];
      if (dk.dot(ref) < 0.0) dk = -dk;
      w += b[k] * dk;
    }
    if (umbilics == 3) return Vec3::Zero();
    w -= w.dot(n) * n;
    const double len = w.norm();
    // Directions that cancel out: the line field turns too fast to follow.
    return len > 0.3 ? Vec3(w / len) : Vec3::Zero();
  }

  void march(int t, Vec3 b, double sign, std::vector<StrokeVertex>& out) const {
    double remaining = 0.5 * o_.length;
    Vec3 prev = Vec3::Zero();
    int entry = -1;  // corner opposite the edge we came in through
    int stalls = 0;
    if (field_ == FieldKind::Curvature1 || field_ == FieldKind::Curvature2) {
      const int k = int(std::max_element(b.data(), b.data() + 3) - b.data());
      const MeshCurvature& c = *m_.curvature;
      const int v = vertex(t, k);
      prev = sign * (field_ == FieldKind::Curvature1 ? c.dir1[v] : c.dir2[v]);
    }
    for (int step = 0; step < o_.maxSteps && remaining > 0.0; ++step) {
      std::array<Vec3, 3> g;
      if (!baryGradients(t, g)) return;
      Vec3 w = direction(t, b, g, prev);
      if (w.squaredNorm() == 0.0) return;
      if (field_ == FieldKind::Isocline) {
        if (entry < 0 ? false : g[entry].dot(w) < 0.0) w = -w;  // into the new triangle
        if (entry < 0) w *= sign;
      } else if (field_ == FieldKind::Orthocline) {
        w *= sign;
      }
      if (entry >= 0 && !(g[entry].dot(w) > 0.0)) return;  // the field turns back
      // Leave through the edge the ray meets first.
      double tau = std::numeric_limits<double>::infinity();
      int kExit = -1;
      for (int k = 0; k < 3; ++k) {
        if (k == entry) continue;
        const double rate = g[k].dot(w);
        if (rate < 0.0) {
          const double tk = std::max(0.0, b[k]) / -rate;
          if (tk < tau) tau = tk, kExit = k;
        }
      }
      if (kExit < 0) return;
      if (tau >= remaining) {
        Vec3 e = b;
        for (int k = 0; k < 3; ++k) e[k] += remaining * g[k].dot(w);
        e = e.cwiseMax(0.0);
        e /= e.sum();
        if (keep(t, e)) out.push_back(meshVertex(m_, t, e, o_.vertexImportance));
        return;
      }
      Vec3 e = b;
      for (int k = 0; k < 3; ++k) e[k] += tau * g[k].dot(w);
      const int a = (kExit + 1) % 3, c = (kExit + 2) % 3;
      e[kExit] = 0.0;
      e = e.cwiseMax(0.0);
      if (!(e.sum() > 0.0)) return;
      e /= e.sum();
      if (field_ == FieldKind::Isocline) {
        // Exactly on the level set: t f_a + (1 - t) f_c = f0 on the exit edge.
        const double fa = f(vertex(t, a)), fc = f(vertex(t, c));
        if ((fa - f0_) * (fc - f0_) <= 0.0 && fa != fc) {
          const double s = std::clamp((f0_ - fa) / (fc - fa), 0.0, 1.0);
          e[a] = 1.0 - s;
          e[c] = s;
        }
      }
      if (!keep(t, e)) return;
      out.push_back(meshVertex(m_, t, e, o_.vertexImportance));
      remaining -= tau;
      stalls = tau <= 1e-12 * o_.length ? stalls + 1 : 0;
      if (stalls > 16) return;  // circling a vertex
      // Cross the edge joining corners a and c.
      const int slot = a;  // edge k of t joins corners k and k + 1
      const int next = m_.topology->neighbors[t][slot];
      if (next < 0) return;
      const int va = vertex(t, a), vc = vertex(t, c);
      Vec3 nb = Vec3::Zero();
      int third = -1;
      for (int k = 0; k < 3; ++k) {
        const int v = vertex(next, k);
        if (v == va) nb[k] = e[a];
        else if (v == vc) nb[k] = e[c];
        else third = k;
      }
      if (third < 0) return;
      prev = w;
      t = next;
      b = nb;
      entry = third;
    }
  }

  bool keep(int t, const Vec3& b) const {
    if (o_.threshold < 0.0 || o_.vertexImportance.empty()) return true;
    double imp = 0.0;
    for (int k = 0; k < 3; ++k) imp += b[k] * o_.vertexImportance[vertex(t, k)];
    return imp >= o_.threshold;
  }

  const MeshData& m_;
  FieldKind field_;
  Vec3 d_;
  const MeshTraceOptions& o_;
  double f0_ = 0.0;
};

}  // namespace

TracedStroke traceOnMesh(const MeshData& m, const MeshPoint& seed, const DirectionField& field,
                         const MeshTraceOptions& options) {
  if (field.kind == FieldKind::IsoU || field.kind == FieldKind::IsoV) return {};
  if ((field.kind == FieldKind::Curvature1 || field.kind == FieldKind::Curvature2) && !m.curvature) return {};
  return MeshWalker(m, field, options).run(seed.triangle, seed.bary);
}

}  // namespace silimp
