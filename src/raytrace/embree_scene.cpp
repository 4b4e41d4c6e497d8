// EmbreeScene: device and scene setup, single rays and packets of shadow rays.
#include "raytrace/embree_scene.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <mutex>
#include <string>

#include "core/error.h"

namespace penumbra::raytrace {

struct EmbreeScene::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  Bounds3 bounds;
  size_t triangles = 0;
  std::vector<int> geometryToMesh;  // Embree geometry id -> mesh index
  // Copies of what shadingNormal() and surfacePoint() need, per mesh.
  std::vector<std::vector<glm::vec3>> positions, normals;
  std::vector<std::vector<uint32_t>> indices;
  std::vector<char> doubleSided;  // per mesh: Mesh::doubleSided
  std::once_flag occludersBuilt;
  std::unique_ptr<OccluderBvh> occluders;

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

namespace {

void checkDevice(RTCDevice device, const char* what) {
  RTCError e = rtcGetDeviceError(device);
  PENUMBRA_CHECK(e == RTC_ERROR_NONE, std::string("Embree failed: ") + what + " (error " + std::to_string(e) + ")");
}

}  // namespace

EmbreeScene::EmbreeScene(const scene::Scene& scene) : EmbreeScene(scene.meshes) {}

EmbreeScene::EmbreeScene(const std::vector<scene::Mesh>& meshes) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.device = rtcNewDevice(nullptr);
  PENUMBRA_CHECK(m.device != nullptr, "rtcNewDevice failed");
  m.scene = rtcNewScene(m.device);
  rtcSetSceneFlags(m.scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(m.scene, RTC_BUILD_QUALITY_HIGH);
  m.positions.resize(meshes.size());
  m.normals.resize(meshes.size());
  m.indices.resize(meshes.size());
  m.doubleSided.resize(meshes.size());
  for (size_t mi = 0; mi < meshes.size(); ++mi) {
    const scene::Mesh& mesh = meshes[mi];
    m.doubleSided[mi] = mesh.doubleSided;
    for (const glm::vec3& p : mesh.positions) m.bounds.extend(p);
    if (mesh.triangleCount() == 0) continue;
    for (uint32_t i : mesh.indices) PENUMBRA_CHECK(i < mesh.positions.size(), "mesh index out of range");
    RTCGeometry geom = rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), mesh.positions.size()));
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
      v[3 * i] = mesh.positions[i].x;
      v[3 * i + 1] = mesh.positions[i].y;
      v[3 * i + 2] = mesh.positions[i].z;
    }
    auto* idx = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                               3 * sizeof(uint32_t), mesh.triangleCount()));
    std::copy(mesh.indices.begin(), mesh.indices.begin() + 3 * mesh.triangleCount(), idx);
    rtcCommitGeometry(geom);
    unsigned id = rtcAttachGeometry(m.scene, geom);
    rtcReleaseGeometry(geom);
    if (m.geometryToMesh.size() <= id) m.geometryToMesh.resize(id + 1, -1);
    m.geometryToMesh[id] = static_cast<int>(mi);
    m.triangles += mesh.triangleCount();
    m.positions[mi] = mesh.positions;
    m.indices[mi] = mesh.indices;
    if (mesh.normals.size() == mesh.positions.size()) m.normals[mi] = mesh.normals;
  }
  rtcCommitScene(m.scene);
  checkDevice(m.device, "building the scene");
}

EmbreeScene::~EmbreeScene() = default;
EmbreeScene::EmbreeScene(EmbreeScene&&) noexcept = default;
EmbreeScene& EmbreeScene::operator=(EmbreeScene&&) noexcept = default;

const Bounds3& EmbreeScene::bounds() const { return impl_->bounds; }

const OccluderBvh& EmbreeScene::occluders() const {
  Impl& m = *impl_;
  std::call_once(m.occludersBuilt, [&m] {
    std::vector<OccluderBvh::Triangle> tris;
    tris.reserve(m.triangles);
    for (size_t mi = 0; mi < m.positions.size(); ++mi)
      for (size_t t = 0; t + 2 < m.indices[mi].size(); t += 3)
        tris.push_back({{m.positions[mi][m.indices[mi][t]], m.positions[mi][m.indices[mi][t + 1]],
                         m.positions[mi][m.indices[mi][t + 2]]}});
    m.occluders = std::make_unique<OccluderBvh>(std::move(tris));
  });
  return *m.occluders;
}
size_t EmbreeScene::triangleCount() const { return impl_->triangles; }

bool EmbreeScene::intersect(const glm::vec3& o, const glm::vec3& d, float tnear, float tfar, Hit& hit) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray.org_x = o.x; rh.ray.org_y = o.y; rh.ray.org_z = o.z;
  rh.ray.dir_x = d.x; rh.ray.dir_y = d.y; rh.ray.dir_z = d.z;
  rh.ray.tnear = tnear;
  rh.ray.tfar = tfar;
  rh.ray.mask = 0xffffffffu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  hit.t = rh.ray.tfar;
  glm::vec3 ng(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
  float len = glm::length(ng);
  hit.geometricNormal = len > 0.0f ? ng / len : glm::vec3(0.0f, 1.0f, 0.0f);
  hit.barycentric = {rh.hit.u, rh.hit.v};
  hit.mesh = impl_->geometryToMesh[rh.hit.geomID];
  hit.triangle = static_cast<int>(rh.hit.primID);
  return true;
}

bool EmbreeScene::intersectSeen(const glm::vec3& o, const glm::vec3& d, float tnear, float tfar, Hit& hit) const {
  for (int passed = 0; passed <= kMaxBackFacesPassed; ++passed) {
    if (!intersect(o, d, tnear, tfar, hit)) return false;
    if (hit.mesh < 0 || impl_->doubleSided[hit.mesh]) return true;
    // The front is the counter-clockwise side, where the right-hand geometric normal points.
    if (glm::dot(hit.geometricNormal, d) <= 0.0f) return true;
    tnear = nextFloatUp(hit.t);  // a back face of a single-sided mesh: go on beyond it
  }
  return false;
}

glm::vec3 EmbreeScene::shadingNormal(const Hit& hit) const {
  if (hit.mesh < 0) return hit.geometricNormal;
  const auto& normals = impl_->normals[hit.mesh];
  if (normals.empty()) return hit.geometricNormal;
  const auto& idx = impl_->indices[hit.mesh];
  size_t t = 3 * static_cast<size_t>(hit.triangle);
  glm::vec3 n = (1.0f - hit.barycentric.x - hit.barycentric.y) * normals[idx[t]] +
                hit.barycentric.x * normals[idx[t + 1]] + hit.barycentric.y * normals[idx[t + 2]];
  float len = glm::length(n);
  return len > 0.0f && std::isfinite(len) ? n / len : hit.geometricNormal;
}

void EmbreeScene::triangle(int mesh, int tri, glm::vec3& v0, glm::vec3& v1, glm::vec3& v2) const {
  const auto& p = impl_->positions[mesh];
  const auto& idx = impl_->indices[mesh];
  size_t t = 3 * static_cast<size_t>(tri);
  v0 = p[idx[t]];
  v1 = p[idx[t + 1]];
  v2 = p[idx[t + 2]];
}

SurfacePoint EmbreeScene::surfacePoint(const Hit& hit, const glm::dvec3& origin, const glm::dvec3& dir) const {
  glm::vec3 v0, v1, v2;
  triangle(hit.mesh, hit.triangle, v0, v1, v2);
  if (auto c = crossTrianglePlane(v0, v1, v2, origin, dir)) return pointOnTriangle(v0, v1, v2, c->b);
  SurfacePoint sp;
  sp.p = glm::vec3(origin + static_cast<double>(hit.t) * dir);
  sp.error = conservativeError(sp.p);
  return sp;
}

bool EmbreeScene::occluded(const glm::vec3& o, const glm::vec3& target) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  glm::vec3 d = target - o;
  RTCRay ray{};
  ray.org_x = o.x; ray.org_y = o.y; ray.org_z = o.z;
  ray.dir_x = d.x; ray.dir_y = d.y; ray.dir_z = d.z;
  ray.tnear = 0.0f;
  ray.tfar = kSegmentEnd;  // the direction spans the whole segment: t = 1 at the target
  ray.mask = 0xffffffffu;
  rtcOccluded1(impl_->scene, &context, &ray);
  return ray.tfar < 0.0f;  // Embree sets tfar to -inf on a hit
}

void EmbreeScene::occluded(const glm::vec3& o, std::span<const glm::vec3> targets, std::span<uint8_t> out) const {
  PENUMBRA_CHECK(out.size() >= targets.size(), "occluded: output too small");
  // Packets of 8 while at least kMinPacketRays rays are left, the last 1 or 2 rays one by one:
  // a packet with 1 to 3 lanes in use costs 2-2.5 single rays (measured on raytrace_bench's
  // scene, 38 and 622k triangles). Embree's default (incoherent) packet traversal beat
  // RTC_INTERSECT_CONTEXT_FLAG_COHERENT there by 15-35%, even for 8 rays from one origin to
  // neighbouring cells.
  constexpr size_t kMinPacketRays = 3;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  // What every ray of every packet shares is set once; per packet only the directions, the
  // lanes in use and tfar (which Embree sets to -inf on a hit) change.
  alignas(64) RTCRay8 packet;
  alignas(32) int valid[8];
  for (int k = 0; k < 8; ++k) {
    packet.org_x[k] = o.x; packet.org_y[k] = o.y; packet.org_z[k] = o.z;
    packet.dir_x[k] = 0.0f; packet.dir_y[k] = 1.0f; packet.dir_z[k] = 0.0f;
    packet.tnear[k] = 0.0f;
    packet.time[k] = 0.0f;
    packet.mask[k] = 0xffffffffu;
    packet.id[k] = 0;
    packet.flags[k] = 0;
  }
  size_t base = 0;
  for (; base + kMinPacketRays <= targets.size(); base += 8) {
    const int lanes = static_cast<int>(std::min<size_t>(8, targets.size() - base));
    for (int k = 0; k < 8; ++k) {
      valid[k] = k < lanes ? -1 : 0;
      packet.tfar[k] = kSegmentEnd;  // the direction spans the whole segment: t = 1 at the target
    }
    for (int k = 0; k < lanes; ++k) {
      const glm::vec3 d = targets[base + k] - o;
      packet.dir_x[k] = d.x; packet.dir_y[k] = d.y; packet.dir_z[k] = d.z;
    }
    rtcOccluded8(valid, impl_->scene, &context, &packet);
    for (int k = 0; k < lanes; ++k) out[base + k] = packet.tfar[k] < 0.0f ? 1 : 0;
  }
  for (; base < targets.size(); ++base) out[base] = occluded(o, targets[base]) ? 1 : 0;
}

}  // namespace penumbra::raytrace
