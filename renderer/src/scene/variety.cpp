// The Variety map (variety.h): parsing, the value-noise field, the per-cell UV offset and
// rotation, and the hue/value/roughness shifts.
#include "tessera/renderer/scene/variety.h"

#include <algorithm>
#include <cmath>

#include "tessera/core/math.h"

namespace tessera {

namespace {

// A 32-bit integer mix: MurmurHash3's finalizer (Appleby 2008, public domain constants).
std::uint32_t mix(std::uint32_t h) {
  h ^= h >> 16;
  h *= 0x85ebca6bu;
  h ^= h >> 13;
  h *= 0xc2b2ae35u;
  h ^= h >> 16;
  return h;
}

std::uint32_t hashCell(std::uint32_t seed, int x, int y, int z) {
  std::uint32_t h = mix(seed ^ 0x9e3779b9u);
  h = mix(h ^ static_cast<std::uint32_t>(x));
  h = mix(h ^ static_cast<std::uint32_t>(y));
  return mix(h ^ static_cast<std::uint32_t>(z));
}

// A hash's 24 high bits as a number in [0, 1).
float unit(std::uint32_t h) {
  return static_cast<float>(h >> 8) * (1.0f / 16777216.0f);
}

// Perlin's (2002) quintic fade: C2 at the lattice points.
float fade(float t) {
  return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f);
}

// Value noise of three independent channels at p (lattice units), each in [-1, 1].
glm::vec3 valueNoise(std::uint32_t seed, const glm::vec3& p) {
  const glm::vec3 cell = glm::floor(p);
  const glm::vec3 f = p - cell;
  const glm::vec3 w(fade(f.x), fade(f.y), fade(f.z));
  const int x0 = static_cast<int>(cell.x), y0 = static_cast<int>(cell.y),
            z0 = static_cast<int>(cell.z);
  glm::vec3 sum(0.0f);
  for (int corner = 0; corner < 8; ++corner) {
    const int dx = corner & 1, dy = (corner >> 1) & 1, dz = corner >> 2;
    const float weight =
        (dx ? w.x : 1.0f - w.x) * (dy ? w.y : 1.0f - w.y) * (dz ? w.z : 1.0f - w.z);
    const std::uint32_t h = hashCell(seed, x0 + dx, y0 + dy, z0 + dz);
    const glm::vec3 values(unit(mix(h ^ 0x68e31da4u)), unit(mix(h ^ 0xb5297a4du)),
                           unit(mix(h ^ 0x1b56c4e9u)));
    sum += weight * (2.0f * values - 1.0f);
  }
  return glm::clamp(sum, glm::vec3(-1.0f), glm::vec3(1.0f));
}

// Rotation of a colour about the grey axis (1, 1, 1)/sqrt(3) by `angle` (Rodrigues' formula).
glm::vec3 rotateHue(const glm::vec3& c, float angle) {
  const glm::vec3 k(0.57735026919f);
  const float cs = std::cos(angle), sn = std::sin(angle);
  return c * cs + glm::cross(k, c) * sn + k * glm::dot(k, c) * (1.0f - cs);
}

float nonNegative(JsonObject& o, const char* key, float fallback, float hi) {
  const float v = o.getFloat(key, fallback);
  if (!(v >= 0.0f && v <= hi)) o.fail(key, "must be in [0, " + std::to_string(hi) + "]");
  return v;
}

void parseTile(JsonObject& t, VarietyInput& v) {
  v.tiles = true;
  if (t.has("size")) {
    if (t.raw("size").is_number()) {
      v.tileSize = glm::vec2(t.getFloat("size", 1.0f));
    } else {
      const auto s = t.getNumbers("size", 2);
      v.tileSize = glm::vec2(static_cast<float>(s[0]), static_cast<float>(s[1]));
    }
    if (!(v.tileSize.x > 0.0f && v.tileSize.y > 0.0f && v.tileSize.x <= 1e6f &&
          v.tileSize.y <= 1e6f))
      t.fail("size", "each side must be in (0, 1e6]");
  }
  v.tileOffset = nonNegative(t, "offset", 1.0f, 1e6f);
  v.tileRotationDegrees = nonNegative(t, "rotation", 0.0f, 180.0f);
  t.finish();
}

}  // namespace

VarietyInput parseVariety(JsonObject o) {
  VarietyInput v;
  const double seed = o.getNumber("seed", 0.0);
  if (!(seed >= 0 && seed <= 4294967295.0) || seed != std::floor(seed))
    o.fail("seed", "must be an integer in 0..4294967295");
  v.seed = static_cast<std::uint32_t>(seed);
  const std::string space = o.getChoice("space", "world", {"world", "object", "uv"});
  v.space = space == "uv"       ? VarietyInput::Space::Uv
            : space == "object" ? VarietyInput::Space::Object
                                : VarietyInput::Space::World;
  v.scale = o.getFloat("scale", 1.0f);
  if (!(v.scale > 0.0f && v.scale <= 1e6f)) o.fail("scale", "must be in (0, 1e6]");
  v.hue = nonNegative(o, "hue", 0.0f, 0.5f);
  v.value = nonNegative(o, "value", 0.0f, 1.0f);
  v.roughness = nonNegative(o, "roughness", 0.0f, 1.0f);
  if (o.has("tile")) {
    JsonObject t = o.getObject("tile");
    parseTile(t, v);
  }
  o.finish();
  return v;
}

std::uint32_t varietySeed(const VarietyInput& v, int shape, int instance) {
  return mix(mix(v.seed ^ mix(static_cast<std::uint32_t>(shape) + 0x632be5abu)) ^
             static_cast<std::uint32_t>(instance + 1));
}

glm::vec3 varietyNoise(const VarietyInput& v, std::uint32_t seed, const glm::vec3& p) {
  return valueNoise(seed, p / v.scale);
}

void varyFootprint(const VarietyInput& v, std::uint32_t seed, tex::Footprint& fp) {
  const glm::vec2 uv(fp.u, fp.v);
  const glm::vec2 cell = glm::floor(uv / v.tileSize);
  const std::uint32_t h =
      hashCell(seed ^ 0x2545f491u, static_cast<int>(cell.x), static_cast<int>(cell.y), 0);
  const glm::vec2 offset = v.tileOffset * glm::vec2(unit(mix(h ^ 1u)), unit(mix(h ^ 2u)));
  const float angle = glm::radians(v.tileRotationDegrees) * (2.0f * unit(mix(h ^ 3u)) - 1.0f);
  const float c = std::cos(angle), s = std::sin(angle);
  const auto rotate = [&](glm::vec2 d) { return glm::vec2(c * d.x - s * d.y, s * d.x + c * d.y); };
  const glm::vec2 centre = (cell + 0.5f) * v.tileSize;
  const glm::vec2 moved = centre + rotate(uv - centre) + offset;
  const glm::vec2 dx = rotate({fp.dudx, fp.dvdx}), dy = rotate({fp.dudy, fp.dvdy});
  fp.u = moved.x;
  fp.v = moved.y;
  fp.dudx = dx.x;
  fp.dvdx = dx.y;
  fp.dudy = dy.x;
  fp.dvdy = dy.y;
}

void varySurface(const VarietyInput& v, const glm::vec3& noise, mat::Bsdf& bsdf) {
  glm::vec3 c = bsdf.baseColor;
  if (v.hue != 0.0f) c = rotateHue(c, 2.0f * kPi * v.hue * noise.x);
  if (v.value != 0.0f) c *= 1.0f + v.value * noise.y;
  if (v.hue != 0.0f || v.value != 0.0f) bsdf.baseColor = glm::clamp(c, 0.0f, 1.0f);
  if (v.roughness != 0.0f)
    bsdf.roughness = std::clamp(bsdf.roughness + v.roughness * noise.z, 0.0f, 1.0f);
}

}  // namespace tessera
