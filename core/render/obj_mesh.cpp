#include "render/obj_mesh.h"

#include <cmath>
#include <limits>
#include <string>

#include <tiny_obj_loader.h>

#include "util/error.h"
#include "util/angle.h"
#include "util/number_text.h"

namespace nefbm {

namespace {

// Rotation by degrees about x, then y, then z (Transform's order).
Vec3 rotate(const Vec3& p, const Vec3& deg) {
  Vec3 q = p;
  const SinCos x = sincos_deg(deg.x), y = sincos_deg(deg.y), z = sincos_deg(deg.z);
  q = {q.x, x.cos * q.y - x.sin * q.z, x.sin * q.y + x.cos * q.z};
  q = {y.cos * q.x + y.sin * q.z, q.y, -y.sin * q.x + y.cos * q.z};
  q = {z.cos * q.x - z.sin * q.y, z.sin * q.x + z.cos * q.y, q.z};
  return q;
}

}  // namespace

ObjMesh load_obj_mesh(const MeshObject& m) {
  const auto fail = [&](const std::string& why) { throw InputError({m.file, 0, 0}, "file", why); };
  tinyobj::ObjReader reader;
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  if (!reader.ParseFromFile(m.file, config)) fail("cannot read the OBJ mesh: " + reader.Error());
  const auto& attrib = reader.GetAttrib();
  const Vec3& scale = m.transform.scale;
  ObjMesh out;
  for (size_t i = 0; i + 2 < attrib.vertices.size(); i += 3) {
    Vec3 p{attrib.vertices[i], attrib.vertices[i + 1], attrib.vertices[i + 2]};
    p = {p.x * scale.x, p.y * scale.y, p.z * scale.z};
    out.vertices.push_back(rotate(p, m.transform.rotate_deg) + m.transform.translate);
    const Vec3& q = out.vertices.back();
    if (!(std::fabs(q.x) <= kMaxSceneCoordinate && std::fabs(q.y) <= kMaxSceneCoordinate &&
          std::fabs(q.z) <= kMaxSceneCoordinate))
      fail("vertex " + std::to_string(i / 3 + 1) + " lies beyond +-" + shortest_text(kMaxSceneCoordinate) +
           " scene units once transformed (rays are traced in single precision)");
  }
  const size_t normals = attrib.normals.size() / 3;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& shape : reader.GetShapes())
    for (const auto& ix : shape.mesh.indices) {
      // OBJ numbers vertices and normals from 1; tinyobjloader from 0.
      if (ix.vertex_index < 0 || static_cast<size_t>(ix.vertex_index) >= out.vertices.size())
        fail("a face refers to vertex " + std::to_string(static_cast<long long>(ix.vertex_index) + 1) + ", but the file has " +
             std::to_string(out.vertices.size()));
      out.indices.push_back(static_cast<uint32_t>(ix.vertex_index));
      Vec3 n{nan, nan, nan};
      if (ix.normal_index >= 0) {
        if (static_cast<size_t>(ix.normal_index) >= normals)
          fail("a face refers to normal " + std::to_string(static_cast<long long>(ix.normal_index) + 1) +
               ", but the file has " + std::to_string(normals));
        const float* a = &attrib.normals[3 * static_cast<size_t>(ix.normal_index)];
        const Vec3 moved = rotate({a[0] / scale.x, a[1] / scale.y, a[2] / scale.z}, m.transform.rotate_deg);
        const double l = length(moved);
        if (l > 0.0 && std::isfinite(l)) n = (1.0 / l) * moved;  // a zero vn counts as none
      }
      out.normals.push_back(n);
    }
  if (out.indices.empty()) fail("OBJ mesh has no faces");
  return out;
}

}  // namespace nefbm
