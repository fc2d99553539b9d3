// Drawing a scene: a Renderer does the view-independent work once
// (importance, seeds, the fixed strokes; paper §2-3), and each render() only
// the view's own (silhouettes, visibility, style). Deterministic for the
// style's seed on any number of threads.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "silimp/export.hpp"
#include "silimp/scene.hpp"

namespace silimp::api {

// One visible piece of a line in the picture.
struct Line {
  std::string kind;  // silhouette, boundary, crease, isocline, orthocline, curvature, isoparametric
  int object = -1;
  int face = -1;               // the object's face; -1 on its mesh
  std::vector<Vec2> points;    // output pixels, y down
  std::vector<Vec3> points3d;  // on the scene's geometry
};

struct RenderStats {
  int strokes = 0, visiblePieces = 0;
  int isoclineSeeds = 0, orthoclineSeeds = 0;  // seeds of the importance and shading strokes
  int strokesCut = 0;                          // cut at a non-finite point (an internal error)
  double milliseconds = 0.0;                   // this view's work
};

class SILIMP_API Drawing {
 public:
  int width() const;
  int height() const;
  // The file's bytes in memory; save() writes one atomically, by extension
  // (.svg, .pdf, .png), or throws Error (status 2) naming the path.
  std::string svg() const;
  std::string pdf() const;
  std::string png() const;
  void save(const std::string& path) const;
  // The visible lines, and the same as `silimp render --lines-json` writes.
  std::vector<Line> lines() const;
  std::string linesJson() const;
  const RenderStats& stats() const;

  struct Data;

 private:
  friend class Renderer;
  explicit Drawing(std::shared_ptr<const Data> d);
  std::shared_ptr<const Data> d_;
};

// A view-independent stroke (the same in every view until visibility cuts it).
struct Stroke {
  std::string kind;
  int object = -1, face = -1;
  std::vector<Vec3> points;
  std::vector<Vec2> uv;  // on a face: its (u, v) per point; empty on meshes
};

// One face's importance map (paper §2.2): texel (i, j) covers
// u0 + [i, i+1] du, v0 + [j, j+1] dv; values are row after row (v), the
// normalised importance in [0, 1] (0 outside the trim).
struct ImportanceMap {
  int object = -1, face = -1;
  int width = 0, height = 0;
  double u0 = 0, u1 = 0, v0 = 0, v1 = 0;
  std::vector<float> values;
  std::vector<float> raw;  // the probability itself, before normalising
};

struct RenderSettings {
  int threads = 0;  // 0: all cores
  int scale = 2;    // depth buffer resolution over the picture's
};

class SILIMP_API Renderer {
 public:
  // Prepares the scene (importance; the fixed strokes unless the seed counts
  // follow the tone, when each view seeds for its own picture).
  explicit Renderer(const Scene& scene, const RenderSettings& settings = {});
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  // The scene's own camera, or the given one. Safe from several threads.
  Drawing render() const;
  Drawing render(const Camera& camera) const;
  void render(const Camera& camera, const std::string& path) const;

  std::vector<ImportanceMap> importanceMaps() const;
  // The normalised importance at (u, v) on a face, interpolated in its map.
  double importance(int object, int face, double u, double v) const;
  // Per triangle of an object's mesh (empty without one), normalised.
  std::vector<float> meshImportance(int object) const;
  // The strokes every view draws (none while each view seeds its own).
  std::vector<Stroke> strokes() const;

  struct Data;

 private:
  std::unique_ptr<Data> d_;
};

// Renderer(scene).render(camera) once.
SILIMP_API Drawing render(const Scene& scene, const Camera& camera);
SILIMP_API void render(const Scene& scene, const Camera& camera, const std::string& path);

}  // namespace silimp::api
