#!/usr/bin/env python3
"""Generate Lucent's built-in default scene: assets/cornell_box.gltf.

Writes a self-contained glTF 2.0 file (one buffer embedded as a base64 data
URI) holding a Cornell box in metres, Y up: a 1 x 1 x 1 m room open at z=0
(floor y=0, ceiling y=1, back wall z=-1, red left wall x=-0.5, green right
wall x=+0.5), an emissive ceiling panel, a tall and a short white block
(each in its own node under a parent "blocks" node), a KHR_lights_punctual
spot light and a perspective camera. After writing, the file is re-loaded
and checked; scene counts are printed.

Run from the repository root (standard library only, deterministic output):

    python3 assets/tools/make_cornell_box.py
"""

import os

from gltf_writer import (X_AXIS, Y_AXIS, Z_AXIS, Builder, Prim, add, box_prim, document, dot, emission,
                         inside, look_at_quat, material, neg, normalize, perspective_camera, quat_rotate,
                         quat_y, scale, sub, verify, write)

OUT_PATH = os.path.normpath(
    os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "cornell_box.gltf"))

ROOM_MIN = (-0.5, 0.0, -1.0)
ROOM_MAX = (0.5, 1.0, 0.0)


# ------------------------------------------------------------------ geometry
def room_prims():
    white, red, green, light = Prim(), Prim(), Prim(), Prim()
    white.quad((0.0, 0.0, -0.5), Y_AXIS, X_AXIS, 0.5, 0.5)       # floor, faces +Y
    white.quad((0.0, 1.0, -0.5), neg(Y_AXIS), X_AXIS, 0.5, 0.5)  # ceiling, faces -Y
    white.quad((0.0, 0.5, -1.0), Z_AXIS, X_AXIS, 0.5, 0.5)       # back wall, faces +Z
    red.quad((-0.5, 0.5, -0.5), X_AXIS, Y_AXIS, 0.5, 0.5)        # left wall, faces +X
    green.quad((0.5, 0.5, -0.5), neg(X_AXIS), Y_AXIS, 0.5, 0.5)  # right wall, faces -X
    light.quad((0.0, 0.999, -0.5), neg(Y_AXIS), X_AXIS, 0.125, 0.125)  # panel, faces -Y
    return [(white, 0), (red, 1), (green, 2), (light, 3)]


def build():
    b = Builder()
    meshes = [
        {"name": "room", "primitives": [b.primitive(p, m) for p, m in room_prims()]},
        {"name": "tall_block", "primitives": [b.primitive(box_prim((0.3, 0.6, 0.3)), 0)]},
        {"name": "short_block", "primitives": [b.primitive(box_prim((0.3, 0.3, 0.3)), 0)]},
    ]
    materials = [
        material("white", [0.73, 0.73, 0.73, 1.0]),
        material("red", [0.63, 0.065, 0.05, 1.0]),
        material("green", [0.14, 0.45, 0.091, 1.0]),
        material("light", [0.78, 0.78, 0.78, 1.0], emission((8.0, 8.0, 8.0))),
    ]
    spot_pos = [0.3, 0.95, -0.25]
    spot_target = (-0.05, 0.0, -0.55)
    nodes = [
        {"name": "room", "mesh": 0},
        {"name": "blocks", "children": [2, 3]},
        {"name": "tall_block", "mesh": 1, "translation": [-0.17, 0.3, -0.62],
         "rotation": quat_y(15.0)},
        {"name": "short_block", "mesh": 2, "translation": [0.18, 0.15, -0.35],
         "rotation": quat_y(-18.0)},
        {"name": "spot", "translation": spot_pos,
         "rotation": look_at_quat(spot_pos, spot_target),
         "extensions": {"KHR_lights_punctual": {"light": 0}}},
        {"name": "camera_front", "camera": 0, "translation": [0.0, 0.5, 1.4]},
    ]
    lights = [{"name": "spot", "type": "spot", "color": [1.0, 0.85, 0.7],
               "intensity": 2.0, "range": 4.0,
               "spot": {"innerConeAngle": 0.25, "outerConeAngle": 0.45}}]
    cameras = [perspective_camera("front", 0.69, aspect_ratio=1.0)]
    return document("make_cornell_box.py", "cornell_box", b, nodes, [0, 1, 4, 5],
                    meshes, materials, cameras, lights)


# ------------------------------------------------------------------- checks
def check_face(mesh_name, world, centroid, normal):
    if mesh_name == "room":  # must face into the room
        assert inside(add(centroid, scale(normal, 0.01)), ROOM_MIN, ROOM_MAX)
    else:  # block faces point outward (mesh centred on origin)
        assert dot(centroid, normal) > 0.0


def check_spot(g):
    spot = next(n for n in g["nodes"] if n["name"] == "spot")
    want = normalize(sub((-0.05, 0.0, -0.55), spot["translation"]))
    got = quat_rotate(spot["rotation"], (0.0, 0.0, -1.0))
    assert dot(got, want) > 1.0 - 1e-8, (got, want)
    side = quat_rotate(spot["rotation"], (1.0, 0.0, 0.0))
    assert abs(side[1]) < 1e-8  # look-at: no roll, local +X stays horizontal
    assert quat_rotate(spot["rotation"], (0.0, 1.0, 0.0))[1] > 0.0
    print("spot rotation", spot["rotation"])


def main():
    write(OUT_PATH, build())
    info = verify(OUT_PATH, check_face)
    check_spot(info["gltf"])


if __name__ == "__main__":
    main()
