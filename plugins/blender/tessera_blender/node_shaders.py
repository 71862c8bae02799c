# Shader node tree -> Tessera material, the surface half: one handler per BSDF / emission node
# kind (SHADERS, keyed by bl_idname), plugged into the Material Output's Surface; the Mix Shader
# handler turns a chain of mixes into a `layered` material. The input half (VALUES, the
# Translator) is node_translate.py.

from .node_translate import SPECULAR_TO_F0, _const_of, _grey, _tuple, _vec3


def _nonzero(tr, node, names):
    for name in names:
        socket = node.inputs.get(name)
        if socket is None:
            continue
        if socket.is_linked or _grey(_const_of(socket)) != 0.0:
            tr.note(f"{node.name}: input '{name}' is not supported, ignored")


def _emission_keys(tr, colour_socket, strength_socket):
    keys = {}
    colour = tr.value(colour_socket)
    strength = tr.number_input(strength_socket)
    if colour.kind == "texture":
        keys["emission"] = _vec3(colour.scale)
        keys["emission_texture"] = tr.texture_ref(colour)
    elif colour.kind == "const" and max(colour.values[:3]) > 0.0:
        keys["emission"] = [colour.values[i % len(colour.values)] * _tuple(colour.scale)[0]
                            for i in range(3)]
    elif colour.kind == "vcol":
        tr.note(f"input '{colour_socket.name}': a colour attribute as emission is not "
                "supported, ignored")
    if keys and strength != 1.0:
        keys["emission_strength"] = strength
    if strength <= 0.0:
        keys = {}
    return keys


def _specular_tint(tr, node, mat):
    """Blender's Specular Tint t (a float in 3.4) tints the dielectric F0 towards the base
    colour's hue: F0 = 0.08 specular lerp(1, base / luminance(base), t). Tessera's F0 is
    specular x min(specular_tint, 1), so the tint is divided by its largest component and the
    specular multiplied by it: exact for a constant base colour."""
    socket = node.inputs["Specular Tint"]
    tint = tr.value(socket)
    if tint.kind != "const" or tint.values[0] == 0.0:
        if tint.kind != "const":
            tr.note(f"{node.name}: input 'Specular Tint' only maps as a constant, ignored")
        return
    base = mat.get("base_color")
    if not isinstance(base, list):
        tr.note(f"{node.name}: input 'Specular Tint' over a textured base colour, ignored")
        return
    t = min(max(tint.values[0], 0.0), 1.0)
    luminance = _grey(base)
    hue = [c / luminance for c in base] if luminance > 0.0 else [1.0, 1.0, 1.0]
    colour = [1.0 - t + t * h for h in hue]
    peak = max(colour)
    if peak <= 0.0:
        return
    mat["specular_tint"] = [c / peak for c in colour]
    if isinstance(mat["specular"], dict):
        mat["specular"]["scale"] = mat["specular"].get("scale", 1.0) * peak
    else:
        mat["specular"] = mat["specular"] * peak
    if isinstance(mat["specular"], float) and mat["specular"] > 1.0:
        tr.note(f"{node.name}: tinted specular F0 above 1 clamped")
        mat["specular"] = 1.0


def _principled(tr, node):
    inp = node.inputs
    mat = {"type": "principled"}
    mat["base_color"] = tr.colour_input(inp["Base Color"], "base_color")
    mat["metallic"] = tr.scalar_input(inp["Metallic"])
    mat["roughness"] = tr.scalar_input(inp["Roughness"])
    mat["specular"] = tr.scalar_input(inp["Specular"], factor=SPECULAR_TO_F0)
    mat["ior"] = max(1.0, min(4.0, tr.number_input(inp["IOR"])))
    transmission = tr.number_input(inp["Transmission"])
    if transmission != 0.0:
        mat["transmission"] = max(0.0, min(1.0, transmission))
    clearcoat = tr.scalar_input(inp["Clearcoat"])
    if clearcoat != 0.0:
        mat["clearcoat"] = clearcoat
        mat["clearcoat_roughness"] = tr.scalar_input(inp["Clearcoat Roughness"])
    mat.update(_emission_keys(tr, inp["Emission"], inp["Emission Strength"]))
    mat.update(tr.normal_keys(inp["Normal"]))
    _specular_tint(tr, node, mat)
    _nonzero(tr, node, ("Subsurface", "Sheen", "Anisotropic"))
    for name in ("Clearcoat Normal", "Tangent", "Transmission Roughness"):
        if name in inp and inp[name].is_linked:
            tr.note(f"{node.name}: input '{name}' is not supported, ignored")
    mat["_alpha"] = inp["Alpha"]
    return {k: v for k, v in mat.items() if v is not None}


def _diffuse(tr, node):
    mat = {"type": "diffuse", "base_color": tr.colour_input(node.inputs["Color"], "base_color")}
    _nonzero(tr, node, ("Roughness",))
    mat.update(tr.normal_keys(node.inputs["Normal"]))
    return {k: v for k, v in mat.items() if v is not None}


def _microfacet_roughness(tr, node):
    """A Glossy / Glass node's roughness: 0 for Sharp; other distributions are read as GGX."""
    if node.distribution not in ("GGX", "MULTI_GGX", "SHARP"):
        tr.note(f"{node.name}: {node.distribution} distribution rendered as GGX")
    return 0.0 if node.distribution == "SHARP" else tr.scalar_input(node.inputs["Roughness"])


def _glossy(tr, node):
    roughness = _microfacet_roughness(tr, node)
    mat = {"type": "conductor",
           "base_color": tr.colour_input(node.inputs["Color"], "base_color"),
           "roughness": roughness}
    _nonzero(tr, node, ("Anisotropy",))
    mat.update(tr.normal_keys(node.inputs["Normal"]))
    return {k: v for k, v in mat.items() if v is not None}


def _glass(tr, node):
    roughness = _microfacet_roughness(tr, node)
    mat = {"type": "dielectric",
           "base_color": tr.colour_input(node.inputs["Color"], "base_color"),
           "roughness": roughness,
           "ior": max(1.0, min(4.0, tr.number_input(node.inputs["IOR"])))}
    mat.update(tr.normal_keys(node.inputs["Normal"]))
    return {k: v for k, v in mat.items() if v is not None}


def _emission(tr, node):
    mat = {"type": "emissive"}
    mat.update(_emission_keys(tr, node.inputs["Color"], node.inputs["Strength"]))
    if "emission" not in mat:
        mat["emission"] = [0.0, 0.0, 0.0]
    return mat


SURFACE_TYPES = ("principled", "conductor", "dielectric", "diffuse")
LAYER_DROPPED_KEYS = ("emission", "emission_strength", "emission_texture")
MAX_LAYERS = 5


def _mask(tr, socket):
    """A Tessera layer mask from a Mix Shader's Fac."""
    value = tr.value(socket)
    if value.kind == "const":
        return {"type": "constant", "value": min(max(_grey(value.values), 0.0), 1.0)}
    if value.kind == "vcol":
        tr.uses_vertex_color = True
        if value.channel is None:
            tr.note(f"input '{socket.name}': a colour attribute's colour as a factor reads its "
                    "red channel (use Separate Color)")
        return {"type": "vertex_color", "channel": value.channel or 0}
    mask = {"type": "texture"}
    mask.update(tr.texture_ref(value))
    mask["channel"] = value.channel or 0
    if value.invert:
        mask["invert"] = True
    if value.scale != 1.0:
        tr.note(f"input '{socket.name}': a scaled factor texture is not supported, unscaled")
    return mask


def _layer_surface(tr, socket, mix):
    """The surface layer a Mix Shader input carries, or None (reported)."""
    source = tr.linked_socket(socket)
    node = source.node if source is not None else None
    handler = SHADERS.get(node.bl_idname) if node is not None and not node.mute else None
    if handler is None or handler is _mix_shader:
        what = f"node '{node.name}' ({node.bl_idname})" if node is not None else "nothing"
        tr.note(f"Mix Shader '{mix.name}': {what} in a shader input is not supported as a "
                "layer")
        return None
    before = tr.uses_vertex_color
    layer = handler(tr, node)
    if tr.uses_vertex_color and not before:
        tr.note(f"Mix Shader '{mix.name}': a colour attribute inside a layered material is "
                "read as a mask only, base colour 1 used")
    alpha = layer.pop("_alpha", None)
    if alpha is not None and (alpha.is_linked or alpha.default_value < 1.0):
        tr.note(f"'{node.name}': alpha inside a Mix Shader is not supported, ignored")
    if any(layer.pop(key, None) is not None for key in LAYER_DROPPED_KEYS):
        tr.note(f"'{node.name}': emission inside a Mix Shader is not supported, ignored")
    if layer.get("type") not in SURFACE_TYPES:
        tr.note(f"Mix Shader '{mix.name}': '{node.name}' is not a surface layer")
        return None
    return layer


def _mix_shader(tr, node):
    """Mix Shader -> layered: bottom = the first shader, top = the second with Fac as its mask.
    A chain nested through the first input flattens exactly (the "over" operator composes as
    nested mixes do); the blend is of parameters, not of BSDFs (docs/scene-format.md)."""
    chain = []
    current = node
    while True:
        chain.append((current.inputs[2], current.inputs[0]))
        inner = tr.linked_socket(current.inputs[1])
        if inner is not None and inner.node.bl_idname == "ShaderNodeMixShader" \
                and not inner.node.mute:
            current = inner.node
            continue
        break
    bottom = _layer_surface(tr, current.inputs[1], current)
    if bottom is None:
        return None
    layers = [bottom]
    for shader_socket, fac in reversed(chain):
        layer = _layer_surface(tr, shader_socket, node)
        if layer is None:
            return None
        layer["mask"] = _mask(tr, fac)
        layers.append(layer)
    if len(layers) > MAX_LAYERS:
        tr.note(f"Mix Shader '{node.name}': {len(layers)} layers, the top "
                f"{len(layers) - MAX_LAYERS} dropped (Tessera takes five)")
        layers = layers[:MAX_LAYERS]
    return {"type": "layered", "layers": layers}


SHADERS = {
    "ShaderNodeMixShader": _mix_shader,
    "ShaderNodeBsdfPrincipled": _principled,
    "ShaderNodeBsdfDiffuse": _diffuse,
    "ShaderNodeBsdfGlossy": _glossy,
    "ShaderNodeBsdfAnisotropic": _glossy,
    "ShaderNodeBsdfGlass": _glass,
    "ShaderNodeEmission": _emission,
}
