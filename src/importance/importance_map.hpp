// Importance maps (paper §3: "an importance texture map usable by any
// renderer"): per-face float textures over the parameter domain holding the
// Eq. 3, exact and intrinsic importance, the trim coverage and texel areas;
// the Fig. 7 threshold levels; the per-texel weights that seeding reads.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "importance/scene_importance.hpp"
#include "importance/surface_importance.hpp"
#include "nurbs/face.hpp"

namespace silimp {

// The raw channel (MapChannel bit) of a method.
unsigned channelOf(SurfaceMethod m);

// The parameter rectangle a face's map covers: the surface's domain,
// narrowed to the trim's extent (CAD faces often use a small part of a
// large surface).
Domain mapDomain(const Face& face);

// 3-D lengths of the map domain's u and v directions (the longest of a few
// iso-lines, measured as polylines): what the automatic resolution scales.
Vec2 domainLengths(const Face& face, const Domain& domain);

// Automatic size: texels about `texelSize` long in 3-D in each direction,
// clamped to [minRes, maxRes].
std::pair<int, int> automaticSize(const Face& face, const Domain& domain, double texelSize, int minRes, int maxRes);

// What one map covers and holds.
struct MapJob {
  const Face* face = nullptr;
  Domain domain;
  int width = 0, height = 0;
};

// Fills out[k] (width, height, domain, coverage, area, the requested raw
// channels and `value` = the channel of `method`) for every job, in
// parallel over faces and row chunks; the result does not depend on the
// thread count. The maps share one new storage. The normalised channels are
// left empty (normalizeFaces). Texel values are cellImportance's on the
// texel's own cell, and 0 where the texel is wholly outside the trim. A
// partly covered texel keeps the value of its whole cell (importance is a
// property of the surface there); its coverage scales what it contributes
// (seed weights, integrals).
void computeFaceMaps(std::span<const MapJob> jobs, unsigned channels, SurfaceMethod method, int trimSamples,
                     std::span<FaceImportance> out);

// A map made by hand (tests, pictures of given values) with storage of its
// own: width x height texels over `domain`, value, normalized, seedWeight,
// coverage and area (and the raw channels in `channels`) all zero.
FaceImportance standaloneFaceMap(int width, int height, const Domain& domain, unsigned channels = 0);

// Fraction of each of `width` texels of the row [v0, v1] inside the trim
// (exact along u from Trim::spans, sampled at `samples` sub-rows in v).
void rowCoverage(const Trim& trim, const Domain& domain, int width, double v0, double v1, int samples,
                 std::span<float> out);

// Scene normalisation (docs/importance.md): the normaliser is the
// q-quantile of the raw values weighted by the area they cover (texel area x
// coverage), over the importance-bearing area only (values above 1e-9 of the
// largest), so that planes do not pull it to 0 and isolated spikes (poles,
// apexes) do not set the scale: 1 - q of that area saturates. q = 1: the
// largest value. Fills normalized = min(1, value / normaliser) and
// seedWeight = normalized x area x coverage (taken from the map's storage
// when empty); returns the normaliser.
double normalizeFaces(std::span<FaceImportance* const> faces, double q);
// The same over mesh triangles (weighted by triangle area), then
// normalizeMesh on each; returns the normaliser.
double normalizeMeshes(std::span<MeshImportance* const> meshes, std::span<const TriMesh* const> triMeshes, double q);

// Expected silhouette length of the face's trimmed part over random views,
// sum of sigma x area x coverage (docs/importance.md, "intrinsic"; needs the
// intrinsic channel).
double expectedSilhouetteLength(const FaceImportance& f);

// Paper Fig. 7: the parts whose normalised importance reaches level t.
std::vector<std::uint8_t> texelsAtLevel(const FaceImportance& f, float t);
std::vector<int> edgesAtLevel(const MeshImportance& m, float t);  // informative edges only
std::vector<int> trianglesAtLevel(const MeshImportance& m, float t);
// Fraction of the scene's importance-bearing area (face texels inside the
// trim and mesh triangles) at level t or above.
double areaFractionAtLevel(const SceneImportance& s, const Scene& scene, float t);

}  // namespace silimp
