# tests/bench/peer/cycles_still.py — renders bench-still (docs/performance.md) with Cycles, from
# md3render's own glTF export, with the fair settings of the comparison: pure Lambert (diffuse
# roughness 0) from the skin textures, a 0.5 ground at the model's lowest point, constant world 1.0,
# 4 bounces, box filter 1 px, no clamping, no light threshold, Standard view, float EXR.
# Usage: blender -b --factory-startup -t 2 --python-exit-code 1 --python cycles_still.py -- \
#            posed.glb out.exr SPP SEED [adaptive]
# Prints "render_seconds <s>" (the render call alone, as for md3render's render time).
# Environment: CYCLES_GROUND_Z (ground height instead of the model's lowest point), CYCLES_RES
# (WxH, default 640x360). cycles_anim.py imports build_scene() and render_still() from here.
import os
import sys
import time

import bpy
import numpy

numpy.bool = bool  # Debian 12: Blender 3.4's glTF importer still uses the alias numpy 1.24 removed


def lambert(mat):
    """Replace the imported Principled BSDF by a Diffuse BSDF fed by the same base colour. Back
    faces are transparent, as the engine (and md3render) cull them: MD3 surfaces are one-sided."""
    nt = mat.node_tree
    principled = next(n for n in nt.nodes if n.type == "BSDF_PRINCIPLED")
    output = next(n for n in nt.nodes if n.type == "OUTPUT_MATERIAL")
    diffuse = nt.nodes.new("ShaderNodeBsdfDiffuse")
    diffuse.inputs["Roughness"].default_value = 0.0
    base = principled.inputs["Base Color"]
    if base.links:
        nt.links.new(base.links[0].from_socket, diffuse.inputs["Color"])
    else:
        diffuse.inputs["Color"].default_value = base.default_value
    geometry = nt.nodes.new("ShaderNodeNewGeometry")
    clear = nt.nodes.new("ShaderNodeBsdfTransparent")
    mix = nt.nodes.new("ShaderNodeMixShader")
    nt.links.new(geometry.outputs["Backfacing"], mix.inputs["Fac"])
    nt.links.new(diffuse.outputs["BSDF"], mix.inputs[1])
    nt.links.new(clear.outputs["BSDF"], mix.inputs[2])
    nt.links.new(mix.outputs["Shader"], output.inputs["Surface"])
    mat.blend_method = "OPAQUE"


def build_scene(glb, out, spp, seed, adaptive=False):
    """Resets Blender to an empty scene and builds bench-still's scene around the glTF export
    `glb`, rendering to `out`; returns the scene and the character's mesh objects."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=glb)
    meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]
    lowest = min((o.matrix_world @ v.co).z for o in meshes for v in o.data.vertices)
    if os.environ.get("CYCLES_GROUND_Z"):  # a fixed ground (bench-anim: md3render's scene ground height)
        lowest = float(os.environ["CYCLES_GROUND_Z"])

    for m in bpy.data.materials:
        if m.use_nodes:
            lambert(m)
    # Colour ignores alpha (md3render: opaque surfaces ignore texture alpha; the skins have alpha 0 on
    # many texels, which Blender's default straight-alpha handling turns black).
    for img in bpy.data.images:
        img.alpha_mode = "CHANNEL_PACKED"

    # Ground: +-3000 Quake units (76.2 m) at the model's lowest point, albedo 0.5.
    bpy.ops.mesh.primitive_plane_add(size=152.4, location=(0.0, 0.0, lowest))
    ground = bpy.context.active_object
    gm = bpy.data.materials.new("ground")
    gm.use_nodes = True
    gp = gm.node_tree.nodes["Principled BSDF"]
    gd = gm.node_tree.nodes.new("ShaderNodeBsdfDiffuse")
    gd.inputs["Color"].default_value = (0.5, 0.5, 0.5, 1.0)
    gd.inputs["Roughness"].default_value = 0.0
    gm.node_tree.links.new(gd.outputs["BSDF"], gm.node_tree.nodes["Material Output"].inputs["Surface"])
    ground.data.materials.append(gm)

    scene = bpy.context.scene
    world = bpy.data.worlds.new("sky")
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Color"].default_value = (1.0, 1.0, 1.0, 1.0)
    world.node_tree.nodes["Background"].inputs["Strength"].default_value = 1.0
    world.cycles.sampling_method = "MANUAL"
    scene.world = world

    # Camera: md3render world (Y up) (-1.143, 1.1176, 1.778) -> Blender (x, -z, y); target (0, 0.7112, 0).
    cam_data = bpy.data.cameras.new("cam")
    cam_data.sensor_fit = "VERTICAL"
    cam_data.angle_y = 40.0 * 3.141592653589793 / 180.0
    cam = bpy.data.objects.new("cam", cam_data)
    scene.collection.objects.link(cam)
    cam.location = (-1.143, -1.778, 1.1176)
    target = bpy.data.objects.new("target", None)
    scene.collection.objects.link(target)
    target.location = (0.0, 0.0, 0.7112)
    track = cam.constraints.new(type="TRACK_TO")
    track.target = target
    track.track_axis = "TRACK_NEGATIVE_Z"
    track.up_axis = "UP_Y"
    scene.camera = cam

    scene.render.engine = "CYCLES"
    c = scene.cycles
    c.device = "CPU"
    c.samples = spp
    c.seed = seed
    c.use_adaptive_sampling = adaptive
    c.adaptive_threshold = 0.01
    c.adaptive_min_samples = 0
    c.max_bounces = 4
    c.diffuse_bounces = 4
    c.glossy_bounces = 4
    c.transmission_bounces = 4
    c.transparent_max_bounces = 8
    c.sample_clamp_direct = 0.0
    c.sample_clamp_indirect = 0.0
    c.light_sampling_threshold = 0.0
    c.pixel_filter_type = "BOX"
    c.filter_width = 1.0
    c.use_denoising = False
    # 640x360, or $CYCLES_RES ("WxH": bench_anim.sh's geometry check renders smaller).
    width, height = (int(n) for n in os.environ.get("CYCLES_RES", "640x360").split("x"))
    scene.render.resolution_x, scene.render.resolution_y, scene.render.resolution_percentage = width, height, 100
    scene.render.threads_mode = "FIXED"
    scene.render.threads = 2
    scene.view_settings.view_transform = "Standard"
    scene.render.image_settings.file_format = "OPEN_EXR"
    scene.render.image_settings.color_depth = "32"
    scene.render.image_settings.color_mode = "RGBA"
    scene.render.filepath = out
    return scene, meshes


def render_still():
    """Renders the current scene to its output path; returns the render call's seconds."""
    t0 = time.time()
    bpy.ops.render.render(write_still=True)
    return time.time() - t0


if __name__ == "__main__":
    args = sys.argv[sys.argv.index("--") + 1:]
    build_scene(args[0], args[1], int(args[2]), int(args[3]), len(args) > 4 and args[4] == "adaptive")
    print("render_seconds %.4f" % render_still())
