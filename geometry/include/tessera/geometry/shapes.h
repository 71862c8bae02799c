// Built-in shapes, in object space. All have outward normals, counter-clockwise winding seen
// from outside (cross(p1 - p0, p2 - p0) points outward) and UVs with v = 0 at the image top.
#pragma once

#include "tessera/geometry/mesh.h"

namespace tessera {

// Unit square in the XZ plane centred at the origin ([-0.5, 0.5]^2, y = 0), normal +Y.
// u = x + 0.5, v = z + 0.5.
TriangleMesh makeQuad();

// Unit cube centred at the origin ([-0.5, 0.5]^3): 24 vertices (4 per face), per-face normals,
// each face mapped to the full [0, 1]^2 UV square, upright when viewed from outside
// (the top and bottom faces have v = 0 at -Z and +Z respectively).
TriangleMesh makeBox();

// Unit-radius UV sphere centred at the origin with smooth normals. `segments` (>= 3) columns of
// longitude, `rings` (>= 2) bands of latitude. u = longitude / 2pi (0 at +X, increasing towards
// -Z, i.e. counter-clockwise seen from +Y), v = 0 at the north pole (+Y) to 1 at the south pole.
// Throws InputError for too few segments or rings.
TriangleMesh makeSphere(int segments = 64, int rings = 32);

// Unit-radius disk in the XZ plane centred at the origin, normal +Y, `segments` >= 3 around.
// u = (x + 1) / 2, v = (z + 1) / 2. Throws InputError for too few segments.
TriangleMesh makeDisk(int segments = 64);

// Cylinder of radius 1 around the Y axis from y = -1 to y = 1 (the bounding box of the unit
// sphere), smooth side normals, optionally closed by flat caps. Side u = longitude / 2pi as for
// the sphere, v = 0 at the top rim; caps mapped like makeDisk seen from outside.
// Throws InputError for too few segments.
TriangleMesh makeCylinder(int segments = 64, bool capped = true);

}  // namespace tessera
