# Times the Blender add-on's control-mesh export (tessera_blender.displacement.subdivision_shape)
# for an N x N grid of quads with a Subdivision Surface modifier and one displacement layer.
#
#   blender -b --factory-startup --python bench/blender/control_mesh_export.py -- N [RUNS]
#
# Prints one line per run: quads, seconds, OBJ bytes (docs/BENCHMARKS.md, "Blender add-on").

import os
import sys
import tempfile
import time

import bpy

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(REPO, "plugins", "blender"))
sys.path.insert(0, os.path.join(REPO, "tests", "blender"))

import material_ctx  # noqa: E402
import tessera_blender  # noqa: E402
from tessera_blender import displacement  # noqa: E402


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    n = int(argv[0]) if argv else 1000
    runs = int(argv[1]) if len(argv) > 1 else 3
    tessera_blender.register()
    bpy.ops.mesh.primitive_grid_add(x_subdivisions=n, y_subdivisions=n, size=2.0)
    obj = bpy.context.object
    obj.modifiers.new("Subdivision", "SUBSURF")
    obj.tessera_displacement.layers.add().image = bpy.data.images.new("height", 8, 8)
    ctx = material_ctx.StandInCtx(tempfile.mkdtemp(prefix="tessera-bench-"))
    depsgraph = bpy.context.evaluated_depsgraph_get()
    for _ in range(runs):
        start = time.perf_counter()
        shape = displacement.subdivision_shape(obj, depsgraph, ctx)
        seconds = time.perf_counter() - start
        print(f"control mesh: {len(obj.data.polygons)} quads, {seconds:.2f} s, "
              f"{os.path.getsize(shape['file'])} bytes")


main()
