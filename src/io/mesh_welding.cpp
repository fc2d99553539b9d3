#include "io/mesh_welding.hpp"

#include <algorithm>
#include <numeric>

#include "io/read_warnings.hpp"

namespace silimp {
namespace {

// Each vertex's representative: the first of its exact position in sorted order.
std::vector<int> weldMap(const std::vector<Vec3>& positions, bool weld) {
  const std::size_t nv = positions.size();
  std::vector<int> remap(nv);
  std::iota(remap.begin(), remap.end(), 0);
  if (!weld) return remap;
  std::vector<int> order(nv);
  std::iota(order.begin(), order.end(), 0);
  auto less = [&](int a, int b) {
    const Vec3 &p = positions[a], &q = positions[b];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return a < b;
  };
  std::sort(order.begin(), order.end(), less);
  for (std::size_t i = 1; i < nv; ++i)
    if (positions[order[i]] == positions[order[i - 1]]) remap[order[i]] = remap[order[i - 1]];
  return remap;
}

// Renumbers the faces through `remap` and drops those that then repeat a
// vertex; returns how many were dropped.
std::size_t remapFaces(RawPolygons& raw, const std::vector<int>& remap) {
  std::vector<int> sizes, indices, sorted;
  std::size_t at = 0, dropped = 0;
  for (int size : raw.faceSizes) {
    const auto first = raw.faceIndices.begin() + static_cast<std::ptrdiff_t>(at);
    at += size;
    sorted.clear();
    for (auto it = first; it != first + size; ++it) sorted.push_back(remap[*it]);
    const std::size_t start = indices.size();
    indices.insert(indices.end(), sorted.begin(), sorted.end());
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
      indices.resize(start);
      ++dropped;
      continue;
    }
    sizes.push_back(size);
  }
  raw.faceSizes = std::move(sizes);
  raw.faceIndices = std::move(indices);
  return dropped;
}

// Drops the vertices no face uses, keeping the others in their relative order.
void dropUnusedVertices(RawPolygons& raw) {
  const std::size_t nv = raw.positions.size();
  std::vector<int> newIndex(nv, -1);
  for (int v : raw.faceIndices) newIndex[v] = 0;
  std::vector<Vec3> positions;
  for (std::size_t v = 0; v < nv; ++v)
    if (newIndex[v] == 0) {
      newIndex[v] = static_cast<int>(positions.size());
      positions.push_back(raw.positions[v]);
    }
  for (int& v : raw.faceIndices) v = newIndex[v];
  raw.positions = std::move(positions);
}

}  // namespace

void weldAndCompact(RawPolygons& raw, bool weld, std::vector<std::string>* warnings) {
  const std::size_t read = raw.faceSizes.size() + raw.pointsAndLines;
  const std::size_t dropped = remapFaces(raw, weldMap(raw.positions, weld));
  if (dropped > 0) raw.polygonSizesValid = false;  // the record of source polygons no longer matches
  if (warnings && dropped + raw.pointsAndLines > 0) {
    // What the file holds and is not drawn: said as a partial read.
    std::string why;
    if (dropped > 0) why = std::to_string(dropped) + (dropped == 1 ? " repeats a vertex" : " repeat a vertex");
    if (raw.pointsAndLines > 0)
      why += (why.empty() ? "" : ", ") + std::to_string(raw.pointsAndLines) +
             (raw.pointsAndLines == 1 ? " is a point or line" : " are points or lines");
    warnings->push_back(std::string(kPartialReadPrefix) + "dropped " + std::to_string(dropped + raw.pointsAndLines) +
                        " of " + std::to_string(read) + " faces (" + why + ")");
  }
  dropUnusedVertices(raw);
}

}  // namespace silimp
