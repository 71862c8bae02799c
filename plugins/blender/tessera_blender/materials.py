# Blender material -> Tessera material (docs/scene-format.md, "materials").
#
# Interface used by the scene exporter:
#   export_material(material, ctx) -> dict   a Tessera material object (JSON-ready)
# where `ctx` (a MaterialContext from the exporter) provides
#   ctx.texture(image, color_space=None, wrap="repeat", filter=None) -> str
#       registers a bpy.types.Image as a scene texture and returns its name
#   ctx.uv_set(uv_map_name) -> int   0 or 1: the mesh's UV set for a UV Map node's map
#   ctx.warn(message)                one warning in Blender's report
# `material` may be None (an object without material): a grey diffuse.

import bpy  # noqa: F401


def export_material(material, ctx):
    """Placeholder until node-tree translation lands: grey diffuse."""
    if material is not None:
        ctx.warn(f"material '{material.name}': node trees are not translated yet, grey diffuse")
    return {"type": "diffuse", "base_color": [0.8, 0.8, 0.8]}


def register():
    pass


def unregister():
    pass
