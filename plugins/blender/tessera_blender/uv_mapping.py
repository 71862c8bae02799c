# Blender Mapping nodes before an Image Texture -> Tessera's texture "transform"
# (docs/scene-format.md, "transform"; docs/blender.md, "Materials").
#
# Blender's Mapping node (3.4) on a UV vector in = (u, v, 0):
#   Point:   out = R (S in) + L            Texture: out = S^-1 (R^-1 (in - L))
# with R the Euler XYZ rotation (only Z is used here: the UV vector has z = 0, so an X/Y
# rotation would mix the image's depth in, which a flat image lookup has not), S = diag(scale)
# (a zero scale divides to 0, as Blender's safe division does) and L the location. Each node
# is a 2-D affine map p -> M p + c of Blender's UVs (v up, v = 0 the bottom row).
#
# Tessera reads the UVs the exporter wrote, (u, 1 - v) (glb.py / mesh_data.py: v = 0 is the top
# row), so with F(p) = D p + e, D = diag(1, -1), e = (0, 1) (F is its own inverse) the lookup
# Blender makes at M in + c is Tessera's at
#   F(M F(t) + c) = (D M D) t + D (M e + c) + e.
# KHR_texture_transform's T R S has linear part [[cos r, sin r], [-sin r, cos r]] diag(su, sv)
# (rows), which D M D of a Point node is exactly: D Rz(theta) S D = R_khr(theta) S, so rotation =
# the Z rotation, scale = (sx, sy). A Texture node's D M D = S^-1 R_khr(-theta), the other order,
# which T R S holds only for a uniform scale or no rotation; otherwise the nearest T R S is used
# and a warning says so.

import math

import numpy as np

_D = np.diag([1.0, -1.0])
_E = np.array([0.0, 1.0])


def _rotation(theta):
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s], [s, c]])  # counter-clockwise with v up (Blender's UVs)


def _inverse_scale(scale):
    return np.diag([1.0 / s if s != 0.0 else 0.0 for s in scale])


def blender_affine(node, note):
    """(M, c) of one Mapping node on Blender UVs, or None when it cannot be mapped."""
    kind = node.vector_type
    if kind not in {"POINT", "TEXTURE"}:
        note(f"Mapping node '{node.name}': vector type {kind} not supported, ignored")
        return None
    sockets = [node.inputs[name] for name in ("Location", "Rotation", "Scale")]
    if any(socket.is_linked for socket in sockets):
        note(f"Mapping node '{node.name}': linked location/rotation/scale not supported, "
             "ignored")
        return None
    location, rotation, scale = (np.array(s.default_value[:], dtype=np.float64) for s in sockets)
    if abs(rotation[0]) > 1e-6 or abs(rotation[1]) > 1e-6:
        note(f"Mapping node '{node.name}': X/Y rotation not supported, only Z is used")
    if kind == "POINT":
        m = _rotation(rotation[2]) @ np.diag(scale[:2])
        return m, location[:2].copy()
    m = _inverse_scale(scale[:2]) @ _rotation(-rotation[2])
    return m, -(m @ location[:2])


def tessera_transform(m, c, name, note):
    """Tessera's {"offset", "rotation", "scale"} of Blender's UV map p -> M p + c, or None for
    the identity."""
    linear = _D @ m @ _D
    offset = _D @ (m @ _E + c) + _E
    # linear = R_khr(r) diag(su, sv): column 0 = su (cos r, -sin r), column 1 = sv (sin r, cos r).
    su = math.hypot(linear[0, 0], linear[1, 0])
    if su > 0.0:
        r = math.atan2(-linear[1, 0], linear[0, 0])
    else:
        r = math.atan2(linear[0, 1], linear[1, 1])
    axis = np.array([math.sin(r), math.cos(r)])
    sv = float(linear[:, 1] @ axis)
    residual = np.abs(linear[:, 1] - sv * axis).max()
    if residual > 1e-6 * max(1.0, np.abs(linear).max()):
        note(f"Mapping node '{name}': a rotation with a non-uniform scale in Texture mode is "
             "a shear, which Tessera's transform has not; the nearest rotation and scale used")
    if (abs(r) < 1e-9 and abs(su - 1.0) < 1e-9 and abs(sv - 1.0) < 1e-9
            and np.abs(offset).max() < 1e-9):
        return None
    return {"offset": [float(offset[0]), float(offset[1])], "rotation": float(r),
            "scale": [float(su), float(sv)]}


def compose(mappings, note):
    """The Tessera transform of Mapping nodes listed from the image node back to the UV source
    (the first one listed is applied last), or None."""
    m, c = np.eye(2), np.zeros(2)
    names = []
    for node in mappings:
        affine = blender_affine(node, note)
        if affine is None:
            continue
        # total(p) = m (a p + b) + c: this node runs before the ones already composed.
        a, b = affine
        m, c = m @ a, m @ b + c
        names.append(node.name)
    if not names:
        return None
    return tessera_transform(m, c, ", ".join(names), note)
