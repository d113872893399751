# Motion-capture test files for the BVH reader, made by Blender's own BVH exporter, headless:
#
#   blender -b --factory-startup --python scripts/blender/make_bvh.py -- OUT_FOLDER
#
# Builds a 17-bone humanoid armature (Mixamo's names without the prefix, 1.8 m, Y up and facing +Z in the
# armature's own space, which is what the exporter writes), keys a short walk-like motion, and writes
#   walk_zxy_30fps_cm.bvh   ZXY channels, 30 fps, centimetres (global scale 100)
#   walk_yxz_120fps_m.bvh   YXZ channels, 120 fps, metres (half a second)
# and, for each, a .json of Blender's own world joint positions (bone heads, metres) at a few frames: the
# oracle the reader's tests check against. The files are CC0 (made here, from nothing but this script).
import json
import math
import os
import sys

import bpy
from mathutils import Vector

# name, parent, head (x, y, z) in metres: Y up, the figure faces +Z, its left on +X.
BONES = [
    ("Hips", None, (0, 0.95, 0)),
    ("Spine", "Hips", (0, 1.05, 0)),
    ("Spine1", "Spine", (0, 1.2, 0)),
    ("Neck", "Spine1", (0, 1.5, 0)),
    ("Head", "Neck", (0, 1.6, 0.01)),
]
for side, s in (("Left", 1), ("Right", -1)):
    BONES += [
        (side + "Shoulder", "Spine1", (s * 0.04, 1.42, 0)),
        (side + "Arm", side + "Shoulder", (s * 0.17, 1.42, 0)),
        (side + "ForeArm", side + "Arm", (s * 0.45, 1.42, 0)),
        (side + "Hand", side + "ForeArm", (s * 0.7, 1.42, 0)),
        (side + "UpLeg", "Hips", (s * 0.09, 0.9, 0)),
        (side + "Leg", side + "UpLeg", (s * 0.09, 0.5, 0.01)),
        (side + "Foot", side + "Leg", (s * 0.09, 0.08, 0)),
        (side + "ToeBase", side + "Foot", (s * 0.09, 0.01, 0.12)),
    ]
# Tails: toward the (first) child, else along the parent's direction.
TAIL = {"Head": (0, 1.8, 0.01), "LeftHand": (0.8, 1.42, 0), "RightHand": (-0.8, 1.42, 0),
        "LeftToeBase": (0.09, 0.01, 0.2), "RightToeBase": (-0.09, 0.01, 0.2)}


def build():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    data = bpy.data.armatures.new("Armature")
    rig = bpy.data.objects.new("Armature", data)
    bpy.context.scene.collection.objects.link(rig)
    bpy.context.view_layer.objects.active = rig
    bpy.ops.object.mode_set(mode="EDIT")
    heads = {name: Vector(head) for name, _, head in BONES}
    first_child = {}
    for name, parent, _ in BONES:
        if parent and parent not in first_child:
            first_child[parent] = name
    for name, parent, head in BONES:
        bone = data.edit_bones.new(name)
        bone.head = heads[name]
        bone.tail = Vector(TAIL[name]) if name in TAIL else heads[first_child[name]]
        if parent:
            bone.parent = data.edit_bones[parent]
            # Joined to its parent's tail: the exporter writes rotation channels only (3), else 6.
            bone.use_connect = (bone.parent.tail - bone.head).length < 1e-6
    bpy.ops.object.mode_set(mode="POSE")
    return rig


def key(rig, frames):
    scene = bpy.context.scene
    scene.frame_start = 1
    scene.frame_end = frames
    for f in range(1, frames + 1):
        t = (f - 1) / (frames - 1)
        w = 2 * math.pi * t
        hips = rig.pose.bones["Hips"]
        hips.location = (0.02 * math.sin(w), 0.4 * t, -0.03 * abs(math.sin(w)))  # bone space: Y along the bone
        hips.keyframe_insert("location", frame=f)
        angles = {
            "Hips": (0.1 * math.sin(w), 0.2 * math.sin(w), 0.05),
            "Spine": (0.1 * math.sin(2 * w), 0.1, 0.05 * math.cos(w)),
            "Neck": (0.2 * math.sin(w), 0.1 * math.cos(w), 0.0),
            "LeftUpLeg": (0.6 * math.sin(w), 0.1, 0.05),
            "RightUpLeg": (-0.6 * math.sin(w), -0.1, -0.05),
            "LeftLeg": (0.5 + 0.5 * math.sin(w), 0.0, 0.0),
            "RightLeg": (0.5 - 0.5 * math.sin(w), 0.0, 0.0),
            "LeftFoot": (0.3 * math.cos(w), 0.1, 0.0),
            "LeftArm": (0.3 * math.sin(w), 0.4, 0.9),
            "RightArm": (-0.3 * math.sin(w), -0.4, -0.9),
            "LeftForeArm": (0.2, 0.6 * math.sin(w) + 0.6, 0.1),
            "RightHand": (0.3 * math.cos(w), 0.2, 0.4 * math.sin(w)),
        }
        for name, (x, y, z) in angles.items():
            bone = rig.pose.bones[name]
            bone.rotation_mode = "XYZ"
            bone.rotation_euler = (x, y, z)
            bone.keyframe_insert("rotation_euler", frame=f)


def world_heads(rig, frames, every):
    out = []
    for f in range(1, frames + 1, every):
        bpy.context.scene.frame_set(f)
        out.append({"frame": f - 1, "joints": {b.name: list(rig.matrix_world @ b.head) for b in rig.pose.bones}})
    return out


def main(argv):
    args = argv[argv.index("--") + 1 :] if "--" in argv else []
    if len(args) != 1:
        print("usage: blender -b --python make_bvh.py -- OUT_FOLDER", file=sys.stderr)
        sys.exit(2)
    folder = args[0]
    os.makedirs(folder, exist_ok=True)
    for name, fps, frames, mode, scale in (
        ("walk_zxy_30fps_cm", 30, 31, "ZXY", 100.0),
        ("walk_yxz_120fps_m", 120, 61, "YXZ", 1.0),
    ):
        rig = build()
        bpy.context.scene.render.fps = fps
        key(rig, frames)
        path = os.path.join(folder, name + ".bvh")
        bpy.ops.export_anim.bvh(filepath=path, frame_start=1, frame_end=frames, rotate_mode=mode, global_scale=scale)
        with open(os.path.join(folder, name + ".json"), "w") as f:
            json.dump({"fps": fps, "unit_scale": scale, "frames": world_heads(rig, frames, 10)}, f, indent=1)


main(sys.argv)
