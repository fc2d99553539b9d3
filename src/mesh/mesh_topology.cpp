#include "mesh/mesh_topology.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <string>

#include "core/error.hpp"
#include "core/memory.hpp"
#include "core/parallel.hpp"

// Both tables come from one stable counting sort of the 3T corners (corner
// 3t+k keyed by its vertex), in two levels so that every counter array and
// every write stream stays in cache:
//  1. per chunk of triangles, histograms over buckets of 2^shift consecutive
//     vertices (at most ~256 buckets, so the scatter has few write streams);
//  2. bucket-major prefix sums, then a scatter into bucket order;
//  3. per bucket, a local counting sort by vertex: the vertex -> triangles
//     lists. Each vertex v then takes from its corners the half-edges whose
//     smaller end it is, sorted by the other end: the unique edges in (a, b)
//     order, with their faces ascending (no second sort of half-edges).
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

// Corner k of triangle t in the vertex sort, with the vertices at corners
// k + 1 and k + 2 (mod 3).
struct Corner {
  u32 id;  // 3 t + k
  u32 next, prev;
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

// Runs independent jobs (here: allocations) possibly in parallel.
void inParallel(std::initializer_list<std::function<void()>> jobs) {
  const std::function<void()>* job = jobs.begin();
  parallelFor(jobs.size(), 1, [&](std::size_t i0, std::size_t i1) {
    for (std::size_t i = i0; i < i1; ++i) job[i]();
  });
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
  std::vector<u32> edgeCursor(L.chunks * L.buckets, 0), cornerCursor(L.chunks * L.buckets, 0);
  std::atomic<bool> invalid{false};
  parallelFor(nt, kTriangleGrain, [&](std::size_t t0, std::size_t t1) {
    u32* eh = edgeCursor.data() + (t0 / kTriangleGrain) * L.buckets;
    u32* ch = cornerCursor.data() + (t0 / kTriangleGrain) * L.buckets;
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
      ++ch[a >> L.shift];
      ++ch[b >> L.shift];
      ++ch[c >> L.shift];
    }
    if (bad) invalid = true;
  });
  if (invalid) validateMesh(mesh);  // throws, naming the first bad triangle
  std::vector<std::size_t> edgeBucket, cornerBucket;
  bucketPrefix(L, edgeCursor, edgeBucket);  // only the bucket starts are used
  bucketPrefix(L, cornerCursor, cornerBucket);

  // 2. Scatter the corners 3t+k into bucket order (stable: chunk order, then
  //    index order), with their vertex's offset in the bucket and the two
  //    other corners' vertices (step 3 then reads no triangle: those reads
  //    would be scattered, here they are sequential).
  auto corner = ScratchArray<Corner>(nh);
  auto cornerLow = ScratchArray<u16>(nh);
  parallelFor(nt, kTriangleGrain, [&](std::size_t t0, std::size_t t1) {
    u32* cat = cornerCursor.data() + (t0 / kTriangleGrain) * L.buckets;
    for (std::size_t t = t0; t < t1; ++t) {
      for (int k = 0; k < 3; ++k) {
        const u32 a = u32(tri[t][k]);
        const u32 pc = cat[a >> L.shift]++;
        corner[pc] = Corner{static_cast<u32>(3 * t + k), u32(tri[t][k == 2 ? 0 : k + 1]), u32(tri[t][k == 0 ? 2 : k - 1])};
        cornerLow[pc] = static_cast<u16>(a & lowMask);
      }
    }
  });

  // 3. Per bucket: counting sort of its corners by vertex (the final
  //    vertex -> triangles lists), then each vertex v gathers from its
  //    corners the half-edges it owns (v the smaller end), sorted by (other
  //    vertex, half-edge), into the bucket's stretch of `half`; the unique
  //    edges of the bucket are counted.
  if (corners) {
    inParallel({[&] { resizeHuge(topo.vertexTriangleStart, nv + 1); },
                [&] { resizeHuge(topo.vertexTriangles, nh); }});
  }
  auto half = ScratchArray<HalfEdge>(nh);
  auto vertexEdgeStart = ScratchArray<int>(nv + 1);  // first half-edge of each smaller vertex
  std::vector<int> bucketEdges(L.buckets + 1, 0);
  parallelFor(L.buckets, 1, [&](std::size_t b0, std::size_t b1) {
    // Per-thread scratch, kept between calls: buckets are separate tasks,
    // and fresh ~150 KB blocks would each be a new mapping to fault in.
    thread_local std::vector<u32> count;
    thread_local std::vector<Corner> sorted;
    count.resize((std::size_t(1) << L.shift) + 1);
    for (std::size_t b = b0; b < b1; ++b) {
      const std::size_t k0 = b << L.shift;
      if (k0 >= nv) continue;
      const std::size_t keys = std::min<std::size_t>(std::size_t(1) << L.shift, nv - k0);
      const std::size_t c0 = cornerBucket[b], c1 = cornerBucket[b + 1];

      std::fill(count.begin(), count.begin() + keys + 1, 0u);
      for (std::size_t j = c0; j < c1; ++j) ++count[cornerLow[j] + 1];
      for (std::size_t k = 0; k < keys; ++k) count[k + 1] += count[k];  // count[k]: start of key k
      if (corners)
        for (std::size_t k = 0; k < keys; ++k) topo.vertexTriangleStart[k0 + k] = static_cast<int>(c0 + count[k]);
      sorted.resize(c1 - c0);
      for (std::size_t j = c0; j < c1; ++j) sorted[count[cornerLow[j]]++] = corner[j];
      if (corners)
        for (std::size_t j = 0; j < sorted.size(); ++j)
          topo.vertexTriangles[c0 + j] = static_cast<int>(sorted[j].id / 3);

      // count[k] now ends key k's corners.
      HalfEdge* out = half.data() + edgeBucket[b];
      int edges = 0;
      std::size_t j = 0;
      for (std::size_t k = 0; k < keys; ++k) {
        const u32 v = static_cast<u32>(k0 + k);
        vertexEdgeStart[v] = static_cast<int>(out - half.data());
        HalfEdge* first = out;
        for (; j < count[k]; ++j) {
          const Corner& c = sorted[j];
          const u32 kc = c.id % 3;
          if (c.next > v) *out++ = HalfEdge{c.next, c.id};  // v -> next is half-edge 3t+k
          if (c.prev > v) *out++ = HalfEdge{c.prev, kc == 0 ? c.id + 2 : c.id - 1};  // prev -> v: 3t+(k+2)%3
        }
        sortByOther(first, out);
        for (HalfEdge* h = first; h < out; ++h) edges += (h == first || h->other != (h - 1)->other);
      }
      bucketEdges[b + 1] = edges;
    }
  });
  if (corners) topo.vertexTriangleStart[nv] = static_cast<int>(nh);
  vertexEdgeStart[nv] = static_cast<int>(nh);
  for (std::size_t b = 0; b < L.buckets; ++b) bucketEdges[b + 1] += bucketEdges[b];
  const int ne = bucketEdges[L.buckets];

  // 4. Number the edges bucket by bucket and fill the edge and triangle tables.
  // The output arrays on huge pages (fresh 4 KiB pages would fault ~20k
  // times), zeroed by std::vector two at a time rather than one.
  inParallel({[&] { resizeHuge(topo.edges, ne); }, [&] { resizeHuge(topo.edgeFaces, nh); },
              [&] { resizeHuge(topo.triangleEdges, nt); }, [&] { resizeHuge(topo.neighbors, nt); },
              [&] {
                resizeHuge(topo.edgeFaceStart, std::size_t(ne) + 1);
                resizeHuge(topo.edgeKind, ne);
              }});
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
