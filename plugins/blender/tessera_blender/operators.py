# File > Export > Tessera scene (.json): writes the scene the Tessera engine renders (the same
# scene_export code), meshes and saved textures next to it, so `tessera render FILE.json`
# reproduces the F12 image bit for bit.

import os

import bpy
from bpy.props import StringProperty
from bpy_extras.io_utils import ExportHelper

from . import scene_export


class TESSERA_OT_export_scene(bpy.types.Operator, ExportHelper):
    """Export the scene as a Tessera scene (JSON + binary glTF meshes)"""

    bl_idname = "export_scene.tessera"
    bl_label = "Export Tessera Scene"
    filename_ext = ".json"
    filter_glob: StringProperty(default="*.json", options={"HIDDEN"})

    def execute(self, context):
        depsgraph = context.evaluated_depsgraph_get()
        stem = os.path.splitext(os.path.basename(self.filepath))[0]
        try:
            warnings = scene_export.write_scene(depsgraph, self.filepath, stem + ".exr")
        except (scene_export.ExportError, OSError) as error:
            self.report({"ERROR"}, f"Tessera export: {error}")
            return {"CANCELLED"}
        for warning in warnings:
            self.report({"WARNING"}, f"Tessera: {warning}")
        self.report({"INFO"}, f"Tessera scene written to {self.filepath}")
        return {"FINISHED"}


def _menu(self, context):
    self.layout.operator(TESSERA_OT_export_scene.bl_idname, text="Tessera scene (.json)")


def register():
    bpy.utils.register_class(TESSERA_OT_export_scene)
    bpy.types.TOPBAR_MT_file_export.append(_menu)


def unregister():
    bpy.types.TOPBAR_MT_file_export.remove(_menu)
    bpy.utils.unregister_class(TESSERA_OT_export_scene)
