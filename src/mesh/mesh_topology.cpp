#include "mesh/mesh_topology.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "core/huge_pages.hpp"
#include "core/parallel.hpp"

// Both tables come from stable counting sorts of the 3T corners: half-edge
// 3t+k (corner k to k+1 of triangle t) keyed by its smaller vertex, and
// corner 3t+k keyed by its vertex. Each sort has two levels so that every
// counter array and every write stream stays in cache:
//  1. per chunk of triangles, histograms over buckets of 2^shift consecutive
//     keys (at most ~256 buckets, so the scatter has few write streams);
//  2. bucket-major prefix sums, then a scatter into bucket order;
//  3. per bucket, a local counting sort by key (and, for half-edges, by the
//     other vertex), which yields the unique edges in (a, b) order.
// Chunks and buckets are fixed by the input size, and every write position is
// fixed by the stable counts, so the output is the same on any thread count.

namespace silimp {

namespace {

using u32 = std::uint32_t;
using u16 = std::uint16_t;

constexpr std::size_t kTriangleGrain = std::size_t(1) << 15;

// A half-edge within its bucket: the key (smaller vertex) is stored apart,
// as its offset in the bucket, to keep the staged arrays small.
struct HalfEdge {
  u32 other;  // larger vertex
  u32 he;     // 3 t + k
};

// Orders one vertex's half-edges by their other vertex, keeping half-edge
// order among equal ones (stable), so each edge's faces come ascending.
void sortByOther(HalfEdge* first, HalfEdge* last) {
  if (last - first > 32) {
    std::stable_sort(first, last, [](const HalfEdge& a, const HalfEdge& b) { return a.other < b.other; });
    return;
  }
  for (HalfEdge* i = first + 1; i < last; ++i) {
    const HalfEdge x = *i;
    HalfEdge* j = i;
    for (; j > first && (j - 1)->other > x.other; --j) *j = *(j - 1);
    *j = x;
  }
}

struct Layout {
  int shift = 4;             // bucket b holds keys [b << shift, (b + 1) << shift)
  std::size_t buckets = 1;
  std::size_t chunks = 0;    // chunks of kTriangleGrain triangles
};

Layout layoutFor(std::size_t vertices, std::size_t triangles) {
  Layout l;
  while ((vertices >> l.shift) > 256 && l.shift < 16) ++l.shift;
  l.buckets = (vertices >> l.shift) + 1;
  l.chunks = (triangles + kTriangleGrain - 1) / kTriangleGrain;
  return l;
}

// cursor[c * buckets + b] holds counts on entry and, on return, where chunk c
// starts writing into bucket b; start[b] is where bucket b begins.
void bucketPrefix(const Layout& l, std::vector<u32>& cursor, std::vector<std::size_t>& start) {
  start.assign(l.buckets + 1, 0);
  std::size_t run = 0;
  for (std::size_t b = 0; b < l.buckets; ++b) {
    start[b] = run;
    for (std::size_t c = 0; c < l.chunks; ++c) {
      const u32 h = cursor[c * l.buckets + b];
      cursor[c * l.buckets + b] = static_cast<u32>(run);
      run += h;
    }
  }
  start[l.buckets] = run;
}

}  // namespace

MeshTopology buildTopology(const TriMesh& mesh, const TopologyOptions& options) {
  MeshTopology topo;
  const std::size_t nt = mesh.triangles.size();
  const std::size_t nv = mesh.positions.size();
  if (nv >= (std::size_t(1) << 31) || 3 * nt >= (std::size_t(1) << 31))
    throw InputError("mesh too large for 32-bit indices: " + std::to_string(nt) + " triangles");
  const std::size_t nh = 3 * nt;
  const Eigen::Vector3i* tri = mesh.triangles.data();
  const Layout L = layoutFor(nv, nt);
  const u32 lowMask = (u32(1) << L.shift) - 1;
  const bool corners = options.vertexTriangles;

  // 1. Histograms of half-edges (by smaller vertex) and corners (by vertex)
  //    per chunk and bucket; invalid triangles are only flagged here.
  std::vector<u32> edgeCursor(L.chunks * L.buckets, 0), cornerCursor(corners ? L.chunks * L.buckets : 0, 0);
  std::atomic<bool> invalid{false};
  parallelFor(nt, kTriangleGrain, [&](std::size_t t0, std::size_t t1) {
    u32* eh = edgeCursor.data() + (t0 / kTriangleGrain) * L.buckets;
    u32* ch = corners ? cornerCursor.data() + (t0 / kTriangleGrain) * L.buckets : nullptr;
    bool bad = false;
    for (std::size_t t = t0; t < t1; ++t) {
      // Negative indices wrap to huge unsigned values and fail the range test.
      const u32 a = u32(tri[t][0]), b = u32(tri[t][1]), c = u32(tri[t][2]);
      if (a >= nv || b >= nv || c >= nv || a == b || b == c || c == a) {
        bad = true;
        continue;
      }
      ++eh[std::min(a, b) >> L.shift];
      ++eh[std::min(b, c) >> L.shift];
      ++eh[std::min(c, a) >> L.shift];
      if (corners) {
        ++ch[a >> L.shift];
        ++ch[b >> L.shift];
        ++ch[c >> L.shift];
      }
    }
    if (bad) invalid = true;
  });
  if (invalid) validateMesh(mesh);  // throws, naming the first bad triangle
  std::vector<std::size_t> edgeBucket, cornerBucket;
  bucketPrefix(L, edgeCursor, edgeBucket);
  if (corners) bucketPrefix(L, cornerCursor, cornerBucket);

  // 2. Scatter into bucket order (stable: chunk order, then index order).
  auto half = HugeArray<HalfEdge>(nh);
  auto halfLow = HugeArray<u16>(nh);
  auto cornerTri = HugeArray<u32>(corners ? nh : 0);
  auto cornerLow = HugeArray<u16>(corners ? nh : 0);
  parallelFor(nt, kTriangleGrain, [&](std::size_t t0, std::size_t t1) {
    u32* eat = edgeCursor.data() + (t0 / kTriangleGrain) * L.buckets;
    u32* cat = corners ? cornerCursor.data() + (t0 / kTriangleGrain) * L.buckets : nullptr;
    for (std::size_t t = t0; t < t1; ++t) {
      const u32 v[3] = {u32(tri[t][0]), u32(tri[t][1]), u32(tri[t][2])};
      for (int k = 0; k < 3; ++k) {
        const u32 a = v[k], b = v[k == 2 ? 0 : k + 1];
        const u32 lo = std::min(a, b);
        const u32 pe = eat[lo >> L.shift]++;
        half[pe] = HalfEdge{std::max(a, b), static_cast<u32>(3 * t + k)};
        halfLow[pe] = static_cast<u16>(lo & lowMask);
        if (corners) {
          const u32 pc = cat[a >> L.shift]++;
          cornerTri[pc] = static_cast<u32>(t);
          cornerLow[pc] = static_cast<u16>(a & lowMask);
        }
      }
    }
  });

  // 3. Per bucket: counting sort by key. Corners land in their final place;
  //    half-edges are sorted in place, then by the other vertex, and the
  //    unique edges of the bucket counted.
  if (corners) {
    resizeHuge(topo.vertexTriangleStart, nv + 1);
    resizeHuge(topo.vertexTriangles, nh);
  }
  auto vertexEdgeStart = HugeArray<int>(nv + 1);  // first half-edge of each smaller vertex
  std::vector<int> bucketEdges(L.buckets + 1, 0);
  parallelFor(L.buckets, 1, [&](std::size_t b0, std::size_t b1) {
    std::vector<u32> count(std::size_t(1) << L.shift);
    std::vector<HalfEdge> local;
    for (std::size_t b = b0; b < b1; ++b) {
      const std::size_t k0 = b << L.shift;
      if (k0 >= nv) continue;
      const std::size_t keys = std::min<std::size_t>(std::size_t(1) << L.shift, nv - k0);

      u32 pos = 0;
      if (corners) {
        std::fill(count.begin(), count.begin() + keys, 0u);
        for (std::size_t j = cornerBucket[b]; j < cornerBucket[b + 1]; ++j) ++count[cornerLow[j]];
        pos = static_cast<u32>(cornerBucket[b]);
        for (std::size_t k = 0; k < keys; ++k) {
          topo.vertexTriangleStart[k0 + k] = static_cast<int>(pos);
          const u32 n = count[k];
          count[k] = pos;
          pos += n;
        }
        for (std::size_t j = cornerBucket[b]; j < cornerBucket[b + 1]; ++j)
          topo.vertexTriangles[count[cornerLow[j]]++] = static_cast<int>(cornerTri[j]);
      }

      const std::size_t e0 = edgeBucket[b], e1 = edgeBucket[b + 1];
      local.assign(half.get() + e0, half.get() + e1);
      std::fill(count.begin(), count.begin() + keys, 0u);
      for (std::size_t j = e0; j < e1; ++j) ++count[halfLow[j]];
      pos = 0;
      for (std::size_t k = 0; k < keys; ++k) {
        vertexEdgeStart[k0 + k] = static_cast<int>(e0 + pos);
        const u32 n = count[k];
        count[k] = pos;
        pos += n;
      }
      for (std::size_t j = e0; j < e1; ++j) half[e0 + count[halfLow[j]]++] = local[j - e0];
      int edges = 0;
      for (std::size_t k = 0; k < keys; ++k) {
        HalfEdge* first = half.get() + vertexEdgeStart[k0 + k];
        HalfEdge* last = half.get() + (k + 1 < keys ? vertexEdgeStart[k0 + k + 1] : static_cast<int>(e1));
        sortByOther(first, last);
        for (HalfEdge* h = first; h < last; ++h) edges += (h == first || h->other != (h - 1)->other);
      }
      bucketEdges[b + 1] = edges;
    }
  });
  if (corners) topo.vertexTriangleStart[nv] = static_cast<int>(nh);
  vertexEdgeStart[nv] = static_cast<int>(nh);
  for (std::size_t b = 0; b < L.buckets; ++b) bucketEdges[b + 1] += bucketEdges[b];
  const int ne = bucketEdges[L.buckets];

  // 4. Number the edges bucket by bucket and fill the edge and triangle tables.
  // The output arrays on huge pages: fresh 4 KiB pages would fault ~20k times.
  resizeHuge(topo.edges, ne);
  resizeHuge(topo.edgeFaceStart, std::size_t(ne) + 1);
  resizeHuge(topo.edgeKind, ne);
  resizeHuge(topo.edgeFaces, nh);
  resizeHuge(topo.triangleEdges, nt);
  resizeHuge(topo.neighbors, nt);
  int* triEdge = nt ? topo.triangleEdges[0].data() : nullptr;
  int* nbr = nt ? topo.neighbors[0].data() : nullptr;
  std::vector<int> bucketBoundary(L.buckets, 0), bucketNonManifold(L.buckets, 0);
  parallelFor(L.buckets, 1, [&](std::size_t b0, std::size_t b1) {
    for (std::size_t b = b0; b < b1; ++b) {
      const std::size_t k0 = b << L.shift;
      if (k0 >= nv) continue;
      const std::size_t k1 = std::min(nv, (b + 1) << L.shift);
      int e = bucketEdges[b], boundary = 0, nonManifold = 0;
      const int bucketEnd = static_cast<int>(edgeBucket[b + 1]);
      constexpr int kAhead = 16;
      for (std::size_t v = k0; v < k1; ++v) {
        const int end = vertexEdgeStart[v + 1];
        for (int s = vertexEdgeStart[v]; s < end;) {
          int r = s + 1;
          while (r < end && half[r].other == half[s].other) ++r;
          topo.edges[e] = Eigen::Vector2i(static_cast<int>(v), static_cast<int>(half[s].other));
          topo.edgeFaceStart[e] = s;
          for (int j = s; j < r; ++j) {
            if (j + kAhead < bucketEnd) {  // the scattered writes to come
              __builtin_prefetch(triEdge + half[j + kAhead].he, 1);
              __builtin_prefetch(nbr + half[j + kAhead].he, 1);
            }
            topo.edgeFaces[j] = static_cast<int>(half[j].he / 3);
            triEdge[half[j].he] = e;
          }
          // Each half-edge's neighbour is written once (these writes are
          // scattered, so they dominate on meshes without locality).
          if (r - s == 2) {
            nbr[half[s].he] = static_cast<int>(half[s + 1].he / 3);
            nbr[half[s + 1].he] = static_cast<int>(half[s].he / 3);
            topo.edgeKind[e] = EdgeKind::Manifold;
          } else {
            for (int j = s; j < r; ++j) nbr[half[j].he] = -1;
            if (r - s == 1) {
              topo.edgeKind[e] = EdgeKind::Boundary;
              ++boundary;
            } else {
              topo.edgeKind[e] = EdgeKind::NonManifold;
              ++nonManifold;
            }
          }
          ++e;
          s = r;
        }
      }
      bucketBoundary[b] = boundary;
      bucketNonManifold[b] = nonManifold;
    }
  });
  topo.edgeFaceStart[ne] = static_cast<int>(nh);
  for (std::size_t b = 0; b < L.buckets; ++b) {
    topo.boundaryEdgeCount += bucketBoundary[b];
    topo.nonManifoldEdgeCount += bucketNonManifold[b];
  }
  return topo;
}

}  // namespace silimp
