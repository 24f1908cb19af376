#include "render/embree_scene.h"

#include <cmath>
#include <mutex>
#include <stdexcept>

#include "render/obj_mesh.h"
#include "util/angle.h"

namespace nefbm {

struct EmbreeErrors {
  std::mutex mutex;
  std::string first;  // the first error Embree reported, empty if none
};

namespace {

void record_error(void* user, RTCError code, const char* message) {
  auto* rec = static_cast<EmbreeErrors*>(user);
  std::lock_guard<std::mutex> lock(rec->mutex);
  if (rec->first.empty()) rec->first = "Embree error " + std::to_string(static_cast<int>(code)) + ": " + (message ? message : "");
}

void add_quad(std::vector<Vec3>& v, std::vector<uint32_t>& idx, const Vec3& c, const Vec3& eu, const Vec3& ev) {
  const uint32_t b = static_cast<uint32_t>(v.size());
  v.insert(v.end(), {c, c + eu, c + eu + ev, c + ev});
  idx.insert(idx.end(), {b, b + 1, b + 2, b, b + 2, b + 3});
}

void add_box(std::vector<Vec3>& v, std::vector<uint32_t>& idx, const Vec3& lo, const Vec3& hi) {
  const Vec3 d = hi - lo;
  const Vec3 ex{d.x, 0, 0}, ey{0, d.y, 0}, ez{0, 0, d.z};
  add_quad(v, idx, lo, ey, ex);        // bottom (-z)
  add_quad(v, idx, lo + ez, ex, ey);   // top (+z)
  add_quad(v, idx, lo, ex, ez);        // front (-y)
  add_quad(v, idx, lo + ey, ez, ex);   // back (+y)
  add_quad(v, idx, lo, ez, ey);        // left (-x)
  add_quad(v, idx, lo + ex, ey, ez);   // right (+x)
}

void add_lathe(std::vector<Vec3>& v, std::vector<uint32_t>& idx, const LatheObject& l) {
  const int n = l.segments, rings = static_cast<int>(l.profile.size());
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < n; ++j) {
      const SinCos a = sincos_deg(360.0 * j / n);
      v.push_back({l.center.x + l.profile[i][0] * a.cos, l.center.y + l.profile[i][0] * a.sin, l.center.z + l.profile[i][1]});
    }
  for (int i = 0; i + 1 < rings; ++i)
    for (int j = 0; j < n; ++j) {
      const uint32_t a = i * n + j, b = i * n + (j + 1) % n, c = (i + 1) * n + (j + 1) % n, d = (i + 1) * n + j;
      idx.insert(idx.end(), {a, b, c, a, c, d});
    }
}

// Shading normals at every corner: `given[i]` where it is a number (an OBJ's
// vn), else the area-weighted mean of the normals of the faces that share the
// corner's vertex (smooth shading of lathes and meshes).
std::vector<float> corner_normals(const std::vector<Vec3>& v, const std::vector<uint32_t>& idx, const std::vector<Vec3>& given) {
  std::vector<Vec3> smooth(v.size());
  for (size_t t = 0; t + 2 < idx.size(); t += 3) {
    const Vec3 n = cross(v[idx[t + 1]] - v[idx[t]], v[idx[t + 2]] - v[idx[t]]);
    for (int k = 0; k < 3; ++k) smooth[idx[t + k]] = smooth[idx[t + k]] + n;
  }
  for (Vec3& n : smooth) {
    const double l = length(n);
    n = l > 0 ? (1.0 / l) * n : Vec3{0, 0, 1};
  }
  std::vector<float> out;
  out.reserve(3 * idx.size());
  for (size_t i = 0; i < idx.size(); ++i) {
    const bool has_given = i < given.size() && std::isfinite(given[i].x);
    const Vec3& n = has_given ? given[i] : smooth[idx[i]];
    out.insert(out.end(), {static_cast<float>(n.x), static_cast<float>(n.y), static_cast<float>(n.z)});
  }
  return out;
}

// True when every triangle's vertex normals are its face normal to float
// precision (within 1e-6 rad), as on a mesh whose faces share no vertices.
bool shading_is_flat(const GeometryInfo& info) {
  for (size_t t = 0; t < info.face_normals.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const float* n = &info.corner_normals[9 * t + 3 * k];
      const Vec3 nv{n[0], n[1], n[2]}, nf = info.face_normals[t];
      if (!(dot(nv, nf) > 0.0) || !(length(cross(nv, nf)) <= 1e-6)) return false;
    }
  return true;
}

}  // namespace

RenderScene::RenderScene(const SceneSpec& spec, std::vector<std::shared_ptr<const SurfaceMaterial>> object_materials,
                         std::vector<std::shared_ptr<const Image>> textures, std::shared_ptr<const Image> env_map)
    : spec_(spec), materials_(std::move(object_materials)), errors_(std::make_unique<EmbreeErrors>()) {
  // No "threads=" setting: with oneTBB Embree would turn it into a process-wide
  // global_control and throttle the tiles' own parallelism too.
  device_.reset(rtcNewDevice(nullptr));
  if (!device_) throw std::runtime_error("cannot create an Embree device: error " + std::to_string(rtcGetDeviceError(nullptr)));
  rtcSetDeviceErrorFunction(device_.get(), record_error, errors_.get());
  scene_.reset(rtcNewScene(device_.get()));
  double extent = 1.0;
  for (size_t i = 0; i < spec.objects.size(); ++i) {
    const ObjectSpec& o = spec.objects[i];
    GeometryInfo info;
    info.material = static_cast<int>(i);
    if (i < textures.size() && textures[i]) {
      info.texture = textures[i];
      info.texture_scale = o.texture ? o.texture->scale : 1.0;
    }
    std::vector<Vec3> v, given_normals;
    std::vector<uint32_t> idx;
    bool smooth = false;
    if (const auto* s = std::get_if<SphereObject>(&o.shape)) {
      attach_sphere(s->center, s->radius, std::move(info));
      extent = std::max(extent, length(s->center) + s->radius);
      continue;
    } else if (const auto* m = std::get_if<MeshObject>(&o.shape)) {
      ObjMesh mesh = load_obj_mesh(*m);
      v = std::move(mesh.vertices), idx = std::move(mesh.indices), given_normals = std::move(mesh.normals);
      smooth = true;
    } else if (const auto* l = std::get_if<LatheObject>(&o.shape)) {
      add_lathe(v, idx, *l);
      smooth = true;
    } else if (const auto* b = std::get_if<BoxObject>(&o.shape)) {
      add_box(v, idx, b->min, b->max);
    } else if (const auto* q = std::get_if<QuadObject>(&o.shape)) {
      add_quad(v, idx, q->corner, q->edge_u, q->edge_v);
    }
    for (const Vec3& p : v) extent = std::max(extent, length(p));
    if (smooth) {
      info.corner_normals = corner_normals(v, idx, given_normals);
    }
    attach_triangles(v, idx, std::move(info));
  }
  for (const LightSpec& ls : spec.lights) {
    lights_.emplace_back(ls, std::holds_alternative<EnvironmentLight>(ls) ? env_map : nullptr);
    GeometryInfo info;
    info.light = static_cast<int>(lights_.size() - 1);
    if (const auto* q = std::get_if<QuadLight>(&ls)) {
      std::vector<Vec3> v;
      std::vector<uint32_t> idx;
      add_quad(v, idx, q->corner, q->edge_u, q->edge_v);
      attach_triangles(v, idx, std::move(info));
    } else if (const auto* s = std::get_if<SphereLight>(&ls)) {
      attach_sphere(s->center, s->radius, std::move(info));
    }
  }
  rtcCommitScene(scene_.get());
  check("committing the scene");
  // Embree intersects in single precision: offsets scale with the scene.
  epsilon_ = 1e-5 * extent;
}

RenderScene::~RenderScene() = default;

void RenderScene::check(const char* step) const {
  std::lock_guard<std::mutex> lock(errors_->mutex);
  if (!errors_->first.empty()) throw std::runtime_error(errors_->first + " (" + step + ")");
}

unsigned RenderScene::attach_triangles(const std::vector<Vec3>& v, const std::vector<uint32_t>& idx, GeometryInfo info) {
  // Released on every path, a failed check included (the scene keeps its own reference).
  const std::unique_ptr<RTCGeometryTy, void (*)(RTCGeometry)> owned(rtcNewGeometry(device_.get(), RTC_GEOMETRY_TYPE_TRIANGLE), rtcReleaseGeometry);
  RTCGeometry g = owned.get();
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), v.size()));
  auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), idx.size() / 3));
  check("allocating triangle buffers");
  for (size_t i = 0; i < v.size(); ++i) {
    vb[3 * i] = static_cast<float>(v[i].x);
    vb[3 * i + 1] = static_cast<float>(v[i].y);
    vb[3 * i + 2] = static_cast<float>(v[i].z);
  }
  std::copy(idx.begin(), idx.end(), ib);
  // Unit geometric normals from the vertices Embree holds (counter-clockwise
  // is the front, as Embree's Ng), once here rather than at every hit.
  info.face_normals.reserve(idx.size() / 3);
  for (size_t t = 0; t + 2 < idx.size(); t += 3) {
    auto vertex = [&](uint32_t i) { return Vec3{vb[3 * i], vb[3 * i + 1], vb[3 * i + 2]}; };
    const Vec3 a = vertex(idx[t]);
    const Vec3 n = cross(vertex(idx[t + 1]) - a, vertex(idx[t + 2]) - a);
    const double l = length(n);
    info.face_normals.push_back(l > 0.0 ? (1.0 / l) * n : Vec3{0, 0, 1});  // Embree never hits a degenerate one
  }
  if (!info.corner_normals.empty() && shading_is_flat(info)) info.corner_normals.clear();  // every hit would interpolate its own face normal
  rtcCommitGeometry(g);
  const unsigned id = rtcAttachGeometry(scene_.get(), g);
  check("attaching triangles");
  triangles_ += idx.size() / 3;
  if (geometry_.size() <= id) geometry_.resize(id + 1);
  geometry_[id] = std::move(info);
  return id;
}

unsigned RenderScene::attach_sphere(const Vec3& c, double r, GeometryInfo info) {
  // Released on every path, a failed check included (the scene keeps its own reference).
  const std::unique_ptr<RTCGeometryTy, void (*)(RTCGeometry)> owned(rtcNewGeometry(device_.get(), RTC_GEOMETRY_TYPE_SPHERE_POINT), rtcReleaseGeometry);
  RTCGeometry g = owned.get();
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), 1));
  check("allocating a sphere");
  vb[0] = static_cast<float>(c.x);
  vb[1] = static_cast<float>(c.y);
  vb[2] = static_cast<float>(c.z);
  vb[3] = static_cast<float>(r);
  rtcCommitGeometry(g);
  const unsigned id = rtcAttachGeometry(scene_.get(), g);
  check("attaching a sphere");
  info.sphere = true;
  info.center = c;
  if (geometry_.size() <= id) geometry_.resize(id + 1);
  geometry_[id] = std::move(info);
  return id;
}

SurfaceHit RenderScene::intersect(const Vec3& o, const Vec3& d, double tfar) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh;
  rh.ray.org_x = static_cast<float>(o.x);
  rh.ray.org_y = static_cast<float>(o.y);
  rh.ray.org_z = static_cast<float>(o.z);
  rh.ray.dir_x = static_cast<float>(d.x);
  rh.ray.dir_y = static_cast<float>(d.y);
  rh.ray.dir_z = static_cast<float>(d.z);
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = std::isfinite(tfar) ? static_cast<float>(tfar) : std::numeric_limits<float>::infinity();
  rh.ray.mask = 0xffffffffu;
  rh.ray.flags = 0;
  rh.ray.time = 0.0f;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_.get(), &ctx, &rh);
  SurfaceHit h;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return h;
  h.hit = true;
  h.t = rh.ray.tfar;
  h.p = o + h.t * d;
  h.info = &geometry_[rh.hit.geomID];
  h.ng = h.info->sphere ? normalize(h.p - h.info->center) : h.info->face_normals[rh.hit.primID];
  h.ns = h.ng;
  if (!h.info->corner_normals.empty()) {
    const float* n = &h.info->corner_normals[9 * static_cast<size_t>(rh.hit.primID)];
    const double u = rh.hit.u, v = rh.hit.v, w = 1.0 - u - v;
    const Vec3 ns{w * n[0] + u * n[3] + v * n[6], w * n[1] + u * n[4] + v * n[7], w * n[2] + u * n[5] + v * n[8]};
    const double l2 = dot(ns, ns);
    if (l2 > 0.0) h.ns = (1.0 / std::sqrt(l2)) * ns;
  }
  // Light emitters keep their outward normal; surfaces are shaded two-sided.
  if (h.info->light < 0 && dot(h.ng, d) > 0.0) {
    h.ng = -1.0 * h.ng;
    h.ns = -1.0 * h.ns;
  }
  if (h.info->light < 0 && dot(h.ns, d) > 0.0) h.ns = h.ng;  // interpolated normal facing away: fall back
  if (h.info->texture) {
    // Planar projection along the normal's dominant axis, repeated every 1/scale.
    const Vec3 a{std::fabs(h.ng.x), std::fabs(h.ng.y), std::fabs(h.ng.z)};
    double s, t;
    if (a.z >= a.x && a.z >= a.y) s = h.p.x, t = h.p.y;
    else if (a.y >= a.x) s = h.p.x, t = h.p.z;
    else s = h.p.y, t = h.p.z;
    const Image& img = *h.info->texture;
    s *= h.info->texture_scale;
    t *= h.info->texture_scale;
    const int x = static_cast<int>((s - std::floor(s)) * img.width) % img.width;
    const int y = static_cast<int>((t - std::floor(t)) * img.height) % img.height;
    const float* px = &img.rgb[3 * (static_cast<size_t>(y) * img.width + x)];
    h.texture = {px[0], px[1], px[2]};
  }
  return h;
}

bool RenderScene::occluded(const Vec3& o, const Vec3& d, double tfar) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRay r;
  r.org_x = static_cast<float>(o.x);
  r.org_y = static_cast<float>(o.y);
  r.org_z = static_cast<float>(o.z);
  r.dir_x = static_cast<float>(d.x);
  r.dir_y = static_cast<float>(d.y);
  r.dir_z = static_cast<float>(d.z);
  r.tnear = 0.0f;
  r.tfar = std::isfinite(tfar) ? static_cast<float>(tfar) : std::numeric_limits<float>::infinity();
  r.mask = 0xffffffffu;
  r.flags = 0;
  r.time = 0.0f;
  rtcOccluded1(scene_.get(), &ctx, &r);
  return r.tfar < 0.0f;
}

}  // namespace nefbm
