# Shared helpers of the Blender add-on tests (run inside `blender -b --factory-startup`):
# enable the add-on from the repository, build small scenes by script, render with an engine
# and read the render result's passes back as numpy arrays.

import os
import sys
import types

import addon_utils
import bpy
import numpy as np

REPO = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def check(condition, message):
    """Fails the test with `message` unless `condition` holds; prints it when it does."""
    if not condition:
        raise AssertionError(message)
    print("ok:", message)


def enable_addon(binary):
    """Enable tessera_blender from plugins/blender and point it at `binary`."""
    sys.path.insert(0, os.path.join(REPO, "plugins", "blender"))
    addon_utils.enable("tessera_blender", default_set=True, handle_error=None)
    preferences = bpy.context.preferences.addons["tessera_blender"].preferences
    preferences.binary = binary


def arguments():
    """The arguments after Blender's `--`."""
    return sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []


def clear_scene():
    for collection in (bpy.data.objects, bpy.data.meshes, bpy.data.lights, bpy.data.cameras,
                       bpy.data.materials):
        for item in list(collection):
            collection.remove(item)


def peer_cycles():
    """The Cycles peer test's module (tests/peer_cycles/render_cycles.py): its Cycles settings
    and its Lambert material are the ones these tests compare against."""
    path = os.path.join(REPO, "tests", "peer_cycles")
    if path not in sys.path:
        sys.path.insert(0, path)
    import render_cycles
    return render_cycles


def diffuse_material(name, colour):
    """A Diffuse BSDF (roughness 0: Lambert) material, the peer test's; Tessera's grey-diffuse
    fallback path reads the same colour through the materials module."""
    material = peer_cycles().lambert_material(name, colour)
    material.diffuse_color = (*colour, 1.0)
    return material


def vertex_colour_material(name, attribute):
    """A Diffuse BSDF whose colour is the mesh's colour attribute `attribute` (Tessera: the
    vertex colour multiplying base_color, written to the .glb only for such materials)."""
    material = diffuse_material(name, (1.0, 1.0, 1.0))
    nodes = material.node_tree.nodes
    colour = nodes.new("ShaderNodeVertexColor")
    colour.layer_name = attribute
    diffuse = next(n for n in nodes if n.bl_idname == "ShaderNodeBsdfDiffuse")
    material.node_tree.links.new(colour.outputs["Color"], diffuse.inputs["Color"])
    return material


def add_camera(location=(0.0, -6.0, 2.0), target=(0.0, 0.0, 0.5), lens=35.0):
    import mathutils
    data = bpy.data.cameras.new("camera")
    data.lens = lens
    obj = bpy.data.objects.new("camera", data)
    bpy.context.scene.collection.objects.link(obj)
    obj.location = location
    direction = mathutils.Vector(target) - mathutils.Vector(location)
    obj.rotation_euler = direction.to_track_quat("-Z", "Y").to_euler()
    bpy.context.scene.camera = obj
    return obj


def add_mesh_object(name, mesh, material=None, location=(0, 0, 0)):
    obj = bpy.data.objects.new(name, mesh)
    bpy.context.scene.collection.objects.link(obj)
    obj.location = location
    if material is not None:
        mesh.materials.append(material)
    return obj


def plane_mesh(name, size):
    s = size / 2.0
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata([(-s, -s, 0), (s, -s, 0), (s, s, 0), (-s, s, 0)], [], [(0, 1, 2, 3)])
    mesh.update()
    return mesh


def cube_mesh(name, size):
    import bmesh
    mesh = bpy.data.meshes.new(name)
    bm = bmesh.new()
    bmesh.ops.create_cube(bm, size=size)
    bm.to_mesh(mesh)
    bm.free()
    return mesh


def sphere_mesh(name, radius, segments=32, rings=16):
    import bmesh
    mesh = bpy.data.meshes.new(name)
    bm = bmesh.new()
    bmesh.ops.create_uvsphere(bm, u_segments=segments, v_segments=rings, radius=radius)
    bm.to_mesh(mesh)
    bm.free()
    for polygon in mesh.polygons:
        polygon.use_smooth = True
    return mesh


def add_light(kind, name, energy, location, target=(0, 0, 0), **settings):
    import mathutils
    light = bpy.data.lights.new(name, kind)
    light.energy = energy
    for key, value in settings.items():
        setattr(light, key, value)
    obj = bpy.data.objects.new(name, light)
    bpy.context.scene.collection.objects.link(obj)
    obj.location = location
    direction = mathutils.Vector(target) - mathutils.Vector(location)
    obj.rotation_euler = direction.to_track_quat("-Z", "Y").to_euler()
    return obj


def set_world(colour):
    world = bpy.data.worlds.new("world")
    world.use_nodes = True
    background = world.node_tree.nodes["Background"]
    background.inputs["Color"].default_value = (*colour, 1.0)
    background.inputs["Strength"].default_value = 1.0
    bpy.context.scene.world = world


def set_resolution(width, height, percentage=100):
    render = bpy.context.scene.render
    render.resolution_x, render.resolution_y = width, height
    render.resolution_percentage = percentage


def render_passes(engine):
    """Render the scene with `engine`; return {pass name: (h, w, c) array, top row first}."""
    scene = bpy.context.scene
    scene.render.engine = engine
    scene.view_settings.view_transform = "Standard"
    bpy.ops.render.render()
    result = bpy.data.images["Render Result"]
    # The Render Result image exposes only the combined pixels through the API; save the
    # multi-layer EXR to read every pass.
    path = os.path.join(bpy.app.tempdir, "result_%s.exr" % engine.lower())
    settings = scene.render.image_settings
    settings.file_format = "OPEN_EXR_MULTILAYER"
    settings.color_depth = "32"
    settings.exr_codec = "ZIP"
    result.save_render(path)
    return read_multilayer(path)


def read_exr(path):
    """(channel names, (h, w, c) float array) of an EXR file, read with OpenImageIO."""
    import OpenImageIO as oiio
    image = oiio.ImageInput.open(path)
    spec = image.spec()
    pixels = np.asarray(image.read_image(0, 0, 0, spec.nchannels, oiio.FLOAT),
                        dtype=np.float32).reshape(spec.height, spec.width, spec.nchannels)
    image.close()
    return list(spec.channelnames), pixels


def read_multilayer(path):
    """{pass name: array} of a Blender multi-layer EXR (channels Layer.Pass.Channel)."""
    channel_names, pixels = read_exr(path)
    passes = {}
    for index, name in enumerate(channel_names):
        parts = name.split(".")
        pass_name = parts[-2] if len(parts) >= 2 else "Combined"
        passes.setdefault(pass_name, []).append(index)
    return {name: pixels[:, :, indices] for name, indices in passes.items()}


def configure_cycles(samples, seed, max_bounces):
    """Cycles as an unbiased path tracer with Tessera's conventions: the peer test's settings
    (tests/peer_cycles/render_cycles.py) on the current scene, whose engine stays as it was."""
    scene = bpy.context.scene
    engine = scene.render.engine
    peer_cycles().configure_cycles(
        scene, types.SimpleNamespace(spp=samples, seed=seed, threads=0), max_bounces)
    scene.render.engine = engine
    scene.render.image_settings.color_mode = "RGBA"
