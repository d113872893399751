# Blender → Bonework (issue 21 §1): a rig built and exported by Blender's glTF exporter, with Blender's own
# deformed meshes at three frames written beside it, so a test can hold Bonework's pose of the file against
# what Blender showed the artist, without Blender installed.
#
#   blender -b --factory-startup --python scripts/blender/rig-to-bonework.py -- OUT.glb OUT.json
#
# The rig has what the 8-influence strip has not: an armature object moved, turned and scaled in the scene;
# bones that point along every axis with rolls; a tail tube bound by Blender's automatic weights (bone heat);
# a rigid prop parented to a bone (Blender hangs it at the bone's tail); a shape key at 0.4; and one action
# keying location, quaternion and Euler rotations and a non-uniform scale.
#
# OUT.json is what Blender evaluates in its own scene (not a re-import): for each mesh object its undeformed
# world positions ("rest": modifiers and shape keys off, the armature at rest) and its evaluated, deformed
# world positions at each frame, all turned from Blender's Z-up to glTF's Y-up, as the exporter turns them:
# {"fps", "frames", "times", "objects": [{"name", "rest", "poses": [[x, y, z, ...], ...]}]}.
import json
import math
import sys

import bpy

FRAMES = (7, 16, 29)  # whole frames: the exporter samples every frame, so these are keys on both sides


def to_gltf(points):
    # Blender (x, y, z) = glTF (x, -z, y).
    out = []
    for x, y, z in points:
        out.extend((round(x, 7), round(z, 7), round(-y, 7)))
    return out


def world_positions(obj, mesh):
    matrix = obj.matrix_world
    return to_gltf((matrix @ v.co)[:] for v in mesh.vertices)


def build():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.fps = 24
    scene.frame_start, scene.frame_end = 1, 36

    bpy.ops.object.armature_add(enter_editmode=True, location=(0, 0, 0))
    armature = bpy.context.object
    armature.name = "Rig"
    edit_bones = armature.data.edit_bones
    edit_bones.remove(edit_bones[0])
    # A root, then a tail that runs along +Y, bends up (+Z) and then sideways (-X), each with its own roll.
    layout = [
        ("Root", None, (0, -0.5, 0), (0, 0, 0), 0.0),
        ("Tail1", "Root", (0, 0, 0), (0, 0.6, 0), 0.3),
        ("Tail2", "Tail1", (0, 0.6, 0), (0, 1.1, 0.35), -0.5),
        ("Tail3", "Tail2", (0, 1.1, 0.35), (-0.4, 1.4, 0.6), 1.1),
        ("Fin", "Root", (0.3, -0.3, 0.1), (0.6, -0.3, 0.4), 0.7),
    ]
    for name, parent, head, tail, roll in layout:
        bone = edit_bones.new(name)
        bone.head, bone.tail, bone.roll = head, tail, roll
        if parent:
            bone.parent = edit_bones[parent]
            bone.use_connect = name.startswith("Tail") and parent.startswith("Tail")
    bpy.ops.object.mode_set(mode="OBJECT")
    # The armature object itself is placed: moved, turned about Z and X, and scaled uniformly.
    armature.location = (0.4, -0.2, 0.3)
    armature.rotation_euler = (0.25, 0.0, 0.6)
    armature.scale = (1.3, 1.3, 1.3)

    # The tail tube: a cylinder along the bones' path, deformed into it by a curve-free mapping.
    bpy.ops.mesh.primitive_cylinder_add(vertices=12, radius=0.12, depth=1.0, location=(0, 0, 0))
    tube = bpy.context.object
    tube.name = "TailTube"
    bpy.ops.object.mode_set(mode="EDIT")
    bpy.ops.mesh.select_all(action="DESELECT")
    bpy.ops.mesh.select_mode(type="EDGE")
    bpy.ops.object.mode_set(mode="OBJECT")
    # Rings along the length: cut only the side edges (those running along Z).
    for edge in tube.data.edges:
        a, b = (tube.data.vertices[i].co for i in edge.vertices)
        edge.select = abs(a.z - b.z) > 0.5
    bpy.ops.object.mode_set(mode="EDIT")
    bpy.ops.mesh.subdivide(number_cuts=15)
    bpy.ops.object.mode_set(mode="OBJECT")
    for v in tube.data.vertices:
        x, y, z = v.co
        s = z + 0.5  # 0 at one end, 1 at the other
        # Along the tail's path (in the armature's space): straight, then rising and bending to -X.
        path = (-0.4 * max(0.0, s - 0.7) / 0.3, 1.4 * s, 0.6 * s * s)
        v.co = (path[0] + x * (1 - 0.4 * s), path[1], path[2] + y * (1 - 0.4 * s))
    tube.data.update()
    # A shape key that fattens the tip, left at 0.4 (the glTF mesh's default weight).
    tube.shape_key_add(name="Basis")
    fat = tube.shape_key_add(name="FatTip")
    for i, v in enumerate(tube.data.vertices):
        s = v.co[1] / 1.4
        fat.data[i].co = (v.co[0] * (1 + s), v.co[1], v.co[2] + 0.05 * s)
    fat.value = 0.4
    # Put it in the armature's frame, then bind with automatic weights (keeps it in place in world space).
    tube.matrix_world = armature.matrix_world.copy()
    bpy.ops.object.select_all(action="DESELECT")
    tube.select_set(True)
    armature.select_set(True)
    bpy.context.view_layer.objects.active = armature
    bpy.ops.object.parent_set(type="ARMATURE_AUTO")
    # Four influences at most, as the exporter writes by default: Blender then shows what the file holds.
    bpy.ops.object.select_all(action="DESELECT")
    tube.select_set(True)
    bpy.context.view_layer.objects.active = tube
    bpy.ops.object.vertex_group_limit_total(group_select_mode="ALL", limit=4)
    bpy.ops.object.vertex_group_normalize_all(group_select_mode="ALL", lock_active=False)

    # A rigid prop on the fin, parented to the bone (it follows the bone, hung at its tail).
    bpy.ops.mesh.primitive_cube_add(size=0.15, location=(0, 0, 0))
    prop = bpy.context.object
    prop.name = "FinProp"
    prop.matrix_world = armature.matrix_world @ bpy_matrix_translation((0.7, -0.3, 0.5))
    bpy.ops.object.select_all(action="DESELECT")
    prop.select_set(True)
    armature.select_set(True)
    bpy.context.view_layer.objects.active = armature
    armature.data.bones.active = armature.data.bones["Fin"]
    bpy.ops.object.parent_set(type="BONE", keep_transform=True)

    # One action: the root travels, the tail turns (quaternions and Euler angles), the fin scales unevenly.
    bpy.context.view_layer.objects.active = armature
    bpy.ops.object.mode_set(mode="POSE")
    bones = armature.pose.bones
    bones["Tail2"].rotation_mode = "XYZ"
    bones["Tail3"].rotation_mode = "ZXY"
    for frame, t in ((1, 0.0), (12, 1.0), (24, -0.6), (36, 0.2)):
        bones["Root"].location = (0.1 * t, 0.05 * t * t, -0.08 * t)
        bones["Root"].keyframe_insert("location", frame=frame)
        bones["Tail1"].rotation_quaternion = axis_angle((1, 0.3, 0.2), 0.5 * t)
        bones["Tail1"].keyframe_insert("rotation_quaternion", frame=frame)
        bones["Tail2"].rotation_euler = (0.6 * t, -0.3 * t, 0.4 * t)
        bones["Tail2"].keyframe_insert("rotation_euler", frame=frame)
        bones["Tail3"].rotation_euler = (-0.5 * t, 0.7 * t, 0.2)
        bones["Tail3"].keyframe_insert("rotation_euler", frame=frame)
        bones["Fin"].scale = (1 + 0.3 * t, 1 - 0.2 * t, 1 + 0.5 * abs(t))
        bones["Fin"].keyframe_insert("scale", frame=frame)
    bpy.ops.object.mode_set(mode="OBJECT")
    armature.animation_data.action.name = "Swish"
    return armature


def bpy_matrix_translation(offset):
    from mathutils import Matrix

    return Matrix.Translation(offset)


def axis_angle(axis, angle):
    from mathutils import Quaternion, Vector

    return Quaternion(Vector(axis).normalized(), angle)


def evaluate(armature, frames):
    scene = bpy.context.scene
    meshes = [obj for obj in scene.objects if obj.type == "MESH"]
    objects = []
    objects = [{"name": obj.name, "rest": None, "poses": []} for obj in meshes]

    def deformed():
        depsgraph = bpy.context.evaluated_depsgraph_get()
        for obj in meshes:
            evaluated = obj.evaluated_get(depsgraph)
            yield world_positions(evaluated, evaluated.to_mesh())
            evaluated.to_mesh_clear()

    # The rest: the armature in its rest position (shape keys applied), what the file's bind pose shows.
    armature.data.pose_position = "REST"
    scene.frame_set(frames[0])
    for entry, positions in zip(objects, deformed()):
        entry["rest"] = positions
    armature.data.pose_position = "POSE"
    for frame in frames:
        scene.frame_set(frame)
        for entry, positions in zip(objects, deformed()):
            entry["poses"].append(positions)
    return objects


def main(argv):
    args = argv[argv.index("--") + 1 :] if "--" in argv else []
    if len(args) != 2:
        print("usage: blender -b --python rig-to-bonework.py -- OUT.glb OUT.json", file=sys.stderr)
        sys.exit(2)
    armature = build()
    scene = bpy.context.scene
    fps = scene.render.fps / scene.render.fps_base
    objects = evaluate(armature, FRAMES)
    bpy.ops.export_scene.gltf(
        filepath=args[0],
        export_format="GLB",
        export_animations=True,
        export_skins=True,
        export_morph=True,
        export_normals=True,
        export_texcoords=False,
        export_materials="NONE",
    )
    report = {
        "blender": bpy.app.version_string,
        "fps": fps,
        "frames": list(FRAMES),
        "times": [f / fps for f in FRAMES],  # the exporter keys frame f at f / fps seconds
        "objects": objects,
    }
    with open(args[1], "w") as out:
        json.dump(report, out)


main(sys.argv)
