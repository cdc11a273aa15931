#!/usr/bin/env python3
"""Generate the sun and indirect-only test scene: assets/sunlit_courtyard.gltf.

An 8 x 8 m courtyard (inside x, z in [-4, 4]) on a 0.2 m floor slab, closed
by four 0.25 m thick walls 3 m high, with a 0.25 m roof over the north half
(z in [-4.25, 0], y in [3, 3.25]) and the south half open to the sky. A
KHR_lights_punctual directional sun of 5 lux shines from the north (the
covered side) and slightly west: 60 degrees above the horizon, its light
travelling towards +Z and 20 degrees towards +X. Any ray that reaches a point
under the roof (z < 0, y < 3) while travelling towards +Z must have crossed
y = 3 at a smaller z, i.e. through the roof or a wall, so the covered half
receives no direct sunlight by construction: it is lit only indirectly
(mostly by the sunlit open floor and south wall). A bench stands in the
covered half, a block in the sun; one perspective camera in the open half
looks at the covered half.

Run from the repository root (standard library only, deterministic output):

    python3 assets/tools/make_sunlit_courtyard.py
"""

import math
import os

from gltf_writer import (Builder, Prim, add, document, inside, look_at_quat, material, normalize,
                         perspective_camera, quat_rotate, scale, sub, verify, write)

OUT_PATH = os.path.normpath(
    os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "sunlit_courtyard.gltf"))

INNER = 4.0       # courtyard half side (inside the walls), metres
WALL = 0.25       # wall and roof thickness
HEIGHT = 3.0      # wall height
FLOOR = 0.2       # floor slab thickness
OUTER = INNER + WALL
SUN_ELEVATION = 60.0  # degrees above the horizon
SUN_AZIMUTH = 20.0    # degrees from +Z towards +X, of the direction the light travels
SUN_LUX = 5.0

FLOOR_BOX = ((-OUTER, -FLOOR, -OUTER), (OUTER, 0.0, OUTER))
WALL_BOXES = [
    ((-OUTER, 0.0, -OUTER), (OUTER, HEIGHT, -INNER)),   # north (covered side)
    ((-OUTER, 0.0, INNER), (OUTER, HEIGHT, OUTER)),     # south (open side)
    ((-OUTER, 0.0, -INNER), (-INNER, HEIGHT, INNER)),   # west
    ((INNER, 0.0, -INNER), (OUTER, HEIGHT, INNER)),     # east
]
ROOF_BOX = ((-OUTER, HEIGHT, -OUTER), (OUTER, HEIGHT + WALL, 0.0))
BENCH_BOX = ((-2.6, 0.0, -2.9), (-1.0, 0.45, -2.4))
BLOCK_BOX = ((1.2, 0.0, 2.0), (1.8, 0.6, 2.6))


def sun_direction():
    """Unit vector the sunlight travels along (the light node's -Z)."""
    e, a = math.radians(SUN_ELEVATION), math.radians(SUN_AZIMUTH)
    return (math.cos(e) * math.sin(a), -math.sin(e), math.cos(e) * math.cos(a))


def solid(boxes):
    prim = Prim()
    for lo, hi in boxes:
        prim.box(lo, hi)
    return prim


def build():
    b = Builder()
    meshes = [
        {"name": "floor", "primitives": [b.primitive(solid([FLOOR_BOX]), 0)]},
        {"name": "walls", "primitives": [b.primitive(solid(WALL_BOXES), 1)]},
        {"name": "roof", "primitives": [b.primitive(solid([ROOF_BOX]), 2)]},
        {"name": "bench", "primitives": [b.primitive(solid([BENCH_BOX]), 3)]},
        {"name": "block", "primitives": [b.primitive(solid([BLOCK_BOX]), 3)]},
    ]
    materials = [
        material("paving", [0.55, 0.55, 0.52, 1.0], roughness=0.9),
        material("plaster", [0.8, 0.72, 0.58, 1.0], roughness=0.9),
        material("roof", [0.5, 0.5, 0.5, 1.0], roughness=0.9),
        material("wood", [0.45, 0.3, 0.18, 1.0], roughness=0.7),
    ]
    sun_pos = (-3.0, 8.0, -8.0)  # irrelevant to a directional light; placed where it reads naturally
    eye = (3.6, 1.7, 2.6)
    nodes = [
        {"name": "floor", "mesh": 0},
        {"name": "walls", "mesh": 1},
        {"name": "roof", "mesh": 2},
        {"name": "bench", "mesh": 3},
        {"name": "block", "mesh": 4},
        {"name": "sun", "translation": list(sun_pos),
         "rotation": look_at_quat(sun_pos, add(sun_pos, sun_direction())),
         "extensions": {"KHR_lights_punctual": {"light": 0}}},
        {"name": "camera_open_half", "camera": 0, "translation": list(eye),
         "rotation": look_at_quat(eye, (-2.0, 0.6, -1.0))},
    ]
    lights = [{"name": "sun", "type": "directional", "color": [1.0, 0.95, 0.85], "intensity": SUN_LUX}]
    cameras = [perspective_camera("open_half", 1.2)]
    return document("make_sunlit_courtyard.py", "sunlit_courtyard", b, nodes, list(range(len(nodes))),
                    meshes, materials, cameras, lights)


BOXES = {"floor": [FLOOR_BOX], "walls": WALL_BOXES, "roof": [ROOF_BOX], "bench": [BENCH_BOX],
         "block": [BLOCK_BOX]}


def check_face(mesh_name, world, centroid, normal):
    # Solids: a point just behind a face is inside the face's box, one just in front is not (it may be inside a
    # neighbouring box where two walls meet).
    back, front = sub(centroid, scale(normal, 1e-3)), add(centroid, scale(normal, 1e-3))
    assert any(inside(back, *box) and not inside(front, *box) for box in BOXES[mesh_name])


def check_covered_half_is_shaded(g):
    """Marches towards the sun from a grid of points under the roof and on the
    east wall's covered part: each path must enter the roof or a wall."""
    sun = next(n for n in g["nodes"] if n["name"] == "sun")
    travel = quat_rotate(sun["rotation"], (0.0, 0.0, -1.0))
    assert travel[1] < 0.0 and travel[2] > 0.0  # falls from the covered side
    towards_sun = normalize(scale(travel, -1.0))
    blockers = WALL_BOXES + [ROOF_BOX]
    shaded = 0
    points = [(x * 0.5, 0.001, z * 0.5) for x in range(-7, 8) for z in range(-7, 0)]
    points += [(INNER - 0.001, y * 0.5, z * 0.5) for y in range(0, 6) for z in range(-7, 0)]
    for p in points:
        for step in range(1, 2000):
            q = add(p, scale(towards_sun, 0.01 * step))
            if any(inside(q, *box) for box in blockers):
                shaded += 1
                break
            if q[1] > HEIGHT + WALL:
                raise AssertionError("sun reaches the covered half at %s" % (p,))
    # And the open half's floor does get sun: the point under the middle of the opening.
    q = (0.0, 0.001, 3.0)
    for step in range(1, 2000):
        q = add(q, scale(towards_sun, 0.01))
        assert not any(inside(q, *box) for box in blockers), "open floor at z = 3 is shaded"
        if q[1] > HEIGHT + WALL:
            break
    print("sun travels along %s; %d points of the covered half checked shaded" % (
        [round(c, 4) for c in travel], shaded))


def main():
    write(OUT_PATH, build())
    info = verify(OUT_PATH, check_face)
    assert info["bounds"] == ((-OUTER, -FLOOR, -OUTER), (OUTER, HEIGHT + WALL, OUTER)), info["bounds"]
    check_covered_half_is_shaded(info["gltf"])


if __name__ == "__main__":
    main()
