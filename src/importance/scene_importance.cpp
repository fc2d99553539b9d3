#include "importance/scene_importance.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "importance/importance_map.hpp"
#include "importance/mesh_importance.hpp"

namespace silimp {
namespace {

constexpr int kLargestMap = 16384;
constexpr double kLargestSmoothing = 10.0;  // mean edge lengths: 100 filter passes

void checkOptions(const ImportanceOptions& o) {
  const auto bad = [](const std::string& what) { throw InputError("importance options: " + what); };
  if (o.resolution < 0 || o.resolution > kLargestMap)
    bad("resolution " + std::to_string(o.resolution) + " outside 0.." + std::to_string(kLargestMap));
  if (o.maxResolution < 1 || o.maxResolution > kLargestMap)
    bad("maximum resolution " + std::to_string(o.maxResolution) + " outside 1.." + std::to_string(kLargestMap));
  if (o.minResolution < 1 || o.minResolution > o.maxResolution)
    bad("minimum resolution " + std::to_string(o.minResolution) + " outside 1.." + std::to_string(o.maxResolution));
  if (!(o.normalizePercentile > 0.0 && o.normalizePercentile <= 1.0))
    bad("normalisation percentile " + std::to_string(o.normalizePercentile) + " outside (0, 1]");
  if (o.trimSamples < 1 || o.trimSamples > 64) bad("trim samples " + std::to_string(o.trimSamples) + " outside 1..64");
  if (!(o.normalSmoothing >= 0.0 && o.normalSmoothing <= kLargestSmoothing))
    bad("normal smoothing " + std::to_string(o.normalSmoothing) + " outside 0.." + std::to_string(kLargestSmoothing));
}

}  // namespace

float FaceImportance::sample(double u, double v) const {
  if (width <= 0 || height <= 0 || normalized.empty()) return 0.0f;
  const double x = (u - domain.u0) / du() - 0.5, y = (v - domain.v0) / dv() - 0.5;
  if (!std::isfinite(x) || !std::isfinite(y)) return 0.0f;
  const double fx = std::floor(x), fy = std::floor(y);
  const double tx = x - fx, ty = y - fy;
  // Texel index along one direction: wrapped across a periodic seam, else clamped.
  const auto index = [](long long i, int n, bool wrap) {
    if (wrap) return static_cast<int>(((i % n) + n) % n);
    return static_cast<int>(std::clamp<long long>(i, 0, n - 1));
  };
  const long long cx = static_cast<long long>(fx), cy = static_cast<long long>(fy);
  double sum = 0.0, weight = 0.0;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const std::size_t k =
          static_cast<std::size_t>(index(cy + j, height, periodicV)) * width + index(cx + i, width, periodicU);
      if (coverage[k] <= 0.0f) continue;
      const double w = (i ? tx : 1.0 - tx) * (j ? ty : 1.0 - ty);
      sum += w * normalized[k];
      weight += w;
    }
  return weight > 0.0 ? static_cast<float>(sum / weight) : 0.0f;
}

SceneImportance computeImportance(const Scene& scene, const ImportanceOptions& options) {
  checkOptions(options);
  SceneImportance out;
  out.options = options;
  out.objects.resize(scene.objects.size());

  // Every face of every object that takes part, as one list of map jobs.
  const double texelSize = scene.bounds().diagonal() / options.maxResolution;
  std::vector<MapJob> jobs;
  std::vector<std::pair<std::size_t, std::size_t>> where;  // (object, face)
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const SceneObject& obj = scene.objects[o];
    if (!obj.importance) continue;
    out.objects[o].faces.resize(obj.faces.size());
    for (std::size_t k = 0; k < obj.faces.size(); ++k) {
      const Face& f = obj.faces[k];
      if (!f.surface) throw InputError("object \"" + obj.name + "\" face " + std::to_string(k) + ": no surface");
      MapJob job{&f, mapDomain(f), options.resolution, options.resolution};
      if (options.resolution == 0)
        std::tie(job.width, job.height) =
            automaticSize(f, job.domain, texelSize, options.minResolution, options.maxResolution);
      jobs.push_back(job);
      where.emplace_back(o, k);
    }
  }
  std::vector<FaceImportance> maps(jobs.size());
  // Without allChannels only `value` is filled (a copy of it in the chosen
  // method's channel would cost a map's worth of fresh pages per face).
  const unsigned channels = options.allChannels ? (kMapPaper | kMapExact | kMapIntrinsic) : 0u;
  computeFaceMaps(jobs, channels, options.method, options.trimSamples, maps);
  for (std::size_t j = 0; j < jobs.size(); ++j) out.objects[where[j].first].faces[where[j].second] = std::move(maps[j]);

  std::vector<MeshImportance*> meshes;
  std::vector<const TriMesh*> triMeshes;
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const SceneObject& obj = scene.objects[o];
    if (!obj.importance || !obj.mesh) continue;
    out.objects[o].mesh = meshImportance(*obj.mesh, options.rule, options.normalSmoothing);
    meshes.push_back(&*out.objects[o].mesh);
    triMeshes.push_back(obj.mesh.get());
  }

  std::vector<FaceImportance*> faces;
  for (ObjectImportance& oi : out.objects)
    for (FaceImportance& f : oi.faces) faces.push_back(&f);
  out.surfaceNormalizer = normalizeFaces(faces, options.normalizePercentile);
  out.meshNormalizer = normalizeMeshes(meshes, triMeshes, options.normalizePercentile);
  return out;
}

}  // namespace silimp
