# Renders docs/images/blender-example.png with the Tessera engine (run inside
# `blender -b --factory-startup --python make_example_image.py -- TESSERA OUT.png`): instanced
# cubes coloured by a colour attribute on a floor, a smooth sphere, a sun, a rectangular area
# light, a sky-coloured world and a depth-of-field camera.

import math
import os
import sys

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_scene as bs  # noqa: E402


def main():
    tessera, output = bs.arguments()[:2]
    bs.enable_addon(tessera)
    bs.clear_scene()
    bs.set_resolution(400, 240)
    grey = bs.diffuse_material("grey", (0.8, 0.8, 0.8))
    bs.add_mesh_object("floor", bs.plane_mesh("floor", 30), grey)
    cube = bs.cube_mesh("cube", 0.8)
    cube.materials.append(bs.vertex_colour_material("tinted", "tint"))
    colours = cube.color_attributes.new("tint", "FLOAT_COLOR", "CORNER")
    for polygon in cube.polygons:
        hue = polygon.index / 6.0
        rgb = (0.5 + 0.4 * math.cos(6.283 * hue), 0.5 + 0.4 * math.cos(6.283 * (hue - 0.33)),
               0.5 + 0.4 * math.cos(6.283 * (hue - 0.67)))
        for loop in polygon.loop_indices:
            colours.data[loop].color = (*rgb, 1.0)
    for i in range(7):
        obj = bpy.data.objects.new("cube%d" % i, cube)
        bpy.context.scene.collection.objects.link(obj)
        angle = 0.9 * i - 2.7
        obj.location = (3.0 * math.sin(angle), 3.0 * math.cos(angle) - 1.0, 0.4)
        obj.rotation_euler = (0.0, 0.0, 0.4 * i)
    bs.add_mesh_object("ball", bs.sphere_mesh("ball", 1.0, 64, 32), grey, (0.0, 0.0, 1.0))
    bs.add_light("SUN", "sun", 1.0, (0, 0, 10), (2.0, 1.0, 0.0), angle=math.radians(3.0))
    bs.add_light("AREA", "area", 120.0, (-3.0, -3.0, 4.0), (0.0, 0.0, 0.5), shape="RECTANGLE",
                 size=2.0, size_y=1.0)
    bs.set_world((0.12, 0.15, 0.2))
    camera = bs.add_camera((0.0, -7.5, 3.0), (0.0, 0.0, 0.7), lens=40.0)
    camera.data.dof.use_dof = True
    camera.data.dof.aperture_fstop = 1.4
    camera.data.dof.focus_distance = 7.8
    settings = bpy.context.scene.tessera
    settings.samples = 128
    scene = bpy.context.scene
    scene.render.engine = "TESSERA"
    scene.view_settings.view_transform = "Standard"
    bpy.ops.render.render()
    scene.render.image_settings.file_format = "PNG"
    scene.render.image_settings.color_mode = "RGB"
    bpy.data.images["Render Result"].save_render(output)
    print("wrote", output)


main()
