// Parsing and validation of each shape source (shape_types.h).
#include "tessera/renderer/scene/shape_types.h"
#include "tessera/renderer/scene/scene_limits.h"

namespace tessera {

namespace {

int segmentsOf(JsonObject& o, int fallback) {
  const int segments = o.getInt("segments", fallback);
  if (segments < 3 || segments > 4096) o.fail("segments", "must be in 3..4096");
  return segments;
}

int controlResolutionOf(JsonObject& o, int fallback) {
  const int resolution = o.getInt("resolution", fallback);
  if (resolution < 1 || resolution > 256) o.fail("resolution", "must be in 1..256");
  return resolution;
}

}  // namespace

MeshFile MeshFile::parse(JsonObject& o, const ParseContext& context) {
  return MeshFile{context.resolve(requireFileName(o, "file"))};
}

SphereShape SphereShape::parse(JsonObject& o, const ParseContext&) {
  SphereShape s;
  s.segments = segmentsOf(o, s.segments);
  s.rings = o.getInt("rings", s.rings);
  if (s.rings < 2 || s.rings > 4096) o.fail("rings", "must be in 2..4096");
  return s;
}

DiskShape DiskShape::parse(JsonObject& o, const ParseContext&) {
  DiskShape s;
  s.segments = segmentsOf(o, s.segments);
  return s;
}

SubdivSphere SubdivSphere::parse(JsonObject& o, const ParseContext&) {
  SubdivSphere s;
  s.controlResolution = controlResolutionOf(o, s.controlResolution);
  return s;
}

SubdivPlane SubdivPlane::parse(JsonObject& o, const ParseContext&) {
  SubdivPlane s;
  s.controlResolution = controlResolutionOf(o, s.controlResolution);
  return s;
}

}  // namespace tessera
