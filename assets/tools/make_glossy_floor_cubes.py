#!/usr/bin/env python3
"""Generate the colour-bleeding showcase: assets/glossy_floor_cubes.gltf.

A 6 x 6 m glossy floor (x, z in [-3, 3], y = 0; dielectric, base colour
0.3, roughness 0.15) and a 6 x 3 m white diffuse back wall at z = -3, lit
only by four emissive 0.4 m cubes on the floor (red, green, blue and white,
KHR_materials_emissive_strength) around a few white diffuse objects: a
sphere, a tall block and a low block (one mesh, two nodes). No punctual
lights: all light on the diffuse objects and in the floor's reflections is
indirect, so with voxel GI off only the cubes show.

Run from the repository root (standard library only, deterministic output):

    python3 assets/tools/make_glossy_floor_cubes.py
"""

import os

from gltf_writer import (X_AXIS, Y_AXIS, Z_AXIS, Builder, Prim, box_prim, document, dot, emission, look_at_quat,
                         material, perspective_camera, quat_y, sphere_prim, verify, write)

OUT_PATH = os.path.normpath(
    os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "glossy_floor_cubes.gltf"))

HALF = 3.0         # floor half side, metres
WALL_HEIGHT = 3.0
CUBE = 0.4         # emissive cube edge, metres
# name, emitted radiance (W/sr/m^2 per channel), position of the cube's centre, yaw in degrees
CUBES = [
    ("red", (6.0, 0.3, 0.15), (-1.2, 0.5 * CUBE, -0.4), 20.0),
    ("green", (0.3, 6.0, 0.3), (-0.4, 0.5 * CUBE, 0.7), -15.0),
    ("blue", (0.3, 0.6, 6.0), (0.9, 0.5 * CUBE, -0.2), 35.0),
    ("white", (4.0, 4.0, 4.0), (1.3, 0.5 * CUBE, 0.9), 10.0),
]
SPHERE_RADIUS = 0.45
SPHERE_CENTER = (0.1, SPHERE_RADIUS, -1.3)


def build():
    b = Builder()
    floor, wall = Prim(), Prim()
    floor.quad((0.0, 0.0, 0.0), Y_AXIS, X_AXIS, HALF, HALF)
    wall.quad((0.0, 0.5 * WALL_HEIGHT, -HALF), Z_AXIS, X_AXIS, HALF, 0.5 * WALL_HEIGHT)
    meshes = [
        {"name": "floor", "primitives": [b.primitive(floor, 0)]},
        {"name": "back_wall", "primitives": [b.primitive(wall, 1)]},
        {"name": "sphere", "primitives": [b.primitive(sphere_prim(SPHERE_RADIUS, 16, 32), 1)]},
        {"name": "block", "primitives": [b.primitive(box_prim((0.5, 1.0, 0.5)), 1)]},
    ]
    materials = [
        material("glossy_floor", [0.3, 0.3, 0.3, 1.0], roughness=0.15),
        material("white", [0.8, 0.8, 0.8, 1.0], roughness=0.9),
    ]
    nodes = [
        {"name": "floor", "mesh": 0},
        {"name": "back_wall", "mesh": 1},
        {"name": "sphere", "mesh": 2, "translation": list(SPHERE_CENTER)},
        {"name": "tall_block", "mesh": 3, "translation": [-1.6, 0.75, -1.7], "rotation": quat_y(25.0),
         "scale": [1.0, 1.5, 1.0]},
        {"name": "low_block", "mesh": 3, "translation": [1.7, 0.25, -1.4], "rotation": quat_y(-30.0),
         "scale": [1.2, 0.5, 1.2]},
    ]
    for name, radiance, center, yaw in CUBES:
        meshes.append({"name": "cube_" + name,
                       "primitives": [b.primitive(box_prim((CUBE, CUBE, CUBE)), len(materials))]})
        materials.append(material("emissive_" + name, [0.0, 0.0, 0.0, 1.0], emission(radiance), roughness=0.5))
        nodes.append({"name": "cube_" + name, "mesh": len(meshes) - 1, "translation": list(center),
                      "rotation": quat_y(yaw)})
    eye = (0.0, 1.6, 4.2)
    nodes.append({"name": "camera", "camera": 0, "translation": list(eye),
                  "rotation": look_at_quat(eye, (0.1, 0.35, -0.6))})
    cameras = [perspective_camera("front", 0.8)]
    return document("make_glossy_floor_cubes.py", "glossy_floor_cubes", b, nodes, list(range(len(nodes))),
                    meshes, materials, cameras)


def check_face(mesh_name, world, centroid, normal):
    if mesh_name == "floor":
        assert normal[1] > 0.999
    elif mesh_name == "back_wall":
        assert normal[2] > 0.999
    else:  # closed solids centred on their node's origin: faces point outward
        assert dot(centroid, normal) > 0.0


def main():
    write(OUT_PATH, build())
    info = verify(OUT_PATH, check_face, smooth_meshes={"sphere"})
    assert info["bounds"] == ((-HALF, 0.0, -HALF), (HALF, WALL_HEIGHT, HALF)), info["bounds"]
    assert len(info["emissive"]) == len(CUBES)


if __name__ == "__main__":
    main()
