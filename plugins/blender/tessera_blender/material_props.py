# Tessera material settings in Blender: the layer stack (up to five layers, each with PBR inputs
# and a mask) on bpy.types.Material, the texture filter on bpy.types.Image, and the Material
# Properties panel that edits them (shown only when the render engine is Tessera).

import bpy
from bpy.props import (BoolProperty, CollectionProperty, EnumProperty, FloatProperty,
                       FloatVectorProperty, IntProperty, PointerProperty, StringProperty)

MAX_LAYERS = 5

FILTERS = ("point", "bilinear", "trilinear", "ewa", "ewa-weightmap", "ewa-weightmap-quarter",
           "ewa-weightmap-1d", "ewa-stochastic")
FILTER_ITEMS = [("DEFAULT", "Default", "Tessera's default filter (the --filter option, else "
                 "ewa-weightmap); Closest interpolation gives point")] + [
    (name, name, f"Tessera's '{name}' texture filter") for name in FILTERS]

CHANNEL_ITEMS = [("0", "R", "red channel"), ("1", "G", "green channel"),
                 ("2", "B", "blue channel"), ("3", "A", "alpha channel")]

LAYER_TYPES = [("principled", "Principled", "dielectric / metal blend"),
               ("conductor", "Metal", "GGX conductor, F0 = colour"),
               ("dielectric", "Glass", "smooth or rough dielectric"),
               ("diffuse", "Diffuse", "Lambertian")]

MASK_TYPES = [("constant", "Constant", "a constant weight"),
              ("texture", "Texture", "a channel of an image"),
              ("vertex_color", "Colour Attribute", "a channel of the mesh's colour attribute"),
              ("ao", "AO", "ambient occlusion traced at shading time"),
              ("cavity", "Cavity", "concave parts (mean curvature)"),
              ("curvature", "Curvature", "convex parts (mean curvature)"),
              ("normal", "Normal Direction", "max(0, n . direction)")]


class TesseraImageSettings(bpy.types.PropertyGroup):
    filter: EnumProperty(name="Tessera Filter", items=FILTER_ITEMS, default="DEFAULT",
                         description="Texture filter Tessera uses for this image")


class TesseraMaterialLayer(bpy.types.PropertyGroup):
    name: StringProperty(name="Name", default="Layer")
    type: EnumProperty(name="Type", items=LAYER_TYPES, default="principled")
    base_color: FloatVectorProperty(name="Colour", subtype="COLOR", size=3, min=0.0, max=1.0,
                                    default=(0.8, 0.8, 0.8))
    base_color_image: PointerProperty(name="Colour Image", type=bpy.types.Image)
    roughness: FloatProperty(name="Roughness", min=0.0, max=1.0, default=0.5)
    roughness_image: PointerProperty(name="Roughness Image", type=bpy.types.Image)
    roughness_channel: EnumProperty(name="Channel", items=CHANNEL_ITEMS, default="0")
    metallic: FloatProperty(name="Metallic", min=0.0, max=1.0, default=0.0)
    metallic_image: PointerProperty(name="Metallic Image", type=bpy.types.Image)
    metallic_channel: EnumProperty(name="Channel", items=CHANNEL_ITEMS, default="0")
    specular: FloatProperty(name="Specular F0", min=0.0, max=1.0, default=0.04)
    ior: FloatProperty(name="IOR", min=1.0, max=4.0, default=1.5)
    normal_image: PointerProperty(name="Normal Map", type=bpy.types.Image)
    normal_strength: FloatProperty(name="Strength", min=0.0, max=10.0, default=1.0)

    mask_type: EnumProperty(name="Mask", items=MASK_TYPES, default="constant")
    mask_value: FloatProperty(name="Value", min=0.0, max=1.0, default=1.0)
    mask_image: PointerProperty(name="Mask Image", type=bpy.types.Image)
    mask_channel: EnumProperty(name="Channel", items=CHANNEL_ITEMS, default="0")
    mask_radius: FloatProperty(name="Radius", min=1e-4, default=1.0, subtype="DISTANCE")
    mask_rays: IntProperty(name="Rays", min=1, max=256, default=8)
    mask_scale: FloatProperty(name="Scale", min=0.0, default=1.0)
    mask_direction: FloatVectorProperty(name="Direction", size=3, subtype="DIRECTION",
                                        default=(0.0, 0.0, 1.0))
    mask_invert: BoolProperty(name="Invert", default=False)
    mask_contrast: FloatProperty(name="Contrast", min=0.0, default=1.0)
    mask_use_threshold: BoolProperty(name="Threshold", default=False)
    mask_threshold: FloatProperty(name="Threshold", min=0.0, max=1.0, default=0.5)
    mask_softness: FloatProperty(name="Softness", min=0.0, max=1.0, default=0.0)


class TesseraMaterialSettings(bpy.types.PropertyGroup):
    use_layers: BoolProperty(name="Layer Stack", default=False,
                             description="Render this material as a Tessera layered material")
    use_node_tree_as_base: BoolProperty(
        name="Node Tree as Base", default=True,
        description="The node tree's surface is the bottom layer, the stack goes above it")
    layers: CollectionProperty(type=TesseraMaterialLayer)
    layer_index: IntProperty(default=0)


def _material(context):
    return getattr(context, "material", None)


class TESSERA_UL_layers(bpy.types.UIList):
    def draw_item(self, context, layout, data, item, icon, active_data, active_prop):
        row = layout.row(align=True)
        row.prop(item, "name", text="", emboss=False, icon="MATERIAL")
        row.label(text=item.mask_type.replace("_", " "))


class TESSERA_OT_layer_add(bpy.types.Operator):
    bl_idname = "tessera.layer_add"
    bl_label = "Add Layer"
    bl_description = "Add a layer on top of the stack (at most five layers)"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        mat = _material(context)
        return mat is not None and len(mat.tessera.layers) < MAX_LAYERS

    def execute(self, context):
        settings = _material(context).tessera
        layer = settings.layers.add()
        layer.name = f"Layer {len(settings.layers)}"
        settings.layer_index = len(settings.layers) - 1
        return {"FINISHED"}


class TESSERA_OT_layer_remove(bpy.types.Operator):
    bl_idname = "tessera.layer_remove"
    bl_label = "Remove Layer"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        mat = _material(context)
        return mat is not None and len(mat.tessera.layers) > 0

    def execute(self, context):
        settings = _material(context).tessera
        settings.layers.remove(settings.layer_index)
        settings.layer_index = max(0, min(settings.layer_index, len(settings.layers) - 1))
        return {"FINISHED"}


class TESSERA_OT_layer_move(bpy.types.Operator):
    bl_idname = "tessera.layer_move"
    bl_label = "Move Layer"
    bl_options = {"REGISTER", "UNDO"}
    direction: EnumProperty(items=[("UP", "Up", ""), ("DOWN", "Down", "")])

    @classmethod
    def poll(cls, context):
        mat = _material(context)
        return mat is not None and len(mat.tessera.layers) > 1

    def execute(self, context):
        settings = _material(context).tessera
        i = settings.layer_index
        j = i + 1 if self.direction == "UP" else i - 1
        if 0 <= j < len(settings.layers):
            settings.layers.move(i, j)
            settings.layer_index = j
        return {"FINISHED"}


def _image_row(layout, owner, prop, image_prop, channel_prop=None):
    row = layout.row(align=True)
    row.prop(owner, prop)
    row.prop(owner, image_prop, text="")
    if channel_prop and getattr(owner, image_prop) is not None:
        row.prop(owner, channel_prop, text="")


def _draw_mask(layout, layer):
    box = layout.box()
    box.prop(layer, "mask_type")
    kind = layer.mask_type
    if kind == "constant":
        box.prop(layer, "mask_value")
    elif kind == "texture":
        row = box.row(align=True)
        row.prop(layer, "mask_image", text="")
        row.prop(layer, "mask_channel", text="")
    elif kind == "vertex_color":
        box.prop(layer, "mask_channel")
    elif kind == "ao":
        row = box.row(align=True)
        row.prop(layer, "mask_radius")
        row.prop(layer, "mask_rays")
    elif kind in ("cavity", "curvature"):
        box.prop(layer, "mask_scale")
    elif kind == "normal":
        box.prop(layer, "mask_direction")
    row = box.row(align=True)
    row.prop(layer, "mask_invert")
    row.prop(layer, "mask_contrast")
    row = box.row(align=True)
    row.prop(layer, "mask_use_threshold")
    sub = row.row(align=True)
    sub.active = layer.mask_use_threshold
    sub.prop(layer, "mask_threshold", text="")
    sub.prop(layer, "mask_softness")


def material_images(material):
    """Every image the material uses: Image Texture nodes and the layer stack."""
    images = []
    if material.use_nodes and material.node_tree is not None:
        for node in material.node_tree.nodes:
            if node.bl_idname == "ShaderNodeTexImage" and node.image is not None:
                images.append(node.image)
    for layer in material.tessera.layers:
        for name in ("base_color_image", "roughness_image", "metallic_image", "normal_image",
                     "mask_image"):
            image = getattr(layer, name)
            if image is not None:
                images.append(image)
    unique = []
    for image in images:
        if image not in unique:
            unique.append(image)
    return unique


class TESSERA_PT_material(bpy.types.Panel):
    bl_idname = "TESSERA_PT_material"
    bl_label = "Tessera Layers"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "material"
    COMPAT_ENGINES = {"TESSERA"}

    @classmethod
    def poll(cls, context):
        return (context.scene.render.engine in cls.COMPAT_ENGINES
                and _material(context) is not None)

    def draw_header(self, context):
        self.layout.prop(_material(context).tessera, "use_layers", text="")

    def draw(self, context):
        layout = self.layout
        settings = _material(context).tessera
        layout.active = settings.use_layers
        layout.prop(settings, "use_node_tree_as_base")
        row = layout.row()
        row.template_list("TESSERA_UL_layers", "", settings, "layers", settings, "layer_index",
                          rows=3, maxrows=MAX_LAYERS)
        col = row.column(align=True)
        col.operator("tessera.layer_add", icon="ADD", text="")
        col.operator("tessera.layer_remove", icon="REMOVE", text="")
        col.separator()
        col.operator("tessera.layer_move", icon="TRIA_UP", text="").direction = "UP"
        col.operator("tessera.layer_move", icon="TRIA_DOWN", text="").direction = "DOWN"
        if not 0 <= settings.layer_index < len(settings.layers):
            return
        layer = settings.layers[settings.layer_index]
        layout.prop(layer, "type")
        _image_row(layout, layer, "base_color", "base_color_image")
        _image_row(layout, layer, "roughness", "roughness_image", "roughness_channel")
        _image_row(layout, layer, "metallic", "metallic_image", "metallic_channel")
        row = layout.row(align=True)
        row.prop(layer, "specular")
        row.prop(layer, "ior")
        row = layout.row(align=True)
        row.prop(layer, "normal_image")
        row.prop(layer, "normal_strength")
        # The bottom layer has no mask: the node tree when it is the base, else the first.
        if settings.use_node_tree_as_base or settings.layer_index > 0:
            _draw_mask(layout, layer)


class TESSERA_PT_material_textures(bpy.types.Panel):
    bl_idname = "TESSERA_PT_material_textures"
    bl_label = "Tessera Texture Filters"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "material"
    bl_options = {"DEFAULT_CLOSED"}
    COMPAT_ENGINES = {"TESSERA"}

    @classmethod
    def poll(cls, context):
        return (context.scene.render.engine in cls.COMPAT_ENGINES
                and _material(context) is not None)

    def draw(self, context):
        images = material_images(_material(context))
        if not images:
            self.layout.label(text="No images")
        for image in images:
            row = self.layout.row()
            row.label(text=image.name, icon="IMAGE_DATA")
            row.prop(image.tessera, "filter", text="")


classes = (TesseraImageSettings, TesseraMaterialLayer, TesseraMaterialSettings,
           TESSERA_UL_layers, TESSERA_OT_layer_add, TESSERA_OT_layer_remove,
           TESSERA_OT_layer_move, TESSERA_PT_material, TESSERA_PT_material_textures)


def register():
    for cls in classes:
        bpy.utils.register_class(cls)
    bpy.types.Image.tessera = PointerProperty(type=TesseraImageSettings)
    bpy.types.Material.tessera = PointerProperty(type=TesseraMaterialSettings)


def unregister():
    del bpy.types.Material.tessera
    del bpy.types.Image.tessera
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)
