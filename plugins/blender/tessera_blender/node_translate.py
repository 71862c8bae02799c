# Shader node tree -> Tessera material keys: one translator per node kind, keyed by bl_idname.
#
# Two registries:
#   SHADERS  BSDF / emission nodes plugged into the Material Output's Surface: node -> material
#            (node_shaders.py)
#   VALUES   nodes feeding a BSDF input (Image Texture, Separate RGB/Color, Color Attribute, RGB,
#            Value, Math multiply, Invert, Mix multiply): output socket -> Value
# A Value is a constant, an image channel or the vertex colour; `colour_input`, `scalar_input`
# and `number_input` turn it into the Tessera forms of docs/scene-format.md ("materials").
# Everything unsupported is reported through Translator.note (the caller gathers the notes of
# one material into one warning). Mapping nodes between a UV source and an Image Texture become
# the texture reference's "transform" (uv_mapping.py).

from . import uv_mapping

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

    def uv_source(self, node):
        """The UV set of an Image Texture node's Vector input (None = the default set) and
        the Mapping nodes on the way, nearest the image first."""
        source = self.linked_socket(node.inputs["Vector"])
        mappings = []
        while source is not None:
            src = source.node
            if src.bl_idname == "ShaderNodeUVMap":
                return (self.ctx.uv_set(src.uv_map) if src.uv_map else None), mappings
            if src.bl_idname == "ShaderNodeTexCoord" and source.name == "UV":
                return None, mappings
            if src.bl_idname == "ShaderNodeMapping":
                if not _mapping_is_identity(src):
                    mappings.append(src)
                source = self.linked_socket(src.inputs["Vector"])
                continue
            self.note(f"image node '{node.name}': vector from '{src.name}' not supported, "
                      "the UV map is used")
            return None, mappings
        return None, mappings

    def texture_ref(self, value, color_space=None):
        """{"texture": name, "uv_set"?, "transform"?} for a texture Value."""
        ref = {"texture": self.texture_name(value.node, color_space)}
        uv, mappings = self.uv_source(value.node)
        if uv:
            ref["uv_set"] = uv
        transform = uv_mapping.compose(mappings, self.note) if mappings else None
        if transform is not None:
            ref["transform"] = transform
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
