#!/usr/bin/env python3
"""Generate the sky-dome test scene: assets/open_plane_dome.gltf.

A diffuse disc (radius 10 m, in the plane y = 0, facing up; base colour 0.5,
metallic 0, roughness 1) under an inward-facing hemisphere (radius 10 m,
centred on the origin, rim at y = 0) that emits uniform radiance L = 1 and
reflects nothing (base colour 0). Both are 64-sided polygons with the same
rim, so together they close the space. No punctual lights; one perspective
camera 1.6 m above the disc looking at its centre from 4 m away.

Every point of the disc sees only the dome above its horizon, so its
irradiance is pi * L, its outgoing radiance albedo * L = 0.5 (Lambertian),
at any number of bounces (the dome absorbs), and nothing but the dome
occludes it (AO = 0 for any cone shorter than the distance to the dome).

Run from the repository root (standard library only, deterministic output):

    python3 assets/tools/make_open_plane_dome.py
"""

import math
import os

from gltf_writer import (Builder, disc_prim, document, dot, emission, look_at_quat, material, perspective_camera,
                         sphere_prim, verify, write)

OUT_PATH = os.path.normpath(
    os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "open_plane_dome.gltf"))

RADIUS = 10.0          # metres, dome and disc
SEGMENTS = 64          # around the rim (both)
RINGS = 16             # dome, from the pole to the rim
ALBEDO = 0.5
DOME_RADIANCE = 1.0


def prims():
    ground = disc_prim(RADIUS, SEGMENTS)
    dome = sphere_prim(RADIUS, RINGS, SEGMENTS, inward=True, hemisphere=True)
    # The disc's rim is the dome's rim, vertex for vertex: no gap between them.
    assert set(ground.positions[1:]) == set(dome.positions[-(SEGMENTS + 1):])
    return ground, dome


def build():
    b = Builder()
    ground, dome = prims()
    meshes = [
        {"name": "ground", "primitives": [b.primitive(ground, 0)]},
        {"name": "dome", "primitives": [b.primitive(dome, 1)]},
    ]
    materials = [
        material("ground", [ALBEDO, ALBEDO, ALBEDO, 1.0], roughness=1.0),
        material("dome", [0.0, 0.0, 0.0, 1.0], emission((DOME_RADIANCE,) * 3), roughness=1.0),
    ]
    eye = (0.0, 1.6, 4.0)
    nodes = [
        {"name": "ground", "mesh": 0},
        {"name": "dome", "mesh": 1},
        {"name": "camera", "camera": 0, "translation": list(eye),
         "rotation": look_at_quat(eye, (0.0, 0.0, 0.0))},
    ]
    cameras = [perspective_camera("above_ground", 1.0, zfar=1000.0)]
    return document("make_open_plane_dome.py", "open_plane_dome", b, nodes, [0, 1, 2], meshes, materials,
                    cameras)


def check_face(mesh_name, world, centroid, normal):
    if mesh_name == "ground":
        assert normal[1] > 0.999 and abs(centroid[1]) < 1e-9
    else:  # faces the centre, lies within the polygonisation's sag of the sphere
        assert dot(normal, centroid) < 0.0
        assert RADIUS * math.cos(math.pi / SEGMENTS) ** 2 < math.sqrt(dot(centroid, centroid)) <= RADIUS


def main():
    write(OUT_PATH, build())
    info = verify(OUT_PATH, check_face, smooth_meshes={"dome"})
    assert info["bounds"] == ((-RADIUS, 0.0, -RADIUS), (RADIUS, RADIUS, RADIUS))


if __name__ == "__main__":
    main()
