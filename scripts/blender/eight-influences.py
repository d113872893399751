# A small rig exported by Blender's glTF exporter with all influences: the 8-influence test file.
#
#   blender -b --factory-startup --python scripts/blender/eight-influences.py -- OUT.glb
#
# A 12 x 12 vertex strip along X, an armature of 8 bones in a row along it, each vertex weighted to all 8
# bones (a smooth falloff, so influences 5-8 carry real weight), and a 1 s clip that bends the bones.
# Exported with export_all_influences, so the file has JOINTS_0/1 and WEIGHTS_0/1.
import math
import sys

import bpy


def main(argv):
    args = argv[argv.index("--") + 1 :] if "--" in argv else []
    if len(args) != 1:
        print("usage: blender -b --python eight-influences.py -- OUT.glb", file=sys.stderr)
        sys.exit(2)
    bpy.ops.wm.read_factory_settings(use_empty=True)

    bones = 8
    bpy.ops.object.armature_add(enter_editmode=True, location=(0, 0, 0))
    armature = bpy.context.object
    armature.name = "Rig"
    edit_bones = armature.data.edit_bones
    edit_bones.remove(edit_bones[0])
    for i in range(bones):
        bone = edit_bones.new(f"b{i}")
        bone.head = (i * 0.5, 0, 0)
        bone.tail = ((i + 1) * 0.5, 0, 0)
        if i > 0:
            bone.parent = edit_bones[f"b{i - 1}"]
            bone.use_connect = True
    bpy.ops.object.mode_set(mode="OBJECT")

    n = 12
    verts = [(x * 4.0 / (n - 1), (y - (n - 1) / 2) * 0.05, 0.1 * math.sin(x)) for y in range(2) for x in range(n * 3)]
    width = n * 3
    faces = [(x, x + 1, width + x + 1, width + x) for x in range(width - 1)]
    mesh = bpy.data.meshes.new("Strip")
    mesh.from_pydata(verts, [], faces)
    strip = bpy.data.objects.new("Strip", mesh)
    bpy.context.collection.objects.link(strip)
    groups = [strip.vertex_groups.new(name=f"b{i}") for i in range(bones)]
    for v, (x, _, _) in enumerate(verts):
        raw = [1.0 / (0.05 + abs(x - (i + 0.5) * 0.5)) ** 2 for i in range(bones)]
        total = sum(raw)
        for i, group in enumerate(groups):
            group.add([v], raw[i] / total, "REPLACE")
    strip.parent = armature
    modifier = strip.modifiers.new("Armature", "ARMATURE")
    modifier.object = armature

    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = 1, 25
    bpy.context.view_layer.objects.active = armature
    bpy.ops.object.mode_set(mode="POSE")
    for frame, angle in ((1, 0.0), (13, 0.35), (25, -0.2)):
        for i, bone in enumerate(armature.pose.bones):
            bone.rotation_mode = "XYZ"
            bone.rotation_euler = (0.1 * i * angle, 0, angle * (1 if i % 2 == 0 else -0.5))
            bone.keyframe_insert("rotation_euler", frame=frame)
    bpy.ops.object.mode_set(mode="OBJECT")
    armature.animation_data.action.name = "Bend"

    bpy.ops.export_scene.gltf(
        filepath=args[0],
        export_format="GLB",
        export_animations=True,
        export_skins=True,
        export_all_influences=True,
        export_normals=True,
        export_texcoords=False,
        export_materials="NONE",
    )


main(sys.argv)
