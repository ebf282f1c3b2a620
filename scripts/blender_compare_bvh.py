# Opens BVH pairs in Blender (a third-party BVH reader) and compares world joint positions.
#   blender -b --factory-startup --python scripts/blender_compare_bvh.py -- ORIGINAL.bvh OURS.bvh [...]
# Prints, per pair, the bone counts and the max/mean distance (file units, cm for our data) of the
# bone heads of every joint the two share, at ~16 frames spread over the clip. Used to check that
# files written by `momask bvh roundtrip` / export open in animators' tools with the same skeleton.
import builtins
import sys

import bpy

_open = builtins.open


def _open_without_universal_newlines(file, mode="r", *args, **kwargs):
    # Blender 3.4's BVH importer opens files with mode "rU", which Python 3.11 rejects.
    return _open(file, mode.replace("U", ""), *args, **kwargs)


builtins.open = _open_without_universal_newlines


def load(path):
    bpy.ops.object.select_all(action="SELECT")
    bpy.ops.object.delete()
    bpy.ops.import_anim.bvh(filepath=path, global_scale=1.0, frame_start=1, use_fps_scale=False,
                            rotate_mode="NATIVE", axis_forward="-Z", axis_up="Y")
    return bpy.context.selected_objects[0]


def head_positions(armature, frames):
    out = {}
    for f in frames:
        bpy.context.scene.frame_set(f)
        for bone in armature.pose.bones:
            out[(f, bone.name)] = (armature.matrix_world @ bone.head).copy()
    return out


args = sys.argv[sys.argv.index("--") + 1:]
for original, ours in zip(args[0::2], args[1::2]):
    a = load(original)
    a_names = [b.name for b in a.pose.bones]
    last = int(a.animation_data.action.frame_range[1])
    frames = list(range(1, last + 1, max(1, last // 15)))
    pa = head_positions(a, frames)
    b = load(ours)
    b_names = [x.name for x in b.pose.bones]
    pb = head_positions(b, frames)
    common = [n for n in b_names if n in a_names]
    errors = [(pa[(f, n)] - pb[(f, n)]).length for f in frames for n in common]
    print("%s: %d bones -> %d bones, %d frames, %d shared bones: max %.4f, mean %.5f"
          % (original.split("/")[-1], len(a_names), len(b_names), last, len(common), max(errors),
             sum(errors) / len(errors)))
