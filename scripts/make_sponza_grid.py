#!/usr/bin/env python3
"""Writes a large test scene: an N x N grid of Crytek Sponza instances (issue 21's large scene).

usage: scripts/make_sponza_grid.py [SPONZA.gltf] [N] [SPACING_M]
       (defaults: .scenes/sponza/Sponza.gltf, 4, 32)

The instances are nodes that share Sponza's one mesh, so the file is a few kilobytes: it is written beside
Sponza.gltf (SponzaGridNxN.gltf) and reads Sponza's buffer and textures there (a scene reads files in its own folder
only). Sponza's camera and sun are kept, the camera in the first instance's atrium; the instances stand SPACING_M
apart along x and z (Sponza is about 30 x 13 x 18 m), so 4 x 4 spans about 126 x 114 m.
"""
import json
import os
import sys


def main():
    source = sys.argv[1] if len(sys.argv) > 1 else ".scenes/sponza/Sponza.gltf"
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 4
    spacing = float(sys.argv[3]) if len(sys.argv) > 3 else 32.0
    if n < 1 or spacing <= 0:
        sys.exit("make_sponza_grid.py: N must be at least 1 and SPACING_M positive")
    with open(source) as f:
        gltf = json.load(f)
    nodes = gltf["nodes"]
    meshes = [i for i, node in enumerate(nodes) if "mesh" in node]
    if len(meshes) != 1 or "children" in nodes[meshes[0]]:
        sys.exit(f"{source}: expected one mesh node without children (Crytek Sponza as in ../shared/scenes/sponza)")
    template = nodes[meshes[0]]
    others = [node for i, node in enumerate(nodes) if i not in meshes]
    grid = []
    for z in range(n):
        for x in range(n):
            node = {key: value for key, value in template.items() if key not in ("translation", "matrix")}
            node["name"] = f"{template.get('name', 'sponza')}_{x}_{z}"
            node["translation"] = [x * spacing, 0.0, z * spacing]
            grid.append(node)
    gltf["nodes"] = grid + others
    gltf["scenes"] = [{"name": f"Sponza grid {n}x{n}", "nodes": list(range(len(grid) + len(others)))}]
    gltf["scene"] = 0
    out = os.path.join(os.path.dirname(source), f"SponzaGrid{n}x{n}.gltf")
    with open(out, "w") as f:
        json.dump(gltf, f, separators=(",", ":"))
    print(f"wrote {out}: {n * n} instances of {source}'s mesh, {spacing} m apart")


if __name__ == "__main__":
    main()
