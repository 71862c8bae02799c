# Material and displacement export tests, run inside Debian's Blender 3.4:
#
#   blender -b --factory-startup --python-exit-code 1 --python tests/blender/test_materials.py \
#       -- --tessera build/bin/tessera --out DIR
#
# Builds materials by script, checks the Tessera JSON that tessera_blender.materials and
# tessera_blender.displacement produce, renders some with `tessera render` (through the stand-in
# exporter context of material_ctx.py) and compares diffuse and emissive ones with Cycles' mean
# colour. Exits non-zero on the first failed check (with --python-exit-code 1).

import argparse
import os
import sys

import bpy
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(REPO, "plugins", "blender"))
sys.path.insert(0, HERE)

import material_ctx  # noqa: E402
import tessera_blender  # noqa: E402
from material_checks import FAILURES, check, checker, image, new_material, output_of, \
    replace_surface, tex_node  # noqa: E402
from material_renders import render_tests  # noqa: E402
from tessera_blender import displacement, materials  # noqa: E402


def arguments():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    parser = argparse.ArgumentParser()
    parser.add_argument("--tessera", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--no-cycles", action="store_true")
    return parser.parse_args(argv)


# ---- building blocks ------------------------------------------------------------------------


def test_principled_textures(ctx):
    mat, nodes, links = new_material("Principled textures")
    bsdf = nodes["Principled BSDF"]
    base = tex_node(nodes, image("base", checker(4, 16, (0.9, 0.2, 0.1), (0.1, 0.3, 0.8))))
    packed = tex_node(nodes, image("metal_rough", checker(2, 8, (0, 0.4, 1), (0, 0.7, 0)),
                                   "Non-Color"), extension="EXTEND", interpolation="Closest")
    normal = tex_node(nodes, image("normal", checker(2, 8, (0.5, 0.5, 1), (0.6, 0.5, 0.9)),
                                   "Non-Color"), extension="CLIP")
    normal.image.tessera.filter = "ewa"
    uv = nodes.new("ShaderNodeUVMap")
    uv.uv_map = "UVMap.001"
    links.new(uv.outputs["UV"], normal.inputs["Vector"])
    sep = nodes.new("ShaderNodeSeparateColor")
    nmap = nodes.new("ShaderNodeNormalMap")
    nmap.inputs["Strength"].default_value = 0.7
    links.new(base.outputs["Color"], bsdf.inputs["Base Color"])
    links.new(packed.outputs["Color"], sep.inputs["Color"])
    links.new(sep.outputs["Green"], bsdf.inputs["Roughness"])
    links.new(sep.outputs["Blue"], bsdf.inputs["Metallic"])
    links.new(normal.outputs["Color"], nmap.inputs["Color"])
    links.new(nmap.outputs["Normal"], bsdf.inputs["Normal"])
    bsdf.inputs["IOR"].default_value = 1.45
    out = materials.export_material(mat, ctx)
    print(out)
    check(out["type"] == "principled", "principled: type")
    check(ctx.textures[out["base_color"]["texture"]]["color_space"] == "srgb",
          "principled: base colour texture is sRGB")
    rough, metal = out["roughness"], out["metallic"]
    check(rough.get("channel") == "g" and metal.get("channel") == "b"
          and rough["texture"] == metal["texture"], "principled: packed metal-rough channels")
    packed_tex = ctx.textures[rough["texture"]]
    check(packed_tex == dict(packed_tex, color_space="linear", wrap="clamp", filter="point"),
          "principled: packed texture linear, EXTEND -> clamp, Closest -> point")
    nm = out["normal_map"]
    check(abs(nm["strength"] - 0.7) < 1e-6 and nm["uv_set"] == 1,
          "principled: normal map strength and second UV set")
    check(ctx.textures[nm["texture"]]["wrap"] == "black"
          and ctx.textures[nm["texture"]]["filter"] == "ewa",
          "principled: CLIP -> black, per-image filter ewa")
    check(abs(out["specular"] - 0.04) < 1e-6 and abs(out["ior"] - 1.45) < 1e-6,
          "principled: specular 0.5 -> F0 0.04, IOR")
    check(not ctx.warnings, f"principled: no warnings ({ctx.warnings})")
    return mat, out


def test_bump_alpha_emission(ctx):
    mat, nodes, links = new_material("Bump alpha emission")
    bsdf = nodes["Principled BSDF"]
    height = tex_node(nodes, image("height", checker(2, 8, (0, 0, 0), (1, 1, 1)), "Non-Color"))
    bump = nodes.new("ShaderNodeBump")
    bump.inputs["Strength"].default_value = 0.5
    bump.inputs["Distance"].default_value = 0.2
    links.new(height.outputs["Color"], bump.inputs["Height"])
    links.new(bump.outputs["Normal"], bsdf.inputs["Normal"])
    links.new(height.outputs["Alpha"], bsdf.inputs["Alpha"])
    bsdf.inputs["Emission"].default_value = (1.0, 0.5, 0.25, 1.0)
    bsdf.inputs["Emission Strength"].default_value = 3.0
    mat.blend_method = "CLIP"
    mat.alpha_threshold = 0.3
    out = materials.export_material(mat, ctx)
    print(out)
    check(abs(out["bump_map"]["strength"] - 0.1) < 1e-6, "bump: strength x distance")
    check(out["alpha_mode"] == "mask" and abs(out["alpha_cutoff"] - 0.3) < 1e-6
          and out["alpha"].get("channel") == "a", "alpha: clip -> mask, alpha channel")
    check(out["emission"] == [1.0, 0.5, 0.25] and out["emission_strength"] == 3.0,
          "emission colour and strength")


def test_glass_emission(ctx):
    mat, nodes, links = new_material("Glass")
    glass = replace_surface(mat, "ShaderNodeBsdfGlass")
    glass.inputs["IOR"].default_value = 1.33
    glass.inputs["Roughness"].default_value = 0.1
    out = materials.export_material(mat, ctx)
    check(out["type"] == "dielectric" and abs(out["ior"] - 1.33) < 1e-6
          and abs(out["roughness"] - 0.1) < 1e-6, f"glass -> dielectric ({out})")
    mat, nodes, links = new_material("Emission")
    emission = replace_surface(mat, "ShaderNodeEmission")
    emission.inputs["Color"].default_value = (0.8, 0.4, 0.2, 1.0)
    emission.inputs["Strength"].default_value = 2.0
    out = materials.export_material(mat, ctx)
    check(out == {"type": "emissive", "emission": [0.800000011920929, 0.4000000059604645,
                                                   0.20000000298023224],
                  "emission_strength": 2.0}, f"emission -> emissive ({out})")
    return mat


def test_unsupported(ctx):
    mat, nodes, links = new_material("Toon")
    toon = replace_surface(mat, "ShaderNodeBsdfToon")
    toon.name = "My Toon"
    before = len(ctx.warnings)
    out = materials.export_material(mat, ctx)
    new = ctx.warnings[before:]
    check(out == {"type": "diffuse", "base_color": [0.8, 0.8, 0.8]}, "unsupported: grey diffuse")
    check(len(new) == 1 and "My Toon" in new[0] and "Toon" in new[0],
          f"unsupported: exactly one warning naming the node ({new})")
    mat, nodes, links = new_material("Noise")
    noise = nodes.new("ShaderNodeTexNoise")
    links.new(noise.outputs["Fac"], nodes["Principled BSDF"].inputs["Roughness"])
    links.new(noise.outputs["Color"], nodes["Principled BSDF"].inputs["Base Color"])
    before = len(ctx.warnings)
    out = materials.export_material(mat, ctx)
    new = ctx.warnings[before:]
    check(len(new) == 1 and "'Roughness'" in new[0] and "'Base Color'" in new[0],
          f"partial: one warning naming the inputs ({new})")


def test_vertex_color(ctx):
    mat, nodes, links = new_material("Vertex colour")
    attr = nodes.new("ShaderNodeVertexColor")
    links.new(attr.outputs["Color"], nodes["Principled BSDF"].inputs["Base Color"])
    out = materials.export_material(mat, ctx)
    check(out["base_color"] == [1.0, 1.0, 1.0] and materials.uses_vertex_color(mat),
          "colour attribute -> base colour 1 times the vertex colour")

    # Mix (Multiply, factor 1): image x colour attribute, then x a constant colour.
    tex = tex_node(nodes, image("albedo", checker(2, 8, (0.5, 0.5, 0.5), (1, 1, 1))))
    by_vcol, by_const = nodes.new("ShaderNodeMix"), nodes.new("ShaderNodeMix")
    for mix in (by_vcol, by_const):
        mix.data_type, mix.blend_type = "RGBA", "MULTIPLY"
        mix.inputs["Factor"].default_value = 1.0
    links.new(tex.outputs["Color"], by_vcol.inputs[6])
    links.new(attr.outputs["Color"], by_vcol.inputs[7])
    links.new(by_vcol.outputs[2], by_const.inputs[6])
    by_const.inputs[7].default_value = (0.5, 0.25, 1.0, 1.0)
    links.new(by_const.outputs[2], nodes["Principled BSDF"].inputs["Base Color"])
    before = len(ctx.warnings)
    out = materials.export_material(mat, ctx)
    check(out["base_color"].get("scale") == [0.5, 0.25, 1.0] and len(ctx.warnings) == before
          and materials.uses_vertex_color(mat),
          f"mix multiply: texture x colour attribute x constant -> scale ({out['base_color']})")


def test_layered(ctx):
    mat, nodes, links = new_material("Layered")
    bsdf = nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (0.8, 0.1, 0.1, 1.0)
    bsdf.inputs["Specular"].default_value = 0.0
    settings = mat.tessera
    settings.use_layers = True
    layer = settings.layers.add()
    layer.type = "diffuse"
    layer.base_color = (0.1, 0.1, 0.8)
    layer.mask_type = "vertex_color"
    layer.mask_channel = "0"
    layer.mask_contrast = 2.0
    out = materials.export_material(mat, ctx)
    print(out)
    check(out["type"] == "layered" and len(out["layers"]) == 2, "layered: two layers")
    check(out["layers"][1]["mask"] == {"type": "vertex_color", "channel": 0, "contrast": 2.0},
          "layered: colour-attribute mask")
    check(materials.uses_vertex_color(mat), "layered: reads the colour attribute")
    for _ in range(5):
        settings.layers.add()
    before = len(ctx.warnings)
    out = materials.export_material(mat, ctx)
    check(len(out["layers"]) == 5 and len(ctx.warnings) == before + 1,
          "layered: at most five layers, one warning")
    while len(settings.layers) > 1:
        settings.layers.remove(1)
    top = settings.layers.add()
    top.mask_type = "normal"
    top.mask_invert = True
    top.mask_use_threshold = True
    top.mask_threshold, top.mask_softness = 0.4, 0.1
    out = materials.export_material(mat, ctx)
    mask = out["layers"][2]["mask"]
    check(mask["type"] == "normal" and mask["direction"] == [0.0, 0.0, 1.0] and mask["invert"]
          and abs(mask["threshold"] - 0.4) < 1e-6 and abs(mask["softness"] - 0.1) < 1e-6,
          f"layered: normal-direction mask with invert and threshold ({mask})")
    settings.layers.remove(1)
    return mat


def test_displacement(ctx, out_dir):
    bpy.ops.mesh.primitive_grid_add(x_subdivisions=4, y_subdivisions=4, size=2.0)
    obj = bpy.context.object
    mod = obj.modifiers.new("Subdivision", "SUBSURF")
    mod.render_levels = 3
    obj.data.edges[0].crease = 1.0
    height = image("bricks", checker(4, 32, (0, 0, 0), (1, 1, 1)), "Non-Color")
    layer = obj.tessera_displacement.layers.add()
    layer.image = height
    layer.scale = 0.1
    depsgraph = bpy.context.evaluated_depsgraph_get()
    shape = displacement.subdivision_shape(obj, depsgraph, ctx)
    print(shape)
    check(shape is not None and shape["subdivision"] == {"scheme": "catmull-clark", "level": 3},
          "displacement: catmull-clark at the render level")
    check(abs(shape["displacement"][0]["scale"] - 0.1) < 1e-6
          and ctx.textures[shape["displacement"][0]["texture"]]["color_space"] == "linear",
          "displacement: layer with a linear height texture")
    with open(os.path.join(ctx.directory, shape["file"])) as f:
        text = f.read()
    faces = [line for line in text.splitlines() if line.startswith("f ")]
    check(len(faces) == 16 and all(len(f.split()) == 5 for f in faces),
          "displacement: the control mesh keeps its 16 quads (not Blender's tessellation)")
    check("t crease 2/1" in text, "displacement: the crease is written")
    check(mod.show_render and mod.show_viewport, "displacement: the modifier is restored")

    # A modifier before the Subdivision Surface: the control mesh is evaluated without it.
    bpy.ops.mesh.primitive_grid_add(x_subdivisions=4, y_subdivisions=4, size=2.0,
                                    location=(5, 0, 0))
    arrayed = bpy.context.object
    arrayed.modifiers.new("Array", "ARRAY").count = 2
    sub = arrayed.modifiers.new("Subdivision", "SUBSURF")
    sub.render_levels = 2
    arrayed.tessera_displacement.dicing = "ADAPTIVE"
    arrayed.tessera_displacement.layers.add().image = height
    depsgraph = bpy.context.evaluated_depsgraph_get()
    arrayed_shape = displacement.subdivision_shape(arrayed, depsgraph, ctx)
    with open(os.path.join(ctx.directory, arrayed_shape["file"])) as f:
        faces = [line for line in f if line.startswith("f ")]
    check(len(faces) == 32 and "max_edge_pixels" in arrayed_shape["subdivision"],
          "displacement: modifiers before the Subdivision Surface apply, adaptive dicing")
    check(sub.show_render and sub.show_viewport, "displacement: the modifier is restored")
    sub.show_render = False
    check(displacement.subdivision_shape(arrayed, depsgraph, ctx) is None,
          "displacement: no enabled Subdivision Surface last -> Blender's mesh")
    bpy.data.objects.remove(arrayed)
    return obj, shape


def test_specular_tint_and_mix(ctx):
    mat, nodes, links = new_material("Tinted")
    bsdf = nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (0.5, 0.25, 0.0, 1.0)
    bsdf.inputs["Specular Tint"].default_value = 1.0
    out = materials.export_material(mat, ctx)
    luminance = 0.2126 * 0.5 + 0.7152 * 0.25
    f0 = [0.04 * c / luminance for c in (0.5, 0.25, 0.0)]
    got = [out["specular"] * t for t in out["specular_tint"]]
    check(max(out["specular_tint"]) == 1.0 and np.allclose(got, f0, rtol=1e-5),
          f"specular tint: F0 = specular x specular_tint as Blender's tinted F0 ({got})")

    mat, nodes, links = new_material("Mix chain")
    for node in list(nodes):
        if node.bl_idname == "ShaderNodeBsdfPrincipled":
            nodes.remove(node)
    diffuse, glossy, glass = (nodes.new("ShaderNodeBsdfDiffuse"),
                              nodes.new("ShaderNodeBsdfGlossy"),
                              nodes.new("ShaderNodeBsdfGlass"))
    inner, outer = nodes.new("ShaderNodeMixShader"), nodes.new("ShaderNodeMixShader")
    attr, sep = nodes.new("ShaderNodeVertexColor"), nodes.new("ShaderNodeSeparateColor")
    links.new(attr.outputs["Color"], sep.inputs["Color"])
    links.new(sep.outputs["Green"], inner.inputs["Fac"])
    links.new(diffuse.outputs[0], inner.inputs[1])
    links.new(glossy.outputs[0], inner.inputs[2])
    links.new(inner.outputs[0], outer.inputs[1])
    links.new(glass.outputs[0], outer.inputs[2])
    outer.inputs["Fac"].default_value = 0.25
    links.new(outer.outputs[0], output_of(nodes).inputs["Surface"])
    out = materials.export_material(mat, ctx)
    print(out)
    types = [layer["type"] for layer in out.get("layers", [])]
    check(out["type"] == "layered" and types == ["diffuse", "conductor", "dielectric"],
          f"mix shader chain -> three layers bottom to top ({types})")
    check(out["layers"][1]["mask"] == {"type": "vertex_color", "channel": 1}
          and out["layers"][2]["mask"] == {"type": "constant", "value": 0.25}
          and materials.uses_vertex_color(mat), "mix shader: factors -> masks")


def _close(a, b, tolerance=1e-6):
    """Numbers, lists and dicts of numbers equal within tolerance."""
    if isinstance(b, dict):
        return isinstance(a, dict) and a.keys() == b.keys() and all(
            _close(a[k], b[k], tolerance) for k in b)
    if isinstance(b, list):
        return isinstance(a, list) and len(a) == len(b) and all(
            _close(x, y, tolerance) for x, y in zip(a, b))
    return isinstance(a, (int, float)) and abs(a - b) <= tolerance


def test_mapping_and_operators(ctx):
    mat, nodes, links = new_material("Mapping")
    tex = tex_node(nodes, image("mapped", checker(2, 8, (1, 1, 1), (0, 0, 0))))
    mapping = nodes.new("ShaderNodeMapping")
    mapping.inputs["Scale"].default_value = (2.0, 2.0, 1.0)
    uv = nodes.new("ShaderNodeUVMap")
    uv.uv_map = "UVMap"
    links.new(uv.outputs["UV"], mapping.inputs["Vector"])
    links.new(mapping.outputs["Vector"], tex.inputs["Vector"])
    links.new(tex.outputs["Color"], nodes["Principled BSDF"].inputs["Base Color"])
    before = len(ctx.warnings)
    out = materials.export_material(mat, ctx)
    new = ctx.warnings[before:]
    # Point, scale 2: Blender looks up (2u, 2v); Tessera's v is 1 - Blender's, so
    # v' = 1 - 2 (1 - v) = 2 v - 1.
    check("uv_set" not in out["base_color"] and not new
          and _close(out["base_color"].get("transform"),
                     {"offset": [0.0, -1.0], "rotation": 0.0, "scale": [2.0, 2.0]}),
          f"mapping: Point scale 2 -> transform offset (0, -1), scale 2 ({out['base_color']}, "
          f"{new})")
    # Texture type (the inverse map), uniform scale 2 and Z rotation 0.5: scale 1/2, rotation
    # -0.5; an X rotation is warned.
    mapping.vector_type = "TEXTURE"
    mapping.inputs["Location"].default_value = (0.25, 0.5, 0.0)
    mapping.inputs["Rotation"].default_value = (0.1, 0.0, 0.5)
    before = len(ctx.warnings)
    out = materials.export_material(mat, ctx)
    new = ctx.warnings[before:]
    transform = out["base_color"].get("transform", {})
    check(_close(transform.get("scale"), [0.5, 0.5]) and _close(transform.get("rotation"), -0.5)
          and len(new) == 1 and "X/Y rotation" in new[0],
          f"mapping: Texture type -> the inverse scale and rotation, X rotation warned "
          f"({transform}, {new})")
    mapping.vector_type = "POINT"
    mapping.inputs["Location"].default_value = (0.0, 0.0, 0.0)
    mapping.inputs["Rotation"].default_value = (0.0, 0.0, 0.0)
    mapping.inputs["Scale"].default_value = (1.0, 1.0, 1.0)
    before = len(ctx.warnings)
    out = materials.export_material(mat, ctx)
    check(len(ctx.warnings) == before and "transform" not in out["base_color"],
          "mapping: an identity Mapping is silent and exports no transform")

    with bpy.context.temp_override(material=mat):
        for _ in range(7):
            if bpy.ops.tessera.layer_add.poll():
                bpy.ops.tessera.layer_add()
        check(len(mat.tessera.layers) == 5, "operators: at most five layers")
        names = [layer.name for layer in mat.tessera.layers]
        mat.tessera.layer_index = 4
        bpy.ops.tessera.layer_move(direction="DOWN")
        check(mat.tessera.layers[3].name == names[4] and mat.tessera.layer_index == 3,
              "operators: move a layer down")
        bpy.ops.tessera.layer_remove()
        check(len(mat.tessera.layers) == 4, "operators: remove a layer")

    class FakeContext:
        def __init__(self, engine):
            self.scene = type("S", (), {"render": type("R", (), {"engine": engine})()})()
            self.material = mat
            self.object = next(o for o in bpy.data.objects if o.type == "MESH")

    panels = (bpy.types.TESSERA_PT_material, bpy.types.TESSERA_PT_material_textures,
              bpy.types.TESSERA_PT_displacement)
    check(all(p.poll(FakeContext("TESSERA")) for p in panels)
          and not any(p.poll(FakeContext("CYCLES")) for p in panels),
          "panels: shown only when the render engine is Tessera")


def main():
    args = arguments()
    tessera_blender.register()
    ctx = material_ctx.StandInCtx(args.out)
    test_principled_textures(ctx)
    test_bump_alpha_emission(ctx)
    emission_mat = test_glass_emission(ctx)
    test_unsupported(ctx)
    test_vertex_color(ctx)
    layered_mat = test_layered(ctx)
    _, shape = test_displacement(ctx, args.out)
    test_mapping_and_operators(ctx)
    test_specular_tint_and_mix(ctx)
    render_tests(args, ctx, emission_mat, layered_mat, shape)
    if FAILURES:
        print(f"{len(FAILURES)} check(s) failed")
        sys.exit(1)
    print("all material checks passed")


main()
