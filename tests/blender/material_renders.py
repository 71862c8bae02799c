# The rendering half of the Blender material tests (test_materials.py): materials exported by
# tessera_blender rendered by `tessera render` through the stand-in context, and diffuse /
# emissive ones compared with Cycles' mean colour and per-block means.

import math
import os
import subprocess

import bpy
import numpy as np

import material_ctx
from material_checks import check, checker, image, new_material, output_of, replace_surface, \
    tex_node
from tessera_blender import materials

# Cycles and Tessera both estimate the same integral (Lambert or emission, uniform sky), so the
# mean colours differ by the Monte Carlo noise of the two estimates (48x48 pixels, 32 spp: the
# standard error of the mean is < 0.3 %), the texture filters (Cycles' bilinear/Closest vs
# Tessera's EWA over the same texels: < 1 % on a mean) and the sRGB decoding (both exact).
# 3 % leaves room for the checker's partial squares at the frame border.
MEAN_TOLERANCE = 0.03
# Per 12x12-pixel block (relative to the brightest block): the same texels under the same UVs
# (the plane's own mesh is rendered), so only the checker edges differ — about 70 of a block's
# 144 pixels straddle one, and there the two renderers' sub-pixel sample positions (32
# samples, different patterns) estimate the covered fraction differently. Observed: <= 1.2 %.
BLOCK_TOLERANCE = 0.03


def run_tessera(args, path):
    result = subprocess.run([args.tessera, "render", path, "--threads", "2"],
                            capture_output=True, text=True)
    check(result.returncode == 0, f"tessera renders {os.path.basename(path)} "
          f"({result.stderr.strip()[-400:]})")
    return result.returncode == 0


def read_exr(path):
    img = bpy.data.images.load(path)
    w, h = img.size
    pixels = np.empty(w * h * 4, np.float32)
    img.pixels.foreach_get(pixels)
    bpy.data.images.remove(img)
    return pixels.reshape(h, w, 4)[..., :3]


CAMERA = {"position": [0, 0, 3], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_y": 30}
BLOCKS = 4


def plane_scene(mat, world):
    """A fresh Blender scene: a 2x2 plane with `mat`, the test camera, a uniform world."""
    scene = bpy.context.scene
    for obj in list(scene.objects):
        bpy.data.objects.remove(obj)
    bpy.ops.mesh.primitive_plane_add(size=2.0)
    plane = bpy.context.object
    plane.data.materials.append(mat)
    cam = bpy.data.cameras.new("cam")
    cam.angle = math.radians(CAMERA["fov_y"])
    cam_obj = bpy.data.objects.new("cam", cam)
    cam_obj.location = (0, 0, 3)
    scene.collection.objects.link(cam_obj)
    scene.camera = cam_obj
    scene.world.use_nodes = True
    scene.world.node_tree.nodes["Background"].inputs["Color"].default_value = (*world, 1.0)
    scene.world.node_tree.nodes["Background"].inputs["Strength"].default_value = 1.0
    return plane


def cycles_render(path, spp=32):
    """Cycles as an unbiased path tracer with Tessera's conventions (as tests/peer_cycles)."""
    scene = bpy.context.scene
    scene.render.engine = "CYCLES"
    cycles = scene.cycles
    cycles.device = "CPU"
    cycles.samples = spp
    cycles.use_adaptive_sampling = False
    cycles.use_denoising = False
    cycles.sample_clamp_direct = cycles.sample_clamp_indirect = 0.0
    cycles.light_sampling_threshold = 0.0
    cycles.pixel_filter_type = "BOX"
    cycles.filter_width = 1.0
    cycles.max_bounces = 4
    scene.render.resolution_x = scene.render.resolution_y = 48
    scene.render.resolution_percentage = 100
    scene.render.threads_mode = "FIXED"
    scene.render.threads = 2
    scene.view_settings.view_transform = "Standard"
    scene.view_settings.look = "None"
    scene.render.image_settings.file_format = "OPEN_EXR"
    scene.render.image_settings.color_depth = "32"
    scene.render.filepath = path
    scene.render.use_file_extension = False
    bpy.ops.render.render(write_still=True)
    return read_exr(path)


def block_means(img):
    h, w = img.shape[:2]
    return img.reshape(BLOCKS, h // BLOCKS, BLOCKS, w // BLOCKS, 3).mean(axis=(1, 3))


def compare(args, ctx, name, mat, world, lights):
    """Renders `mat` on the plane with tessera (the plane's own mesh and UVs) and Cycles;
    checks the mean colour and the means of 4x4 blocks. Returns the worst deviations."""
    plane = plane_scene(mat, world)
    out = materials.export_material(mat, ctx)
    shape = {"type": "mesh", "file": material_ctx.write_mesh_obj(ctx, plane, name + ".obj")}
    scene = material_ctx.scene(ctx, out, shape, camera=CAMERA, lights=lights, spp=32,
                               output=name + ".exr")
    path = material_ctx.write_scene(ctx, scene, name + ".json")
    if not run_tessera(args, path):
        return
    tessera = read_exr(os.path.join(ctx.directory, name + ".exr"))
    if args.no_cycles:
        print(f"{name}: tessera mean {tessera.reshape(-1, 3).mean(0)}")
        return
    cycles = cycles_render(os.path.join(ctx.directory, name + "_cycles.exr"))
    t_mean, c_mean = tessera.reshape(-1, 3).mean(0), cycles.reshape(-1, 3).mean(0)
    mean_dev = np.abs(t_mean / np.maximum(c_mean, 1e-6) - 1.0).max()
    t_blocks, c_blocks = block_means(tessera), block_means(cycles)
    block_dev = (np.abs(t_blocks - c_blocks) / np.maximum(c_blocks.max(), 1e-6)).max()
    print(f"AGREEMENT {name}: tessera mean {t_mean} cycles mean {c_mean}: mean deviation "
          f"{mean_dev:.3%}, worst 12x12-pixel block {block_dev:.3%} (of the brightest block)")
    check(mean_dev < MEAN_TOLERANCE, f"{name}: mean colour within {MEAN_TOLERANCE:.0%} of "
          f"Cycles ({mean_dev:.3%})")
    check(block_dev < BLOCK_TOLERANCE, f"{name}: every 12x12 block within "
          f"{BLOCK_TOLERANCE:.0%} of Cycles ({block_dev:.3%})")


def render_tests(args, ctx, emission_mat, layered_mat, disp_shape):
    # Lambert with an sRGB checker texture under a uniform sky of radiance 0.5. Closest
    # interpolation (-> Tessera's point filter): with Linear, Cycles' mean came out 11-15 %
    # lower in the channels where the two colours differ most, as if it interpolated the 8-bit
    # sRGB texels before decoding them, while Tessera filters decoded (linear) texels.
    mat, nodes, links = new_material("Diffuse checker")
    diffuse = replace_surface(mat, "ShaderNodeBsdfDiffuse")
    tex = tex_node(nodes, image("diffuse_checker", checker(16, 64, (0.9, 0.5, 0.1),
                                                           (0.2, 0.4, 0.7))),
                   interpolation="Closest")
    links.new(tex.outputs["Color"], diffuse.inputs["Color"])
    sky = {"type": "environment", "radiance": [0.5, 0.5, 0.5]}
    compare(args, ctx, "diffuse_checker", mat, (0.5, 0.5, 0.5), [sky])

    # The same through a Mapping node (Point: offset, Z rotation 30 degrees, non-uniform scale)
    # fed by a UV Map node: the exported texture transform must put the checker where Cycles
    # does, block by block.
    mat, nodes, links = new_material("Diffuse mapped checker")
    diffuse = replace_surface(mat, "ShaderNodeBsdfDiffuse")
    tex = tex_node(nodes, image("diffuse_mapped", checker(8, 64, (0.9, 0.5, 0.1),
                                                          (0.2, 0.4, 0.7))),
                   interpolation="Closest")
    mapping = nodes.new("ShaderNodeMapping")
    mapping.inputs["Location"].default_value = (0.15, -0.1, 0.0)
    mapping.inputs["Rotation"].default_value = (0.0, 0.0, math.radians(30.0))
    mapping.inputs["Scale"].default_value = (1.5, 0.75, 1.0)
    uv = nodes.new("ShaderNodeUVMap")
    uv.uv_map = "UVMap"
    links.new(uv.outputs["UV"], mapping.inputs["Vector"])
    links.new(mapping.outputs["Vector"], tex.inputs["Vector"])
    links.new(tex.outputs["Color"], diffuse.inputs["Color"])
    compare(args, ctx, "diffuse_mapped", mat, (0.5, 0.5, 0.5), [sky])
    compare(args, ctx, "emission", emission_mat, (0.0, 0.0, 0.0), [])

    # Two Diffuse BSDFs mixed by a texture: Tessera's layered material blends base colours,
    # which for two Lambert lobes is exactly Cycles' mix of the BSDFs.
    mat, nodes, links = new_material("Mixed diffuse")
    for node in list(nodes):
        if node.bl_idname == "ShaderNodeBsdfPrincipled":
            nodes.remove(node)
    red, blue = nodes.new("ShaderNodeBsdfDiffuse"), nodes.new("ShaderNodeBsdfDiffuse")
    red.inputs["Color"].default_value = (0.8, 0.1, 0.05, 1.0)
    blue.inputs["Color"].default_value = (0.05, 0.2, 0.7, 1.0)
    mix = nodes.new("ShaderNodeMixShader")
    fac = tex_node(nodes, image("mix_factor", checker(4, 16, (0.2, 0.2, 0.2), (0.9, 0.9, 0.9)),
                                "Non-Color"), interpolation="Closest")
    links.new(fac.outputs["Color"], mix.inputs["Fac"])
    links.new(red.outputs[0], mix.inputs[1])
    links.new(blue.outputs[0], mix.inputs[2])
    links.new(mix.outputs[0], output_of(nodes).inputs["Surface"])
    compare(args, ctx, "mixed_diffuse", mat, (0.5, 0.5, 0.5), [sky])

    # An Emission node with an image (Closest) as its colour -> emissive + emission_texture.
    mat, nodes, links = new_material("Emission texture")
    emission = replace_surface(mat, "ShaderNodeEmission")
    emission.inputs["Strength"].default_value = 1.5
    tex = tex_node(nodes, image("emission_checker", checker(8, 32, (1.0, 0.6, 0.2),
                                                            (0.1, 0.2, 0.9))),
                   interpolation="Closest")
    links.new(tex.outputs["Color"], emission.inputs["Color"])
    compare(args, ctx, "emission_texture", mat, (0.0, 0.0, 0.0), [])

    # Layered: red base, blue top masked by the colour attribute's red channel (1 on the left
    # half of the quad's OBJ, 0 on the right).
    obj_path = os.path.join(ctx.directory, "vcol_quad.obj")
    with open(obj_path, "w") as f:
        f.write("v -1 -1 0 1 0 0\nv 0 -1 0 1 0 0\nv 0 1 0 1 0 0\nv -1 1 0 1 0 0\n"
                "v 0.001 -1 0 0 0 0\nv 1 -1 0 0 0 0\nv 1 1 0 0 0 0\nv 0.001 1 0 0 0 0\n"
                "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\nf 5/1 6/2 7/3 8/4\n")
    out = materials.export_material(layered_mat, ctx)
    scene = material_ctx.scene(ctx, out, {"type": "mesh", "file": obj_path}, camera=CAMERA,
                               lights=[sky], spp=8, output="layered.exr")
    path = material_ctx.write_scene(ctx, scene, "layered.json")
    if run_tessera(args, path):
        img = read_exr(os.path.join(ctx.directory, "layered.exr"))
        left, right = img[:, :20].reshape(-1, 3).mean(0), img[:, 28:].reshape(-1, 3).mean(0)
        print("layered left", left, "right", right)
        check(left[2] > 2 * left[0] and right[0] > 2 * right[2],
              "layered: the colour-attribute mask shows the top layer where red = 1")

    # The displaced control mesh renders (tessellated by OpenSubdiv inside tessera).
    # Against the same control mesh undisplaced (scale 0), the displaced one must differ: its
    # bricks occlude the sky in their grooves.
    images = []
    for name, scale in (("displaced", None), ("undisplaced", 0.0)):
        shape = dict(disp_shape)
        if scale is not None:
            shape["displacement"] = [dict(layer, scale=scale) for layer in shape["displacement"]]
        scene = material_ctx.scene(ctx, {"type": "diffuse"}, shape, camera=CAMERA,
                                   lights=[sky], spp=4, output=name + ".exr")
        if run_tessera(args, material_ctx.write_scene(ctx, scene, name + ".json")):
            images.append(read_exr(os.path.join(ctx.directory, name + ".exr")))
    if len(images) == 2:
        difference = float(np.abs(images[0] - images[1]).mean())
        check(difference > 0.005, f"displacement: visible in the render (mean |difference| "
              f"{difference:.4f})")
