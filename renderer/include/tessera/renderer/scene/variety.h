// The Variety map (docs/scene-format.md, "Variety"): a seeded low-frequency noise field that
// shifts a material's hue, value and roughness, and optionally gives each cell of a UV grid its
// own random offset and rotation of every UV-set-0 lookup, so that a large tiled surface stops
// repeating. Parsed and evaluated side by side here; the renderer calls varyFootprint before a
// material's lookups (shading and the level-of-detail AOVs) and varySurface on its blended BSDF.
//
// Noise: value noise of our own — per lattice point of a cubic grid of `scale` scene units (or
// UV units) a hashed value in [-1, 1], interpolated with the quintic fade 6t^5 - 15t^4 + 10t^3
// (Perlin 2002, "Improving Noise", for the fade only), so the field is C2 and within [-1, 1].
// Three independent fields (hue, value, roughness) come from three hashes of the lattice point.
//
// Thread-safety: pure functions. Allocation: none after parsing. Degenerate input: a zero
// amplitude leaves its quantity bit for bit untouched; all amplitudes zero and no tile grid make
// the input inactive (the material renders exactly as without it).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>

#include "tessera/materials/bsdf.h"
#include "tessera/renderer/scene/json_reader.h"
#include "tessera/texturing/texture.h"

namespace tessera {

struct VarietyInput {
  enum class Space { World, Object, Uv };
  std::uint32_t seed = 0;  // "seed"
  // "space": "world" (hit position), "object" (the hit in the shape's own coordinates, before its
  // transform: the pattern moves with the object) or "uv" (UV set 0)
  Space space = Space::World;
  float scale = 1.0f;      // "scale": the noise cell size (scene units, or UV units)
  float hue = 0.0f;        // "hue": hue rotation amplitude in turns (0.5 = up to +-180 degrees)
  float value = 0.0f;      // "value": relative brightness amplitude (colour x (1 + value n))
  float roughness = 0.0f;  // "roughness": additive roughness amplitude
  // "tile": {"size": [su, sv], "offset": o, "rotation": degrees}: a UV grid of cells su x sv
  // (default 1: one per texture repeat); each cell's lookups are rotated about the cell centre
  // by a random angle in [-rotation, rotation] and shifted by a random offset in [0, o)^2.
  bool tiles = false;
  glm::vec2 tileSize{1.0f};
  float tileOffset = 0.0f;
  float tileRotationDegrees = 0.0f;

  bool shiftsSurface() const { return hue != 0.0f || value != 0.0f || roughness != 0.0f; }
  bool movesLookups() const { return tiles && (tileOffset != 0.0f || tileRotationDegrees != 0.0f); }
  bool active() const { return shiftsSurface() || movesLookups(); }
};

// The "variety" object (docs/scene-format.md); errors name the key.
VarietyInput parseVariety(JsonObject o);

// The seed of one object: the material's seed mixed with the shape's index in the scene's
// "shapes" and the instance index of a placed glTF mesh (-1: none), so copies differ.
std::uint32_t varietySeed(const VarietyInput& v, int shape, int instance);

// The three noise values (hue, value, roughness), each in [-1, 1], at point p (world position,
// or (u, v, 0) in UV space).
glm::vec3 varietyNoise(const VarietyInput& v, std::uint32_t seed, const glm::vec3& p);

// The tile grid's offset and rotation applied to a UV-set-0 footprint: the point moves, the
// derivatives rotate with it (their lengths, and so an isotropic filter's MIP level, unchanged).
// Cell borders are hard: a footprint is not clipped at them.
void varyFootprint(const VarietyInput& v, std::uint32_t seed, tex::Footprint& fp);

// The hue, value and roughness shifts at a hit: hue rotates the colour about the grey axis
// (Rodrigues), value scales it, roughness adds; each clamped to [0, 1] afterwards.
void varySurface(const VarietyInput& v, const glm::vec3& noise, mat::Bsdf& bsdf);

}  // namespace tessera
