#!/usr/bin/env python3
"""Writes the seed corpora of the mesh and project fuzz targets (corpus/NAME/seed-*), small on purpose.

Three shapes (a tetrahedron, a cube, three steps at different depths so the pipeline makes several
layers), each in every form a reader takes. Run from anywhere; it rewrites only seed-* files.
The CLI and SVG seeds are written by hand (corpus/cli_lists, corpus/svg_checker).
"""
import base64
import json
import pathlib
import struct

HERE = pathlib.Path(__file__).resolve().parent
CORPUS = HERE / "corpus"


def box(x0, y0, z0, x1, y1, z1, base):
    v = [(x, y, z) for z in (z0, z1) for y in (y0, y1) for x in (x0, x1)]
    # Quads, counter-clockwise seen from outside.
    q = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    return v, [tuple(base + i for i in f) for f in q]


def shapes():
    tet_v = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
    tet_f = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
    cube_v, cube_f = box(0, 0, 0, 1, 1, 1, 0)
    steps_v, steps_f = [], []
    for i, (w, h, d) in enumerate([(3, 1, 3), (2, 2, 2), (1, 3, 1)]):
        v, f = box(-w / 2, 0, 0, w / 2, h, d, len(steps_v))
        steps_v += v
        steps_f += f
    return {"tetra": (tet_v, tet_f), "cube": (cube_v, cube_f), "steps": (steps_v, steps_f)}


def triangles(faces):
    for f in faces:
        for k in range(1, len(f) - 1):
            yield (f[0], f[k], f[k + 1])


def normal(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    w = [c[i] - a[i] for i in range(3)]
    n = (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])
    length = sum(x * x for x in n) ** 0.5 or 1
    return tuple(x / length for x in n)


def obj(v, f, extras):
    lines = [f"v {x} {y} {z}" for x, y, z in v]
    if extras:
        lines += ["vt 0 0", "vt 1 0", "vt 0 1", "vn 0 0 1"]
        lines += ["f " + " ".join(f"{i + 1}/{1 + k % 3}/1" for k, i in enumerate(face)) for face in f]
    else:
        lines += ["f " + " ".join(str(i + 1) for i in face) for face in f]
    return ("# seed\no shape\n" + "\n".join(lines) + "\n").encode()


def ply_header(fmt, v, f, colour):
    h = ["ply", f"format {fmt} 1.0", "comment seed", f"element vertex {len(v)}",
         "property float x", "property float y", "property float z"]
    if colour:
        h += ["property uchar red", "property uchar green", "property uchar blue"]
    h += [f"element face {len(f)}", "property list uchar int vertex_indices", "end_header"]
    return ("\n".join(h) + "\n").encode()


def ply_ascii(v, f, colour):
    body = [" ".join(str(c) for c in p) + (" 200 100 50" if colour else "") for p in v]
    body += [f"{len(face)} " + " ".join(str(i) for i in face) for face in f]
    return ply_header("ascii", v, f, colour) + ("\n".join(body) + "\n").encode()


def ply_binary(v, f, big_endian):
    e = ">" if big_endian else "<"
    out = ply_header("binary_big_endian" if big_endian else "binary_little_endian", v, f, False)
    for p in v:
        out += struct.pack(e + "3f", *p)
    for face in f:
        out += struct.pack(e + "B" + "i" * len(face), len(face), *face)
    return out


def stl_ascii(v, f):
    lines = ["solid seed"]
    for t in triangles(f):
        a, b, c = (v[i] for i in t)
        lines.append("  facet normal %g %g %g" % normal(a, b, c))
        lines.append("    outer loop")
        lines += ["      vertex %g %g %g" % p for p in (a, b, c)]
        lines += ["    endloop", "  endfacet"]
    lines.append("endsolid seed")
    return ("\n".join(lines) + "\n").encode()


def stl_binary(v, f):
    tris = list(triangles(f))
    out = b"seed binary stl".ljust(80, b" ") + struct.pack("<I", len(tris))
    for t in tris:
        a, b, c = (v[i] for i in t)
        out += struct.pack("<12fH", *normal(a, b, c), *a, *b, *c, 0)
    return out


def off(v, f, colour):
    head = "COFF" if colour else "OFF"
    lines = [head, "# seed", f"{len(v)} {len(f)} 0"]
    lines += [" ".join(str(c) for c in p) + (" 0.8 0.4 0.2 1" if colour else "") for p in v]
    lines += [f"{len(face)} " + " ".join(str(i) for i in face) for face in f]
    return ("\n".join(lines) + "\n").encode()


def gltf_parts(v, f):
    tris = list(triangles(f))
    positions = b"".join(struct.pack("<3f", *p) for p in v)
    indices = b"".join(struct.pack("<3H", *t) for t in tris)
    indices += b"\0" * (-len(indices) % 4)
    data = positions + indices
    lo = [min(p[i] for p in v) for i in range(3)]
    hi = [max(p[i] for p in v) for i in range(3)]
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [{"byteLength": len(data)}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": len(positions), "target": 34962},
            {"buffer": 0, "byteOffset": len(positions), "byteLength": len(tris) * 6, "target": 34963},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(v), "type": "VEC3", "min": lo, "max": hi},
            {"bufferView": 1, "componentType": 5123, "count": len(tris) * 3, "type": "SCALAR"},
        ],
    }
    return doc, data


def gltf(v, f):
    doc, data = gltf_parts(v, f)
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    return json.dumps(doc, indent=1).encode()


def glb(v, f):
    doc, data = gltf_parts(v, f)
    js = json.dumps(doc).encode()
    js += b" " * (-len(js) % 4)
    data += b"\0" * (-len(data) % 4)
    chunks = struct.pack("<I4s", len(js), b"JSON") + js + struct.pack("<I4s", len(data), b"BIN\0") + data
    return struct.pack("<4sII", b"glTF", 2, 12 + len(chunks)) + chunks


def fnv1a64(data):
    h = 0xCBF29CE484222325
    for byte in data:
        h = ((h ^ byte) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return "%016x" % h


def project(name, data, px_per_mm):
    doc = json.loads((HERE / "project-template.json").read_text())
    model = doc["models"][0]
    model["path"] = "/models/" + name
    model["file"].update({"name": name, "size_bytes": len(data), "fnv1a64": fnv1a64(data),
                          "base64": base64.b64encode(data).decode()})
    doc["params"]["card"]["px_per_mm"] = px_per_mm
    return (json.dumps(doc, indent=2) + "\n").encode()


def write(target, name, data):
    folder = CORPUS / target
    folder.mkdir(parents=True, exist_ok=True)
    (folder / ("seed-" + name)).write_bytes(data)


def main():
    for old in CORPUS.glob("*/seed-*"):
        old.unlink()
    for shape, (v, f) in shapes().items():
        write("obj", shape + ".obj", obj(v, f, False))
        write("obj", shape + "-vt-vn.obj", obj(v, f, True))
        write("ply", shape + "-ascii.ply", ply_ascii(v, f, False))
        write("ply", shape + "-ascii-colour.ply", ply_ascii(v, f, True))
        write("ply", shape + "-binary-le.ply", ply_binary(v, f, False))
        write("ply", shape + "-binary-be.ply", ply_binary(v, f, True))
        write("stl", shape + "-ascii.stl", stl_ascii(v, f))
        write("stl", shape + "-binary.stl", stl_binary(v, f))
        write("off", shape + ".off", off(v, f, False))
        write("off", shape + "-colour.off", off(v, f, True))
        write("gltf", shape + ".gltf", gltf(v, f))
        write("gltf", shape + ".glb", glb(v, f))
    v, f = shapes()["steps"]
    write("project", "steps-obj.oaproj", project("steps.obj", obj(v, f, False), 5.0))
    write("project", "steps-ply.oaproj", project("steps.ply", ply_binary(v, f, False), 2.0))
    write("project", "tetra-glb.oaproj", project("tetra.glb", glb(*shapes()["tetra"]), 5.0))


if __name__ == "__main__":
    main()
