#include "tessera/geometry/shapes.h"

#include "tessera/core/error.h"

#include <glm/gtc/constants.hpp>

#include <cmath>
#include <string>

namespace tessera {
namespace {

// Appends one vertex with all three attributes.
uint32_t addVertex(TriangleMesh& m, const glm::vec3& p, const glm::vec3& n, const glm::vec2& uv) {
  m.positions.push_back(p);
  m.normals.push_back(n);
  m.uvs.push_back(uv);
  return static_cast<uint32_t>(m.positions.size() - 1);
}

// Appends the quad a-b-c-d (counter-clockwise seen from outside) as two triangles.
void addQuad(TriangleMesh& m, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  m.triangles.emplace_back(a, b, c);
  m.triangles.emplace_back(a, c, d);
}

void requireSegments(const char* shape, int segments) {
  if (segments < 3) {
    throw InputError(std::string(shape) + ": needs at least 3 segments, got " +
                     std::to_string(segments));
  }
}

// Point on the unit circle in the XZ plane at longitude phi: +X at 0, -Z at pi/2, so the
// longitude runs counter-clockwise seen from +Y.
glm::vec3 circlePoint(float phi) {
  return {std::cos(phi), 0.0f, -std::sin(phi)};
}

// A flat disk of `segments` wedges at height y facing +Y (up) or -Y, for disks and caps.
void addDisk(TriangleMesh& m, int segments, float y, bool up) {
  const glm::vec3 normal(0.0f, up ? 1.0f : -1.0f, 0.0f);
  // UV from x/z; seen from below the image is mirrored in z so it reads upright from outside.
  auto uvOf = [up](const glm::vec3& p) {
    return glm::vec2((p.x + 1.0f) * 0.5f, ((up ? p.z : -p.z) + 1.0f) * 0.5f);
  };
  const glm::vec3 centre(0.0f, y, 0.0f);
  const uint32_t c = addVertex(m, centre, normal, uvOf(centre));
  const uint32_t first = static_cast<uint32_t>(m.positions.size());
  for (int s = 0; s < segments; ++s) {
    const float phi = glm::two_pi<float>() * static_cast<float>(s) / static_cast<float>(segments);
    const glm::vec3 p = circlePoint(phi) + glm::vec3(0.0f, y, 0.0f);
    addVertex(m, p, normal, uvOf(p));
  }
  // Wedges: counter-clockwise around +Y when facing up, reversed when facing down.
  for (int s = 0; s < segments; ++s) {
    const uint32_t a = first + static_cast<uint32_t>(s);
    const uint32_t b = first + static_cast<uint32_t>((s + 1) % segments);
    if (up) {
      m.triangles.emplace_back(c, a, b);
    } else {
      m.triangles.emplace_back(c, b, a);
    }
  }
}

}  // namespace

TriangleMesh makeQuad() {
  TriangleMesh m;
  const glm::vec3 up(0.0f, 1.0f, 0.0f);
  // Corners at (x, z) = (-,-), (-,+), (+,+), (+,-): counter-clockwise seen from +Y.
  const uint32_t a = addVertex(m, {-0.5f, 0.0f, -0.5f}, up, {0.0f, 0.0f});
  const uint32_t b = addVertex(m, {-0.5f, 0.0f, 0.5f}, up, {0.0f, 1.0f});
  const uint32_t c = addVertex(m, {0.5f, 0.0f, 0.5f}, up, {1.0f, 1.0f});
  const uint32_t d = addVertex(m, {0.5f, 0.0f, -0.5f}, up, {1.0f, 0.0f});
  addQuad(m, a, b, c, d);
  return m;
}

TriangleMesh makeBox() {
  TriangleMesh m;
  // Each face: outward normal n, and the image's right (u) and down (v) directions on the face.
  struct Face {
    glm::vec3 n, right, down;
  };
  const Face faces[6] = {
      {{1, 0, 0}, {0, 0, -1}, {0, -1, 0}},   // +X
      {{-1, 0, 0}, {0, 0, 1}, {0, -1, 0}},   // -X
      {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}},     // +Y (top of the image towards -Z)
      {{0, -1, 0}, {1, 0, 0}, {0, 0, -1}},   // -Y (top of the image towards +Z)
      {{0, 0, 1}, {1, 0, 0}, {0, -1, 0}},    // +Z
      {{0, 0, -1}, {-1, 0, 0}, {0, -1, 0}},  // -Z
  };
  for (const Face& f : faces) {
    // Corner at (u, v) = centre + (u - 0.5) right + (v - 0.5) down, on the face plane.
    auto corner = [&](float u, float v) {
      const glm::vec3 p = 0.5f * f.n + (u - 0.5f) * f.right + (v - 0.5f) * f.down;
      return addVertex(m, p, f.n, {u, v});
    };
    // right x down = -n on every face, so (0,0) -> (0,1) -> (1,1) -> (1,0) winds around +n.
    const uint32_t a = corner(0, 0), b = corner(0, 1), c = corner(1, 1), d = corner(1, 0);
    addQuad(m, a, b, c, d);
  }
  return m;
}

TriangleMesh makeSphere(int segments, int rings) {
  requireSegments("makeSphere", segments);
  if (rings < 2) {
    throw InputError("makeSphere: needs at least 2 rings, got " + std::to_string(rings));
  }
  TriangleMesh m;
  const auto segs = static_cast<float>(segments);
  // North pole: one vertex per column, u centred in the column so the fan samples evenly.
  for (int s = 0; s < segments; ++s) {
    addVertex(m, {0.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 0.0f},
              {(static_cast<float>(s) + 0.5f) / segs, 0.0f});
  }
  // Inner rings: segments + 1 vertices; the last duplicates the first with u = 1 (texture seam).
  for (int r = 1; r < rings; ++r) {
    const float v = static_cast<float>(r) / static_cast<float>(rings);
    const float theta = glm::pi<float>() * v;  // polar angle from +Y
    for (int s = 0; s <= segments; ++s) {
      const float u = static_cast<float>(s) / segs;
      const glm::vec3 p = std::sin(theta) * circlePoint(glm::two_pi<float>() * u) +
                          glm::vec3(0.0f, std::cos(theta), 0.0f);
      addVertex(m, p, p, {u, v});
    }
  }
  // South pole, like the north pole.
  for (int s = 0; s < segments; ++s) {
    addVertex(m, {0.0f, -1.0f, 0.0f}, {0.0f, -1.0f, 0.0f},
              {(static_cast<float>(s) + 0.5f) / segs, 1.0f});
  }
  // Index of inner-ring vertex (r, s) and of the pole vertices of column s.
  const auto n = static_cast<uint32_t>(segments);
  const auto ring = [n](int r, uint32_t s) {
    return n + static_cast<uint32_t>(r - 1) * (n + 1) + s;
  };
  const auto south = [n, rings](uint32_t s) {
    return n + static_cast<uint32_t>(rings - 1) * (n + 1) + s;
  };
  // Winding: u runs counter-clockwise around +Y and v downwards, so (upper-left, lower-left,
  // lower-right) and (upper-left, lower-right, upper-right) face outward.
  for (uint32_t s = 0; s < n; ++s) {
    m.triangles.emplace_back(s, ring(1, s), ring(1, s + 1));  // north fan
    for (int r = 1; r + 1 < rings; ++r) {
      addQuad(m, ring(r, s), ring(r + 1, s), ring(r + 1, s + 1), ring(r, s + 1));
    }
    m.triangles.emplace_back(ring(rings - 1, s), south(s), ring(rings - 1, s + 1));  // south fan
  }
  return m;
}

TriangleMesh makeDisk(int segments) {
  requireSegments("makeDisk", segments);
  TriangleMesh m;
  addDisk(m, segments, 0.0f, true);
  return m;
}

TriangleMesh makeCylinder(int segments, bool capped) {
  requireSegments("makeCylinder", segments);
  TriangleMesh m;
  // Side: two rows (top rim at v = 0, bottom rim at v = 1) of segments + 1 vertices.
  for (int r = 0; r < 2; ++r) {
    const float y = r == 0 ? 1.0f : -1.0f;
    for (int s = 0; s <= segments; ++s) {
      const float u = static_cast<float>(s) / static_cast<float>(segments);
      const glm::vec3 n = circlePoint(glm::two_pi<float>() * u);
      addVertex(m, n + glm::vec3(0.0f, y, 0.0f), n, {u, static_cast<float>(r)});
    }
  }
  const auto top = [](int s) { return static_cast<uint32_t>(s); };
  const auto bottom = [segments](int s) { return static_cast<uint32_t>(segments + 1 + s); };
  for (int s = 0; s < segments; ++s) {
    addQuad(m, top(s), bottom(s), bottom(s + 1), top(s + 1));
  }
  // Caps: separate vertices so the rim stays sharp.
  if (capped) {
    addDisk(m, segments, 1.0f, true);
    addDisk(m, segments, -1.0f, false);
  }
  return m;
}

}  // namespace tessera
