#!/usr/bin/env python3
"""Writes shader variants of the compute voxelizer that each remove one part of its work, for timing on the GPU
machine (LUCENT_GLSL_DIR=DIR/NAME runs one): what is left of the pass's time without that part bounds its cost.

  base      the shaders as they are
  nocas     each attribute written with one imageAtomicMax instead of the compare-and-swap moving average
  notex     no base-colour texture fetch
  onewrite  per overlapped voxel only one atomic OR (no attributes, no texture, no averages)
  setup     triangle setup and the group's prefix sum, no columns visited
  empty     every invocation returns at once (dispatches, barriers and clears only)

usage: scripts/voxelize_variants.py OUTDIR"""
import pathlib
import re
import shutil
import sys

root = pathlib.Path(__file__).resolve().parent.parent / "glsl"
out = pathlib.Path(sys.argv[1])


def edit(name, path, old, new, count=1):
    file = out / name / path
    text = file.read_text()
    if text.count(old) < count:
        sys.exit(f"{name}: '{old[:40]}...' not found {count}x in {path}")
    file.write_text(text.replace(old, new))


variants = ["base", "nocas", "notex", "onewrite", "setup", "empty"]
for name in variants:
    shutil.rmtree(out / name, ignore_errors=True)
    shutil.copytree(root, out / name)

atomics = out / "nocas" / "lib/voxel_atomics.glsl"
text = atomics.read_text()
text = re.sub(r"#define LUCENT_DEFINE_VOXEL_AVERAGE\(NAME, IMAGE\).*?\n  }\n",
              "#define LUCENT_DEFINE_VOXEL_AVERAGE(NAME, IMAGE) void NAME(ivec3 coord, vec3 value) { "
              "imageAtomicMax(IMAGE, coord, packVoxelValue(clamp(value, 0.0, 1.0) * 255.0, 1u)); }\n",
              text, flags=re.S)
assert "imageAtomicMax" in text
atomics.write_text(text)

V = "passes/voxelize_compute.comp"
edit("notex", V, "textureLod(baseColorTexture, uv, tri.uv2.z)", "vec4(1.0)")

shader = (out / "onewrite" / V).read_text()
start = shader.index("    vec3 w = nearestBarycentrics")
end = shader.index("  }\n}\n", start)
(out / "onewrite" / V).write_text(shader[:start] + "    imageAtomicOr(voxelAlbedo, v, 1u);\n" + shader[end:])

edit("setup", V, "uint total = groupEnds[LUCENT_VOXELIZE_GROUP - 1];", "uint total = 0u;")
edit("setup", V, "for (uint i = gl_LocalInvocationIndex; i < count;", "for (uint i = gl_LocalInvocationIndex; i < 0u;")

edit("empty", V, "void main() {\n", "void main() {\n  if (drawIndex < 0xffffffffu) return;\n", 2)
print(" ".join(variants))
