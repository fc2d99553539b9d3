#include "mesh/mesh_data.hpp"

namespace silimp {

MeshData prepareMesh(const TriMesh& mesh, std::shared_ptr<const MeshTopology> topology, bool withCurvature) {
  MeshData m;
  m.mesh = &mesh;
  m.topology = topology ? std::move(topology) : std::make_shared<const MeshTopology>(buildTopology(mesh));
  m.faces = faceGeometry(mesh);
  m.vertexNormals = vertexNormals(mesh, *m.topology, m.faces);
  if (withCurvature) m.curvature = meshCurvature(mesh, *m.topology, m.faces, m.vertexNormals);
  return m;
}

}  // namespace silimp
