# Tessera render settings (a PropertyGroup on Scene), their panel in Render Properties and the
# add-on preferences (the path of the `tessera` binary).

import bpy
from bpy.props import (BoolProperty, EnumProperty, IntProperty, PointerProperty,
                       StringProperty)

ADDON_ID = __package__


class TesseraPreferences(bpy.types.AddonPreferences):
    bl_idname = ADDON_ID

    binary: StringProperty(
        name="Tessera binary", subtype="FILE_PATH", default="",
        description="Path of the `tessera` command; empty: found on PATH, else the repository's "
        "build/bin/tessera next to the add-on source")

    def draw(self, context):
        self.layout.prop(self, "binary")


class TesseraRenderSettings(bpy.types.PropertyGroup):
    samples: IntProperty(name="Samples", default=64, min=1, max=1048576,
                         description="Samples per pixel")
    seed: IntProperty(name="Seed", default=0, min=0, description="Random seed")
    animated_seed: BoolProperty(
        name="Animated Seed", default=False,
        description="Use a different seed for each frame of an animation (as Cycles' Animated "
                    "Seed): noise changes from frame to frame instead of staying in place")
    max_bounces: IntProperty(name="Max Bounces", default=8, min=1, max=1024,
                             description="Maximum bounces per path (Tessera's max_depth)")
    look_dev: BoolProperty(name="Look Development (no shadows)", default=False,
                           description="Shadow rays are never blocked (render.shadows false)")
    bend_normals: BoolProperty(
        name="Bend Normals", default=True,
        description="Turn shading normals whose reflection of the view points below the surface "
                    "back towards it, as Cycles does (render.bend_normals)")
    bump_shadowing: BoolProperty(
        name="Bump Shadowing", default=True,
        description="Soften the diffuse terminator of normal- and bump-mapped surfaces, as Cycles "
                    "does (render.bump_shadowing)")
    texture_cache_mb: IntProperty(
        name="Texture Cache (MB)", default=0, min=0, max=1048576,
        description="Stream tiled, MIP-mapped image textures (.tx, tiled TIFF) through a tile "
                    "cache of this size instead of loading them whole; 0: off "
                    "(render.texture_cache_mb)")
    preview_aov: EnumProperty(
        name="Mask Preview", default="none",
        description="Show a mask AOV as the Combined pass",
        items=[("none", "Off", "The beauty image"),
               ("ao", "AO", "The first AO mask value"),
               ("cavity", "Cavity", "The first cavity / curvature mask value"),
               ("mask1", "Layer 1 Mask", "The final mask of layer 1 (above the bottom)"),
               ("mask2", "Layer 2 Mask", "The final mask of layer 2"),
               ("mask3", "Layer 3 Mask", "The final mask of layer 3"),
               ("mask4", "Layer 4 Mask", "The final mask of layer 4")])
    aov_mask: BoolProperty(name="Mask", default=False, description="Layer masks pass")
    aov_ao: BoolProperty(name="AO", default=False, description="AO mask pass")
    aov_cavity: BoolProperty(name="Cavity", default=False, description="Cavity mask pass")
    aov_mip_level: BoolProperty(name="MIP Level", default=False,
                                description="Texture MIP level pass")
    aov_anisotropy: BoolProperty(name="Anisotropy", default=False,
                                 description="Texture footprint anisotropy pass")


class TESSERA_PT_render(bpy.types.Panel):
    bl_label = "Tessera"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "render"
    COMPAT_ENGINES = {"TESSERA"}

    @classmethod
    def poll(cls, context):
        return context.engine in cls.COMPAT_ENGINES

    def draw(self, context):
        settings = context.scene.tessera
        layout = self.layout
        layout.use_property_split = True
        for name in ("samples", "seed", "animated_seed", "max_bounces", "look_dev",
                     "bend_normals", "bump_shadowing", "texture_cache_mb", "preview_aov"):
            layout.prop(settings, name)
        column = layout.column(heading="Tessera Passes")
        for name in ("aov_mask", "aov_ao", "aov_cavity", "aov_mip_level", "aov_anisotropy"):
            column.prop(settings, name)


def _compatible_panels():
    """Blender's own render panels that apply to Tessera (resolution, output, passes)."""
    names = ("RENDER_PT_format", "RENDER_PT_frame_range", "RENDER_PT_output",
             "RENDER_PT_format_presets", "RENDER_PT_output_views", "RENDER_PT_color_management",
             "RENDER_PT_encoding", "VIEWLAYER_PT_layer_passes", "DATA_PT_lens",
             "DATA_PT_camera", "DATA_PT_camera_dof", "DATA_PT_camera_dof_aperture",
             "DATA_PT_light", "DATA_PT_EEVEE_light", "DATA_PT_area", "DATA_PT_spot",
             "DATA_PT_context_light", "DATA_PT_context_camera", "WORLD_PT_context_world",
             "EEVEE_WORLD_PT_surface", "EEVEE_MATERIAL_PT_surface",
             "EEVEE_MATERIAL_PT_context_material", "MATERIAL_PT_preview")
    for name in names:
        panel = getattr(bpy.types, name, None)
        if panel is not None and hasattr(panel, "COMPAT_ENGINES"):
            yield panel


classes = (TesseraPreferences, TesseraRenderSettings, TESSERA_PT_render)


def register():
    for cls in classes:
        bpy.utils.register_class(cls)
    bpy.types.Scene.tessera = PointerProperty(type=TesseraRenderSettings)
    for panel in _compatible_panels():
        panel.COMPAT_ENGINES.add("TESSERA")


def unregister():
    for panel in _compatible_panels():
        panel.COMPAT_ENGINES.discard("TESSERA")
    del bpy.types.Scene.tessera
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)
