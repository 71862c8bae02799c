// The Embree 3 device and scene: one geometry per shape (geometry ID = shape index); an
// instanced shape is one Embree scene of its mesh and one instance geometry per placement (IDs
// after the shapes'). Shapes whose
// triangles come mostly in consecutive quad halves are given to Embree as quads (a smaller BVH,
// built faster); hits are still reported per original triangle. Embree and the quad maps read
// the Scene's arrays in place: the Scene must outlive this object, unchanged.
// Embree's own header stays in embree_scene.cpp: this one only forward-declares its handles, so
// the integrator and shading compile without <embree3/rtcore.h>.
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "tessera/renderer/render/ray.h"
#include "tessera/renderer/scene/scene.h"

struct RTCDeviceTy;
struct RTCSceneTy;

namespace tessera {

// Scenes with more triangles than this get a compact, medium-quality BVH (see embree_scene.cpp).
constexpr std::size_t kLargeSceneTriangles = 1'000'000;
// Shapes with fewer triangles stay triangle geometries (quads only pay off on big meshes).
constexpr std::size_t kMinQuadShapeTriangles = 16'384;

namespace embree_detail {

// Where the original triangles of a shape's Embree quads are (see embree_scene.cpp).
// triangles == nullptr: the shape is a triangle geometry. No blocks: quad q is the triangles
// 2q, 2q+1. Else per block of 32 quads (8 bytes) the first triangle of its first quad and which
// of its quads are lone triangles (degenerate quads).
struct QuadBlock {
  uint32_t firstTriangle = 0;
  uint32_t lone = 0;  // bit j: quad j of the block is a lone triangle
};
constexpr std::size_t kQuadsPerBlock = 32;

struct QuadMap {
  const glm::uvec3* triangles = nullptr;  // the shape's own (Scene-owned) index buffer
  std::vector<QuadBlock> blocks;
  std::size_t quads = 0;
};

// Original triangle and barycentrics of a hit (u, v) on quad `primID` (embree_scene.cpp).
void quadHitToTriangle(const QuadMap& map, unsigned primID, float u, float v, RayHit& hit);

}  // namespace embree_detail

// Embree's 16-wide ray-and-hit layout (RTCRayHit16: structure of arrays), mirrored so that this
// header needs no Embree include; embree_scene.cpp checks every offset against Embree's own.
struct alignas(64) RayHitLanes16 {
  float org_x[16], org_y[16], org_z[16], tnear[16];
  float dir_x[16], dir_y[16], dir_z[16], time[16];
  float tfar[16];
  unsigned mask[16], id[16], flags[16];
  float Ng_x[16], Ng_y[16], Ng_z[16];
  float u[16], v[16];
  unsigned primID[16], geomID[16], instID[16];
};

// Up to 16 rays in Embree's packet layout (structure of arrays), filled lane by lane and kept
// by the caller from one packet to the next: the fields every ray shares (tnear, time, mask,
// id, flags) are written once, at construction, not for every packet.
class RayPacket {
 public:
  static constexpr int kSize = 16;
  RayPacket();
  void set(int lane, const Ray& r) { set(lane, r.origin, r.direction, r.tMax); }
  void set(int lane, const glm::vec3& origin, const glm::vec3& direction, float tMax) {
    rays_.org_x[lane] = origin.x;
    rays_.org_y[lane] = origin.y;
    rays_.org_z[lane] = origin.z;
    rays_.dir_x[lane] = direction.x;
    rays_.dir_y[lane] = direction.y;
    rays_.dir_z[lane] = direction.z;
    rays_.tfar[lane] = tMax;
  }

 private:
  friend class EmbreeScene;
  // Lanes from `count` on become inactive rays (see embree_scene.cpp).
  void closeLanes(int count);
  RayHitLanes16 rays_;
};

class EmbreeScene {
 public:
  // threads: 0 = all cores (Embree shares TBB's arena with the renderer).
  // minQuadShapeTriangles: smallest shape given to Embree as quads (tests lower it).
  // deviceConfig: further Embree device options, e.g. "isa=avx2" (tests run Embree's narrower
  // kernels with it, whatever this CPU has).
  EmbreeScene(const Scene& scene, int threads,
              std::size_t minQuadShapeTriangles = kMinQuadShapeTriangles,
              const std::string& deviceConfig = "");
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  bool intersect(const Ray& ray, RayHit& hit) const;
  bool occluded(const glm::vec3& origin, const glm::vec3& direction, float tMax) const;

  // count <= kPacketSize rays traced as one Embree packet: found[i] / hits[i] as intersect()
  // gives them, blocked[i] as occluded() does, up to rounding in the last bits. `coherent`
  // hints Embree that the rays share origin and direction (camera rays of one pixel).
  static constexpr int kPacketSize = RayPacket::kSize;
  void intersectPacket(const Ray* rays, int count, bool coherent, RayHit* hits, bool* found) const;
  void occludedPacket(const Ray* rays, int count, bool coherent, bool* blocked) const;
  // The same for rays already in a packet (lanes 0..count-1); Embree overwrites their tfar.
  void intersectPacket(RayPacket& packet, int count, bool coherent, RayHit* hits,
                       bool* found) const;
  void occludedPacket(RayPacket& packet, int count, bool coherent, bool* blocked) const;

  // Number of Embree quads of a shape (paired triangles + lone ones), 0 if it is a triangle
  // geometry. For tests and statistics.
  std::size_t quadCount(std::size_t shape) const { return quadMaps_[shape].quads; }
  // Number of Embree instance geometries (placements of instanced shapes).
  std::size_t instanceCount() const { return instances_.size(); }
  // Embree's instance ID of a hit outside any instance (RTC_INVALID_GEOMETRY_ID).
  static constexpr unsigned kNoInstanceID = ~0u;

 private:
  RTCDeviceTy* device_ = nullptr;
  RTCSceneTy* scene_ = nullptr;
  // Per shape: Embree quad -> original triangles (no triangles: given to Embree as triangles).
  std::vector<embree_detail::QuadMap> quadMaps_;
  // Instanced shapes: one Embree scene per shape's mesh, and per instance geometry (ID
  // firstInstanceID_ + i) its shape and placement.
  struct InstanceOf {
    int shape = -1, instance = -1;
  };
  std::vector<RTCSceneTy*> prototypes_;
  std::vector<InstanceOf> instances_;
  unsigned firstInstanceID_ = 0;

  void attachInstances(const Shape& shape, int index, std::size_t minQuadShapeTriangles,
                       bool large);

  // Embree's (instance, geometry, primitive, u, v) -> our shape, instance, triangle and
  // barycentrics. Inline for triangle geometries (every hit goes through it).
  void resolveHit(unsigned instID, unsigned geomID, unsigned primID, float u, float v, float t,
                  RayHit& hit) const {
    hit.t = t;
    hit.shape = static_cast<int>(geomID);
    hit.instance = -1;
    if (instID != kNoInstanceID) [[unlikely]] {
      const InstanceOf& of = instances_[instID - firstInstanceID_];
      hit.shape = of.shape;
      hit.instance = of.instance;
    }
    const embree_detail::QuadMap& quads = quadMaps_[hit.shape];
    if (!quads.triangles) {
      hit.triangle = static_cast<int>(primID);
      hit.b1 = u;
      hit.b2 = v;
    } else {
      embree_detail::quadHitToTriangle(quads, primID, u, v, hit);
    }
  }
};

}  // namespace tessera
