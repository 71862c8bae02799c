# Tessera render engine for Blender: an add-on that exports the evaluated scene to a Tessera
# scene (JSON + binary mesh files), renders it with the `tessera` command-line renderer and
# loads the multi-layer EXR back into Blender's render result.
#
# Modules (each registers its own classes):
#   materials     Blender material (node tree + Tessera material settings) -> Tessera material
#                 (node_translate: the node table; material_props: layer stack, image filters)
#   displacement  Tessera displacement layers of a subdivided mesh -> a control-mesh shape
#   properties    the Tessera render settings (Render Properties) and add-on preferences
#   engine        the RenderEngine: export, run the CLI, load the EXR passes
#   operators     File > Export > Tessera scene (.json)
#   scene_export, mesh_data, glb, lights: the depsgraph -> scene JSON + .glb exporter

bl_info = {
    "name": "Tessera",
    "author": "Tessera developers",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "Render Properties > Render Engine > Tessera",
    "description": "Tessera path tracer with the EWA / layered-material texturing workflow",
    "category": "Render",
}

from . import materials, displacement  # noqa: E402
from . import properties, engine, operators  # noqa: E402

_modules = (materials, displacement, properties, engine, operators)


def register():
    for module in _modules:
        module.register()


def unregister():
    for module in reversed(_modules):
        module.unregister()
