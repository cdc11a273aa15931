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

import base64
import json
import math
import os
import struct

OUT_PATH = os.path.normpath(
    os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "cornell_box.gltf"))

ROOM_MIN = (-0.5, 0.0, -1.0)
ROOM_MAX = (0.5, 1.0, 0.0)

ARRAY_BUFFER = 34962
ELEMENT_ARRAY_BUFFER = 34963
FLOAT = 5126
UNSIGNED_SHORT = 5123


# ---------------------------------------------------------------- vector math
def add(a, b):
    return tuple(x + y for x, y in zip(a, b))


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def scale(a, s):
    return tuple(x * s for x in a)


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0])


def normalize(a):
    length = math.sqrt(dot(a, a))
    return tuple(x / length for x in a)


def rnd(x, digits=6):
    """Fixed rounding for everything written to JSON or the buffer (no -0.0)."""
    v = round(x, digits)
    return 0.0 if v == 0.0 else v


def quat_y(degrees):
    """Quaternion [x, y, z, w] for a rotation about +Y."""
    h = math.radians(degrees) * 0.5
    return [0.0, rnd(math.sin(h), 9), 0.0, rnd(math.cos(h), 9)]


def quat_from_basis(x_axis, y_axis, z_axis):
    """Quaternion [x, y, z, w] of the rotation matrix with these columns."""
    m00, m10, m20 = x_axis
    m01, m11, m21 = y_axis
    m02, m12, m22 = z_axis
    trace = m00 + m11 + m22
    if trace > 0.0:
        s = 2.0 * math.sqrt(trace + 1.0)
        q = ((m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s, 0.25 * s)
    elif m00 > m11 and m00 > m22:
        s = 2.0 * math.sqrt(1.0 + m00 - m11 - m22)
        q = (0.25 * s, (m01 + m10) / s, (m02 + m20) / s, (m21 - m12) / s)
    elif m11 > m22:
        s = 2.0 * math.sqrt(1.0 + m11 - m00 - m22)
        q = ((m01 + m10) / s, 0.25 * s, (m12 + m21) / s, (m02 - m20) / s)
    else:
        s = 2.0 * math.sqrt(1.0 + m22 - m00 - m11)
        q = ((m02 + m20) / s, (m12 + m21) / s, 0.25 * s, (m10 - m01) / s)
    q = normalize(q)
    if q[3] < 0.0:
        q = scale(q, -1.0)
    return [rnd(c, 9) for c in q]


def look_at_quat(eye, target, up=(0.0, 1.0, 0.0)):
    """Rotation mapping local -Z onto (target - eye), local +Y kept near up."""
    forward = normalize(sub(target, eye))
    z_axis = scale(forward, -1.0)
    x_axis = normalize(cross(up, z_axis))
    y_axis = cross(z_axis, x_axis)
    return quat_from_basis(x_axis, y_axis, z_axis)


def quat_rotate(q, v):
    qv = (q[0], q[1], q[2])
    w = q[3]
    t = scale(cross(qv, v), 2.0)
    return add(add(v, scale(t, w)), cross(qv, t))


# ------------------------------------------------------------------ geometry
class Prim:
    """Flat-shaded triangle list built from quads (4 own vertices per face)."""

    def __init__(self):
        self.positions = []
        self.normals = []
        self.uvs = []
        self.indices = []

    def quad(self, center, normal, u, half_u, half_v):
        """Quad around center facing `normal`; u is an in-plane unit axis.

        Corners are c-u-v, c+u-v, c+u+v, c-u+v with v = normal x u, so
        u x v = normal and the winding is counter-clockwise seen from the
        side the normal points to (glTF front face)."""
        v = cross(normal, u)
        du = scale(u, half_u)
        dv = scale(v, half_v)
        corners = [sub(sub(center, du), dv), sub(add(center, du), dv),
                   add(add(center, du), dv), add(sub(center, du), dv)]
        base = len(self.positions)
        for corner, uv in zip(corners, [(0.0, 1.0), (1.0, 1.0), (1.0, 0.0), (0.0, 0.0)]):
            self.positions.append(tuple(rnd(c) for c in corner))
            self.normals.append(tuple(rnd(c) for c in normal))
            self.uvs.append(uv)
        self.indices += [base, base + 1, base + 2, base, base + 2, base + 3]


def box_prim(size):
    """Closed box centred on the origin, outward normals."""
    half = scale(size, 0.5)
    prim = Prim()
    for axis in range(3):
        ua = (axis + 1) % 3
        va = (axis + 2) % 3
        u = tuple(1.0 if i == ua else 0.0 for i in range(3))
        for sign in (1.0, -1.0):
            n = tuple(sign if i == axis else 0.0 for i in range(3))
            center = scale(n, half[axis])
            # v = n x u is +/- the va axis; its half extent is half[va].
            prim.quad(center, n, u, half[ua], half[va])
    return prim


def room_prims():
    X, Y, Z = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)
    neg = lambda a: scale(a, -1.0)
    white, red, green, light = Prim(), Prim(), Prim(), Prim()
    white.quad((0.0, 0.0, -0.5), Y, X, 0.5, 0.5)       # floor, faces +Y
    white.quad((0.0, 1.0, -0.5), neg(Y), X, 0.5, 0.5)  # ceiling, faces -Y
    white.quad((0.0, 0.5, -1.0), Z, X, 0.5, 0.5)       # back wall, faces +Z
    red.quad((-0.5, 0.5, -0.5), X, Y, 0.5, 0.5)        # left wall, faces +X
    green.quad((0.5, 0.5, -0.5), neg(X), Y, 0.5, 0.5)  # right wall, faces -X
    light.quad((0.0, 0.999, -0.5), neg(Y), X, 0.125, 0.125)  # panel, faces -Y
    return [(white, 0), (red, 1), (green, 2), (light, 3)]


# ------------------------------------------------------------------- writer
class Builder:
    def __init__(self):
        self.data = bytearray()
        self.views = []
        self.accessors = []

    def _view(self, payload, target):
        while len(self.data) % 4:
            self.data.append(0)
        self.views.append({"buffer": 0, "byteOffset": len(self.data),
                           "byteLength": len(payload), "target": target})
        self.data += payload
        return len(self.views) - 1

    def vec(self, values, type_name, with_bounds=False):
        n = len(values[0])
        payload = b"".join(struct.pack("<%df" % n, *v) for v in values)
        acc = {"bufferView": self._view(payload, ARRAY_BUFFER),
               "componentType": FLOAT, "count": len(values), "type": type_name}
        if with_bounds:
            acc["min"] = [rnd(min(v[i] for v in values)) for i in range(n)]
            acc["max"] = [rnd(max(v[i] for v in values)) for i in range(n)]
        self.accessors.append(acc)
        return len(self.accessors) - 1

    def indices(self, values):
        payload = struct.pack("<%dH" % len(values), *values)
        self.accessors.append({
            "bufferView": self._view(payload, ELEMENT_ARRAY_BUFFER),
            "componentType": UNSIGNED_SHORT, "count": len(values), "type": "SCALAR"})
        return len(self.accessors) - 1

    def primitive(self, prim, material):
        return {"attributes": {"POSITION": self.vec(prim.positions, "VEC3", True),
                               "NORMAL": self.vec(prim.normals, "VEC3"),
                               "TEXCOORD_0": self.vec(prim.uvs, "VEC2")},
                "indices": self.indices(prim.indices),
                "material": material, "mode": 4}


def material(name, color, extra=None):
    m = {"name": name,
         "pbrMetallicRoughness": {"baseColorFactor": color,
                                  "metallicFactor": 0.0, "roughnessFactor": 0.8}}
    if extra:
        m.update(extra)
    return m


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
        material("light", [0.78, 0.78, 0.78, 1.0], {
            "emissiveFactor": [1.0, 1.0, 1.0],
            "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 8.0}}}),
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
    uri = "data:application/octet-stream;base64," + base64.b64encode(bytes(b.data)).decode("ascii")
    return {
        "asset": {"version": "2.0", "generator": "Lucent assets/tools/make_cornell_box.py"},
        "extensionsUsed": ["KHR_lights_punctual", "KHR_materials_emissive_strength"],
        "extensions": {"KHR_lights_punctual": {"lights": [{
            "name": "spot", "type": "spot", "color": [1.0, 0.85, 0.7],
            "intensity": 2.0, "range": 4.0,
            "spot": {"innerConeAngle": 0.25, "outerConeAngle": 0.45}}]}},
        "scene": 0,
        "scenes": [{"name": "cornell_box", "nodes": [0, 1, 4, 5]}],
        "nodes": nodes,
        "cameras": [{"name": "front", "type": "perspective",
                     "perspective": {"yfov": 0.69, "aspectRatio": 1.0,
                                     "znear": 0.01, "zfar": 100.0}}],
        "meshes": meshes,
        "materials": materials,
        "accessors": b.accessors,
        "bufferViews": b.views,
        "buffers": [{"byteLength": len(b.data), "uri": uri}],
    }


# ------------------------------------------------------------------- checks
def verify(path):
    with open(path, "r", encoding="ascii") as f:
        g = json.load(f)
    buf = g["buffers"][0]
    prefix = "data:application/octet-stream;base64,"
    assert buf["uri"].startswith(prefix)
    data = base64.b64decode(buf["uri"][len(prefix):])
    assert len(data) == buf["byteLength"]
    sizes = {"SCALAR": 1, "VEC2": 2, "VEC3": 3}
    fmt = {FLOAT: ("f", 4), UNSIGNED_SHORT: ("H", 2)}

    for v in g["bufferViews"]:
        assert v["byteOffset"] % 4 == 0
        assert v["byteOffset"] + v["byteLength"] <= len(data)
        assert v["target"] in (ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER)

    def read(index):
        a = g["accessors"][index]
        v = g["bufferViews"][a["bufferView"]]
        code, size = fmt[a["componentType"]]
        n = sizes[a["type"]]
        off = v["byteOffset"] + a.get("byteOffset", 0)
        length = a["count"] * n * size
        assert length <= v["byteLength"] and off + length <= len(data)
        flat = struct.unpack_from("<%d%s" % (a["count"] * n, code), data, off)
        return a, [tuple(flat[i:i + n]) for i in range(0, len(flat), n)]

    def f32(x):
        return struct.unpack("<f", struct.pack("<f", x))[0]

    triangles = primitives = 0
    for mi, mesh in enumerate(g["meshes"]):
        for p in mesh["primitives"]:
            primitives += 1
            pa, pos = read(p["attributes"]["POSITION"])
            _, nrm = read(p["attributes"]["NORMAL"])
            _, uv = read(p["attributes"]["TEXCOORD_0"])
            ia, idx = read(p["indices"])
            assert ia["componentType"] == UNSIGNED_SHORT
            assert len(pos) == len(nrm) == len(uv) and len(pos) % 4 == 0
            for i in range(3):
                assert f32(pa["min"][i]) == min(q[i] for q in pos)
                assert f32(pa["max"][i]) == max(q[i] for q in pos)
            assert all(0.0 <= c <= 1.0 for t in uv for c in t)
            idx = [i[0] for i in idx]
            assert len(idx) % 3 == 0 and all(i < len(pos) for i in idx)
            triangles += len(idx) // 3
            for t in range(0, len(idx), 3):
                a, b, c = (pos[i] for i in idx[t:t + 3])
                geo = normalize(cross(sub(b, a), sub(c, a)))  # CCW front normal
                for i in idx[t:t + 3]:
                    assert dot(geo, nrm[i]) > 0.999, "winding disagrees with NORMAL"
                centroid = scale(add(add(a, b), c), 1.0 / 3.0)
                if mesh["name"] == "room":  # must face into the room
                    probe = add(centroid, scale(geo, 0.01))
                    assert all(ROOM_MIN[k] < probe[k] < ROOM_MAX[k] for k in range(3))
                else:  # block faces point outward (mesh centred on origin)
                    assert dot(centroid, geo) > 0.0

    for n in g["nodes"]:
        if "rotation" in n:
            assert abs(dot(n["rotation"], n["rotation"]) - 1.0) < 1e-8
    spot = next(n for n in g["nodes"] if n["name"] == "spot")
    want = normalize(sub((-0.05, 0.0, -0.55), spot["translation"]))
    got = quat_rotate(spot["rotation"], (0.0, 0.0, -1.0))
    assert dot(got, want) > 1.0 - 1e-8, (got, want)
    side = quat_rotate(spot["rotation"], (1.0, 0.0, 0.0))
    assert abs(side[1]) < 1e-8  # look-at: no roll, local +X stays horizontal
    assert quat_rotate(spot["rotation"], (0.0, 1.0, 0.0))[1] > 0.0

    def depth(i):
        return 1 + max([depth(c) for c in g["nodes"][i].get("children", [])] or [0])
    lights = g["extensions"]["KHR_lights_punctual"]["lights"]
    print("wrote %s (%d bytes, buffer %d bytes)" % (path, os.path.getsize(path), len(data)))
    print("meshes=%d primitives=%d materials=%d nodes=%d lights=%d cameras=%d "
          "triangles=%d hierarchy_depth=%d" % (
              len(g["meshes"]), primitives, len(g["materials"]), len(g["nodes"]),
              len(lights), len(g["cameras"]), triangles,
              max(depth(i) for i in g["scenes"][0]["nodes"])))
    print("spot rotation", spot["rotation"])


def main():
    gltf = build()
    with open(OUT_PATH, "w", encoding="ascii", newline="\n") as f:
        json.dump(gltf, f, indent=1, sort_keys=True)
        f.write("\n")
    verify(OUT_PATH)


if __name__ == "__main__":
    main()
