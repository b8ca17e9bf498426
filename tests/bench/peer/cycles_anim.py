# tests/bench/peer/cycles_anim.py — bench-anim's Cycles side (docs/performance.md): renders a
# sequence of md3render glTF exports (one posed character per frame) in one Blender process, each
# frame set up and rendered by cycles_still.py (same settings, ground at $CYCLES_GROUND_Z), so
# Blender starts once. No deformation motion blur: each frame is one static pose.
# Usage: blender -b --factory-startup -t 2 --python-exit-code 1 --python cycles_anim.py -- \
#            OUT_PREFIX SPP SEED frame1.glb frame2.glb ...
# Writes OUT_PREFIX.0001.exr ... and prints "render_seconds <s>" per frame.
import os
import runpy
import sys

args = sys.argv[sys.argv.index("--") + 1:]
prefix, spp, seed, glbs = args[0], args[1], args[2], args[3:]
still = os.path.join(os.path.dirname(os.path.abspath(__file__)), "cycles_still.py")
for i, glb in enumerate(glbs, start=1):
    sys.argv = ["blender", "--", glb, "%s.%04d.exr" % (prefix, i), spp, seed]
    runpy.run_path(still, run_name="__main__")
