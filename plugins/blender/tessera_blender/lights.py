# Blender lights and world -> Tessera lights (docs/scene-format.md, "lights"; docs/blender.md,
# "Lights"). Units follow Cycles 3.4 so that a Blender scene is lit alike by both renderers:
#
#   point / spot of power P [W]  -> intensity P / (4 pi) W/sr (Cycles' point light radiates
#                                   P / (4 pi) per steradian; Blender's glTF importer agrees)
#   point of radius r > 0        -> an emissive sphere of radius r and radiance P / (4 pi^2 r^2)
#                                   (Cycles' sphere light: the intensity P / (4 pi) spread over
#                                   the disc of area pi r^2 it shows from every direction)
#   spot of radius r > 0         -> a spot of that radius: the same disc, facing the shading
#                                   point, times the cone falloff
#   sun of strength S [W/m^2]    -> directional irradiance S, angular radius = angle / 2
#   area of power P, area A      -> an emissive quad / disk of radiance P / (4 A) (Cycles'
#                                   area light evaluates strength x 1/4 x 1/area)
#   world colour x strength      -> environment radiance (W/m^2/sr)
#
# Matrices given here are already in Tessera's frame (scene_export.to_tessera_matrix).

import math
import os

import numpy as np

# A Tessera quad lies in its local XZ plane facing +Y; a Blender area light lies in its local
# XY plane and shines down -Z. Columns: quad X -> X, quad Y (normal) -> -Z, quad Z -> Y.
_QUAD_TO_AREA = np.array([[1.0, 0.0, 0.0, 0.0],
                          [0.0, 0.0, 1.0, 0.0],
                          [0.0, -1.0, 0.0, 0.0],
                          [0.0, 0.0, 0.0, 1.0]])


def _colour(light):
    return np.array(light.color[:3], dtype=np.float64)


def _list(values):
    return [float(v) for v in values]


def _axes(matrix):
    """Position and unit direction of -Z (where a Blender light shines) of a Tessera matrix."""
    direction = -matrix[:3, 2]
    norm = np.linalg.norm(direction)
    return matrix[:3, 3], direction / (norm if norm > 0 else 1.0)


def _point_or_spot(obj, light, matrix, ctx):
    position, direction = _axes(matrix)
    intensity = _colour(light) * light.energy / (4.0 * math.pi)
    desc = {"type": "point", "position": _list(position), "intensity": _list(intensity)}
    if light.type == "SPOT":
        outer = 0.5 * light.spot_size
        if outer > math.radians(90.0):
            ctx.warn(f"light '{obj.name}': spot cone wider than 180 degrees, clamped")
            outer = math.radians(90.0)
        # Cycles fades over the cosine range (1 - cos outer) x blend inside the edge, by its own
        # falloff (cos theta x a smoothstep), which Tessera's "cycles" falloff reproduces.
        cos_outer = math.cos(outer)
        cos_inner = min(1.0, cos_outer + (1.0 - cos_outer) * light.spot_blend)
        inner = min(math.acos(cos_inner), outer * 0.9999)
        desc.update({"type": "spot", "direction": _list(direction),
                     "outer_cone_angle_deg": math.degrees(outer),
                     "inner_cone_angle_deg": math.degrees(inner), "falloff": "cycles"})
        if light.shadow_soft_size > 0.0:
            # Cycles' spot with a size: a disc of that radius facing the shading point (the
            # object's scale does not apply), radiance P / (4 pi^2 r^2) x the falloff; Tessera's
            # spot radius is the same disc with radiance intensity / (pi r^2).
            desc["radius"] = float(light.shadow_soft_size)
    return desc


def _emissive_material(obj, radiance, scene_materials):
    name = "light_" + "".join(c if c.isalnum() else "_" for c in obj.name)
    while name in scene_materials:
        name += "_"
    scene_materials[name] = {"type": "emissive", "emission": _list(radiance)}
    return name


def _sphere(obj, light, matrix, scene_materials, shapes):
    """A point light with a radius: an emissive sphere (the object's scale does not apply,
    as in Cycles)."""
    radius = light.shadow_soft_size
    radiance = _colour(light) * light.energy / (4.0 * math.pi ** 2 * radius ** 2)
    name = _emissive_material(obj, radiance, scene_materials)
    shapes.append({"type": "sphere", "material": name,
                   "transform": {"position": _list(matrix[:3, 3]), "scale": float(radius)}})


def _area(obj, light, matrix, ctx, scene_materials, shapes):
    size_x = light.size
    size_y = light.size if light.shape in {"SQUARE", "DISK"} else light.size_y
    round_shape = light.shape in {"DISK", "ELLIPSE"}
    axes_scale = np.linalg.norm(matrix[:3, :2], axis=0)
    area = size_x * axes_scale[0] * size_y * axes_scale[1]
    if round_shape:
        area *= math.pi / 4.0
    if area <= 0.0:
        ctx.warn(f"light '{obj.name}': zero area, skipped")
        return
    if getattr(light, "spread", math.pi) < math.pi - 1e-4:
        ctx.warn(f"light '{obj.name}': area light spread is not supported, 180 degrees used")
    radiance = _colour(light) * light.energy / (4.0 * area)
    name = _emissive_material(obj, radiance, scene_materials)
    # Built-in quad: unit square; disk: unit radius. Blender sizes are full widths.
    half = 0.5 if round_shape else 1.0
    scale = np.diag([size_x * half, 1.0, size_y * half, 1.0])
    placement = matrix @ _QUAD_TO_AREA @ scale
    shapes.append({"type": "disk" if round_shape else "quad", "material": name,
                   "transform": {"matrix": _list(placement.reshape(-1))}})


def export_light(obj, matrix, ctx, scene_materials, shapes, light_list):
    """Append the Tessera light (or emissive shape) of a Blender light object."""
    light = obj.data
    if light.energy <= 0.0 or max(light.color[:3]) <= 0.0:
        return
    if light.type == "POINT" and light.shadow_soft_size > 0.0:
        _sphere(obj, light, matrix, scene_materials, shapes)
    elif light.type in {"POINT", "SPOT"}:
        light_list.append(_point_or_spot(obj, light, matrix, ctx))
    elif light.type == "SUN":
        _, direction = _axes(matrix)
        light_list.append({"type": "directional", "direction": _list(direction),
                           "irradiance": _list(_colour(light) * light.energy),
                           "angular_radius_deg": math.degrees(0.5 * light.angle)})
    elif light.type == "AREA":
        _area(obj, light, matrix, ctx, scene_materials, shapes)


def _linked_node(socket):
    return socket.links[0].from_node if socket.is_linked else None


def _environment_rotation(texture_node, ctx):
    """Tessera's rotation_deg (about +Y) for an Environment Texture and its Mapping node.

    Cycles looks up u = 0.5 - atan2(y, x) / 2 pi (the image centre on +X); Tessera's
    u = 0.5 + atan2(x, -z) / 2 pi of its frame puts it on Blender's -Y, a quarter turn the
    other way; a Mapping node turns the lookup vector about Z. Together: rotation_deg =
    -90 - the Mapping node's Z rotation (Point / Vector type; Texture type turns the other way).
    """
    mapping = _linked_node(texture_node.inputs["Vector"])
    angle = 0.0
    if mapping is not None and mapping.type == "MAPPING":
        rotation = mapping.inputs["Rotation"].default_value
        if abs(rotation[0]) > 1e-6 or abs(rotation[1]) > 1e-6:
            ctx.warn("world: Mapping node X/Y rotation is not supported, only Z is used")
        angle = math.degrees(rotation[2])
        if mapping.vector_type == "TEXTURE":
            angle = -angle
    elif mapping is not None and mapping.type != "TEX_COORD":
        ctx.warn(f"world: node '{mapping.name}' before the Environment Texture is not "
                 "supported, ignored")
    return -90.0 - angle


def export_world(world, ctx):
    """The Tessera environment light of the world, or None for a black world."""
    if world is None:
        return None
    if not world.use_nodes or world.node_tree is None:
        radiance = np.array(world.color[:3], dtype=np.float64)
        return {"type": "environment", "radiance": _list(radiance)} if radiance.max() > 0 \
            else None
    output = next((n for n in world.node_tree.nodes
                   if n.type == "OUTPUT_WORLD" and n.is_active_output), None)
    background = _linked_node(output.inputs["Surface"]) if output is not None else None
    if background is None:
        return None
    if background.type != "BACKGROUND":
        ctx.warn(f"world: node '{background.name}' is not supported, black world")
        return None
    strength = background.inputs["Strength"].default_value
    colour_socket = background.inputs["Color"]
    source = _linked_node(colour_socket)
    if source is not None and source.type == "TEX_ENVIRONMENT" and source.image is not None:
        if source.projection != "EQUIRECTANGULAR":
            ctx.warn("world: only equirectangular environment textures are supported")
        path = ctx._image_file(source.image)
        if os.path.splitext(path)[1].lower() not in {".exr", ".hdr"}:
            ctx.warn(f"world: environment image '{source.image.name}' is read as linear")
        return {"type": "environment", "file": path, "radiance": float(strength),
                "rotation_deg": _environment_rotation(source, ctx)}
    if source is not None:
        ctx.warn(f"world: node '{source.name}' on the background colour is not supported, "
                 "its unlinked colour is used")
    radiance = np.array(colour_socket.default_value[:3], dtype=np.float64) * strength
    if radiance.max() <= 0.0:
        return None
    return {"type": "environment", "radiance": _list(radiance)}
