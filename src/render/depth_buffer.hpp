// A software depth and primitive-id buffer of the opaque tessellated scene,
// at a multiple of the output resolution: the Z-buffer that hides strokes
// (paper §4; transparent objects are left out of it, Fig. 12). Plumbing.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "render/camera.hpp"
#include "render/scene_tessellation.hpp"

namespace silimp {

class DepthBuffer {
 public:
  // Rasterises every opaque part seen through `camera` into a buffer of
  // (scale * width) x (scale * height) pixels; pixel (x, y) covers buffer
  // coordinates [x, x+1) x [y, y+1), i.e. output pixels divided by `scale`.
  // Perspective triangles are clipped at the camera's near depth. Triangles
  // that a trim loop crosses are tested per pixel at the (perspective-
  // correct) interpolated (u,v). Parallel over bands of rows; each pixel
  // keeps the nearest fragment (ties: lower primitive index), so the result
  // does not depend on the thread count.
  DepthBuffer(const SceneTessellation& scene, const Camera& camera, int scale);

  int width() const { return width_; }
  int height() const { return height_; }
  int scale() const { return scale_; }
  const Camera& camera() const { return camera_; }

  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  // Depth at the pixel's centre (+inf where nothing was drawn).
  float depth(int x, int y) const { return depth_[static_cast<std::size_t>(y) * width_ + x]; }
  // The primitive drawn at the pixel, -1 for background.
  int primitive(int x, int y) const { return prim_[static_cast<std::size_t>(y) * width_ + x]; }

  // What a primitive is: which part (the index of its PartId, which is also
  // its place in the SceneTessellation) and which of its triangles.
  int primitiveCount() const { return static_cast<int>(tris_.size()); }
  int partOf(int prim) const { return triPart_[prim]; }
  // How far the part's triangles may be from its surface (0 for meshes).
  double partTolerance(int part) const { return partTol_[part]; }
  // Whether the primitive's outward side faces the viewer.
  bool frontFacing(int prim) const { return planes_[prim].front != 0; }
  int sourceTriangle(int prim) const { return triSource_[prim]; }
  // Depth of the primitive's plane at buffer coordinates (bx, by), and the
  // magnitude of its depth gradient (world depth per buffer pixel).
  double planeDepth(int prim, double bx, double by) const {
    const PrimPlanes& q = planes_[prim];
    const double d = q.za * bx + q.zb * by + q.zc;
    if (!perspective_) return d;
    return d > 0.0 ? 1.0 / d : HUGE_VAL;
  }
  double depthSlope(int prim) const { return planes_[prim].slope; }
  // Whether the primitive's screen triangle contains (bx, by) (edges included).
  bool covers(int prim, double bx, double by) const {
    const PrimPlanes& q = planes_[prim];
    const double b1 = q.ua * bx + q.ub * by + q.uc, b2 = q.va * bx + q.vb * by + q.vc;
    constexpr double eps = -1e-9;
    return b1 >= eps && b2 >= eps && 1.0 - b1 - b2 >= eps;
  }
  // (u,v) on the primitive's face at buffer coordinates (bx, by).
  Vec2 planeUV(int prim, double bx, double by) const;
  // Barycentric weights of (bx, by) in the primitive's screen triangle.
  Vec3 barycentric(int prim, double bx, double by) const;
  // Screen position of a primitive's corner k (buffer pixels, depth).
  const Vec3& corner(int prim, int k) const { return verts_[tris_[prim][k]]; }

  static constexpr float kEmpty = std::numeric_limits<float>::infinity();

 private:
  // rasterize's steps, in order (depth_buffer.cpp).
  struct Bins;
  void rasterize(const SceneTessellation& scene);
  std::vector<std::size_t> projectVertices(const SceneTessellation& scene);
  void clipTriangles(const SceneTessellation& scene, const std::vector<std::size_t>& vertexStart);
  void setUpPlanes(const SceneTessellation& scene);
  Bins binByBands() const;
  void drawBands(const Bins& bins);
  void drawTriangle(int t, int y0, int y1, const Bins& bins);

  Camera camera_;
  int scale_ = 1, width_ = 0, height_ = 0;
  // Pixels and per-primitive data are allocated without initialisation and
  // first written by the parallel passes (so page faults are spread), on
  // huge pages where the system offers them (first touches of fresh 4 KiB
  // pages are costly where page faults are slow). The spans view blocks
  // that storage_ owns.
  std::shared_ptr<const void> storage_;
  std::span<float> depth_;
  std::span<std::int32_t> prim_;
  // Projected geometry: vertices (x, y in buffer pixels; depth) and their
  // (u,v); triangles with their part, source triangle and depth slope.
  std::vector<Vec3> verts_;
  std::vector<Vec2> uv_;
  std::vector<Eigen::Vector3i> tris_;
  std::vector<int> triPart_, triSource_;
  std::vector<std::uint8_t> triTrim_;
  // Per primitive, precomputed: barycentric weights b1, b2 and the depth
  // (orthographic) or inverse depth (perspective) as affine functions of
  // the buffer coordinates; depth slope; facing.
  struct PrimPlanes {
    double ua, ub, uc, va, vb, vc;
    double za, zb, zc;
    double slope;  // HUGE_VAL: degenerate on screen, never drawn
    std::uint8_t front;
  };
  std::span<PrimPlanes> planes_;
  bool perspective_ = false;
  std::vector<double> partTol_;
  std::vector<const Trim*> partTrim_;
};

}  // namespace silimp
