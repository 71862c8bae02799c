# Shader node tree -> Tessera material keys: one translator per node kind, keyed by bl_idname.
#
# Two registries:
#   SHADERS  BSDF / emission nodes plugged into the Material Output's Surface: node -> material
#   VALUES   nodes feeding a BSDF input (Image Texture, Separate RGB/Color, Color Attribute, RGB,
#            Value, Math multiply, Invert, Mix multiply): output socket -> Value
# A Value is a constant, an image channel or the vertex colour; `colour_input`, `scalar_input`
# and `number_input` turn it into the Tessera forms of docs/scene-format.md ("materials").
# Everything unsupported is reported through Translator.note (the caller gathers the notes of
# one material into one warning).

# The input names and defaults are Blender 3.4's Principled BSDF (Specular 0.5 = F0 0.04).
SPECULAR_TO_F0 = 0.08

WRAP = {"REPEAT": "repeat", "EXTEND": "clamp", "CLIP": "black", "MIRROR": "mirror"}
LINEAR_SPACES = {"Non-Color", "Linear", "Linear Rec.709", "Raw", "Linear ACES", "XYZ",
                 "Filmic Log", "Linear Rec.2020", "Linear ACEScg"}
CHANNEL_LETTERS = ("r", "g", "b", "a")


class Value:
    """What a socket carries: kind "const" (values: tuple), "texture" (image node, channel None
    = the colour, 0..3 = one channel), or "vcol" (the mesh's vertex colour, channel None/0..3).
    `scale` multiplies (a number or a 3-tuple), `invert` gives 1 - t (scalars only)."""

    def __init__(self, kind, values=None, node=None, channel=None, scale=1.0, invert=False):
        self.kind = kind
        self.values = values
        self.node = node
        self.channel = channel
        self.scale = scale
        self.invert = invert


def _const_of(socket):
    value = socket.default_value
    try:
        return tuple(float(v) for v in value)
    except TypeError:
        return (float(value),)


def _grey(values):
    """Blender's colour -> float conversion (luminance weights of Rec.709)."""
    if len(values) >= 3:
        return 0.2126 * values[0] + 0.7152 * values[1] + 0.0722 * values[2]
    return values[0]


class Translator:
    """Per-material translation state: the exporter's ctx, the notes for the one warning."""

    def __init__(self, ctx, material_name):
        self.ctx = ctx
        self.material_name = material_name
        self.notes = []
        self.uses_vertex_color = False

    def note(self, message):
        if message not in self.notes:
            self.notes.append(message)

    # ---- following links ------------------------------------------------------------------

    def linked_socket(self, socket):
        """The output socket feeding `socket` (through reroutes), or None."""
        seen = 0
        while socket.is_linked and seen < 64:
            link = socket.links[0]
            if not link.is_valid or link.is_muted:
                return None
            node = link.from_node
            if node.bl_idname == "NodeReroute":
                socket = node.inputs[0]
                seen += 1
                continue
            return link.from_socket
        return None

    def value(self, socket):
        """The Value an input socket carries (its constant when unlinked)."""
        source = self.linked_socket(socket)
        if source is None:
            return Value("const", _const_of(socket))
        node = source.node
        if node.mute:
            self.note(f"input '{socket.name}': muted node '{node.name}' ignored")
            return Value("const", _const_of(socket))
        handler = VALUES.get(node.bl_idname)
        if handler is None:
            self.note(f"input '{socket.name}': node '{node.name}' ({node.bl_idname}) is not "
                      "supported, its value is used")
            return Value("const", _const_of(socket))
        result = handler(self, node, source, socket)
        return result if result is not None else Value("const", _const_of(socket))

    # ---- textures -------------------------------------------------------------------------

    def texture_name(self, node, color_space=None):
        image = node.image
        settings = getattr(image, "tessera", None)
        chosen = getattr(settings, "filter", "DEFAULT") if settings is not None else "DEFAULT"
        if chosen != "DEFAULT":
            texture_filter = chosen
        elif node.interpolation == "Closest":
            texture_filter = "point"
        else:
            texture_filter = None
        if color_space is None:
            space = image.colorspace_settings.name
            color_space = "linear" if space in LINEAR_SPACES else "srgb"
            if space not in LINEAR_SPACES and space != "sRGB":
                self.note(f"image '{image.name}': colour space '{space}' read as sRGB")
        wrap = WRAP.get(node.extension, "repeat")
        return self.ctx.texture(image, color_space=color_space, wrap=wrap, filter=texture_filter)

    def uv_set(self, node):
        """The UV set of an Image Texture node's Vector input (None = the default set)."""
        source = self.linked_socket(node.inputs["Vector"])
        while source is not None:
            src = source.node
            if src.bl_idname == "ShaderNodeUVMap":
                return self.ctx.uv_set(src.uv_map) if src.uv_map else None
            if src.bl_idname == "ShaderNodeTexCoord" and source.name == "UV":
                return None
            if src.bl_idname == "ShaderNodeMapping":
                if not _mapping_is_identity(src):
                    self.note(f"Mapping node '{src.name}': Tessera scene textures have no "
                              "texture transform, ignored")
                source = self.linked_socket(src.inputs["Vector"])
                continue
            self.note(f"image node '{node.name}': vector from '{src.name}' not supported, "
                      "the UV map is used")
            return None
        return None

    def texture_ref(self, value, color_space=None):
        """{"texture": name, "uv_set"?} for a texture Value."""
        ref = {"texture": self.texture_name(value.node, color_space)}
        uv = self.uv_set(value.node)
        if uv:
            ref["uv_set"] = uv
        return ref

    # ---- Value -> Tessera input -----------------------------------------------------------

    def colour_input(self, socket, what):
        """A colour / texture-object input (base_color, specular_tint); None = keep default."""
        value = self.value(socket)
        if value.kind == "const":
            return [_scaled(value.values[i % len(value.values)], value.scale, i)
                    for i in range(3)]
        if value.kind == "vcol":
            if what != "base_color":
                self.note(f"input '{socket.name}': a colour attribute only multiplies base "
                          "colour in Tessera, ignored")
                return None
            self.uses_vertex_color = True
            return [_scaled(1.0, value.scale, i) for i in range(3)]
        if value.channel is not None or value.invert:
            self.note(f"input '{socket.name}': a single channel / inverted texture as a "
                      "colour is not supported, the texture's colour is used")
        ref = self.texture_ref(value)
        if value.scale != 1.0:
            ref["scale"] = _vec3(value.scale)
        return ref

    def scalar_input(self, socket, factor=1.0):
        """A scalar input (number or {"texture", "channel", "scale", "invert", "uv_set"})."""
        value = self.value(socket)
        if value.kind == "const":
            return factor * _grey(value.values) * _grey(_tuple(value.scale))
        if value.kind == "vcol":
            self.note(f"input '{socket.name}': a colour attribute is not a scalar input in "
                      "Tessera, its value is used")
            return factor * _grey(_const_of(socket))
        ref = self.texture_ref(value, color_space=None)
        if value.channel:
            ref["channel"] = CHANNEL_LETTERS[value.channel]
        scale = factor * _grey(_tuple(value.scale))
        if scale != 1.0:
            ref["scale"] = scale
        if value.invert:
            ref["invert"] = True
        return ref

    def number_input(self, socket):
        """A number-only Tessera key (ior, transmission, emission strength)."""
        value = self.value(socket)
        if value.kind != "const":
            self.note(f"input '{socket.name}': only a constant maps (Tessera takes a number), "
                      "the input's value is used")
            return _grey(_const_of(socket))
        return _grey(value.values) * _grey(_tuple(value.scale))

    def normal_keys(self, socket):
        """normal_map / bump_map keys from a Normal input (Normal Map and Bump nodes)."""
        keys = {}
        source = self.linked_socket(socket)
        while source is not None:
            node = source.node
            if node.bl_idname == "ShaderNodeNormalMap":
                if node.space != "TANGENT":
                    self.note(f"Normal Map '{node.name}': only tangent space maps, ignored")
                    break
                colour = self.value(node.inputs["Color"])
                if colour.kind != "texture":
                    self.note(f"Normal Map '{node.name}': its Color is not an image, ignored")
                    break
                ref = self.texture_ref(colour)
                strength = self.number_input(node.inputs["Strength"])
                if strength != 1.0:
                    ref["strength"] = strength
                keys["normal_map"] = ref
                break
            if node.bl_idname == "ShaderNodeBump":
                height = self.value(node.inputs["Height"])
                if height.kind != "texture":
                    self.note(f"Bump '{node.name}': its Height is not an image, ignored")
                else:
                    ref = self.texture_ref(height)
                    if height.channel:
                        ref["channel"] = CHANNEL_LETTERS[height.channel]
                    strength = (self.number_input(node.inputs["Strength"])
                                * self.number_input(node.inputs["Distance"])
                                * _grey(_tuple(height.scale)))
                    if node.invert != height.invert:
                        strength = -strength
                    if height.invert:
                        self.note(f"Bump '{node.name}': an inverted height is a negated "
                                  "strength (offset ignored)")
                    ref["strength"] = strength
                    keys["bump_map"] = ref
                source = self.linked_socket(node.inputs["Normal"])
                continue
            self.note(f"input '{socket.name}': node '{node.name}' ({node.bl_idname}) is not "
                      "supported, ignored")
            break
        return keys


def _tuple(scale):
    return scale if isinstance(scale, tuple) else (scale,)


def _vec3(scale):
    s = _tuple(scale)
    return [s[i % len(s)] for i in range(3)]


def _scaled(v, scale, i):
    s = _tuple(scale)
    return v * s[i % len(s)]


def _mapping_is_identity(node):
    for name, neutral in (("Location", 0.0), ("Rotation", 0.0), ("Scale", 1.0)):
        socket = node.inputs.get(name)
        if socket is None or not socket.enabled:
            continue
        if socket.is_linked or any(abs(v - neutral) > 1e-6 for v in socket.default_value):
            return False
    return True


# ---- VALUES: output socket -> Value ---------------------------------------------------------

def _image_value(tr, node, source, target):
    if node.image is None:
        tr.note(f"image node '{node.name}' has no image, the input's value is used")
        return None
    if node.projection != "FLAT":
        tr.note(f"image node '{node.name}': {node.projection} projection read as flat (UV)")
    channel = 3 if source.name == "Alpha" else None
    return Value("texture", node=node, channel=channel)


def _separate_value(tr, node, source, target):
    if getattr(node, "mode", "RGB") != "RGB":
        tr.note(f"Separate Color '{node.name}': only RGB mode maps")
    inner = tr.value(node.inputs[0])
    index = list(node.outputs).index(source)
    if inner.kind == "const":
        return Value("const", (inner.values[index % len(inner.values)],))
    if inner.channel is not None:
        tr.note(f"Separate '{node.name}': a channel of a single channel, read as that channel")
        return inner
    return Value(inner.kind, node=inner.node, channel=index, scale=1.0)


def _vertex_color_value(tr, node, source, target):
    channel = 3 if source.name == "Alpha" else None
    return Value("vcol", channel=channel)


def _rgb_value(tr, node, source, target):
    return Value("const", _const_of(source))


def _math_value(tr, node, source, target):
    if node.operation != "MULTIPLY" or node.use_clamp:
        tr.note(f"Math '{node.name}': only an unclamped Multiply maps, the input's value is "
                "used")
        return None
    a, b = tr.value(node.inputs[0]), tr.value(node.inputs[1])
    return _multiply(tr, node, a, b)


def _multiply(tr, node, a, b):
    if a.kind == "const" and b.kind == "const":
        n = max(len(a.values), len(b.values))
        return Value("const", tuple(a.values[i % len(a.values)] * b.values[i % len(b.values)]
                                    for i in range(n)))
    if b.kind == "const":
        a, b = b, a
    if a.kind == "const":
        s = tuple(x * y for x, y in zip(_vec3(b.scale), _vec3(a.values)))
        if len(set(s)) == 1:
            s = s[0]
        return Value(b.kind, node=b.node, channel=b.channel, scale=s, invert=b.invert)
    if a.kind == "vcol" and b.kind == "texture" or a.kind == "texture" and b.kind == "vcol":
        tex = a if a.kind == "texture" else b
        tr.uses_vertex_color = True
        return tex
    tr.note(f"node '{node.name}': a product of two textures is not supported, the first is "
            "used")
    return a


def _mix_value(tr, node, source, target):
    blend = getattr(node, "blend_type", "MIX")
    if getattr(node, "data_type", "RGBA") != "RGBA" or blend != "MULTIPLY":
        tr.note(f"Mix '{node.name}': only a colour Multiply with factor 1 maps, the input's "
                "value is used")
        return None
    sockets = [s for s in node.inputs if s.enabled]
    factor, a_socket, b_socket = sockets[0], sockets[1], sockets[2]
    if factor.is_linked or abs(_grey(_const_of(factor)) - 1.0) > 1e-6:
        tr.note(f"Mix '{node.name}': only a colour Multiply with factor 1 maps, the input's "
                "value is used")
        return None
    return _multiply(tr, node, tr.value(a_socket), tr.value(b_socket))


def _invert_value(tr, node, source, target):
    fac = node.inputs["Fac"]
    if fac.is_linked or abs(fac.default_value - 1.0) > 1e-6:
        tr.note(f"Invert '{node.name}': only factor 1 maps, the input's value is used")
        return None
    inner = tr.value(node.inputs["Color"])
    if inner.kind == "const":
        return Value("const", tuple(1.0 - v for v in inner.values))
    if inner.scale != 1.0:
        tr.note(f"Invert '{node.name}': the inverse of a scaled texture is not supported")
    return Value(inner.kind, node=inner.node, channel=inner.channel, scale=inner.scale,
                 invert=not inner.invert)


VALUES = {
    "ShaderNodeTexImage": _image_value,
    "ShaderNodeSeparateRGB": _separate_value,
    "ShaderNodeSeparateColor": _separate_value,
    "ShaderNodeVertexColor": _vertex_color_value,
    "ShaderNodeRGB": _rgb_value,
    "ShaderNodeValue": _rgb_value,
    "ShaderNodeMath": _math_value,
    "ShaderNodeMixRGB": _mix_value,
    "ShaderNodeMix": _mix_value,
    "ShaderNodeInvert": _invert_value,
}


# ---- SHADERS: BSDF node -> material dict -----------------------------------------------------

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


def _glossy(tr, node):
    if node.distribution not in ("GGX", "MULTI_GGX", "SHARP"):
        tr.note(f"{node.name}: {node.distribution} distribution rendered as GGX")
    roughness = 0.0 if node.distribution == "SHARP" else tr.scalar_input(node.inputs["Roughness"])
    mat = {"type": "conductor",
           "base_color": tr.colour_input(node.inputs["Color"], "base_color"),
           "roughness": roughness}
    _nonzero(tr, node, ("Anisotropy",))
    mat.update(tr.normal_keys(node.inputs["Normal"]))
    return {k: v for k, v in mat.items() if v is not None}


def _glass(tr, node):
    if node.distribution not in ("GGX", "MULTI_GGX", "SHARP"):
        tr.note(f"{node.name}: {node.distribution} distribution rendered as GGX")
    roughness = 0.0 if node.distribution == "SHARP" else tr.scalar_input(node.inputs["Roughness"])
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
