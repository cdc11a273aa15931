#!/usr/bin/env python3
"""Generate the furnace test scene: assets/furnace_box.gltf.

A closed 2 x 2 x 2 m box (x, z in [-1, 1], y in [0, 2]) whose six walls face
inward and share one material: diffuse base colour a = 0.5 (metallic 0,
roughness 1) emitting radiance Le = 1 (emissiveFactor 1, no strength
extension). No punctual lights; one perspective camera inside looking into a
corner. Every point sees only walls, so the radiance everywhere is the
geometric series Le * (1 + a + a^2 + ...) = Le / (1 - a) = 2 (with B bounces,
emission counted as bounce 0: Le * (1 - a^(B+1)) / (1 - a)).

Run from the repository root (standard library only, deterministic output):

    python3 assets/tools/make_furnace_box.py
"""

import os

from gltf_writer import (Builder, Prim, add, document, emission, inside, look_at_quat, material,
                         perspective_camera, scale, verify, write)

OUT_PATH = os.path.normpath(
    os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "furnace_box.gltf"))

BOX_MIN = (-1.0, 0.0, -1.0)
BOX_MAX = (1.0, 2.0, 1.0)
ALBEDO = 0.5
EMITTED_RADIANCE = 1.0


def build():
    b = Builder()
    walls = Prim()
    walls.box(BOX_MIN, BOX_MAX, inward=True)
    meshes = [{"name": "furnace_walls", "primitives": [b.primitive(walls, 0)]}]
    materials = [material("furnace_wall", [ALBEDO, ALBEDO, ALBEDO, 1.0],
                          emission((EMITTED_RADIANCE,) * 3), roughness=1.0)]
    eye = (0.6, 1.3, 0.7)
    nodes = [
        {"name": "furnace_walls", "mesh": 0},
        {"name": "camera_inside", "camera": 0, "translation": list(eye),
         "rotation": look_at_quat(eye, (-1.0, 0.7, -1.0))},
    ]
    cameras = [perspective_camera("inside", 1.2)]
    return document("make_furnace_box.py", "furnace_box", b, nodes, [0, 1], meshes, materials, cameras)


def check_face(mesh_name, world, centroid, normal):
    assert inside(add(centroid, scale(normal, 0.01)), BOX_MIN, BOX_MAX)  # faces into the box


def main():
    write(OUT_PATH, build())
    info = verify(OUT_PATH, check_face)
    assert info["bounds"] == (BOX_MIN, BOX_MAX)
    assert inside(info["gltf"]["nodes"][1]["translation"], BOX_MIN, BOX_MAX)


if __name__ == "__main__":
    main()
