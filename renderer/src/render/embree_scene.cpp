#include "tessera/renderer/render/embree_scene.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstring>
#include <iterator>
#include <limits>
#include <string>

#include "tessera/core/error.h"
#include "tessera/renderer/render/alpha.h"

namespace tessera {

namespace {

void reportEmbreeError(void*, RTCError code, const char* message) {
  if (code == RTC_ERROR_NONE) return;
  // Errors surface as a failed build/commit below; this only adds detail on stderr.
  std::fprintf(stderr, "embree: error %d: %s\n", static_cast<int>(code), message ? message : "");
}

// Quad pairing. Two consecutive triangles T1 = (x0, x1, x2) and T2 = (y0, y1, y2) of the same
// material that share one edge with consistent winding, y_m = x_k+1 and y_m+1 = x_k (indices
// mod 3), become the Embree quad (v0, v1, v2, v3) = (x_k+2, x_k, y_m+2, x_k+1): its diagonal
// v1-v3 is the shared edge, and Embree intersects it as the triangles (v0, v1, v3) = T1 rotated
// and (v2, v3, v1) = T2 rotated, i.e. the very same surface. The pairing code 3k + m builds the
// quad (it covers (a,b,c)+(a,c,d) fans, (a,b,d)+(b,c,d) splits, mirrored and rotated variants);
// at a hit, k or m is found again from the two triangles. kLone marks a triangle on its own, the
// degenerate quad (x0, x1, x2, x2) (k = 1; the second triangle is a line, never hit).
using embree_detail::kQuadsPerBlock;
using embree_detail::QuadBlock;
using embree_detail::QuadMap;
constexpr uint32_t kLone = 15;

bool distinctCorners(const glm::uvec3& t) {
  return t.x != t.y && t.y != t.z && t.z != t.x;
}

// Pairing code 3k + m of triangles a, b, or kLone if they do not form a quad.
uint32_t pairCode(const glm::uvec3& a, const glm::uvec3& b) {
  if (!distinctCorners(a) || !distinctCorners(b)) return kLone;
  for (int k = 0; k < 3; ++k) {
    for (int m = 0; m < 3; ++m) {
      if (a[k] == b[(m + 1) % 3] && a[(k + 1) % 3] == b[m]) {
        // Same opposite corner: b is a reversed copy of a, not the other half of a quad.
        return a[(k + 2) % 3] != b[(m + 2) % 3] ? uint32_t(3 * k + m) : kLone;
      }
    }
  }
  return kLone;
}

// Walks a shape's triangles front to back, pairing greedily: emit(first triangle, code) per quad.
template <class Emit>
void forEachQuad(const Shape& shape, Emit&& emit) {
  const std::vector<glm::uvec3>& tris = shape.mesh.triangles;
  const std::vector<int>& material = shape.triangleMaterial;
  for (std::size_t i = 0; i < tris.size();) {
    uint32_t code = kLone;
    if (i + 1 < tris.size() && (i + 1 >= material.size() || material[i] == material[i + 1])) {
      code = pairCode(tris[i], tris[i + 1]);
    }
    emit(i, code);
    i += code == kLone ? 1 : 2;
  }
}

// The Embree quad of a pairing code (see above).
glm::uvec4 quadCorners(const std::vector<glm::uvec3>& tris, std::size_t first, uint32_t code) {
  const glm::uvec3& a = tris[first];
  if (code == kLone) return {a.x, a.y, a.z, a.z};
  const int k = int(code / 3), m = int(code % 3);
  return {a[(k + 2) % 3], a[k], tris[first + 1][(m + 2) % 3], a[(k + 1) % 3]};
}

// Appends the next quad (its first triangle, lone or not) to the map's blocks.
void addToMap(QuadMap& map, std::size_t first, bool lone) {
  const std::size_t j = map.quads++ % kQuadsPerBlock;
  if (j == 0) map.blocks.push_back(QuadBlock{uint32_t(first)});
  if (lone) map.blocks.back().lone |= 1u << j;
}

// Embree reads the scene's own vertex array (shared buffer, no copy): the Scene outlives this
// object and the builder keeps one spare vertex of capacity, since Embree may load 16 bytes at
// the last vertex.
void setVertices(RTCGeometry geom, const TriangleMesh& mesh) {
  if (mesh.positions.capacity() > mesh.positions.size()) {
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                               mesh.positions.data(), 0, sizeof(glm::vec3), mesh.positions.size());
  } else {  // no padding: copy into a buffer Embree pads itself
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), mesh.positions.size()));
    std::memcpy(vertices, mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3));
  }
}

// The intersection and occlusion filter of shapes with masked or blended materials: rejects
// (valid = 0) the hits that do not exist (render/alpha.h). Such shapes are triangle geometries,
// so Embree's (primID, u, v) are the triangle and its barycentrics; the user data is the Scene.
void alphaFilter(const RTCFilterFunctionNArguments* args) {
  const Scene& scene = *static_cast<const Scene*>(args->geometryUserPtr);
  const unsigned n = args->N;
  for (unsigned i = 0; i < n; ++i) {
    if (args->valid[i] != -1) continue;
    RTCRayN* r = args->ray;
    RTCHitN* h = args->hit;
    const glm::vec3 origin(RTCRayN_org_x(r, n, i), RTCRayN_org_y(r, n, i), RTCRayN_org_z(r, n, i));
    const glm::vec3 dir(RTCRayN_dir_x(r, n, i), RTCRayN_dir_y(r, n, i), RTCRayN_dir_z(r, n, i));
    const glm::vec2 b(RTCHitN_u(h, n, i), RTCHitN_v(h, n, i));
    if (!hitExists(scene, int(RTCHitN_geomID(h, n, i)), int(RTCHitN_primID(h, n, i)), b, origin,
                   dir)) {
      args->valid[i] = 0;
    }
  }
}

// Attaches one shape as geometry `id` and returns its quad map (no triangles: a triangle
// geometry). Quads when the shape has at least minQuadShapeTriangles triangles and at least
// half of them pair up: each lone triangle costs a degenerate quad (a second, wasted triangle
// test), so mostly unpaired shapes stay triangles (shared index buffer). Small shapes stay
// triangles too: there the BVH is a few nodes either way and mapping each hit back to its
// triangle costs more than the smaller BVH saves (docs/BENCHMARKS.md has both sides' figures).
// `alphaScene`: non-null for a shape with masked or blended materials, which stays a triangle
// geometry and gets the alpha filters.
QuadMap attachShape(RTCDevice device, RTCScene scene, const Shape& shape, unsigned id,
                    std::size_t minQuadShapeTriangles, const Scene* alphaScene) {
  const std::vector<glm::uvec3>& tris = shape.mesh.triangles;
  std::size_t quads = 0;
  if (tris.size() >= minQuadShapeTriangles && !alphaScene) {
    forEachQuad(shape, [&](std::size_t, uint32_t) { ++quads; });
  }
  const std::size_t paired = quads > 0 ? 2 * (tris.size() - quads) : 0;
  const bool useQuads = quads > 0 && 2 * paired >= tris.size() &&
                        tris.size() <= std::size_t(std::numeric_limits<int>::max());
  RTCGeometry geom =
      rtcNewGeometry(device, useQuads ? RTC_GEOMETRY_TYPE_QUAD : RTC_GEOMETRY_TYPE_TRIANGLE);
  setVertices(geom, shape.mesh);
  QuadMap map;
  if (useQuads) {
    // Index buffer owned by Embree (lives as long as the geometry); blocks only if some
    // triangle is alone (otherwise quad q is triangles 2q, 2q+1).
    auto* index = static_cast<glm::uvec4*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4, sizeof(glm::uvec4), quads));
    map.triangles = tris.data();
    if (paired < tris.size()) map.blocks.reserve((quads + kQuadsPerBlock - 1) / kQuadsPerBlock);
    forEachQuad(shape, [&](std::size_t first, uint32_t code) {
      index[map.quads] = quadCorners(tris, first, code);
      if (paired < tris.size()) {
        addToMap(map, first, code == kLone);
      } else {
        ++map.quads;
      }
    });
  } else {
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, tris.data(), 0,
                               sizeof(glm::uvec3), tris.size());
  }
  if (alphaScene) {
    rtcSetGeometryUserData(geom, const_cast<Scene*>(alphaScene));
    rtcSetGeometryIntersectFilterFunction(geom, alphaFilter);
    rtcSetGeometryOccludedFilterFunction(geom, alphaFilter);
  }
  rtcCommitGeometry(geom);
  rtcAttachGeometryByID(scene, geom, id);
  rtcReleaseGeometry(geom);
  return map;
}

}  // namespace

EmbreeScene::EmbreeScene(const Scene& scene, int threads, std::size_t minQuadShapeTriangles,
                         const std::string& deviceConfig) {
  std::string config = threads > 0 ? "threads=" + std::to_string(threads) : "";
  if (!deviceConfig.empty()) config += (config.empty() ? "" : ",") + deviceConfig;
  device_ = rtcNewDevice(config.c_str());
  if (!device_) throw std::runtime_error("cannot create the Embree device");
  rtcSetDeviceErrorFunction(device_, reportEmbreeError, nullptr);
  scene_ = rtcNewScene(device_);
  // BVH policy: a high-quality BVH (fastest traversal) up to kLargeSceneTriangles; above, a
  // compact BVH of medium build quality (bench_displacement: ~90 instead of ~175 bytes per
  // triangle all included, and a 3-4x faster build). Robust traversal always: no leaks on
  // exact shared edges, so watertight meshes stay watertight.
  std::size_t triangles = 0;
  for (const auto& shape : scene.shapes) triangles += shape.mesh.triangles.size();
  const bool large = triangles > kLargeSceneTriangles;
  rtcSetSceneBuildQuality(scene_, large ? RTC_BUILD_QUALITY_MEDIUM : RTC_BUILD_QUALITY_HIGH);
  rtcSetSceneFlags(scene_,
                   large ? RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_COMPACT : RTC_SCENE_FLAG_ROBUST);
  // Geometries: quads where triangles pair up, with the map back to the original triangles.
  quadMaps_.reserve(scene.shapes.size());
  firstInstanceID_ = static_cast<unsigned>(scene.shapes.size());
  for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
    if (!scene.shapes[i].instances.empty()) {
      attachInstances(scene.shapes[i], static_cast<int>(i), minQuadShapeTriangles, large);
      continue;
    }
    const Scene* alpha = shapeHasAlpha(scene, scene.shapes[i]) ? &scene : nullptr;
    quadMaps_.push_back(attachShape(device_, scene_, scene.shapes[i], static_cast<unsigned>(i),
                                    minQuadShapeTriangles, alpha));
  }
  rtcCommitScene(scene_);
  if (rtcGetDeviceError(device_) != RTC_ERROR_NONE) {
    throw std::runtime_error("Embree failed to build the scene");
  }
}

// An instanced shape: its mesh as geometry 0 of a scene of its own (quads or triangles, as any
// shape, the same BVH policy), then one instance geometry per placement in the top-level scene.
// Embree commits the instanced scene before its instances (its documented order).
void EmbreeScene::attachInstances(const Shape& shape, int index, std::size_t minQuadShapeTriangles,
                                  bool large) {
  RTCScene prototype = rtcNewScene(device_);
  prototypes_.push_back(prototype);
  rtcSetSceneBuildQuality(prototype, large ? RTC_BUILD_QUALITY_MEDIUM : RTC_BUILD_QUALITY_HIGH);
  rtcSetSceneFlags(prototype,
                   large ? RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_COMPACT : RTC_SCENE_FLAG_ROBUST);
  quadMaps_.push_back(attachShape(device_, prototype, shape, 0, minQuadShapeTriangles, nullptr));
  rtcCommitScene(prototype);
  for (std::size_t i = 0; i < shape.instances.size(); ++i) {
    RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(geom, prototype);
    // glm stores matrices column by column: Embree's 4x4 column-major layout.
    rtcSetGeometryTransform(geom, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR,
                            &shape.instances[i].objectToWorld[0][0]);
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(scene_, geom,
                          firstInstanceID_ + static_cast<unsigned>(instances_.size()));
    rtcReleaseGeometry(geom);
    instances_.push_back(InstanceOf{index, static_cast<int>(i)});
  }
}

EmbreeScene::~EmbreeScene() {
  if (scene_) rtcReleaseScene(scene_);
  for (RTCScene prototype : prototypes_) rtcReleaseScene(prototype);
  if (device_) rtcReleaseDevice(device_);
}

// Original triangle and barycentrics of a hit on quad `primID`. Its first triangle comes after
// two per earlier quad, one per lone triangle (counted per block). Embree reports (u, v) of the
// quad's parametrisation: on its first triangle (v0, v1, v3) the point is (1-u-v) v0 + u v1 +
// v v3, weights (u, v, 1-u-v) on T1's (x_k, x_k+1, x_k+2); on the second, (v2, v3, v1), it
// reports u = 1-u', v = 1-v' for that triangle's own (u', v'), weights (1-u, 1-v, u+v-1) on T2's
// (y_m, y_m+1, y_m+2). The first is hit iff u + v <= 1 (both on the shared diagonal).
void embree_detail::quadHitToTriangle(const QuadMap& map, unsigned primID, float u, float v,
                                      RayHit& hit) {
  uint32_t first = 2 * primID;
  bool lone = false;
  if (!map.blocks.empty()) {
    const QuadBlock& block = map.blocks[primID / kQuadsPerBlock];
    const unsigned j = primID % kQuadsPerBlock;
    const uint32_t before = block.lone & ((1u << j) - 1u);  // lone triangles before quad j
    first = block.firstTriangle + 2 * j;
    if (before) first -= uint32_t(std::popcount(before));  // (a libgcc call: skip it if 0)
    lone = (block.lone >> j) & 1u;
  }
  // The hit triangle and the rotation k (or m) from the triangles themselves, which the caller
  // reads next anyway: x_k+2 (y_m+2) is the corner c not on the partner triangle, k = c + 1.
  // Branch-free: which half is hit is a coin flip for the branch predictor.
  const bool second = !lone && u + v > 1.0f;
  const glm::uvec3 t = map.triangles[first + second];
  const glm::uvec3 partner = map.triangles[first + (lone ? 0 : !second)];
  const auto outside = [&](uint32_t x) {
    return x != partner.x && x != partner.y && x != partner.z;
  };
  const unsigned c = lone ? 0u : unsigned(outside(t.y)) + 2u * unsigned(outside(t.z));
  // Corner i has weight s[(i - k) % 3] = s[(i + 2 - c) % 3]; a lone triangle is k = 1 (c = 0).
  const float w = 1.0f - u - v;
  const float s[3] = {second ? 1.0f - u : u, second ? 1.0f - v : v, second ? -w : w};
  hit.triangle = int(first + uint32_t(second));
  hit.b1 = std::clamp(s[(3 - c) % 3], 0.0f, 1.0f);
  hit.b2 = std::clamp(s[(4 - c) % 3], 0.0f, 1.0f);
}

bool EmbreeScene::intersect(const Ray& ray, RayHit& hit) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = ray.origin.x;
  rh.ray.org_y = ray.origin.y;
  rh.ray.org_z = ray.origin.z;
  rh.ray.dir_x = ray.direction.x;
  rh.ray.dir_y = ray.direction.y;
  rh.ray.dir_z = ray.direction.z;
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = ray.tMax;
  rh.ray.time = 0.0f;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  resolveHit(rh.hit.instID[0], rh.hit.geomID, rh.hit.primID, rh.hit.u, rh.hit.v, rh.ray.tfar, hit);
  return true;
}

bool EmbreeScene::occluded(const glm::vec3& origin, const glm::vec3& direction, float tMax) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay r;
  r.org_x = origin.x;
  r.org_y = origin.y;
  r.org_z = origin.z;
  r.dir_x = direction.x;
  r.dir_y = direction.y;
  r.dir_z = direction.z;
  r.tnear = 0.0f;
  r.tfar = tMax;
  r.time = 0.0f;
  r.mask = 0xFFFFFFFFu;
  r.id = 0;
  r.flags = 0;
  rtcOccluded1(scene_, &context, &r);
  return r.tfar < 0.0f;  // Embree sets tfar to -inf on a hit
}

namespace {

RTCIntersectContext packetContext(bool coherent) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags =
      coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  return context;
}

// RayHitLanes16 must be RTCRayHit16 field for field.
#define TESSERA_SAME_LANES(ours, theirs)                                          \
  static_assert(offsetof(RayHitLanes16, ours) == offsetof(RTCRayHit16, theirs) && \
                sizeof(RayHitLanes16::ours) == sizeof(RTCRayHit16::theirs))
TESSERA_SAME_LANES(org_x, ray.org_x);
TESSERA_SAME_LANES(org_y, ray.org_y);
TESSERA_SAME_LANES(org_z, ray.org_z);
TESSERA_SAME_LANES(tnear, ray.tnear);
TESSERA_SAME_LANES(dir_x, ray.dir_x);
TESSERA_SAME_LANES(dir_y, ray.dir_y);
TESSERA_SAME_LANES(dir_z, ray.dir_z);
TESSERA_SAME_LANES(time, ray.time);
TESSERA_SAME_LANES(tfar, ray.tfar);
TESSERA_SAME_LANES(mask, ray.mask);
TESSERA_SAME_LANES(id, ray.id);
TESSERA_SAME_LANES(flags, ray.flags);
TESSERA_SAME_LANES(Ng_x, hit.Ng_x);
TESSERA_SAME_LANES(Ng_y, hit.Ng_y);
TESSERA_SAME_LANES(Ng_z, hit.Ng_z);
TESSERA_SAME_LANES(u, hit.u);
TESSERA_SAME_LANES(v, hit.v);
TESSERA_SAME_LANES(primID, hit.primID);
TESSERA_SAME_LANES(geomID, hit.geomID);
TESSERA_SAME_LANES(instID, hit.instID);
#undef TESSERA_SAME_LANES
static_assert(EmbreeScene::kNoInstanceID == RTC_INVALID_GEOMETRY_ID);
static_assert(sizeof(RayHitLanes16) == sizeof(RTCRayHit16) &&
              alignof(RayHitLanes16) == alignof(RTCRayHit16));

// The packet as Embree's types (the layouts are checked equal above).
RTCRayHit16& embreeRayHit(RayHitLanes16& lanes) {
  return *reinterpret_cast<RTCRayHit16*>(&lanes);
}
RTCRay16& embreeRay(RayHitLanes16& lanes) {
  return *reinterpret_cast<RTCRay16*>(&lanes);
}

}  // namespace

RayPacket::RayPacket() {
  RayHitLanes16& r = rays_;
  std::fill(std::begin(r.tnear), std::end(r.tnear), 0.0f);
  std::fill(std::begin(r.time), std::end(r.time), 0.0f);
  std::fill(std::begin(r.mask), std::end(r.mask), 0xFFFFFFFFu);
  std::fill(std::begin(r.id), std::end(r.id), 0u);
  std::fill(std::begin(r.flags), std::end(r.flags), 0u);
  for (int i = 0; i < kSize; ++i) set(i, Ray{});
  std::fill(std::begin(r.instID), std::end(r.instID), RTC_INVALID_GEOMETRY_ID);
}

// Lanes past count go to Embree as inactive rays (tfar < tnear; their origin and direction stay
// finite). The valid mask alone is not enough: on CPUs without 16-wide vectors (no AVX-512)
// Embree splits the packet into narrower ones or streams that check every lane's ray (Debian's
// build asserts it is well-formed: it aborted on uninitialised lanes) and take tfar < tnear
// as "off".
void RayPacket::closeLanes(int count) {
  for (int i = count; i < kSize; ++i) rays_.tfar[i] = -std::numeric_limits<float>::infinity();
}

void EmbreeScene::intersectPacket(RayPacket& packet, int count, bool coherent, RayHit* hits,
                                  bool* found) const {
  if (count <= 0) return;
  RTCIntersectContext context = packetContext(coherent);
  alignas(64) int valid[kPacketSize];
  for (int i = 0; i < kPacketSize; ++i) valid[i] = i < count ? -1 : 0;
  packet.closeLanes(count);
  RTCRayHit16& rh = embreeRayHit(packet.rays_);
  std::fill(std::begin(rh.hit.geomID), std::end(rh.hit.geomID), RTC_INVALID_GEOMETRY_ID);
  rtcIntersect16(valid, scene_, &context, &rh);
  for (int i = 0; i < count; ++i) {
    found[i] = rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
    if (found[i]) {
      resolveHit(rh.hit.instID[0][i], rh.hit.geomID[i], rh.hit.primID[i], rh.hit.u[i], rh.hit.v[i],
                 rh.ray.tfar[i], hits[i]);
    }
  }
}

void EmbreeScene::occludedPacket(RayPacket& packet, int count, bool coherent, bool* blocked) const {
  if (count <= 0) return;
  RTCIntersectContext context = packetContext(coherent);
  alignas(64) int valid[kPacketSize];
  for (int i = 0; i < kPacketSize; ++i) valid[i] = i < count ? -1 : 0;
  packet.closeLanes(count);
  RTCRay16& r = embreeRay(packet.rays_);
  rtcOccluded16(valid, scene_, &context, &r);
  for (int i = 0; i < count; ++i) blocked[i] = r.tfar[i] < 0.0f;  // Embree: -inf when hit
}

void EmbreeScene::intersectPacket(const Ray* rays, int count, bool coherent, RayHit* hits,
                                  bool* found) const {
  RayPacket packet;
  for (int i = 0; i < count; ++i) packet.set(i, rays[i]);
  intersectPacket(packet, count, coherent, hits, found);
}

void EmbreeScene::occludedPacket(const Ray* rays, int count, bool coherent, bool* blocked) const {
  RayPacket packet;
  for (int i = 0; i < count; ++i) packet.set(i, rays[i]);
  occludedPacket(packet, count, coherent, blocked);
}

}  // namespace tessera
