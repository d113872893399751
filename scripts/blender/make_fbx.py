# A Mixamo-style rigged character for the FBX reader's tests, made by Blender's own FBX exporter, headless:
#
#   blender -b --factory-startup --python scripts/blender/make_fbx.py -- OUT_FOLDER
#
# Builds a 22-bone humanoid armature named as Mixamo names it (`mixamorig:Hips` …, 1.8 m tall, facing -Y in
# Blender, which the exporter writes as +Z with Y up), a blocky mesh bound to it (one box per bone, each box
# weighted fully to its bone, two boxes blended across the knees), and a two-second walk-like clip ("walk"):
#   mixamo_walk.fbx    binary FBX 7.4, Blender's default unit scale (1 Blender unit = 1 m)
#   mixamo_walk.json   Blender's own world joint positions (bone heads, metres, converted to the file's Y up)
#                      at the rest pose and every tenth frame, and the mesh's vertex count: the oracle the
#                      reader's tests check against; and the mesh's vertices as Blender skins them at one frame.
# The files are CC0 (made here, from nothing but this script).
import json
import math
import os
import sys

import bmesh
import bpy
from mathutils import Matrix, Vector

# name, parent, head (x, y, z) in metres, Blender's Z up; the figure faces -Y, its left on +X.
BONES = [
    ("Hips", None, (0, 0, 0.95)),
    ("Spine", "Hips", (0, 0, 1.05)),
    ("Spine1", "Spine", (0, 0, 1.17)),
    ("Spine2", "Spine1", (0, 0, 1.3)),
    ("Neck", "Spine2", (0, 0, 1.5)),
    ("Head", "Neck", (0, -0.01, 1.6)),
]
for side, s in (("Left", 1), ("Right", -1)):
    BONES += [
        (side + "Shoulder", "Spine2", (s * 0.04, 0, 1.42)),
        (side + "Arm", side + "Shoulder", (s * 0.17, 0, 1.42)),
        (side + "ForeArm", side + "Arm", (s * 0.45, 0, 1.42)),
        (side + "Hand", side + "ForeArm", (s * 0.7, 0, 1.42)),
        (side + "UpLeg", "Hips", (s * 0.09, 0, 0.9)),
        (side + "Leg", side + "UpLeg", (s * 0.09, -0.01, 0.5)),
        (side + "Foot", side + "Leg", (s * 0.09, 0, 0.08)),
        (side + "ToeBase", side + "Foot", (s * 0.09, -0.12, 0.01)),
    ]
TAIL = {"Head": (0, -0.01, 1.8), "LeftHand": (0.8, 0, 1.42), "RightHand": (-0.8, 0, 1.42),
        "LeftToeBase": (0.09, -0.2, 0.01), "RightToeBase": (-0.09, -0.2, 0.01)}
PREFIX = "mixamorig:"
FRAMES = 49  # two seconds at 24 fps, the last frame equal to the first


def build():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    data = bpy.data.armatures.new("Armature")
    rig = bpy.data.objects.new("Armature", data)
    bpy.context.scene.collection.objects.link(rig)
    bpy.context.view_layer.objects.active = rig
    bpy.ops.object.mode_set(mode="EDIT")
    first_child = {}
    for name, parent, _ in BONES:
        if parent and parent not in first_child:
            first_child[parent] = name
    heads = {name: Vector(head) for name, _, head in BONES}
    for name, parent, head in BONES:
        bone = data.edit_bones.new(PREFIX + name)
        bone.head = heads[name]
        bone.tail = Vector(TAIL[name]) if name in TAIL else heads[first_child[name]]
        if parent:
            bone.parent = data.edit_bones[PREFIX + parent]
            bone.use_connect = (bone.parent.tail - bone.head).length < 1e-6
    bpy.ops.object.mode_set(mode="OBJECT")
    return rig


def body(rig):
    """One box around each bone, its vertices weighted to that bone (a knee box blends thigh and shin)."""
    mesh = bpy.data.meshes.new("Body")
    obj = bpy.data.objects.new("Body", mesh)
    bpy.context.scene.collection.objects.link(obj)
    bm = bmesh.new()
    groups = []  # per vertex: [(bone name, weight)]
    for bone in rig.data.bones:
        head, tail = bone.head_local, bone.tail_local
        axis = tail - head
        width = 0.05 if "Hand" in bone.name or "Toe" in bone.name else 0.07
        frame = axis.to_track_quat("Z", "Y").to_matrix().to_4x4()
        frame.translation = head
        start = len(bm.verts)
        for z in (0.0, axis.length):
            for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                bm.verts.new(frame @ Vector((x * width, y * width, z)))
        bm.verts.ensure_lookup_table()
        v = bm.verts[start : start + 8]
        for face in ((0, 1, 2, 3), (7, 6, 5, 4), (0, 4, 5, 1), (1, 5, 6, 2), (2, 6, 7, 3), (3, 7, 4, 0)):
            bm.faces.new([v[i] for i in face])
        for i in range(8):
            if bone.name.endswith("UpLeg") and i >= 4:
                groups.append([(bone.name, 0.5), (bone.name.replace("UpLeg", "Leg"), 0.5)])
            else:
                groups.append([(bone.name, 1.0)])
    bm.to_mesh(mesh)
    bm.free()
    for i, weights in enumerate(groups):
        for name, weight in weights:
            group = obj.vertex_groups.get(name) or obj.vertex_groups.new(name=name)
            group.add([i], weight, "REPLACE")
    obj.parent = rig
    modifier = obj.modifiers.new("Armature", "ARMATURE")
    modifier.object = rig
    return obj


def key(rig):
    """A walk-like cycle: legs swing in opposite phase, knees bend in the swing, arms counter-swing."""
    scene = bpy.context.scene
    scene.render.fps = 24
    scene.frame_start = 1
    scene.frame_end = FRAMES
    bpy.context.view_layer.objects.active = rig
    bpy.ops.object.mode_set(mode="POSE")
    for f in range(1, FRAMES + 1):
        w = 2 * math.pi * (f - 1) / (FRAMES - 1)
        hips = rig.pose.bones[PREFIX + "Hips"]
        hips.location = (0.01 * math.sin(w), 0.02 * abs(math.sin(w)), 0.03 * math.sin(w))  # bone space
        hips.keyframe_insert("location", frame=f)
        angles = {
            "Hips": (0.05, 0.1 * math.sin(w), 0.0),
            "Spine": (0.05 * math.sin(2 * w), -0.1 * math.sin(w), 0.0),
            "Neck": (0.1 * math.sin(w), 0.0, 0.05 * math.cos(w)),
            "LeftUpLeg": (0.5 * math.sin(w), 0.0, 0.05),
            "RightUpLeg": (-0.5 * math.sin(w), 0.0, -0.05),
            "LeftLeg": (0.4 + 0.4 * math.cos(w), 0.0, 0.0),
            "RightLeg": (0.4 - 0.4 * math.cos(w), 0.0, 0.0),
            "LeftFoot": (-0.2 * math.sin(w), 0.0, 0.0),
            "RightFoot": (0.2 * math.sin(w), 0.0, 0.0),
            "LeftArm": (-0.4 * math.sin(w), 0.0, 1.1),
            "RightArm": (0.4 * math.sin(w), 0.0, -1.1),
            "LeftForeArm": (0.3, 0.0, 0.2),
            "RightForeArm": (0.3, 0.0, -0.2),
        }
        for name, (x, y, z) in angles.items():
            bone = rig.pose.bones[PREFIX + name]
            bone.rotation_mode = "XYZ"
            bone.rotation_euler = (x, y, z)
            bone.keyframe_insert("rotation_euler", frame=f)
    rig.animation_data.action.name = "walk"
    bpy.ops.object.mode_set(mode="OBJECT")


def y_up(v):
    """Blender's Z-up world to the file's Y up (the exporter's default axes: forward -Z, up Y)."""
    return [v[0], v[2], -v[1]]


def heads(rig):
    return {b.name: y_up(rig.matrix_world @ b.head) for b in rig.pose.bones}


def main(argv):
    args = argv[argv.index("--") + 1 :] if "--" in argv else []
    if len(args) != 1:
        print("usage: blender -b --python make_fbx.py -- OUT_FOLDER", file=sys.stderr)
        sys.exit(2)
    folder = args[0]
    os.makedirs(folder, exist_ok=True)
    rig = build()
    mesh = body(rig)
    rest = {b.name: y_up(b.head_local) for b in rig.data.bones}
    key(rig)
    frames = []
    for f in range(1, FRAMES + 1, 8):
        bpy.context.scene.frame_set(f)
        frames.append({"frame": f - 1, "joints": heads(rig)})
    # The skinned mesh as Blender deforms it at one frame: the oracle for the skin and its bind.
    posed_frame = 13
    bpy.context.scene.frame_set(posed_frame)
    evaluated = mesh.evaluated_get(bpy.context.evaluated_depsgraph_get())
    posed = [y_up(evaluated.matrix_world @ v.co) for v in evaluated.to_mesh().vertices]
    evaluated.to_mesh_clear()
    bpy.context.scene.frame_set(1)
    path = os.path.join(folder, "mixamo_walk.fbx")
    bpy.ops.export_scene.fbx(
        filepath=path,
        object_types={"ARMATURE", "MESH"},
        add_leaf_bones=False,
        bake_anim=True,
        bake_anim_use_all_actions=True,
        bake_anim_use_nla_strips=False,
        bake_anim_force_startend_keying=True,
        bake_anim_simplify_factor=0.0,
    )
    with open(os.path.join(folder, "mixamo_walk.json"), "w") as f:
        json.dump({"fps": 24, "vertices": len(mesh.data.vertices), "rest": rest, "frames": frames,
                   "posed": {"frame": posed_frame - 1, "vertices": posed}}, f, indent=1)


main(sys.argv)
