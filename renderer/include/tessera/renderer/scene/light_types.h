// The kinds of light a scene declares (docs/scene-format.md, "lights"): one struct per JSON
// `type`, with its parameters and its parse + validation. The renderer's per-kind power
// estimate and sampling are in render/lights.h. Emissive triangles (area lights) are not
// declared here: they come from emissive materials (Scene::emitters).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

#include "tessera/renderer/scene/kind_table.h"

namespace tessera {

// "point": isotropic point light; a surface at distance d facing it receives intensity / d².
struct PointLight {
  static constexpr std::string_view kType = "point";
  glm::vec3 position{0.0f};   // "position", required
  glm::vec3 intensity{0.0f};  // "intensity", required: W/sr (>= 0)

  static PointLight parse(JsonObject& o, const ParseContext& context);
  // Where the light sits (it widens the scene bounds); null for distant lights.
  const glm::vec3* location() const { return &position; }
};

// "spot": a point light restricted to a cone, with KHR_lights_punctual's angular falloff:
// attenuation = clamp((cos θ − cos outer) / (cos inner − cos outer), 0, 1)², θ measured from
// `direction`; full intensity inside the inner cone, zero outside the outer one. With a radius
// r > 0 the light is a disc of radius r centred at `position` that always faces the shading
// point (Cycles' spot light with a size), of radiance intensity / (pi r^2) times the falloff of
// the direction from the disc point to the shading point: next-event estimation samples the
// disc, BSDF rays hit it, and the two are combined by MIS; r = 0 is the point spot.
//
// "falloff": "gltf" (default, above) or "cycles": Blender Cycles 3.4's spot attenuation,
// cos θ · smoothstep(t), t = clamp((cos θ − cos outer) / (cos inner − cos outer), 0, 1),
// smoothstep(t) = t² (3 − 2t) (Cycles' spot_attenuation, its blend range being
// cos inner − cos outer).
enum class SpotFalloff : uint8_t { Gltf, Cycles };

struct SpotLight {
  static constexpr std::string_view kType = "spot";
  glm::vec3 position{0.0f};                 // "position", required
  glm::vec3 direction{0.0f, -1.0f, 0.0f};   // "direction", required: where the light points (unit)
  glm::vec3 intensity{0.0f};                // "intensity", required: W/sr on the axis (>= 0)
  float innerConeDegrees = 0.0f;            // "inner_cone_angle_deg", 0 <= inner < outer
  float outerConeDegrees = 45.0f;           // "outer_cone_angle_deg", in (0, 90]
  SpotFalloff falloff = SpotFalloff::Gltf;  // "falloff"
  float radius = 0.0f;  // "radius", >= 0: the disc's radius (0 = a point), at most 1e7

  static SpotLight parse(JsonObject& o, const ParseContext& context);
  const glm::vec3* location() const { return &position; }
  // The falloff as clamp(cos θ · angleScale() + angleOffset(), 0, 1)² (the glTF reference form):
  float angleScale() const;   // 1 / max(0.001, cos inner − cos outer)
  float angleOffset() const;  // −cos outer · angleScale()
};

// "directional": a distant light, sharp or a disc of uniform radiance (soft shadows).
struct DirectionalLight {
  static constexpr std::string_view kType = "directional";
  glm::vec3 direction{0.0f, -1.0f, 0.0f};  // "direction", required: where the light travels (unit)
  glm::vec3 irradiance{0.0f};  // "irradiance", required: on a surface facing the light (>= 0)
  float angularRadiusDegrees = 0.0f;  // "angular_radius_deg", [0, 90]; 0 = delta light

  static DirectionalLight parse(JsonObject& o, const ParseContext& context);
  const glm::vec3* location() const { return nullptr; }
};

// "environment" (at most one per scene): constant radiance, or an equirectangular image
// (importance-sampled; the sampler is render/environment_light.h's EnvironmentLight).
struct EnvironmentLightDesc {
  static constexpr std::string_view kType = "environment";
  glm::vec3 radiance{0.0f};      // "radiance": required without "file", else a multiplier (1)
  std::string file;              // "file": resolved path of the image; empty = constant radiance
  float rotationDegrees = 0.0f;  // "rotation_deg": about +Y

  static EnvironmentLightDesc parse(JsonObject& o, const ParseContext& context);
  const glm::vec3* location() const { return nullptr; }
};

// Adding a light: a struct above (kType, fields, parse, location) and an alternative here; its
// record, power estimate (makeLight) and sampling (a case of lights::sampleLight) in
// render/lights.h/.cpp. The compiler points at what is missing.
using LightKind = std::variant<PointLight, DirectionalLight, EnvironmentLightDesc, SpotLight>;

}  // namespace tessera
