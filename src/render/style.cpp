#include "render/style.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace silimp {
namespace {

// Drawing order: hatching below, feature lines over the seeded strokes,
// outlines on top.
constexpr StrokeKind kOrder[kStrokeKindCount] = {
    StrokeKind::Orthocline, StrokeKind::Isoparametric, StrokeKind::Curvature,  StrokeKind::Isocline,
    StrokeKind::Valley,     StrokeKind::Ridge,         StrokeKind::Suggestive, StrokeKind::Crease,
    StrokeKind::Boundary,   StrokeKind::Silhouette};

bool importanceKind(StrokeKind k) { return k == StrokeKind::Isocline || k == StrokeKind::Curvature; }
bool featureKind(StrokeKind k) {
  return k == StrokeKind::Suggestive || k == StrokeKind::Ridge || k == StrokeKind::Valley;
}

// Filled outline of a variable-width polyline: (x, y, half-width) points,
// offset both ways along the mitred normals, joined at the ends.
std::vector<Vec2> outline(const std::vector<Vec3>& c) {
  const int n = static_cast<int>(c.size());
  std::vector<Vec2> centre(n);
  for (int i = 0; i < n; ++i) centre[i] = c[i].head<2>();
  const std::vector<Vec2> normals = mitredNormals(centre);
  std::vector<Vec2> out(2 * n);
  for (int i = 0; i < n; ++i) {
    out[i] = centre[i] + c[i].z() * normals[i];
    out[2 * n - 1 - i] = centre[i] - c[i].z() * normals[i];
  }
  return out;
}

// A stroke's own phase for the sketch style's wobble, from where it starts
// in the scene (not its index, which changes with the view): the same stroke
// wobbles the same way in every picture of it.
double strokePhase(const Stroke& s) {
  if (s.points.empty()) return 0.0;
  const Vec3& p = s.points.front().p;
  std::uint64_t h = 0x9E3779B97F4A7C15ull * (std::uint64_t(s.part.index) + 1);
  for (int i = 0; i < 3; ++i) {
    const double q = std::isfinite(p[i]) ? std::round(p[i] * 1e6) : 0.0;
    h = (h ^ std::uint64_t(std::int64_t(q))) * 0xBF58476D1CE4E5B9ull;
    h ^= h >> 31;
  }
  return double(h >> 11) * 0x1.0p-53;
}

// The piece's screen points moved across the line by the wobble: two sines
// of the 3-D distance along the whole line (wavelengths w and w / 2.3), so
// pieces of one line join up, and the wobble stays on the surface from view
// to view.
std::vector<Vec2> wobbled(const StrokePiece& piece, const Stroke& stroke, const StrokeStyle& style) {
  std::vector<Vec2> pts;
  for (const ScreenPoint& p : piece.screen) pts.emplace_back(p.x, p.y);
  if (!(style.jitter > 0.0 && style.jitterWavelength > 0.0) || pts.size() < 2 || piece.arc.size() != pts.size())
    return pts;
  double strokeLength = 0.0;
  for (std::size_t i = 1; i < stroke.points.size(); ++i)
    strokeLength += (stroke.points[i].p - stroke.points[i - 1].p).norm();
  const double share = stroke.arcEnd - stroke.arcBegin;
  const double cycles = (share > 0.0 ? strokeLength / share : strokeLength) / style.jitterWavelength;
  const double phase = 2.0 * M_PI * strokePhase(stroke);
  std::vector<Vec2> out(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec2 t = pts[std::min(i + 1, pts.size() - 1)] - pts[i == 0 ? 0 : i - 1];
    const double len = t.norm();
    const Vec2 across = len > 0.0 ? Vec2(-t.y() / len, t.x() / len) : Vec2(Vec2::Zero());
    const double x = 2.0 * M_PI * cycles * piece.arc[i];
    const double w = (2.0 / 3.0) * std::sin(x + phase) + (1.0 / 3.0) * std::sin(2.3 * x + 2.0 * phase);
    out[i] = pts[i] + style.jitter * w * across;
  }
  return out;
}

}  // namespace

StrokeStyle strokeStyleFor(const Style& s) {
  StrokeStyle st;
  const double L = s.lineWidth, S = s.silhouetteWidth;
  auto set = [&](StrokeKind k, Rgb c, double w, double floor, bool variable, bool dash) {
    st.kinds[static_cast<int>(k)] = KindStyle{c, w, floor, variable, dash};
  };
  set(StrokeKind::Silhouette, {0.0, 0.0, 0.0}, S, 1.0, false, true);
  set(StrokeKind::Boundary, {0.05, 0.05, 0.05}, std::max(L, 0.6 * S), 1.0, false, true);
  set(StrokeKind::Crease, {0.1, 0.1, 0.1}, L, 1.0, false, true);
  set(StrokeKind::Isocline, {0.08, 0.08, 0.1}, L, 0.25, true, false);
  set(StrokeKind::Orthocline, {0.2, 0.2, 0.2}, Style::kShadingWidthShare * L, 0.15, true, false);
  set(StrokeKind::Curvature, {0.12, 0.12, 0.12}, L, 0.25, true, false);
  set(StrokeKind::Isoparametric, {0.3, 0.3, 0.3}, 0.6 * L, 0.5, true, false);
  // Feature lines by importance, so that those on important regions dominate.
  set(StrokeKind::Suggestive, {0.05, 0.05, 0.05}, std::max(L, 0.6 * S), 0.4, true, false);
  set(StrokeKind::Ridge, {0.1, 0.1, 0.15}, std::max(L, 0.5 * S), 0.4, true, false);
  set(StrokeKind::Valley, {0.15, 0.1, 0.1}, std::max(L, 0.5 * S), 0.4, true, false);
  for (int k = 0; k < kStrokeKindCount; ++k)
    if (const std::optional<Vec3>& c = s.kindColors[k]) {
      st.kinds[k].color = rgbOf(*c);
      st.kinds[k].colorGiven = true;
    }
  st.hidden = s.hidden;
  st.threshold = s.threshold;
  st.jitter = s.jitter;
  st.background = rgbOf(s.background);
  st.clearBackground = s.clearBackground;
  return st;
}

double pictureWidthScale(StrokeKind kind, int width, int height) {
  const bool outline =
      kind == StrokeKind::Silhouette || kind == StrokeKind::Boundary || kind == StrokeKind::Crease || featureKind(kind);
  return std::clamp(std::sqrt(double(width) * double(height)) / 1024.0, outline ? 0.25 : 0.125, 1.0);
}

StrokeStyle strokeStyleFor(const PreparedScene& scene, int width, int height) {
  StrokeStyle st = strokeStyleFor(scene.scene().style);
  for (int k = 0; k < kStrokeKindCount; ++k) st.kinds[k].width *= pictureWidthScale(StrokeKind(k), width, height);
  st.jitter *= pictureWidthScale(StrokeKind::Silhouette, width, height);
  st.jitterWavelength = kJitterWavelength * scene.diagonal();
  if (scene.scene().style.colors != ColorSource::File) return st;
  st.partColors.resize(static_cast<std::size_t>(scene.partCount()));
  for (const SurfacePart& p : scene.surfaces()) {
    const std::optional<Vec3>& own = p.face->color;
    const std::optional<Vec3>& object = scene.scene().objects[p.object].color;
    if (own || object) st.partColors[p.id.index] = rgbOf(own ? *own : *object);
  }
  for (const MeshPart& m : scene.meshes())
    if (const std::optional<Vec3>& c = scene.scene().objects[m.object].color) st.partColors[m.id.index] = rgbOf(*c);
  return st;
}

double penWidth(const StrokeStyle& style, StrokeKind k, const StrokeVertex& v, double arc) {
  const KindStyle& ks = style.of(k);
  if (!ks.variable) return ks.width;
  if (importanceKind(k) && v.importance < style.threshold) return 0.0;
  const double level = std::clamp(static_cast<double>(k == StrokeKind::Orthocline ? v.tone : v.importance), 0.0, 1.0);
  double w = ks.width * (ks.floor + (1.0 - ks.floor) * level);
  if (style.taper > 0.0) {
    const double e = std::min(arc, 1.0 - arc) / style.taper;
    if (e < 1.0) w *= std::max(0.0, e) * std::max(0.0, e) * (3.0 - 2.0 * std::max(0.0, e));
  }
  return std::isfinite(w) ? w : 0.0;
}

Drawing drawStrokes(const std::vector<StrokePiece>& pieces, const std::vector<Stroke>& strokes,
                    const StrokeStyle& style, int width, int height) {
  Drawing d;
  d.width = width;
  d.height = height;
  d.background = style.background;
  d.clearBackground = style.clearBackground;
  const bool dashed = style.hidden == HiddenStyle::Dashed;
  // Group index per kind, visible and hidden.
  int visibleGroup[kStrokeKindCount], hiddenGroup[kStrokeKindCount];
  std::fill(std::begin(hiddenGroup), std::end(hiddenGroup), -1);
  if (dashed)
    for (StrokeKind k : kOrder) {
      const KindStyle& ks = style.of(k);
      if (!ks.dashHidden) continue;
      DrawGroup g;
      g.id = "hidden-" + std::string(strokeKindName(k));
      g.color = style.hiddenColor;
      g.width = std::max(0.5, ks.width * style.hiddenWidth);
      g.dash = style.hiddenDash;
      hiddenGroup[static_cast<int>(k)] = static_cast<int>(d.groups.size());
      d.groups.push_back(std::move(g));
    }
  for (StrokeKind k : kOrder) {
    const KindStyle& ks = style.of(k);
    DrawGroup g;
    g.id = std::string(strokeKindName(k));
    g.filled = ks.variable;
    g.color = ks.color;
    g.width = ks.width;
    visibleGroup[static_cast<int>(k)] = static_cast<int>(d.groups.size());
    d.groups.push_back(std::move(g));
  }

  for (const StrokePiece& piece : pieces) {
    if (piece.stroke < 0 || piece.stroke >= static_cast<int>(strokes.size())) continue;
    const StrokeKind k = strokes[piece.stroke].kind;
    const KindStyle& ks = style.of(k);
    const int n = static_cast<int>(piece.points.size());
    if (!piece.visible) {
      const int gi = hiddenGroup[static_cast<int>(k)];
      if (gi < 0) continue;
      std::vector<Vec2> pts = simplifyPolyline<2>(wobbled(piece, strokes[piece.stroke], style), style.simplify);
      if (pts.size() >= 2) d.groups[gi].paths.push_back({std::move(pts), 0.0});
      continue;
    }
    DrawGroup& g = d.groups[visibleGroup[static_cast<int>(k)]];
    const std::size_t part = static_cast<std::size_t>(strokes[piece.stroke].part.index);
    const std::optional<Rgb> colour =
        !ks.colorGiven && part < style.partColors.size() ? style.partColors[part] : std::nullopt;
    if (!ks.variable) {
      if (!(ks.width >= style.minWidth)) continue;
      std::vector<Vec2> pts = simplifyPolyline<2>(wobbled(piece, strokes[piece.stroke], style), style.simplify);
      if (pts.size() >= 2) g.paths.push_back({std::move(pts), 0.0, colour});
      continue;
    }
    // Variable width: runs where the pen is wide enough, each a filled outline.
    const std::vector<Vec2> at = wobbled(piece, strokes[piece.stroke], style);
    std::vector<Vec3> run;
    auto flush = [&] {
      if (run.size() >= 2) {
        std::vector<Vec3> c = simplifyPolyline<3>(run, style.simplify);
        double len = 0.0;
        for (std::size_t i = 1; i < c.size(); ++i) len += (c[i].head<2>() - c[i - 1].head<2>()).norm();
        if (len > 0.25) g.paths.push_back({outline(c), 0.0, colour});
      }
      run.clear();
    };
    for (int i = 0; i < n; ++i) {
      const double w = penWidth(style, k, piece.points[i], piece.arc[i]);
      const Vec2& p = at[i];
      if (w > 0.0 && p.allFinite()) {
        if (!run.empty() && (run.back().head<2>() - p).norm() < 1e-6) continue;
        run.emplace_back(p.x(), p.y(), 0.5 * std::max(w, style.minWidth));  // tapered tips end at the thinnest pen
      } else {
        flush();
      }
    }
    flush();
  }
  return d;
}

}  // namespace silimp
