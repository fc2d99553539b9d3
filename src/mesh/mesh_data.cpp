#include "mesh/mesh_data.hpp"

#include "mesh/normal_filter.hpp"

namespace silimp {

MeshData prepareMesh(const TriMesh& mesh, std::shared_ptr<const MeshTopology> topology,
                     std::shared_ptr<const FaceGeometry> faces, bool withCurvature, double normalSmoothing) {
  MeshData m;
  m.mesh = &mesh;
  m.topology = topology ? std::move(topology) : std::make_shared<const MeshTopology>(buildTopology(mesh));
  m.faces = faces ? std::move(faces)
                  : std::make_shared<const FaceGeometry>(smoothedFaceGeometry(mesh, *m.topology, normalSmoothing));
  m.vertexNormals = vertexNormals(mesh, *m.topology, *m.faces);
  if (withCurvature) m.curvature = meshCurvature(mesh, *m.topology, *m.faces, m.vertexNormals);
  return m;
}

}  // namespace silimp
