# Export speed of the Blender add-on's scene exporter (docs/BENCHMARKS.md, "Blender export"):
# a grid of about N million triangles (smooth shaded, one UV map, a colour attribute) exported
# to a Tessera scene (the .glb written by foreach_get + numpy), timed R times; prints the
# median and each run.
#
#   blender -b --factory-startup --python bench/blender/scene_export_bench.py -- [MTRIS] [R]

import os
import statistics
import sys
import tempfile
import time

import bpy

REPO = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(REPO, "plugins", "blender"))

import addon_utils  # noqa: E402


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    million = float(argv[0]) if argv else 1.0
    repeats = int(argv[1]) if len(argv) > 1 else 3
    addon_utils.enable("tessera_blender", default_set=True)
    from tessera_blender import scene_export
    side = int(round((million * 1e6 / 2.0) ** 0.5)) + 1  # vertices per side
    bpy.ops.mesh.primitive_grid_add(x_subdivisions=side, y_subdivisions=side, size=10.0,
                                    calc_uvs=True)
    grid = bpy.context.active_object
    grid.data.polygons.foreach_set("use_smooth", [True] * len(grid.data.polygons))
    grid.data.color_attributes.new("tint", "FLOAT_COLOR", "POINT")
    grid.data.update()
    bpy.context.scene.render.engine = "TESSERA"
    depsgraph = bpy.context.evaluated_depsgraph_get()
    grid.data.calc_loop_triangles()
    triangles = len(grid.data.loop_triangles)
    times = []
    for _ in range(repeats):
        directory = tempfile.mkdtemp(prefix="tessera-export-bench-")
        start = time.perf_counter()
        scene_export.export_scene(depsgraph, directory)
        times.append(time.perf_counter() - start)
        size = sum(os.path.getsize(os.path.join(directory, "meshes", f))
                   for f in os.listdir(os.path.join(directory, "meshes")))
        scene_export.clear_directory(directory)
    print(f"scene export: {triangles} triangles, .glb {size / 1e6:.1f} MB, median "
          f"{statistics.median(times):.2f} s over {repeats} runs "
          f"({', '.join('%.2f' % t for t in times)})")


main()
