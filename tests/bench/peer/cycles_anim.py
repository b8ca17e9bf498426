# tests/bench/peer/cycles_anim.py — bench-anim's Cycles side (docs/performance.md). Owns the
# Blender half of bench-anim: one Blender process renders every frame of a run, each frame's scene
# built by cycles_still.py's build_scene() around md3render's glTF export of the frame's pose (same
# settings as bench-still, ground at $CYCLES_GROUND_Z), optionally with deformation motion blur that
# matches md3render's `camera.shutter = [-0.25, 0.25]`, `camera.time_samples = 3`.
#
# Deformation blur (Blender blurs a deforming mesh only through a shape key or a deform modifier;
# ../shared/docs/peer-cycles.md): md3render poses the MD3 at t = (f - 0.25, f, f + 0.25) / fps and
# interpolates linearly between the poses over the shutter. Here each frame's three poses (three
# md3render glTF exports) go into one .pc2 point cache per mesh object (3 samples), read by a Mesh
# Cache modifier (PC2, time in frames, frame_scale 4, frame_start 4f - 1, so scene time f - 0.25, f,
# f + 0.25 read samples 0, 1, 2 exactly). Cycles: motion blur on, shutter 0.5 frames, position
# CENTER, per object motion_steps 1 (= 3 time steps, at the shutter ends and centre), deformation
# motion on. The object's own mesh is the centre pose's import, so the unblurred (centre) geometry,
# normals and UVs are those of the static mode.
#
# Usage (blender -b --factory-startup -t 2 --python-exit-code 1 --python cycles_anim.py -- ...):
#   prepare PC2_PREFIX FIRST  before1.glb centre1.glb after1.glb  before2.glb ...
#       Imports every export (three per frame, frames FIRST, FIRST+1, ...) with Blender's glTF
#       importer, checks that all have the same objects, vertex counts, face-vertex lists and object
#       matrices (so one mesh's vertex i is the same MD3 vertex in all), and writes
#       PC2_PREFIX.<frame:04d>.<object index>.pc2 (vertex coordinates in the object's space).
#   render OUT_PREFIX SPP SEED none|blur FIRST PC2_PREFIX  centre1.glb centre2.glb ...
#       Renders OUT_PREFIX.<frame:04d>.exr per frame and prints "render_seconds <s>" per frame (the
#       render call alone: sync, the Mesh Cache reads at the three time steps, BVH, path tracing).
#       With blur, first checks on the first frame that the evaluated mesh at scene time f - 0.25,
#       f, f + 0.25 is the cache's sample 0, 1, 2 (exits non-zero if not).
# Any failure raises, so Blender exits 1 (--python-exit-code 1).
import importlib.util
import os
import struct
import sys

import bpy
import numpy

numpy.bool = bool  # Debian 12: Blender 3.4's glTF importer still uses the alias numpy 1.24 removed

_spec = importlib.util.spec_from_file_location(
    "cycles_still", os.path.join(os.path.dirname(os.path.abspath(__file__)), "cycles_still.py"))
still = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(still)

SHUTTER = 0.5        # frames, centred on the frame: md3render's camera.shutter = [-0.25, 0.25]
OFFSETS = (-0.25, 0.0, 0.25)  # md3render's 3 time samples, in frames from the frame


def character_meshes():
    """The character's mesh objects in a fixed order (by name; the importer names them after the
    glTF nodes, so every export of the same model gives the same names)."""
    return sorted((o for o in bpy.context.scene.objects if o.type == "MESH"), key=lambda o: o.name)


def mesh_state(objs):
    """Per object: name, local vertex coordinates (n x 3 float32), face-vertex list, world matrix."""
    state = []
    for o in objs:
        me = o.data
        co = numpy.empty(len(me.vertices) * 3, dtype=numpy.float32)
        me.vertices.foreach_get("co", co)
        loops = numpy.empty(len(me.loops), dtype=numpy.int32)
        me.loops.foreach_get("vertex_index", loops)
        state.append((o.name, co.reshape(-1, 3), loops, numpy.array(o.matrix_world, dtype=numpy.float64)))
    return state


def import_state(glb):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=glb)
    return mesh_state(character_meshes())


def same_topology(a, b, what):
    if [s[0] for s in a] != [s[0] for s in b]:
        raise RuntimeError("%s: objects %s vs %s" % (what, [s[0] for s in a], [s[0] for s in b]))
    for (name, co_a, loops_a, m_a), (_, co_b, loops_b, m_b) in zip(a, b):
        if co_a.shape != co_b.shape or not numpy.array_equal(loops_a, loops_b):
            raise RuntimeError("%s: object %s has a different vertex count or face-vertex list" % (what, name))
        if numpy.abs(m_a - m_b).max() > 1e-6:
            raise RuntimeError("%s: object %s has a different object matrix" % (what, name))


def pc2_path(prefix, frame, index):
    return "%s.%04d.%d.pc2" % (prefix, frame, index)


def write_pc2(path, frame, samples):
    """A PC2 point cache: 'POINTCACHE2\\0', version 1, vertex count, start, sampling (here in frames,
    informational: the modifier reads it in frame mode), sample count; then float32 xyz per vertex
    per sample."""
    with open(path, "wb") as f:
        f.write(struct.pack("<12siiffi", b"POINTCACHE2\0", 1, samples[0].shape[0],
                            frame + OFFSETS[0], OFFSETS[1] - OFFSETS[0], len(samples)))
        for s in samples:
            f.write(numpy.ascontiguousarray(s, dtype="<f4").tobytes())


def prepare(prefix, first, glbs):
    if len(glbs) % 3:
        raise RuntimeError("prepare wants three exports per frame, got %d files" % len(glbs))
    reference = None
    for i in range(len(glbs) // 3):
        frame = first + i
        poses = [import_state(g) for g in glbs[3 * i:3 * i + 3]]
        reference = reference or poses[1]
        for k, p in enumerate(poses):
            same_topology(reference, p, "frame %d export %s" % (frame, glbs[3 * i + k]))
        moved = 0.0
        for index in range(len(reference)):
            samples = [p[index][1] for p in poses]
            write_pc2(pc2_path(prefix, frame, index), frame, samples)
            moved = max(moved, float(numpy.abs(samples[2] - samples[0]).max()))
        print("prepared frame %d: %d objects, %d vertices, largest shutter motion %.4f m" %
              (frame, len(reference), sum(len(s[1]) for s in reference), moved))


def add_shutter_cache(scene, objs, prefix, frame):
    """Mesh Cache modifiers reading the frame's 3-sample caches; Cycles' deformation blur on."""
    for index, o in enumerate(objs):
        m = o.modifiers.new("shutter_poses", "MESH_CACHE")
        m.cache_format = "PC2"
        m.filepath = pc2_path(prefix, frame, index)
        m.play_mode = "SCENE"
        m.time_mode = "FRAME"
        m.interpolation = "LINEAR"
        m.deform_mode = "OVERWRITE"
        m.forward_axis, m.up_axis = "POS_Y", "POS_Z"   # the identity: the cache is in object space
        m.factor = 1.0
        m.frame_scale = 1.0 / (OFFSETS[1] - OFFSETS[0])        # 4 samples per frame
        m.frame_start = (frame + OFFSETS[0]) * m.frame_scale   # time f - 0.25 -> sample 0
        o.cycles.use_motion_blur = True
        o.cycles.use_deform_motion = True
        o.cycles.motion_steps = 1   # Cycles uses 2^(steps - 1) * 2 + 1 = 3 time steps
    scene.render.use_motion_blur = True
    scene.render.motion_blur_shutter = SHUTTER
    scene.cycles.motion_blur_position = "CENTER"
    scene.cycles.rolling_shutter_type = "NONE"


def check_shutter_cache(scene, objs, prefix, frame):
    """The evaluated meshes at the three shutter times are the cache's three samples."""
    for k, offset in enumerate(OFFSETS):
        t = frame + offset
        scene.frame_set(int(numpy.floor(t)), subframe=float(t - numpy.floor(t)))
        depsgraph = bpy.context.evaluated_depsgraph_get()
        for index, o in enumerate(objs):
            ev = o.evaluated_get(depsgraph)
            me = ev.to_mesh()
            co = numpy.empty(len(me.vertices) * 3, dtype=numpy.float32)
            me.vertices.foreach_get("co", co)
            ev.to_mesh_clear()
            with open(pc2_path(prefix, frame, index), "rb") as f:
                head = struct.unpack("<12siiffi", f.read(32))
                data = numpy.frombuffer(f.read(), dtype="<f4").reshape(head[5], head[2], 3)
            err = float(numpy.abs(co.reshape(-1, 3) - data[k]).max())
            if err > 1e-6:
                raise RuntimeError("frame %d time %+.2f: %s evaluates %.3g m away from cache sample %d" %
                                   (frame, offset, o.name, err, k))
    scene.frame_set(frame)
    print("shutter cache check: frame %d, %d objects, times %s read samples 0-2 exactly" %
          (frame, len(objs), ", ".join("%+.2f" % o for o in OFFSETS)))


def render(prefix, spp, seed, mode, first, pc2_prefix, glbs):
    if mode not in ("none", "blur"):
        raise RuntimeError("mode is none or blur, not %r" % mode)
    for i, glb in enumerate(glbs):
        frame = first + i
        scene, meshes = still.build_scene(glb, "%s.%04d.exr" % (prefix, frame), spp, seed)
        scene.frame_set(frame)
        if mode == "blur":
            objs = sorted(meshes, key=lambda o: o.name)   # the character, in prepare's order
            add_shutter_cache(scene, objs, pc2_prefix, frame)
            if i == 0:
                check_shutter_cache(scene, objs, pc2_prefix, frame)
        print("render_seconds %.4f" % still.render_still())
        sys.stdout.flush()


args = sys.argv[sys.argv.index("--") + 1:]
if args and args[0] == "prepare":
    prepare(args[1], int(args[2]), args[3:])
elif args and args[0] == "render":
    render(args[1], int(args[2]), int(args[3]), args[4], int(args[5]), args[6], args[7:])
else:
    raise RuntimeError("usage: cycles_anim.py -- prepare ... | render ... (see the header)")
