# Blender's deformed meshes of a glTF at given times of its first clip, headless: the interop peer of `rig pose`.
#
#   blender -b --factory-startup --python scripts/blender/pose.py -- IN.glb OUT.json TIME [TIME ...]
#
# Imports IN with Blender's glTF importer (defaults: the first animation is the active action), and for each
# TIME in seconds sets the scene to that frame (the importer keys glTF seconds at scene fps) and writes the
# evaluated mesh of every mesh object (armature, shape keys and all modifiers applied) in world space, turned
# back from Blender's Z-up to glTF's Y-up: {"fps", "poses": [{"time", "objects": [{"name", "positions"}]}]}.
import json
import math
import sys

import numpy

# Blender 3.4's glTF importer still uses numpy.bool, which NumPy >= 1.24 removed.
numpy.bool = bool

import bpy  # noqa: E402


def main(argv):
    args = argv[argv.index("--") + 1 :] if "--" in argv else []
    if len(args) < 3:
        print("usage: blender -b --python pose.py -- IN.glb OUT.json TIME [TIME ...]", file=sys.stderr)
        sys.exit(2)
    source, target, times = args[0], args[1], [float(t) for t in args[2:]]
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=source)
    scene = bpy.context.scene
    fps = scene.render.fps / scene.render.fps_base
    poses = []
    for time in times:
        frame = time * fps
        whole = math.floor(frame)
        scene.frame_set(whole, subframe=frame - whole)
        depsgraph = bpy.context.evaluated_depsgraph_get()
        objects = []
        for obj in scene.objects:
            if obj.type != "MESH":
                continue
            evaluated = obj.evaluated_get(depsgraph)
            mesh = evaluated.to_mesh()
            local = numpy.empty(len(mesh.vertices) * 3, dtype=numpy.float64)
            mesh.vertices.foreach_get("co", local)
            local = local.reshape(-1, 3)
            world = numpy.array(evaluated.matrix_world)
            points = local @ world[:3, :3].T + world[:3, 3]
            # Blender (x, y, z) = glTF (x, -z, y).
            gltf = numpy.stack([points[:, 0], points[:, 2], -points[:, 1]], axis=1)
            objects.append({"name": obj.name, "positions": gltf.reshape(-1).tolist()})
            evaluated.to_mesh_clear()
        poses.append({"time": time, "objects": objects})
    with open(target, "w") as out:
        json.dump({"fps": fps, "poses": poses}, out)


main(sys.argv)
