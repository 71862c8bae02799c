# Blender add-on test (runs inside `blender -b --factory-startup`): renders a small scene with
# the Tessera engine whose binary is BINARY — a missing file, or a stand-in that fails like the
# CLI does on bad input (a message on stderr, exit status 2). run_blender_test.py checks that
# Blender's report (raised by the render operator in background mode, printed here as
# "REPORT: ...") is a readable "Error: Tessera: ..." message and no Python traceback appears.
#
#   blender -b --factory-startup --python error_report_test.py -- BINARY

import os
import sys

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_scene as bs  # noqa: E402


def main():
    binary = bs.arguments()[0]
    bs.enable_addon(binary)
    bs.clear_scene()
    bs.set_resolution(16, 12)
    bs.add_mesh_object("floor", bs.plane_mesh("floor", 4))
    bs.add_camera()
    bpy.context.scene.render.engine = "TESSERA"
    try:
        bpy.ops.render.render()
    except RuntimeError as error:
        # In background mode the operator raises the engine's ERROR report.
        print("REPORT:", error)
        return
    print("error_report_test: no error was reported")


main()
