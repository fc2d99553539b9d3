#include "render/seed_density.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "core/parallel.hpp"
#include "core/rng.hpp"
#include "render/style.hpp"
#include "render/visibility.hpp"
#include "strokes/edges.hpp"
#include "strokes/silhouette_mesh.hpp"

namespace silimp {
namespace {

// Per part: the sum over its triangles of projected area / pixel size (that
// is, pixels over the pixel length of a unit of world length at the triangle),
// its 3-D area, and the sum of 3-D area x pixel size.
void reachAndArea(const SceneView& view, std::vector<double>& reach, std::vector<double>& area,
                  std::vector<double>& pixelArea) {
  const Camera& cam = view.camera;
  const std::vector<TessellatedPart>& parts = view.tessellation.parts;
  reach.assign(parts.size(), 0.0);
  area.assign(parts.size(), 0.0);
  pixelArea.assign(parts.size(), 0.0);
  parallelFor(parts.size(), 1, [&](std::size_t a, std::size_t b) {
    for (std::size_t k = a; k < b; ++k) {
      const auto pos = parts[k].positions();
      for (const Eigen::Vector3i& t : parts[k].triangles()) {
        const Vec3 c = (pos[t[1]] - pos[t[0]]).cross(pos[t[2]] - pos[t[0]]);
        const Vec3 mid = (pos[t[0]] + pos[t[1]] + pos[t[2]]) / 3.0;
        area[k] += 0.5 * c.norm();
        const double depth = cam.depthOf(mid);
        if (cam.projection() == Projection::Perspective && !(depth > cam.nearDepth())) continue;
        const double pixel = cam.pixelSize(depth);
        reach[k] += 0.5 * std::abs(c.dot(cam.toViewer(mid))) / pixel;
        pixelArea[k] += 0.5 * c.norm() * pixel;
      }
    }
  });
}

// The world normal of a primitive's source triangle.
Vec3 primitiveNormal(const SceneView& view, int prim) {
  const TessellatedPart& part = view.tessellation.parts[view.buffer->partOf(prim)];
  const auto pos = part.positions();
  const Eigen::Vector3i& t = part.triangles()[view.buffer->sourceTriangle(prim)];
  return (pos[t[1]] - pos[t[0]]).cross(pos[t[2]] - pos[t[0]]).normalized();
}

// Per object: its visible buffer pixels, and the length in buffer pixels of
// the outlines it draws there, from the buffer's edges between neighbouring
// pixels: against another object or nothing (counted for the nearer side),
// a jump in depth within it (a silhouette in front of itself), or two of its
// faces meeting at more than the crease angle; each times its line's width
// over the silhouette width. A 4-neighbour count overstates a line's length
// by 4/pi on average over directions.
void visibleAndOutline(const PreparedScene& scene, const SceneView& view, const StrokeStyle& drawn,
                       std::vector<double>& visible, std::vector<double>& outline) {
  const DepthBuffer& buffer = *view.buffer;
  const int w = buffer.width(), h = buffer.height();
  std::vector<int> objectOfPart(scene.partCount());
  for (int k = 0; k < scene.partCount(); ++k) objectOfPart[k] = scene.objectOf(PartId{k});
  auto object = [&](int prim) { return prim < 0 ? -1 : objectOfPart[buffer.partOf(prim)]; };
  // Meshes' outlines are measured from their strokes (meshOutlineInk).
  auto onMesh = [&](int prim) { return prim >= 0 && scene.kind(PartId{buffer.partOf(prim)}) == PartKind::Mesh; };
  const Style& style = scene.scene().style;
  const double creaseCos = std::cos(style.creaseAngleDegrees * std::numbers::pi / 180.0);
  const double outlineShare = style.silhouettes ? 1.0 : 0.0;
  const double creaseShare =
      style.creases ? drawn.of(StrokeKind::Crease).width / std::max(drawn.of(StrokeKind::Silhouette).width, 1e-3) : 0.0;
  const std::size_t objects = scene.scene().objects.size();
  const int bands = std::max(1, std::min(h, 64));
  std::vector<std::vector<double>> vis(bands, std::vector<double>(objects, 0.0)), edge = vis;
  parallelFor(bands, 1, [&](std::size_t a, std::size_t b) {
    for (std::size_t band = a; band < b; ++band)
      for (int y = int(band) * h / bands; y < int(band + 1) * h / bands; ++y)
        for (int x = 0; x < w; ++x) {
          const int p = buffer.primitive(x, y), o = object(p);
          if (o >= 0) vis[band][o] += 1.0;
          auto across = [&](int nx, int ny) {
            const int q = nx < w && ny < h ? buffer.primitive(nx, ny) : -1, n = object(q);
            const float d = o >= 0 ? buffer.depth(x, y) : DepthBuffer::kEmpty;
            const float dn = n >= 0 ? buffer.depth(nx, ny) : DepthBuffer::kEmpty;
            if (n != o) {
              const bool near = d <= dn;
              if ((near ? o : n) >= 0 && !onMesh(near ? p : q)) edge[band][near ? o : n] += outlineShare;
            } else if (o >= 0 && p != q && !onMesh(p)) {
              if (std::abs(d - dn) > 4.0 * (buffer.depthSlope(p) + buffer.depthSlope(q)))
                edge[band][o] += outlineShare;
              else if (buffer.partOf(p) != buffer.partOf(q) &&
                       std::abs(primitiveNormal(view, p).dot(primitiveNormal(view, q))) < creaseCos)
                edge[band][o] += creaseShare;
            }
          };
          across(x + 1, y);
          across(x, y + 1);
        }
  });
  visible.assign(objects, 0.0);
  outline.assign(objects, 0.0);
  for (int band = 0; band < bands; ++band)
    for (std::size_t o = 0; o < objects; ++o) {
      visible[o] += vis[band][o];
      outline[o] += edge[band][o] * std::numbers::pi / 4.0;
    }
}

// Per object: the visible ink of its meshes' outlines, in output pixels,
// from the lines the stroke stage draws: smooth silhouettes, boundaries and
// creases, each segment seen or not at its middle. On a mesh the buffer's
// depth jumps miss the silhouettes it has in front of itself, where its
// surface grazes the view, and most of a scan's outline ink is there. The
// lines are laid down in half-pixel steps, along and across, and each pixel
// holds at most one pixel of ink, so that lines crowding into a pixel (a
// bump's silhouette loop in a small picture) count once.
std::vector<double> meshOutlineInk(const PreparedScene& scene, const SceneView& view, const StrokeStyle& drawn) {
  const Style& style = scene.scene().style;
  const ViewSpec spec = view.camera.view();
  const int w = view.camera.width(), h = view.camera.height();
  const auto meshes = scene.meshes();
  std::vector<double> perMesh(meshes.size(), 0.0);
  parallelFor(meshes.size(), 1, [&](std::size_t a, std::size_t b) {
    for (std::size_t i = a; i < b; ++i) {
      const MeshPart& m = meshes[i];
      std::vector<std::pair<std::int64_t, float>> laid;  // (pixel, ink)
      const auto add = [&](StrokeKind kind, const std::vector<std::vector<StrokeVertex>>& lines) {
        const double width = drawn.of(kind).width;
        for (const std::vector<StrokeVertex>& line : lines)
          for (std::size_t k = 1; k < line.size(); ++k) {
            const StrokeVertex &u = line[k - 1], &v = line[k];
            const MeshReach* reach = kind == StrokeKind::Silhouette ? &m.reach : nullptr;
            if (!sampleVisible(*view.buffer, segmentSample(u, v, 0.5, kind, m.id, PartKind::Mesh, reach))) continue;
            const ScreenPoint pu = view.camera.project(u.p), pv = view.camera.project(v.p);
            const double length = std::hypot(pv.x - pu.x, pv.y - pu.y);
            if (!(length > 0.0 && std::isfinite(length))) continue;
            // Half-pixel steps along, and across a line wider than a pixel.
            const int steps = static_cast<int>(std::ceil(2.0 * length));
            const int across = static_cast<int>(std::ceil(2.0 * width));
            const double nx = -(pv.y - pu.y) / length, ny = (pv.x - pu.x) / length;
            const float share = static_cast<float>(width * length / (double(steps) * across));
            for (int j = 0; j < steps; ++j)
              for (int c = 0; c < across; ++c) {
                const double t = (j + 0.5) / steps, o = ((c + 0.5) / across - 0.5) * width;
                const double x = pu.x + t * (pv.x - pu.x) + o * nx, y = pu.y + t * (pv.y - pu.y) + o * ny;
                if (!(x >= 0.0 && y >= 0.0 && x < w && y < h)) continue;
                laid.emplace_back(std::int64_t(y) * w + std::int64_t(x), share);
              }
          }
      };
      if (style.silhouettes) add(StrokeKind::Silhouette, meshSmoothSilhouettes(m.data, spec, {}));
      if (style.boundaries) add(StrokeKind::Boundary, meshBoundaries(m.data));
      if (style.creases) add(StrokeKind::Crease, meshCreases(m.data, style.creaseAngleDegrees));
      std::sort(laid.begin(), laid.end());
      for (std::size_t j = 0; j < laid.size();) {
        double pixel = 0.0;
        const std::int64_t at = laid[j].first;
        for (; j < laid.size() && laid[j].first == at; ++j) pixel += laid[j].second;
        perMesh[i] += std::min(1.0, pixel);
      }
    }
  });
  std::vector<double> ink(scene.scene().objects.size(), 0.0);
  for (std::size_t i = 0; i < meshes.size(); ++i) ink[meshes[i].object] += perMesh[i];
  return ink;
}

}  // namespace

ToneSeeds toneSeeds(const PreparedScene& scene, const SceneView& view, double headroom) {
  std::vector<double> reach, area, pixelArea, visible, outline;
  reachAndArea(view, reach, area, pixelArea);
  const Style& style = scene.scene().style;
  const StrokeStyle drawn = strokeStyleFor(scene, view.camera.width(), view.camera.height());
  visibleAndOutline(scene, view, drawn, visible, outline);
  const std::vector<double> meshInk = meshOutlineInk(scene, view, drawn);
  const double lineWidth = std::max(drawn.of(StrokeKind::Isocline).width, 1e-3);
  const double outlineWidth = drawn.of(StrokeKind::Silhouette).width;
  const double scale = view.buffer->scale();
  const double perReach = 1.0 / (lineWidth * seededStrokeLength(scene));
  ToneSeeds out;
  out.seeds.assign(scene.scene().objects.size(), 0.0);
  out.area.assign(out.seeds.size(), 0.0);
  out.hatchSpacing.assign(out.seeds.size(), HUGE_VAL);
  out.ink.assign(out.seeds.size(), 0.0);
  std::vector<double> objectReach(out.seeds.size(), 0.0), objectPixelArea(out.seeds.size(), 0.0);
  for (std::size_t k = 0; k < reach.size(); ++k) {
    const TessellatedPart& part = view.tessellation.parts[k];
    const int o = scene.objectOf(part.part);
    objectReach[o] += reach[k] * (part.kind == PartKind::Mesh ? kSeedsPerInkOnMeshes : kSeedsPerInk);
    out.area[o] += area[k];
    objectPixelArea[o] += pixelArea[k];
  }
  const double hatchWidth = drawn.of(StrokeKind::Orthocline).width;
  for (std::size_t o = 0; o < out.seeds.size(); ++o) {
    // Buffer pixels to output pixels: lengths by the scale, areas by its square.
    const double inked =
        visible[o] > 0.0 ? (outline[o] * scale * outlineWidth + meshInk[o] * scale * scale) / visible[o] : 0.0;
    // Half: both sides of a closed object project onto its outline.
    const double share = std::max(0.0, style.tone - inked);
    out.seeds[o] = headroom * share * 0.5 * objectReach[o] * perReach;
    out.ink[o] = share * visible[o] / (scale * scale);
    // Lines w pixels wide, s pixels apart, ink w / s of a face seen square on.
    if (share > 0.0 && out.area[o] > 0.0) out.hatchSpacing[o] = hatchWidth * objectPixelArea[o] / out.area[o] / share;
  }
  return out;
}

std::array<int, 2> thinToTone(const PreparedScene& scene, const ToneSeeds& tone,
                              const std::array<std::vector<int>, 2>& tonedSeeds, const StrokeStyle& drawn,
                              std::vector<Stroke>& strokes, std::vector<StrokePiece>& pieces) {
  const std::size_t objects = scene.scene().objects.size();
  const std::uint64_t styleSeed = scene.scene().style.seed;
  auto toned = [&](const Stroke& s) {
    return s.seed && (s.seed->stream == kIsoclineSeeds || s.seed->stream == kShadingSeeds) &&
           !tonedSeeds[s.seed->stream == kIsoclineSeeds ? 0 : 1].empty();
  };
  // A seed's draw: the same for all strokes of the seed, on any thread.
  auto draw = [&](std::uint32_t stream, std::int32_t index) {
    return Rng(styleSeed ^ 0x70AEull, (std::uint64_t(stream) << 32) | std::uint32_t(index)).uniform();
  };
  std::vector<double> laid(objects, 0.0);
  std::vector<double> ink(pieces.size(), 0.0);
  parallelFor(pieces.size(), 64, [&](std::size_t a, std::size_t b) {
    for (std::size_t i = a; i < b; ++i) {
      const StrokePiece& piece = pieces[i];
      const Stroke& s = strokes[piece.stroke];
      if (!piece.visible || !toned(s)) continue;
      for (std::size_t k = 1; k < piece.points.size(); ++k) {
        const double length =
            std::hypot(piece.screen[k].x - piece.screen[k - 1].x, piece.screen[k].y - piece.screen[k - 1].y);
        const double width = penWidth(drawn, s.kind, piece.points[k], 0.5 * (piece.arc[k] + piece.arc[k - 1]));
        if (std::isfinite(length)) ink[i] += length * width;
      }
    }
  });
  for (std::size_t i = 0; i < pieces.size(); ++i) laid[scene.objectOf(strokes[pieces[i].stroke].part)] += ink[i];
  std::vector<double> keep(objects, 1.0);
  for (std::size_t o = 0; o < objects; ++o)
    if (laid[o] > tone.ink[o]) keep[o] = tone.ink[o] / laid[o];
  // Drop the strokes of the seeds drawn out, and their pieces.
  std::vector<int> index(strokes.size(), -1);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    const Stroke& s = strokes[i];
    if (toned(s) && !(draw(s.seed->stream, s.seed->index) < keep[scene.objectOf(s.part)])) continue;
    index[i] = static_cast<int>(kept);
    if (kept != i) strokes[kept] = std::move(strokes[i]);
    ++kept;
  }
  strokes.resize(kept);
  std::erase_if(pieces, [&](const StrokePiece& p) { return index[p.stroke] < 0; });
  for (StrokePiece& p : pieces) p.stroke = index[p.stroke];
  std::array<int, 2> seeds{0, 0};
  const SeedStream streams[2] = {kIsoclineSeeds, kShadingSeeds};
  for (int f = 0; f < 2; ++f)
    for (std::size_t i = 0; i < tonedSeeds[f].size(); ++i)
      seeds[f] += draw(streams[f], static_cast<std::int32_t>(i)) < keep[tonedSeeds[f][i]];
  return seeds;
}

}  // namespace silimp
