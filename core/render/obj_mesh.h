#pragma once
// A mesh object's OBJ file as triangles, placed by its transform: what the
// Embree scene attaches, and what a job checks before any work.

#include <cstdint>
#include <vector>

#include "numeric/vec3.h"
#include "render/scene.h"

namespace nefbm {

struct ObjMesh {
  std::vector<Vec3> vertices;     // transformed, scene units
  std::vector<uint32_t> indices;  // three a triangle
  // normals[i] for corner indices[i]: the face's vn moved with the mesh (by
  // the transform's inverse transpose), NaN where the face gives none.
  std::vector<Vec3> normals;
};

// InputError at the file for one that cannot be read, a face that refers to
// a missing vertex or normal, a mesh without faces, or a vertex beyond
// kMaxSceneCoordinate once transformed.
ObjMesh load_obj_mesh(const MeshObject& m);

}  // namespace nefbm
