// Strokes across smooth seams (strokes/seam_crossing): on the Newell teapot
// (32 Bézier patches) and the sunglasses lens (9 trimmed faces), the length
// of shading strokes per unit area in a band along the faces' smooth seams
// matches the density just beyond it. Strokes that stopped at a seam left a
// visibly lighter band there: every stroke seeded within half a stroke's
// length of a seam lost the part beyond it.
#include <gtest/gtest.h>

#include <cmath>
#include <unordered_map>

#include "io/load.hpp"
#include "strokes/generate.hpp"
#include "support/test_support.hpp"

namespace silimp {
namespace {

// Points of the smooth seams in a hash grid of cells `cell` wide: the
// distance from any point to the nearest of them, up to one cell.
class SeamPoints {
 public:
  SeamPoints(const PreparedScene& scene, double cell, double creaseAngleDegrees) : cell_(cell) {
    const double cosCrease = std::cos(creaseAngleDegrees * M_PI / 180.0);
    for (int o = 0; o < static_cast<int>(scene.scene().objects.size()); ++o) {
      const std::vector<Face>& faces = scene.scene().objects[o].faces;
      const std::span<const FaceEdge> edges = scene.edges(o);
      for (const FaceEdge& e : edges)
        for (std::size_t i = 0; i + 1 < e.p.size(); ++i) {
          if (!e.across[i] || e.kind == FaceEdgeKind::Kink) continue;
          const FaceEdge& x = edges[e.across[i]->edge];
          const Vec2 uv = 0.5 * (e.uv[i] + e.uv[i + 1]);
          const Vec3 n1 = faces[e.face].outward(faces[e.face].surface->evaluate(uv.x(), uv.y()).f.n);
          const Vec2 xv = e.across[i]->uv;
          const Vec3 n2 = faces[x.face].outward(faces[x.face].surface->evaluate(xv.x(), xv.y()).f.n);
          if (n1.dot(n2) < cosCrease) continue;
          // Dense enough along the piece that the distance is to the curve.
          const int steps = 1 + static_cast<int>((e.p[i + 1] - e.p[i]).norm() / (0.1 * cell));
          for (int k = 0; k <= steps; ++k) add(e.p[i] + (e.p[i + 1] - e.p[i]) * (double(k) / steps));
        }
    }
  }

  std::size_t size() const { return count_; }

  double distance(const Vec3& q) const {
    const Key c = key(q);
    double best = HUGE_VAL;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(pack({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (it == cells_.end()) continue;
          for (const Vec3& p : it->second) best = std::min(best, (p - q).squaredNorm());
        }
    return std::sqrt(best);
  }

 private:
  using Key = std::array<long, 3>;
  Key key(const Vec3& p) const {
    return {std::lround(std::floor(p.x() / cell_)), std::lround(std::floor(p.y() / cell_)),
            std::lround(std::floor(p.z() / cell_))};
  }
  static long pack(const Key& k) { return (k[0] * 73856093L) ^ (k[1] * 19349663L) ^ (k[2] * 83492791L); }
  void add(const Vec3& p) {
    cells_[pack(key(p))].push_back(p);
    ++count_;
  }
  double cell_;
  std::unordered_map<long, std::vector<Vec3>> cells_;
  std::size_t count_ = 0;
};

struct Density {
  double nearLength = 0, nearArea = 0, farLength = 0, farArea = 0;
  double ratio() const { return (nearLength / nearArea) / (farLength / farArea); }
};

class SeamDensity : public testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { SILIMP_NEED_SHARED_DATA(); }
};

TEST_P(SeamDensity, ShadingStrokesAsDenseAlongSmoothSeamsAsBesideThem) {
  Scene scene = loadScene(test::sharedData(GetParam()));
  Style& s = scene.style;
  s.isoclines = 0;
  s.orthoclines = 20000;
  s.curvatureLines = s.isoparametric = 0;
  s.boundaries = s.creases = false;
  const PreparedScene prepared(std::move(scene));
  const double diag = prepared.scene().bounds().diagonal();
  // The band: within w of a seam; beside it: from w to 3w. A stroke is
  // 0.05 of the diagonal long, so a stroke stopped at the seam thins
  // the band out to about half that.
  const double w = 0.01 * diag;
  const SeamPoints seams(prepared, 3.0 * w, prepared.scene().style.creaseAngleDegrees);
  ASSERT_GT(seams.size(), 100u);
  Density d;
  const auto add = [&](const Vec3& p, double amount, bool isArea) {
    const double r = seams.distance(p);
    if (r < w) (isArea ? d.nearArea : d.nearLength) += amount;
    else if (r < 3.0 * w) (isArea ? d.farArea : d.farLength) += amount;
  };
  // Area on a fine grid of each face, inside its trim.
  for (const SurfacePart& part : prepared.surfaces()) {
    const Face& f = *part.face;
    const Domain D = f.surface->domain();
    constexpr int n = 300;
    const double du = D.width() / n, dv = D.height() / n;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double u = D.u0 + (i + 0.5) * du, v = D.v0 + (j + 0.5) * dv;
        if (!f.inside(u, v)) continue;
        const SurfacePoint sp = f.surface->evaluate(u, v);
        add(sp.d.p, sp.d.su.cross(sp.d.sv).norm() * du * dv, true);
      }
  }
  const FixedStrokes fixed = fixedStrokes(prepared);
  int shading = 0;
  for (const Stroke& st : fixed.strokes) {
    if (st.kind != StrokeKind::Orthocline) continue;
    ++shading;
    for (std::size_t k = 0; k + 1 < st.points.size(); ++k)
      add(0.5 * (st.points[k].p + st.points[k + 1].p), (st.points[k + 1].p - st.points[k].p).norm(), false);
  }
  ASSERT_GT(shading, 1000);
  ASSERT_GT(d.nearArea, 0.0);
  ASSERT_GT(d.farArea, 0.0);
  RecordProperty("ratio", std::to_string(d.ratio()));
  EXPECT_GT(d.ratio(), 0.85) << "near " << d.nearLength / d.nearArea << " beside " << d.farLength / d.farArea;
  EXPECT_LT(d.ratio(), 1.15) << "near " << d.nearLength / d.nearArea << " beside " << d.farLength / d.farArea;
}

INSTANTIATE_TEST_SUITE_P(SharedFiles, SeamDensity,
                         testing::Values("bezier/newell_teaset/teapot", "cad/iges/sunglasses_lens.igs"),
                         [](const auto& info) { return info.index == 0 ? std::string("teapot") : std::string("lens"); });

}  // namespace
}  // namespace silimp
