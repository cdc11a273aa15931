"""Shared helpers for Lucent's scene generators (assets/tools/make_*.py).

Writes self-contained glTF 2.0 files: one buffer embedded as a base64 data
URI, float POSITION/NORMAL/TEXCOORD_0 and unsigned-short indices, metres,
Y up. Everything written is rounded by rnd() so output is deterministic
(standard library only). verify() re-loads a written file, checks buffers,
accessors, bounds and that every triangle's winding agrees with its normals,
and returns the scene's world-space bounds and counts.
"""

import base64
import json
import math
import os
import struct

ARRAY_BUFFER = 34962
ELEMENT_ARRAY_BUFFER = 34963
FLOAT = 5126
UNSIGNED_SHORT = 5123
URI_PREFIX = "data:application/octet-stream;base64,"

X_AXIS, Y_AXIS, Z_AXIS = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)


# ---------------------------------------------------------------- vector math
def add(a, b):
    return tuple(x + y for x, y in zip(a, b))


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def scale(a, s):
    return tuple(x * s for x in a)


def neg(a):
    return scale(a, -1.0)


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


def look_at_quat(eye, target, up=Y_AXIS):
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
    """Triangle list: flat quads (4 own vertices per face) or shared-vertex grids."""

    def __init__(self):
        self.positions = []
        self.normals = []
        self.uvs = []
        self.indices = []

    def vertex(self, position, normal, uv):
        self.positions.append(tuple(rnd(c) for c in position))
        self.normals.append(tuple(rnd(c) for c in normal))
        self.uvs.append(tuple(rnd(c) for c in uv))
        return len(self.positions) - 1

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

    def box(self, lo, hi, inward=False):
        """Six quads of the axis-aligned box [lo, hi]: outward normals (a solid)
        or inward ones (a room seen from inside)."""
        center = scale(add(lo, hi), 0.5)
        half = scale(sub(hi, lo), 0.5)
        for axis in range(3):
            ua = (axis + 1) % 3
            va = (axis + 2) % 3
            u = tuple(1.0 if i == ua else 0.0 for i in range(3))
            for sign in (1.0, -1.0):
                n = tuple(sign if i == axis else 0.0 for i in range(3))
                face = add(center, scale(n, half[axis]))
                # v = n x u is +/- the va axis; its half extent is half[va].
                self.quad(face, neg(n) if inward else n, u, half[ua], half[va])

    def grid(self, rows, cols, point):
        """Shared-vertex grid: point(s, t) -> (position, normal) for s, t in
        [0, 1]; (rows + 1) x (cols + 1) vertices, uv = (s, t). Faces are
        counter-clockwise seen from the normal's side when d/ds x d/dt points
        along the normal. Degenerate triangles (a pole) are skipped."""
        base = len(self.positions)
        for r in range(rows + 1):
            for c in range(cols + 1):
                s, t = c / cols, r / rows
                position, normal = point(s, t)
                self.vertex(position, normal, (s, t))
        for r in range(rows):
            for c in range(cols):
                i00 = base + r * (cols + 1) + c
                i10, i01, i11 = i00 + 1, i00 + cols + 1, i00 + cols + 2
                for tri in ((i00, i10, i11), (i00, i11, i01)):
                    a, b, d = (self.positions[i] for i in tri)
                    area = cross(sub(b, a), sub(d, a))
                    if dot(area, area) > 1e-16:
                        self.indices += list(tri)


def box_prim(size):
    """Closed box centred on the origin, outward normals."""
    half = scale(size, 0.5)
    prim = Prim()
    prim.box(neg(half), half)
    return prim


def sphere_prim(radius, rings=16, segments=32, inward=False, hemisphere=False):
    """UV sphere (or its upper half, rim at y = 0) centred on the origin,
    smooth normals, outward or inward."""
    top = 0.5 * math.pi
    bottom = 0.0 if hemisphere else -top

    def point(s, t):
        phi = 2.0 * math.pi * s              # azimuth, from +X towards -Z
        theta = top + (bottom - top) * t     # elevation: pole first
        if not inward:
            phi = -phi                       # mirrors the winding: counter-clockwise seen from outside
        n = (math.cos(theta) * math.cos(phi), math.sin(theta), -math.cos(theta) * math.sin(phi))
        return scale(n, radius), neg(n) if inward else n
    prim = Prim()
    prim.grid(rings, segments, point)
    return prim


def disc_prim(radius, segments, y=0.0):
    """Disc in the plane y facing +Y, a fan around its centre; its rim is
    the same polygon as sphere_prim(..., hemisphere=True) with as many
    segments, so the two close each other exactly."""
    prim = Prim()
    centre = prim.vertex((0.0, y, 0.0), Y_AXIS, (0.5, 0.5))
    ring = []
    for c in range(segments + 1):
        phi = 2.0 * math.pi * c / segments
        x, z = math.cos(phi), -math.sin(phi)
        ring.append(prim.vertex((radius * x, y, radius * z), Y_AXIS, (0.5 + 0.5 * x, 0.5 + 0.5 * z)))
    for c in range(segments):
        prim.indices += [centre, ring[c], ring[c + 1]]  # counter-clockwise seen from +Y
    return prim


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
        assert max(values) < 65536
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

    def buffer(self):
        uri = URI_PREFIX + base64.b64encode(bytes(self.data)).decode("ascii")
        return {"byteLength": len(self.data), "uri": uri}


def material(name, color, extra=None, metallic=0.0, roughness=0.8):
    m = {"name": name,
         "pbrMetallicRoughness": {"baseColorFactor": color,
                                  "metallicFactor": metallic, "roughnessFactor": roughness}}
    if extra:
        m.update(extra)
    return m


def emission(radiance):
    """Material fields for emitted radiance (W/sr/m^2 per channel): the
    colour as emissiveFactor when it fits in [0, 1], else normalised by its
    largest channel with KHR_materials_emissive_strength carrying the rest."""
    peak = max(radiance)
    if peak <= 1.0:
        return {"emissiveFactor": [rnd(c) for c in radiance]}
    return {"emissiveFactor": [rnd(c / peak) for c in radiance],
            "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": rnd(peak)}}}


def perspective_camera(name, yfov, znear=0.01, zfar=100.0, aspect_ratio=None):
    """aspect_ratio None leaves it out: the viewport's is used."""
    p = {"yfov": yfov, "znear": znear, "zfar": zfar}
    if aspect_ratio is not None:
        p["aspectRatio"] = aspect_ratio
    return {"name": name, "type": "perspective", "perspective": p}


def document(generator, scene_name, builder, nodes, roots, meshes, materials, cameras, lights=()):
    """The whole glTF document; extensionsUsed lists what the content uses."""
    used = sorted({name for m in materials for name in m.get("extensions", {})} |
                  ({"KHR_lights_punctual"} if lights else set()))
    gltf = {
        "asset": {"version": "2.0", "generator": "Lucent assets/tools/" + generator},
        "scene": 0,
        "scenes": [{"name": scene_name, "nodes": roots}],
        "nodes": nodes,
        "cameras": cameras,
        "meshes": meshes,
        "materials": materials,
        "accessors": builder.accessors,
        "bufferViews": builder.views,
        "buffers": [builder.buffer()],
    }
    if used:
        gltf["extensionsUsed"] = used
    if lights:
        gltf["extensions"] = {"KHR_lights_punctual": {"lights": list(lights)}}
    return gltf


def write(path, gltf):
    with open(path, "w", encoding="ascii", newline="\n") as f:
        json.dump(gltf, f, indent=1, sort_keys=True)
        f.write("\n")


# ------------------------------------------------------------------- checks
def mat_mul(a, b):
    return [[sum(a[r][k] * b[k][c] for k in range(4)) for c in range(4)] for r in range(4)]


def node_matrix(node):
    """Row-major 4x4 of a node's TRS (or its matrix)."""
    if "matrix" in node:
        m = node["matrix"]  # column-major in glTF
        return [[m[c * 4 + r] for c in range(4)] for r in range(4)]
    t = node.get("translation", [0.0, 0.0, 0.0])
    s = node.get("scale", [1.0, 1.0, 1.0])
    q = node.get("rotation", [0.0, 0.0, 0.0, 1.0])
    columns = [scale(quat_rotate(q, axis), s[i]) for i, axis in enumerate((X_AXIS, Y_AXIS, Z_AXIS))]
    return [[columns[0][r], columns[1][r], columns[2][r], t[r]] for r in range(3)] + [[0.0, 0.0, 0.0, 1.0]]


def transform_point(m, p):
    return tuple(m[r][0] * p[0] + m[r][1] * p[1] + m[r][2] * p[2] + m[r][3] for r in range(3))


def verify(path, face_check=None, smooth_meshes=()):
    """Re-loads `path` and checks it; returns a dict of counts and bounds.

    face_check(mesh_name, world_matrix, centroid, geometric_normal) is called
    for every triangle of every mesh node (object-space centroid and normal)
    to assert scene-specific facts such as faces pointing into a room. Meshes
    named in smooth_meshes have interpolated normals: their vertex normals
    need only lie within 15 degrees of the face's."""
    with open(path, "r", encoding="ascii") as f:
        g = json.load(f)
    buf = g["buffers"][0]
    assert buf["uri"].startswith(URI_PREFIX)
    data = base64.b64decode(buf["uri"][len(URI_PREFIX):])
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

    def check_mesh(mesh, world):
        triangles = 0
        min_dot = 0.966 if mesh["name"] in smooth_meshes else 0.999
        for p in mesh["primitives"]:
            pa, pos = read(p["attributes"]["POSITION"])
            _, nrm = read(p["attributes"]["NORMAL"])
            _, uv = read(p["attributes"]["TEXCOORD_0"])
            ia, idx = read(p["indices"])
            assert ia["componentType"] == UNSIGNED_SHORT
            assert len(pos) == len(nrm) == len(uv)
            assert 0 <= p["material"] < len(g["materials"])
            for i in range(3):
                assert f32(pa["min"][i]) == min(q[i] for q in pos)
                assert f32(pa["max"][i]) == max(q[i] for q in pos)
            assert all(0.0 <= c <= 1.0 for t in uv for c in t)
            assert all(abs(dot(n, n) - 1.0) < 1e-4 for n in nrm)
            idx = [i[0] for i in idx]
            assert len(idx) % 3 == 0 and all(i < len(pos) for i in idx)
            triangles += len(idx) // 3
            for t in range(0, len(idx), 3):
                a, b, c = (pos[i] for i in idx[t:t + 3])
                geo = normalize(cross(sub(b, a), sub(c, a)))  # CCW front normal
                for i in idx[t:t + 3]:
                    assert dot(geo, nrm[i]) > min_dot, "winding disagrees with NORMAL"
                if face_check:
                    face_check(mesh["name"], world, scale(add(add(a, b), c), 1.0 / 3.0), geo)
            for corner in [(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)]:
                box = (pa["min"], pa["max"])
                bounds.append(transform_point(world, tuple(box[corner[k]][k] for k in range(3))))
        return triangles

    for n in g["nodes"]:
        if "rotation" in n:
            assert abs(dot(n["rotation"], n["rotation"]) - 1.0) < 1e-8

    bounds = []
    counts = {"triangles": 0, "mesh_nodes": 0, "light_nodes": 0, "camera_nodes": 0, "depth": 0}

    def visit(index, parent, depth):
        node = g["nodes"][index]
        world = mat_mul(parent, node_matrix(node))
        counts["depth"] = max(counts["depth"], depth)
        if "mesh" in node:
            counts["mesh_nodes"] += 1
            counts["triangles"] += check_mesh(g["meshes"][node["mesh"]], world)
        counts["camera_nodes"] += "camera" in node
        counts["light_nodes"] += "KHR_lights_punctual" in node.get("extensions", {})
        for child in node.get("children", []):
            visit(child, world, depth + 1)

    identity = [[1.0 if r == c else 0.0 for c in range(4)] for r in range(4)]
    for root in g["scenes"][g.get("scene", 0)]["nodes"]:
        visit(root, identity, 1)

    lights = g.get("extensions", {}).get("KHR_lights_punctual", {}).get("lights", [])
    emissive = [m["name"] for m in g["materials"] if max(m.get("emissiveFactor", [0.0])) > 0.0]
    lo = tuple(min(p[k] for p in bounds) for k in range(3))
    hi = tuple(max(p[k] for p in bounds) for k in range(3))
    print("wrote %s (%d bytes, buffer %d bytes)" % (path, os.path.getsize(path), len(data)))
    print("meshes=%d primitives=%d materials=%d nodes=%d lights=%d cameras=%d "
          "triangles=%d hierarchy_depth=%d" % (
              len(g["meshes"]), sum(len(m["primitives"]) for m in g["meshes"]),
              len(g["materials"]), len(g["nodes"]), len(lights), len(g["cameras"]),
              counts["triangles"], counts["depth"]))
    print("emissive materials: %s" % (", ".join(emissive) or "none"))
    print("bounds min %s max %s" % (
        [rnd(c, 4) for c in lo], [rnd(c, 4) for c in hi]))
    return {"gltf": g, "bounds": (lo, hi), "lights": lights, "emissive": emissive, **counts}


def inside(point, lo, hi):
    return all(lo[k] < point[k] < hi[k] for k in range(3))
