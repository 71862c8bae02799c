# Shared pieces of the Blender material tests (test_materials.py, material_renders.py): the
# check log and the builders of images, materials and Image Texture nodes.

import bpy
import numpy as np

FAILURES = []


def check(condition, message):
    if not condition:
        FAILURES.append(message)
        print("FAIL:", message)
    else:
        print("ok:", message)


def image(name, pixels, colorspace="sRGB"):
    """A generated image from an (h, w, 4) float array (row 0 = bottom, as Blender)."""
    h, w = pixels.shape[:2]
    img = bpy.data.images.new(name, w, h, alpha=True)
    img.colorspace_settings.name = colorspace  # first: it regenerates a generated image
    img.pixels.foreach_set(np.ascontiguousarray(pixels, np.float32).ravel())
    img.update()
    return img


def checker(n, size, c0, c1):
    y, x = np.mgrid[0:size, 0:size]
    on = ((x * n // size) + (y * n // size)) % 2 == 1
    out = np.empty((size, size, 4), np.float32)
    out[...] = (*c0, 1.0)
    out[on] = (*c1, 1.0)
    return out


def new_material(name):
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    return mat, mat.node_tree.nodes, mat.node_tree.links


def output_of(nodes):
    return next(n for n in nodes if n.bl_idname == "ShaderNodeOutputMaterial")


def replace_surface(mat, bl_idname):
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    for node in list(nodes):
        if node.bl_idname == "ShaderNodeBsdfPrincipled":
            nodes.remove(node)
    shader = nodes.new(bl_idname)
    links.new(shader.outputs[0], output_of(nodes).inputs["Surface"])
    return shader


def tex_node(nodes, img, **settings):
    node = nodes.new("ShaderNodeTexImage")
    node.image = img
    for key, value in settings.items():
        setattr(node, key, value)
    return node


# ---- JSON checks ----------------------------------------------------------------------------
