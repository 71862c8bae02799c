# Blender material -> Tessera material (docs/scene-format.md, "materials"; docs/blender.md,
# "Materials").
#
# Interface used by the scene exporter:
#   export_material(material, ctx) -> dict   a Tessera material object (JSON-ready)
# where `ctx` (a MaterialContext from the exporter) provides
#   ctx.texture(image, color_space=None, wrap="repeat", filter=None) -> str
#       registers a bpy.types.Image as a scene texture and returns its name
#   ctx.uv_set(uv_map_name) -> int   0 or 1: the mesh's UV set for a UV Map node's map
#   ctx.warn(message)                one warning in Blender's report
# and optionally
#   ctx.world_direction(vector) -> [x, y, z]   a Blender world direction in the scene's axes
#       (for normal-direction masks); without it the exporter's scene_export.
#       to_tessera_direction, and without that module the direction unchanged.
# `material` may be None (an object without material): a grey diffuse.
#   uses_vertex_color(material) -> bool  whether the node tree multiplies base colour by a
#       Color Attribute (Tessera multiplies base_color by the mesh's vertex colour whenever the
#       mesh has one, so the exporter writes colour attributes for such materials, and for
#       layered materials with a colour-attribute mask).
#
# How the node tree and the layer stack combine (material.tessera.use_layers): the node tree's
# surface is the bottom layer when "Node Tree as Base" is on (its emission and alpha stay on the
# material), then the stack's layers bottom to top; at most five layers in all (the top ones
# beyond five are dropped with a warning). With the base off, the stack alone is the material.
# Each material's unsupported nodes and inputs are reported in ONE warning naming them.

import bpy  # noqa: F401

from . import material_props
from .node_shaders import SHADERS
from .node_translate import LINEAR_SPACES, Translator

GREY = [0.8, 0.8, 0.8]
SURFACE_TYPES = ("principled", "conductor", "dielectric", "diffuse")
ALPHA_MODES = {"OPAQUE": "opaque", "CLIP": "mask", "HASHED": "blend", "BLEND": "blend"}
MATERIAL_KEYS = ("emission", "emission_strength", "emission_texture", "alpha", "alpha_mode",
                 "alpha_cutoff")


def _surface_node(material):
    tree = material.node_tree
    output = tree.get_output_node("CYCLES") or tree.get_output_node("ALL")
    if output is None:
        return None, None, "no Material Output node"
    socket = output.inputs["Surface"]
    if output.inputs["Displacement"].is_linked:
        displacement = "its Displacement output (use Tessera displacement layers on a " \
                       "Subdivision Surface object)"
    else:
        displacement = None
    if not socket.is_linked:
        return None, displacement, None
    node = socket.links[0].from_node
    while node.bl_idname == "NodeReroute" and node.inputs[0].is_linked:
        node = node.inputs[0].links[0].from_node
    return node, displacement, None


def _alpha_keys(tr, material, alpha_socket):
    mode = ALPHA_MODES.get(material.blend_method, "opaque")
    if alpha_socket is None or mode == "opaque":
        if alpha_socket is not None and (alpha_socket.is_linked
                                         or alpha_socket.default_value < 1.0):
            tr.note("input 'Alpha' ignored: the blend mode is Opaque")
        return {}
    keys = {"alpha_mode": mode, "alpha": tr.scalar_input(alpha_socket)}
    if mode == "mask":
        keys["alpha_cutoff"] = float(material.alpha_threshold)
    return keys


def _node_tree_material(tr, material):
    if not material.use_nodes or material.node_tree is None:
        return {"type": "principled", "base_color": list(material.diffuse_color)[:3],
                "roughness": float(material.roughness), "metallic": float(material.metallic)}
    node, displacement, problem = _surface_node(material)
    if displacement:
        tr.note(displacement + " is not exported")
    if problem or node is None:
        tr.note(problem or "nothing plugged into Surface")
        return {"type": "diffuse", "base_color": GREY}
    handler = SHADERS.get(node.bl_idname)
    if handler is None or node.mute:
        tr.notes.insert(0, f"node '{node.name}' ({node.bl_idname}) is not supported, "
                           "grey diffuse")
        return {"type": "diffuse", "base_color": GREY}
    mat = handler(tr, node)
    if mat is None:
        tr.notes.insert(0, f"node '{node.name}' ({node.bl_idname}) is not translatable, "
                           "grey diffuse")
        return {"type": "diffuse", "base_color": GREY}
    alpha_socket = mat.pop("_alpha", None)
    mat.update(_alpha_keys(tr, material, alpha_socket))
    return mat


def _image_texture(ctx, image, color_space=None):
    chosen = image.tessera.filter
    space = color_space
    if space is None:
        linear = image.colorspace_settings.name in LINEAR_SPACES
        space = "linear" if linear else "srgb"
    return ctx.texture(image, color_space=space, wrap="repeat",
                       filter=None if chosen == "DEFAULT" else chosen)


def _layer_scalar(ctx, layer, prop):
    image = getattr(layer, prop + "_image")
    if image is None:
        return float(getattr(layer, prop))
    ref = {"texture": _image_texture(ctx, image, "linear")}
    channel = int(getattr(layer, prop + "_channel"))
    if channel:
        ref["channel"] = channel
    return ref


def _world_direction(ctx):
    """Blender world direction -> the scene's axes: ctx.world_direction, else the exporter's
    axis conversion (scene_export.to_tessera_direction), else unchanged."""
    convert = getattr(ctx, "world_direction", None)
    if convert is not None:
        return convert
    try:
        from .scene_export import to_tessera_direction
    except ImportError:
        return lambda direction: direction
    return to_tessera_direction


def _layer_mask(ctx, layer):
    kind = layer.mask_type
    mask = {"type": kind}
    if kind == "constant":
        mask["value"] = layer.mask_value
    elif kind == "texture":
        if layer.mask_image is None:
            return None
        mask["texture"] = _image_texture(ctx, layer.mask_image, "linear")
        mask["channel"] = int(layer.mask_channel)
    elif kind == "vertex_color":
        mask["channel"] = int(layer.mask_channel)
    elif kind == "ao":
        mask["radius"] = layer.mask_radius
        mask["rays"] = layer.mask_rays
    elif kind in ("cavity", "curvature"):
        mask["scale"] = layer.mask_scale
    elif kind == "normal":
        direction = list(layer.mask_direction)
        mask["direction"] = [float(v) for v in _world_direction(ctx)(direction)]
    if layer.mask_invert:
        mask["invert"] = True
    if layer.mask_contrast != 1.0:
        mask["contrast"] = layer.mask_contrast
    if layer.mask_use_threshold:
        mask["threshold"] = layer.mask_threshold
        mask["softness"] = layer.mask_softness
    return mask


def _stack_layer(ctx, layer, with_mask):
    out = {"type": layer.type}
    if layer.base_color_image is not None:
        out["base_color"] = {"texture": _image_texture(ctx, layer.base_color_image)}
        if tuple(layer.base_color) != (1.0, 1.0, 1.0):
            out["base_color"]["scale"] = list(layer.base_color)
    else:
        out["base_color"] = list(layer.base_color)
    if layer.type != "diffuse":
        out["roughness"] = _layer_scalar(ctx, layer, "roughness")
    if layer.type == "principled":
        out["metallic"] = _layer_scalar(ctx, layer, "metallic")
        out["specular"] = layer.specular
    if layer.type in ("principled", "dielectric"):
        out["ior"] = layer.ior
    if layer.normal_image is not None:
        out["normal_map"] = {"texture": _image_texture(ctx, layer.normal_image, "linear")}
        if layer.normal_strength != 1.0:
            out["normal_map"]["strength"] = layer.normal_strength
    if with_mask:
        mask = _layer_mask(ctx, layer)
        if mask is not None:
            out["mask"] = mask
    return out


def _layered(tr, material, base):
    settings = material.tessera
    outer = {k: base.pop(k) for k in MATERIAL_KEYS if k in base}
    layers = []
    if settings.use_node_tree_as_base:
        if base.get("type") == "layered":
            layers.extend(base["layers"])
        elif base.get("type") in SURFACE_TYPES:
            layers.append(base)
        else:
            tr.note(f"the node tree's '{base.get('type')}' surface cannot be a layer, "
                    "the base layer is grey diffuse")
            layers.append({"type": "diffuse", "base_color": GREY})
    for layer in settings.layers:
        layers.append(_stack_layer(tr.ctx, layer, with_mask=bool(layers)))
    if len(layers) > material_props.MAX_LAYERS:
        tr.note(f"{len(layers)} layers: the top {len(layers) - material_props.MAX_LAYERS} "
                "dropped (Tessera takes five)")
        layers = layers[:material_props.MAX_LAYERS]
    outer["type"] = "layered"
    outer["layers"] = layers
    return outer


def export_material(material, ctx):
    """The Tessera material of a Blender material (see the top of this file)."""
    if material is None:
        return {"type": "diffuse", "base_color": GREY}
    tr = Translator(ctx, material.name)
    mat = _node_tree_material(tr, material)
    settings = getattr(material, "tessera", None)
    if settings is not None and settings.use_layers and len(settings.layers) > 0:
        mat = _layered(tr, material, mat)
    if tr.notes:
        ctx.warn(f"material '{material.name}': " + "; ".join(tr.notes))
    return mat


class _NullCtx:
    def texture(self, image, color_space=None, wrap="repeat", filter=None):
        return image.name

    def uv_set(self, uv_map_name):
        return 0

    def warn(self, message):
        pass


def uses_vertex_color(material):
    """Whether the material reads the mesh's colour attribute (see the top of this file)."""
    if material is None:
        return False
    settings = getattr(material, "tessera", None)
    if settings is not None and settings.use_layers:
        if any(layer.mask_type == "vertex_color" for layer in settings.layers):
            return True
    tr = Translator(_NullCtx(), material.name)
    _node_tree_material(tr, material)
    return tr.uses_vertex_color


def register():
    material_props.register()


def unregister():
    material_props.unregister()
