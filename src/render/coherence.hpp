// How much an animation flickers (silimp animate --coherence-report,
// docs/animation.md). The interior strokes (the seeded ones, which stay on
// the surface from frame to frame) are sampled at their vertices; in each
// frame a sample is visible as drawn (a visible piece of the hidden-line
// removal covers it) and as traced (a ray from it towards the viewer meets
// no opaque triangle of that frame's tessellation). The share of their
// length whose visibility flips between two frames, drawn against traced:
// the motion itself flips the traced share, and flicker is what the
// drawing adds to it.
#pragma once

#include <cstdint>
#include <map>
#include <tuple>
#include <vector>

#include "render/render_scene.hpp"

namespace silimp {

struct FrameVisibility {
  std::vector<std::uint8_t> drawn, traced;  // per sample: 1 visible
};

class CoherenceMeter {
 public:
  // Samples the seeded strokes among `fixed` (importance, shading, lines of
  // curvature, iso-parametric lines).
  CoherenceMeter(const PreparedScene& scene, const FixedStrokes& fixed);

  std::size_t samples() const { return samples_.size(); }
  // One frame: `r` drawn from `view` with the same fixed strokes. Const: frames may be measured in parallel.
  FrameVisibility frame(const SceneView& view, const RenderResult& r) const;
  struct Flips {
    double drawn = 0, traced = 0;  // shares of the sampled length
  };
  Flips flips(const FrameVisibility& a, const FrameVisibility& b) const;

 private:
  struct Sample {
    Vec3 p = Vec3::Zero(), n = Vec3::UnitZ();
    int stroke = 0;     // index into the fixed strokes
    double arc = 0.0;   // position along its line, as StrokePiece::arc
    double weight = 0;  // the length it stands for
  };
  using Key = std::tuple<std::uint32_t, std::int32_t, int, double>;  // seed stream, seed, part, arcBegin
  static Key keyOf(const Stroke& s);

  const PreparedScene& scene_;
  std::vector<Sample> samples_;
  std::vector<std::pair<std::size_t, std::size_t>> ranges_;  // per fixed stroke: its samples
  std::map<Key, int> strokeOf_;
  double length_ = 0.0;
};

}  // namespace silimp
