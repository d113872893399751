# Blender's automatic weights on a glTF, headless: the benchmark peer of `rig autoweights`.
#
#   blender -b --factory-startup --python scripts/blender/autoweights.py -- IN.glb OUT.glb [REPORT.json]
#
# Imports IN, and for every skinned mesh clears its vertex groups and parents it again to its armature with
# automatic weights (bone heat, Object > Parent > With Automatic Weights), then exports OUT as GLB. REPORT
# (default OUT + ".json") gets the seconds spent in parent_set, the warnings Blender printed ("failed to
# find solution for one or more bones") and, per mesh, how many vertices were left with no weight.
import json
import sys
import time

import numpy

# Blender 3.4's glTF importer still uses numpy.bool, which NumPy ≥ 1.24 removed.
numpy.bool = bool

import bpy  # noqa: E402


def main(argv):
    args = argv[argv.index("--") + 1 :] if "--" in argv else []
    if len(args) not in (2, 3):
        print("usage: blender -b --python autoweights.py -- IN.glb OUT.glb [REPORT.json]", file=sys.stderr)
        sys.exit(2)
    source, target = args[0], args[1]
    report_path = args[2] if len(args) == 3 else target + ".json"

    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=source)

    meshes = []
    seconds = 0.0
    for obj in list(bpy.data.objects):
        armature = skin_armature(obj)
        if armature is None:
            continue
        obj.vertex_groups.clear()
        for modifier in list(obj.modifiers):
            if modifier.type == "ARMATURE":
                obj.modifiers.remove(modifier)
        # parent_set keeps the object where it is in world space and adds an Armature modifier.
        bpy.ops.object.select_all(action="DESELECT")
        obj.select_set(True)
        armature.select_set(True)
        bpy.context.view_layer.objects.active = armature
        start = time.perf_counter()
        bpy.ops.object.parent_set(type="ARMATURE_AUTO")
        seconds += time.perf_counter() - start
        meshes.append(dump_weights(obj))

    exported = True
    try:
        bpy.ops.export_scene.gltf(filepath=target, export_format="GLB", export_animations=True, export_skins=True)
    except RuntimeError as error:
        # Blender 3.4's exporter fails on a skinned mesh whose vertices all lost their weights
        # (add_neutral_bones: 'NoneType' object has no attribute 'joints'); the report still has them.
        print(f"glTF export failed: {error}", file=sys.stderr)
        exported = False
    with open(report_path, "w") as out:
        json.dump({"blender": bpy.app.version_string, "parentSetSeconds": seconds, "exported": exported, "meshes": meshes}, out)


def skin_armature(obj):
    """The armature an imported skinned mesh deforms with (the glTF importer adds an Armature modifier)."""
    if obj.type != "MESH":
        return None
    for modifier in obj.modifiers:
        if modifier.type == "ARMATURE" and modifier.object is not None:
            return modifier.object
    if obj.parent is not None and obj.parent.type == "ARMATURE":
        return obj.parent
    return None


def dump_weights(obj):
    """
    The mesh's vertices and Blender's weights, read straight from the vertex groups: world positions at
    rest converted back to glTF's Y-up (the importer maps glTF (x, y, z) to (x, -z, y)),
    and per vertex [bone, weight, bone, weight, ...] over the groups with a weight above zero, the bones
    by name. "unweighted" counts the vertices with none: where bone heat "failed to find a solution".
    """
    to_world = obj.matrix_world
    names = [group.name for group in obj.vertex_groups]
    bones = sorted(set(names))
    bone_of_group = [bones.index(name) for name in names]
    positions, weights = [], []
    for vertex in obj.data.vertices:
        x, y, z = to_world @ vertex.co
        positions.extend((x, z, -y))
        weights.append([item for g in vertex.groups if g.weight > 0 for item in (bone_of_group[g.group], g.weight)])
    return {
        "mesh": obj.name,
        "vertices": len(obj.data.vertices),
        "unweighted": sum(1 for w in weights if not w),
        "bones": bones,
        "positions": positions,
        "weights": weights,
    }


main(sys.argv)
