#include "plotter/pen_passes.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace silimp {
namespace {

// A point of a stroke's centre line on the page, with the stroke's width there.
struct WidePoint {
  Vec2 p;
  double w;
};

// The pass at signed offset `offset` where the width reaches `need`, with
// ends interpolated where the width crosses it.
void offsetPass(const std::vector<WidePoint>& run, const std::vector<Vec2>& normals, double offset, double need,
                std::vector<PlotPath>& out) {
  PlotPath cur;
  auto at = [&](std::size_t i) { return Vec2(run[i].p + offset * normals[i]); };
  for (std::size_t i = 0; i < run.size(); ++i) {
    const bool in = run[i].w >= need;
    if (i > 0 && in != (run[i - 1].w >= need)) {
      const double t = (need - run[i - 1].w) / (run[i].w - run[i - 1].w);
      cur.push_back(at(i - 1) + std::clamp(t, 0.0, 1.0) * (at(i) - at(i - 1)));
      if (!in) {
        if (cur.size() >= 2) out.push_back(std::move(cur));
        cur.clear();
      }
    }
    if (in) cur.push_back(at(i));
  }
  if (cur.size() >= 2) out.push_back(std::move(cur));
}

// On/off dashes along a polyline, starting with a dash.
void dashes(const PlotPath& path, const std::vector<double>& pattern, std::vector<PlotPath>& out) {
  double total = 0;
  for (double d : pattern) total += d;
  if (pattern.empty() || !(total > 0)) {
    out.push_back(path);
    return;
  }
  std::size_t k = 0;
  double left = pattern[0];
  bool on = true;
  PlotPath cur{path.front()};
  for (std::size_t i = 1; i < path.size(); ++i) {
    Vec2 a = path[i - 1];
    double len = (path[i] - a).norm();
    while (len > left) {
      a += (path[i] - a) * (left / len);
      len -= left;
      if (on) {
        cur.push_back(a);
        if (cur.size() >= 2) out.push_back(std::move(cur));
        cur.clear();
      } else {
        cur = {a};
      }
      on = !on;
      k = (k + 1) % pattern.size();
      left = pattern[k];
    }
    left -= len;
    if (on) cur.push_back(path[i]);
  }
  if (on && cur.size() >= 2) out.push_back(std::move(cur));
}

}  // namespace

std::vector<PlotPath> clipToBox(const PlotPath& path, const Vec2& lo, const Vec2& hi) {
  std::vector<PlotPath> out;
  PlotPath cur;
  auto inside = [&](const Vec2& p) { return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all(); };
  auto flush = [&] {
    if (cur.size() >= 2) out.push_back(std::move(cur));
    cur.clear();
  };
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec2 a = path[i], d = path[i + 1] - a;
    double t0 = 0, t1 = 1;
    bool visible = true;
    for (int axis = 0; axis < 2 && visible; ++axis) {
      const double p[2] = {-d[axis], d[axis]}, q[2] = {a[axis] - lo[axis], hi[axis] - a[axis]};
      for (int s = 0; s < 2; ++s) {
        if (p[s] == 0.0) {
          if (q[s] < 0) visible = false;
          continue;
        }
        const double r = q[s] / p[s];
        if (p[s] < 0) t0 = std::max(t0, r);
        else t1 = std::min(t1, r);
      }
      if (t0 > t1) visible = false;
    }
    if (!visible) {
      flush();
      continue;
    }
    const Vec2 s = t0 > 0 ? Vec2((a + t0 * d).cwiseMax(lo).cwiseMin(hi)) : a;
    const Vec2 e = t1 < 1 ? Vec2((a + t1 * d).cwiseMax(lo).cwiseMin(hi)) : Vec2(path[i + 1]);
    if (cur.empty() || t0 > 0) {
      flush();
      cur.push_back(s);
    }
    cur.push_back(e);
    if (t1 < 1 || !inside(path[i + 1])) flush();
  }
  flush();
  return out;
}

PenPlot penPasses(const std::vector<StrokePiece>& pieces, const std::vector<Stroke>& strokes,
                  const StrokeStyle& style, const PenTable& pens, const PageFit& fit, double minPassSpacingMm) {
  PenPlot plot;
  plot.widthMm = fit.widthMm;
  plot.heightMm = fit.heightMm;
  plot.marginMm = fit.marginMm;
  std::map<int, std::vector<PlotPath>> byPen;
  const Vec2 lo = fit.offset, hi = fit.offset + fit.pictureMm;
  const double minRun = 0.25 * fit.scale;  // as the picture: shorter runs are not drawn
  const bool dashed = style.hidden == HiddenStyle::Dashed;

  auto emit = [&](int pen, const PlotPath& path) {
    std::vector<PlotPath>& layer = byPen[pen];
    for (PlotPath& c : clipToBox(path, lo, hi)) layer.push_back(std::move(c));
  };

  for (const StrokePiece& piece : pieces) {
    if (piece.stroke < 0 || piece.stroke >= static_cast<int>(strokes.size())) continue;
    const StrokeKind k = strokes[piece.stroke].kind;
    const KindStyle& ks = style.of(k);
    const std::size_t n = piece.screen.size();
    if (!piece.visible) {
      if (!dashed || !ks.dashHidden) continue;
      PlotPath line;
      for (const ScreenPoint& s : piece.screen)
        if (std::isfinite(s.x) && std::isfinite(s.y)) line.push_back(fit.toPage(Vec2(s.x, s.y)));
      if (line.size() < 2) continue;
      std::vector<double> pattern;
      for (double d : style.hiddenDash) pattern.push_back(d * fit.scale);
      std::vector<PlotPath> parts;
      dashes(line, pattern, parts);
      for (const PlotPath& d : parts) emit(pens.hiddenPen, d);
      continue;
    }
    if (!ks.variable && !(ks.width >= style.minWidth)) continue;
    const Pen& pen = pens.pen(pens.kindPen[static_cast<int>(k)]);
    const double p = pen.widthMm, spacing = std::max(p, minPassSpacingMm);

    std::vector<WidePoint> run;
    auto flush = [&] {
      double len = 0;
      for (std::size_t i = 1; i < run.size(); ++i) len += (run[i].p - run[i - 1].p).norm();
      if (run.size() >= 2 && len > minRun) {
        PlotPath centre;
        double widest = 0;
        for (const WidePoint& q : run) {
          centre.push_back(q.p);
          widest = std::max(widest, q.w);
        }
        const std::vector<Vec2> normals = mitredNormals(centre);
        emit(pen.number, centre);
        for (int j = 1; 2.0 * j * p <= widest; ++j)
          for (double side : {1.0, -1.0}) {
            std::vector<PlotPath> passes;
            offsetPass(run, normals, side * j * spacing, 2.0 * j * p, passes);
            for (const PlotPath& q : passes) emit(pen.number, q);
          }
      }
      run.clear();
    };
    for (std::size_t i = 0; i < n && i < piece.points.size() && i < piece.arc.size(); ++i) {
      const ScreenPoint& s = piece.screen[i];
      const double w = (ks.variable ? penWidth(style, k, piece.points[i], piece.arc[i]) : ks.width) * fit.scale;
      if (w > 0.0 && std::isfinite(s.x) && std::isfinite(s.y)) {
        const Vec2 q = fit.toPage(Vec2(s.x, s.y));
        if (!run.empty() && (run.back().p - q).norm() < 1e-9) continue;
        run.push_back({q, w});
      } else {
        flush();
      }
    }
    flush();
  }
  for (auto& [number, paths] : byPen) plot.layers.push_back(PenLayer{pens.pen(number), std::move(paths)});
  return plot;
}

}  // namespace silimp
