# Tessera displacement layers on a mesh with a Subdivision Surface modifier -> a Tessera
# subdivided `mesh` shape (control mesh + `subdivision` + `displacement`; docs/displacement.md).
#
# Interface used by the scene exporter:
#   subdivision_shape(obj, depsgraph, ctx) -> dict | None
#       None: export the object's evaluated (tessellated) mesh as usual. Otherwise a Tessera
#       shape object whose control mesh the function has written (ctx.mesh_path(name) -> str
#       gives a path in the export directory, relative to the scene file), to be used instead.

import bpy  # noqa: F401


def subdivision_shape(obj, depsgraph, ctx):
    """Placeholder until displacement layers land: Blender's own tessellation is exported."""
    return None


def register():
    pass


def unregister():
    pass
