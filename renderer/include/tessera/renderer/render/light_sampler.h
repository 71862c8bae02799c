// All the scene's lights behind one interface for next-event estimation: the declared lights
// (scene/light_types.h: point, spot, directional, environment) and every emissive triangle
// (Scene::emitters, area lights). A light is chosen with probability proportional to an
// estimate of its power. Each kind's record and sampling are in render/lights.h.
#pragma once

#include <glm/glm.hpp>

#include <memory>
#include <vector>

#include "tessera/renderer/render/distribution.h"
#include "tessera/renderer/render/environment_light.h"
#include "tessera/renderer/render/lights.h"
#include "tessera/renderer/render/sampler.h"
#include "tessera/renderer/scene/scene.h"

namespace tessera {

class LightSampler {
 public:
  // Reads the scene's lights and emitters (assigned by buildScene); the scene is not changed.
  explicit LightSampler(const Scene& scene);

  bool empty() const { return lights_.empty(); }
  // What sample() draws from a PathSampler: the selection (several lights), a point (a light
  // with extent among them).
  bool drawsSelection() const { return lights_.size() > 1; }
  bool drawsPoints() const;
  // A light sample towards p from the random numbers uSelect (the light) and u (its point).
  bool sample(const glm::vec3& p, float uSelect, const glm::vec2& u, LightSample& out) const;
  // The same sample drawing its two requests from `sampler`, each only when it decides
  // something (several lights to choose from; a light with extent): the others are skipped.
  bool sample(const glm::vec3& p, PathSampler& sampler, LightSample& out) const;
  // Solid-angle pdf that sample() would produce for hitting emissive triangle `emitter`
  // (a Scene::emitters index) from p, landing at q with geometric normal n.
  float pdfArea(int emitter, const glm::vec3& p, const glm::vec3& q, const glm::vec3& n) const;
  float pdfEnvironment(const glm::vec3& direction) const;
  // Spot lights with a radius (discs facing the receiver) are not in the Embree scene: each
  // path segment asks here whether it hits one. hitSpotDisk gives the nearest disc a ray from
  // `origin` along the unit `direction` meets before tMax: the radiance it sends back along the
  // ray and the solid-angle pdf (selection included) with which sample() would have chosen
  // that direction from `origin`; false when the ray meets none.
  bool hasSpotDisks() const { return !spotDisks_.empty(); }
  bool hitSpotDisk(const glm::vec3& origin, const glm::vec3& direction, float tMax,
                   glm::vec3& radiance, float& pdf) const;
  const EnvironmentLight* environment() const { return environment_.get(); }
  // Whether a path segment can end on emission: an emissive triangle, the environment or a
  // spot disc (point, spot and directional lights are reached only by light samples).
  bool emissionOnRays() const {
    return static_cast<int>(lights_.size()) > firstEmitter_ || environment_ || !spotDisks_.empty();
  }
  // Emitted radiance of an area light seen from direction wo (zero on its back side) at the
  // point of barycentrics b (of vertices 1 and 2) of its triangle, where an emission texture
  // is evaluated.
  glm::vec3 areaRadiance(int emitter, const glm::vec3& n, const glm::vec3& wo,
                         const glm::vec2& b = glm::vec2(0.0f)) const;

 private:
  bool sampleChosen(int index, float pmf, const glm::vec3& p, const glm::vec2& u,
                    LightSample& out) const;
  std::vector<LightRecord> lights_;  // declared lights in file order, then the emitters
  int firstEmitter_ = 0;             // lights_ index of Scene::emitters[0]
  Distribution1D selection_;
  std::unique_ptr<EnvironmentLight> environment_;
  int environmentIndex_ = -1;
  std::vector<int> spotDisks_;  // lights_ indices of the SpotDisk records

  // Emitters whose material has an emission texture: the texture (UV set, transform) and the
  // triangle's vertex UVs of that set. Looked up without a footprint (the finest level).
  struct TexturedEmitter {
    int texture = -1;
    UvTransform transform;
    glm::vec2 uv0{0.0f}, uv1{0.0f}, uv2{0.0f};
  };
  void addEmissionTextures(const Scene& scene);
  glm::vec3 emissionTexel(int textured, const glm::vec2& b) const;
  const std::vector<SceneTexture>* textures_ = nullptr;
  std::vector<TexturedEmitter> texturedEmitters_;
  std::vector<int> emitterTexture_;  // per Scene::emitters entry: texturedEmitters_ index or -1
};

}  // namespace tessera
