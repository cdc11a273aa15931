#!/usr/bin/env python3
"""Generate the light-leak test scenes: assets/two_room_leak_<T>vox.gltf.

A sealed box split into two rooms by an internal wall, one file per wall
thickness T = 0.25, 0.5, 1, 2 and 4 voxels of the reference volume: 64^3
voxels over a 6.4 m cube centred on the scene's bounds, so one voxel is
0.1 m and the walls are 0.025, 0.05, 0.1, 0.2 and 0.4 m thick.

Interior x in [-2.8, 2.8], y in [0, 2.4], z in [-1.2, 1.2] m; the outer
shell is a 0.4 m solid (inward faces at the interior, outward faces at
x = +-3.2, y = -0.4 and 2.8, z = +-1.6), so the bounds are 6.4 x 3.2 x 3.2 m
centred on (0, 1.2, 0). The internal wall is a closed box spanning the whole
interior height and depth, centred on x = 0.05 (the middle of a voxel
column of the reference volume). Room A (x < 0.05) holds a point light and an
emissive ceiling panel; room B (x > 0.05) holds the camera, looking at the
wall. Every surface is white diffuse. Room B receives exactly 0 light.

Run from the repository root (standard library only, deterministic output):

    python3 assets/tools/make_two_room_leak.py
"""

import os

from gltf_writer import (X_AXIS, Builder, Prim, add, document, emission, inside, look_at_quat, material,
                         perspective_camera, rnd, scale, sub, verify, write)

ASSETS = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

VOXEL_SIZE = 0.1  # metres: the reference volume, 64 voxels over its 6.4 m side
THICKNESSES_VOXELS = (0.25, 0.5, 1, 2, 4)
INTERIOR_MIN = (-2.8, 0.0, -1.2)
INTERIOR_MAX = (2.8, 2.4, 1.2)
SHELL = 0.4
OUTER_MIN = sub(INTERIOR_MIN, (SHELL,) * 3)
OUTER_MAX = add(INTERIOR_MAX, (SHELL,) * 3)
WALL_CENTER_X = 0.05
LIGHT_POSITION = (-1.4, 1.6, 0.0)
PANEL_CENTER = (-1.4, 2.399, 0.0)


def out_path(thickness_voxels):
    return os.path.join(ASSETS, "two_room_leak_%svox.gltf" % ("%g" % thickness_voxels))


def divider_box(thickness_voxels):
    half = 0.5 * thickness_voxels * VOXEL_SIZE
    return ((WALL_CENTER_X - half, INTERIOR_MIN[1], INTERIOR_MIN[2]),
            (WALL_CENTER_X + half, INTERIOR_MAX[1], INTERIOR_MAX[2]))


def build(thickness_voxels):
    b = Builder()
    shell = Prim()
    shell.box(INTERIOR_MIN, INTERIOR_MAX, inward=True)
    shell.box(OUTER_MIN, OUTER_MAX)
    divider = Prim()
    divider.box(*divider_box(thickness_voxels))
    panel = Prim()
    panel.quad(PANEL_CENTER, (0.0, -1.0, 0.0), X_AXIS, 0.5, 0.5)  # 1 x 1 m, faces down
    meshes = [
        {"name": "shell", "primitives": [b.primitive(shell, 0)]},
        {"name": "divider", "primitives": [b.primitive(divider, 0)]},
        {"name": "panel", "primitives": [b.primitive(panel, 1)]},
    ]
    materials = [
        material("white", [0.8, 0.8, 0.8, 1.0], roughness=1.0),
        material("panel", [0.8, 0.8, 0.8, 1.0], emission((5.0, 5.0, 5.0)), roughness=1.0),
    ]
    x0, x1 = divider_box(thickness_voxels)[0][0], divider_box(thickness_voxels)[1][0]
    eye = (2.55, 1.5, 0.9)
    nodes = [
        {"name": "shell", "mesh": 0},
        {"name": "divider", "mesh": 1},
        {"name": "panel_room_a", "mesh": 2},
        {"name": "point_room_a", "translation": list(LIGHT_POSITION),
         "extensions": {"KHR_lights_punctual": {"light": 0}}},
        {"name": "camera_room_b", "camera": 0, "translation": list(eye),
         "rotation": look_at_quat(eye, (x1, 1.1, -0.1))},
    ]
    lights = [{"name": "point_room_a", "type": "point", "color": [1.0, 1.0, 1.0], "intensity": 10.0}]
    cameras = [perspective_camera("room_b", 1.1)]
    assert x0 > LIGHT_POSITION[0] and x1 < eye[0]
    name = os.path.splitext(os.path.basename(out_path(thickness_voxels)))[0]
    return document("make_two_room_leak.py", name, b, nodes, [0, 1, 2, 3, 4], meshes, materials, cameras,
                    lights)


def main():
    for t in THICKNESSES_VOXELS:
        divider = divider_box(t)

        def in_shell(p):
            return inside(p, OUTER_MIN, OUTER_MAX) and not inside(p, INTERIOR_MIN, INTERIOR_MAX)

        def check_face(mesh_name, world, centroid, normal):
            front, back = add(centroid, scale(normal, 1e-3)), sub(centroid, scale(normal, 1e-3))
            if mesh_name == "shell":  # a solid: faces point out of it
                assert in_shell(back) and not in_shell(front)
            elif mesh_name == "divider":
                assert inside(back, *divider) and not inside(front, *divider)
            else:  # the panel faces down into room A
                assert normal[1] < -0.999
                assert inside(front, INTERIOR_MIN, (divider[0][0],) + INTERIOR_MAX[1:])

        path = out_path(t)
        write(path, build(t))
        info = verify(path, check_face)
        assert info["bounds"] == (tuple(map(rnd, OUTER_MIN)), tuple(map(rnd, OUTER_MAX)))
        print("divider x in [%g, %g] m (%g voxels of %g m)" % (divider[0][0], divider[1][0], t, VOXEL_SIZE))


if __name__ == "__main__":
    main()
