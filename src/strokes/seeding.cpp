#include "strokes/seeding.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <unordered_map>

#include "core/rng.hpp"
#include "importance/mesh_importance.hpp"

namespace silimp {
namespace {

// The stream of a target for a purpose: by its object and face, meshes
// apart from every face; -2, -2 splits the seeds among the targets.
constexpr int kMeshStream = -1;
std::uint64_t seedStream(std::uint64_t purpose, int object, int face) {
  std::uint64_t x = purpose * 0x9E3779B97F4A7C15ull;
  x ^= (std::uint64_t(std::int64_t(object) + 7) * 0xBF58476D1CE4E5B9ull);
  x = (x ^ (x >> 31)) * 0x94D049BB133111EBull;
  x ^= (std::uint64_t(std::int64_t(face) + 7) * 0xD6E8FEB86659FD93ull);
  return x ^ (x >> 29);
}

bool usable(float w) { return std::isfinite(w) && w > 0.0f; }

double thresholded(const SeedTarget& t, std::size_t i) {
  const float w = t.weight[i];
  if (!usable(w)) return 0.0;
  if (!t.density.empty() && !(t.density[i] >= t.threshold)) return 0.0;
  return w;
}

// Piecewise-constant density over a texel grid, sampled by inverting the
// marginal over rows and then the row's conditional (continuous in both
// coordinates, so stratified input stays stratified).
class TexelSampler {
 public:
  explicit TexelSampler(const SeedTarget& t) : t_(t), rowCdf_(t.height + 1, 0.0), cdf_(t.height * (t.width + 1), 0.0) {
    for (int r = 0; r < t.height; ++r) {
      double* c = &cdf_[r * (t.width + 1)];
      for (int col = 0; col < t.width; ++col) c[col + 1] = c[col] + thresholded(t, std::size_t(r) * t.width + col);
      rowCdf_[r + 1] = rowCdf_[r] + c[t.width];
    }
  }
  double total() const { return rowCdf_.back(); }

  // (u, v) for xi in [0,1)^2; *texel receives the texel index.
  Vec2 sample(const Vec2& xi, int* texel) const {
    const double y = xi.y() * total();
    int r = int(std::upper_bound(rowCdf_.begin(), rowCdf_.end(), y) - rowCdf_.begin()) - 1;
    r = std::clamp(r, 0, t_.height - 1);
    while (r > 0 && !(rowCdf_[r + 1] > rowCdf_[r])) --r;  // never land on an empty row
    while (r < t_.height - 1 && !(rowCdf_[r + 1] > rowCdf_[r])) ++r;
    const double rowMass = rowCdf_[r + 1] - rowCdf_[r];
    const double fy = rowMass > 0.0 ? std::clamp((y - rowCdf_[r]) / rowMass, 0.0, 1.0) : 0.5;
    const double* c = &cdf_[r * (t_.width + 1)];
    const double x = xi.x() * c[t_.width];
    int col = int(std::upper_bound(c, c + t_.width + 1, x) - c) - 1;
    col = std::clamp(col, 0, t_.width - 1);
    while (col > 0 && !(c[col + 1] > c[col])) --col;
    while (col < t_.width - 1 && !(c[col + 1] > c[col])) ++col;
    const double m = c[col + 1] - c[col];
    const double fx = m > 0.0 ? std::clamp((x - c[col]) / m, 0.0, 1.0) : 0.5;
    *texel = r * t_.width + col;
    return at(*texel, Vec2(fx, fy));
  }
  // 3-D area of texel k (at its centre) over its weight.
  double areaPerMass(int k) const {
    const Vec2 c = at(k, Vec2(0.5, 0.5));
    const SurfaceDerivs d = t_.surface->surface->derivs(c.x(), c.y(), 1);
    const double area = d.su.cross(d.sv).norm() * t_.domain.width() / t_.width * t_.domain.height() / t_.height;
    return area / thresholded(t_, k);
  }
  // The point at fractions f of texel k.
  Vec2 at(int k, const Vec2& f) const {
    const double du = t_.domain.width() / t_.width, dv = t_.domain.height() / t_.height;
    const int r = k / t_.width, col = k % t_.width;
    return {std::min(t_.domain.u1, t_.domain.u0 + (col + f.x()) * du),
            std::min(t_.domain.v1, t_.domain.v0 + (r + f.y()) * dv)};
  }

 private:
  const SeedTarget& t_;
  std::vector<double> rowCdf_, cdf_;
};

// A candidate for blue-noise elimination.
struct Candidate {
  Seed seed;
  double areaPerMass = 0.0;  // its texel's or triangle's 3-D area / weight
};

// Weighted sample elimination (Yuksel 2015) down to k of the candidates.
// Candidate i expects k w_t / W seeds on the area A_t of its texel or
// triangle t (W the total weight), so its radius is the spacing of that
// density, r_i = sqrt(W A_t / w_t / (2 sqrt(3) k)) (the 2-D hexagonal
// packing bound), kept within twice the median radius so neighbour
// searches stay small; pairs closer than r_i + r_j weigh
// (1 - d / (r_i + r_j))^8. The heaviest candidate goes first, its weight
// removed from its neighbours, until k remain. Ties go by index.
std::vector<Seed> eliminate(std::vector<Candidate>& cand, int k, double mass) {
  const int m = static_cast<int>(cand.size());
  if (m <= k) {
    std::vector<Seed> out;
    for (const Candidate& c : cand) out.push_back(c.seed);
    return out;
  }
  const double packing = 2.0 * std::sqrt(3.0) * k;
  std::vector<double> radius(m);
  for (int i = 0; i < m; ++i) radius[i] = std::sqrt(mass * cand[i].areaPerMass / packing);
  std::vector<double> sorted = radius;
  std::nth_element(sorted.begin(), sorted.begin() + m / 2, sorted.end());
  const double rmed = std::max(sorted[m / 2], 1e-300);
  double rmax = 0.0;
  for (double& r : radius) {
    r = std::min(r, 2.0 * rmed);
    rmax = std::max(rmax, r);
  }
  // Cells as wide as the longest interaction: neighbours are in the 27 cells around.
  const double cell = std::max(2.0 * rmax, 1e-300);
  // Distinct cells get distinct keys (21 bits a coordinate), so a cell's
  // bucket is visited once.
  auto key = [](std::int64_t x, std::int64_t y, std::int64_t z) {
    const std::uint64_t m = (1u << 21) - 1;
    return std::int64_t(((std::uint64_t(x) & m) << 42) | ((std::uint64_t(y) & m) << 21) | (std::uint64_t(z) & m));
  };
  auto cellOf = [&](const Vec3& p) {
    return Eigen::Matrix<std::int64_t, 3, 1>(std::int64_t(std::floor(p.x() / cell)), std::int64_t(std::floor(p.y() / cell)),
                                             std::int64_t(std::floor(p.z() / cell)));
  };
  std::unordered_map<std::int64_t, std::vector<int>> grid;
  for (int i = 0; i < m; ++i) {
    const auto c = cellOf(cand[i].seed.p);
    grid[key(c.x(), c.y(), c.z())].push_back(i);
  }
  // Neighbour lists with pair weights.
  std::vector<std::vector<std::pair<int, double>>> nb(m);
  std::vector<double> w(m, 0.0);
  for (int i = 0; i < m; ++i) {
    const Vec3& p = cand[i].seed.p;
    const auto c = cellOf(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find(key(c.x() + dx, c.y() + dy, c.z() + dz));
          if (it == grid.end()) continue;
          for (int j : it->second) {
            if (j == i) continue;
            const double rr = radius[i] + radius[j];
            const double d = (cand[j].seed.p - p).norm();
            if (d >= rr) continue;
            const double x = 1.0 - d / rr, x2 = x * x, x4 = x2 * x2;
            const double wij = x4 * x4;
            nb[i].emplace_back(j, wij);
            w[i] += wij;
          }
        }
  }
  // Max-heap with lazy deletion: entries (weight, -index) are stale when the
  // weight changed since.
  std::priority_queue<std::pair<double, int>> heap;
  for (int i = 0; i < m; ++i) heap.emplace(w[i], -i);
  std::vector<char> gone(m, 0);
  int left = m;
  while (left > k && !heap.empty()) {
    const auto [wi, ni] = heap.top();
    heap.pop();
    const int i = -ni;
    if (gone[i] || wi != w[i]) continue;
    gone[i] = 1;
    --left;
    for (auto [j, wij] : nb[i]) {
      if (gone[j]) continue;
      w[j] -= wij;
      heap.emplace(w[j], -j);
    }
  }
  std::vector<Seed> out;
  for (int i = 0; i < m; ++i)
    if (!gone[i]) out.push_back(cand[i].seed);
  return out;
}

Vec3 triangleChoose(const TriMesh& mesh, int t, const Vec2& b) {
  const auto& tri = mesh.triangles[t];
  return (1.0 - b.x() - b.y()) * mesh.positions[tri[0]] + b.x() * mesh.positions[tri[1]] + b.y() * mesh.positions[tri[2]];
}

// Paper §3: P = V1 + a V12 + b V13, reflected into the triangle when a + b > 1.
Vec2 reflectIntoTriangle(double a, double b) {
  if (a + b > 1.0) return {1.0 - a, 1.0 - b};
  return {a, b};
}

std::vector<Seed> meshSeeds(const SeedTarget& t, int k, SeedPlacement placement, std::uint64_t seed,
                            std::uint64_t purpose) {
  const TriMesh& mesh = *t.mesh;
  const std::uint64_t stream = seedStream(purpose, t.object, kMeshStream);
  const int draws = placement == SeedPlacement::BlueNoise ? 4 * k : k;
  std::vector<double> w(t.weight.size());
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = thresholded(t, i);
  const std::vector<int> counts = allocateSeeds(w, draws, seed, stream ^ 0x5EED5EEDull);
  Rng rng(seed, stream);
  const std::uint32_t sx = std::uint32_t(rng.next()), sy = std::uint32_t(rng.next());
  std::vector<Candidate> cand;
  for (int tri = 0; tri < static_cast<int>(counts.size()); ++tri)
    for (int j = 0; j < counts[tri]; ++j) {
      Vec2 ab;
      if (placement == SeedPlacement::Stratified) {
        // Several seeds in one triangle spread over the unit square's strata.
        ab = shiftedSobol2(std::uint32_t(j), sx ^ std::uint32_t(tri * 2654435761u), sy);
      } else {
        ab = Vec2(rng.uniform(), rng.uniform());
      }
      Candidate c;
      c.seed.part = t.part;
      c.seed.mesh = MeshPoint{tri, reflectIntoTriangle(ab.x(), ab.y())};
      c.seed.p = triangleChoose(mesh, tri, c.seed.mesh.bary);
      c.areaPerMass = triangleArea(mesh, tri) / w[tri];
      cand.push_back(c);
    }
  if (placement == SeedPlacement::BlueNoise) return eliminate(cand, k, targetMass(t));
  std::vector<Seed> out;
  for (const Candidate& c : cand) out.push_back(c.seed);
  return out;
}

std::vector<Seed> surfaceSeeds(const SeedTarget& t, int k, SeedPlacement placement, std::uint64_t seed,
                               std::uint64_t purpose) {
  const TexelSampler sampler(t);
  if (!(sampler.total() > 0.0)) return {};
  Rng rng(seed, seedStream(purpose, t.object, t.face));
  const std::uint32_t sx = std::uint32_t(rng.next()), sy = std::uint32_t(rng.next());
  const int draws = placement == SeedPlacement::BlueNoise ? 4 * k : k;
  const Face& face = *t.surface;
  std::vector<Candidate> cand;
  for (int i = 0; i < draws; ++i) {
    Vec2 xi = placement == SeedPlacement::Stratified ? shiftedSobol2(std::uint32_t(i), sx, sy)
                                                     : Vec2(rng.uniform(), rng.uniform());
    int texel = 0;
    Vec2 uv = sampler.sample(xi, &texel);
    // Texels cut by the trim: retry inside the same texel, whose weight
    // already counts only its inside part.
    bool ok = face.inside(uv.x(), uv.y());
    for (int attempt = 0; attempt < 16 && !ok; ++attempt) {
      uv = sampler.at(texel, Vec2(rng.uniform(), rng.uniform()));
      ok = face.inside(uv.x(), uv.y());
    }
    if (!ok) continue;
    Candidate c;
    c.seed.part = t.part;
    c.seed.uv = uv;
    c.seed.p = face.surface->point(uv.x(), uv.y());
    c.areaPerMass = sampler.areaPerMass(texel);
    cand.push_back(c);
  }
  if (placement == SeedPlacement::BlueNoise) return eliminate(cand, k, sampler.total());
  std::vector<Seed> out;
  for (const Candidate& c : cand) out.push_back(c.seed);
  return out;
}

}  // namespace

double targetMass(const SeedTarget& t) {
  double m = 0.0;
  for (std::size_t i = 0; i < t.weight.size(); ++i) m += thresholded(t, i);
  return m;
}

std::vector<int> allocateSeeds(std::span<const double> weights, int n, std::uint64_t seed, std::uint64_t stream) {
  std::vector<int> counts(weights.size(), 0);
  double total = 0.0;
  for (double w : weights)
    if (std::isfinite(w) && w > 0.0) total += w;
  if (n <= 0 || !(total > 0.0)) return counts;
  Rng rng(seed, stream);
  const double offset = rng.uniform();
  const double scale = double(n) / total;
  double cum = 0.0;
  long long prev = 0;  // floor(C_{i-1} + offset), C_{-1} = 0
  for (std::size_t i = 0; i < weights.size(); ++i) {
    const double w = weights[i];
    if (std::isfinite(w) && w > 0.0) cum += w;
    // The last positive entry closes the sum exactly at n.
    const long long now = static_cast<long long>(std::floor(std::min(cum * scale, double(n)) + offset));
    counts[i] = static_cast<int>(now - prev);
    prev = now;
  }
  // Rounding in the running sum may leave the total at n - 1 or n + 1: the
  // floor of n + offset is n.
  long long sum = 0;
  for (int c : counts) sum += c;
  if (sum != n) {
    for (std::size_t i = weights.size(); i-- > 0;)
      if (std::isfinite(weights[i]) && weights[i] > 0.0) {
        counts[i] = std::max(0, counts[i] + int(n - sum));
        break;
      }
  }
  return counts;
}

Vec2 shiftedSobol2(std::uint32_t i, std::uint32_t shiftX, std::uint32_t shiftY) {
  // Dimension 1: bit reversal. Dimension 2: direction numbers
  // v_1 = 2^31, v_k = v_{k-1} ^ (v_{k-1} >> 1) (primitive polynomial x + 1).
  std::uint32_t x = 0, y = 0, v = 0x80000000u;
  for (std::uint32_t k = 0; i; i >>= 1, ++k) {
    if (i & 1u) {
      x ^= 0x80000000u >> k;
      y ^= v;
    }
    v ^= v >> 1;
  }
  x ^= shiftX;
  y ^= shiftY;
  return {x * 0x1.0p-32, y * 0x1.0p-32};
}

std::vector<Seed> placeSeeds(std::span<const SeedTarget> targets, int n, SeedPlacement placement,
                             std::uint64_t seed, std::uint64_t purpose) {
  std::vector<double> mass;
  for (const SeedTarget& t : targets) mass.push_back(targetMass(t) * t.share);
  const std::vector<int> counts = allocateSeeds(mass, n, seed, seedStream(purpose, -2, -2));
  std::vector<Seed> out;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    if (counts[i] == 0) continue;
    const SeedTarget& t = targets[i];
    const std::vector<Seed> s = t.kind == PartKind::Mesh ? meshSeeds(t, counts[i], placement, seed, purpose)
                                                         : surfaceSeeds(t, counts[i], placement, seed, purpose);
    out.insert(out.end(), s.begin(), s.end());
  }
  return out;
}

}  // namespace silimp
