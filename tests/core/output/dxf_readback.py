#!/usr/bin/python3
"""Reads every DXF that `origamic generate` writes back with ezdxf, a reader that is not ours.

    dxf_readback.py CLI OUTDIR NAME=MODEL[@UP,FRONT] ...

For each model it runs `CLI generate MODEL -o card.svg --dxf card.dxf --report card.json`, then checks
the DXF against the report and the SVG: the layers CUT, MOUNTAIN, VALLEY and OUTLINE, millimetres
($INSUNITS 4), the sheet border, every fold of the report (kind, place, length) and every cut of the
SVG (count, ends, total length); and the report's node count per cut against the SVG's paths. Exit 0 all good, 1 a check failed, 77 (CTest's skip) without ezdxf.
It must run under Debian's /usr/bin/python3, where python3-ezdxf installs the module.
"""
import json
import math
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

try:
    import ezdxf
except ImportError:
    print("SKIP: the Python module ezdxf is missing (Debian package python3-ezdxf; scripts/setup.sh --test installs it)")
    sys.exit(77)

FOLD_TOL_MM = 1e-3       # folds are written as exact lines: only the number format may move them
END_TOL_MM = 1e-3        # cut ends are the same points in both files
LENGTH_REL_TOL = 0.005   # the DXF flattens curves within 0.05 mm; chords are a little shorter than arcs
SVG_NS = "{http://www.w3.org/2000/svg}"

failures = []


def fail(card, message):
    failures.append(f"{card}: {message}")


def svg_cuts(path):
    """Cut paths of the SVG as (polyline in SVG mm, closed, nodes), cubic pieces sampled finely."""
    cuts = []
    root = ET.parse(path).getroot()
    for el in root.iter(SVG_NS + "path"):
        if el.get("class") != "cut":
            continue
        tokens = re.findall(r"[MLCZ]|-?\d+(?:\.\d+)?", el.get("d"))
        pts, closed, k, cmd, nodes = [], False, 0, None, 0
        while k < len(tokens):
            t = tokens[k]
            if t in "MLCZ":
                cmd = t
                k += 1
                if t == "Z":
                    closed = True
                continue
            n = {"M": 2, "L": 2, "C": 6}[cmd]
            v = [float(x) for x in tokens[k:k + n]]
            k += n
            nodes += 1
            if cmd in "ML":
                pts.append((v[0], v[1]))
            else:
                p0, c0, c1, p1 = pts[-1], (v[0], v[1]), (v[2], v[3]), (v[4], v[5])
                for s in range(1, 65):
                    u = s / 64
                    a, b, c, d = (1 - u) ** 3, 3 * (1 - u) ** 2 * u, 3 * (1 - u) * u * u, u ** 3
                    pts.append((a * p0[0] + b * c0[0] + c * c1[0] + d * p1[0],
                                a * p0[1] + b * c0[1] + c * c1[1] + d * p1[1]))
        cuts.append((pts, closed, nodes - (1 if closed else 0)))
    return cuts


def length(pts, closed):
    total = sum(math.dist(pts[i], pts[i + 1]) for i in range(len(pts) - 1))
    return total + (math.dist(pts[-1], pts[0]) if closed and len(pts) > 1 else 0)


def check(card, svg, dxf, report):
    rep = json.load(open(report))
    W, H = rep["sheet"]["width"], rep["sheet"]["height"]
    doc = ezdxf.readfile(dxf)
    auditor = doc.audit()
    if auditor.has_errors:
        fail(card, f"ezdxf's audit found {len(auditor.errors)} errors")
    if doc.header.get("$INSUNITS") != 4:
        fail(card, f"$INSUNITS is {doc.header.get('$INSUNITS')}, not 4 (millimetres)")
    names = {layer.dxf.name for layer in doc.layers}
    for name in ("CUT", "MOUNTAIN", "VALLEY", "OUTLINE"):
        if name not in names:
            fail(card, f"no layer {name} (layers: {sorted(names)})")

    by_layer = {}
    for e in doc.modelspace():
        by_layer.setdefault(e.dxf.layer, []).append(e)
    extra = set(by_layer) - {"CUT", "MOUNTAIN", "VALLEY", "OUTLINE"}
    if extra:
        fail(card, f"entities on unexpected layers {sorted(extra)}")

    def segments(layer):
        out = []
        for e in by_layer.get(layer, []):
            if e.dxftype() != "LINE":
                fail(card, f"{layer}: a {e.dxftype()} where a LINE was expected")
                continue
            out.append(((e.dxf.start.x, e.dxf.start.y), (e.dxf.end.x, e.dxf.end.y)))
        return out

    # The border: four lines around the sheet, its bottom-left corner at the origin.
    border = segments("OUTLINE")
    corners = {(round(x, 3), round(y, 3)) for seg in border for (x, y) in seg}
    if len(border) != 4 or corners != {(0, 0), (round(W, 3), 0), (round(W, 3), round(H, 3)), (0, round(H, 3))}:
        fail(card, f"OUTLINE is not the {W} x {H} mm sheet: {border}")

    # Folds: each one of the report as one LINE of its kind, at y = v + H/2 from x0 to x1.
    for kind, layer in (("mountain", "MOUNTAIN"), ("valley", "VALLEY")):
        expected = [f for f in rep["folds"] if f["kind"] == kind]
        lines = segments(layer)
        if len(lines) != len(expected):
            fail(card, f"{len(expected)} {kind} folds in the report, {len(lines)} LINEs on {layer}")
        unmatched = list(lines)
        for f in expected:
            a, b = (f["x0"] + W / 2, f["v"] + H / 2), (f["x1"] + W / 2, f["v"] + H / 2)
            hit = next((s for s in unmatched if (math.dist(s[0], a) < FOLD_TOL_MM and math.dist(s[1], b) < FOLD_TOL_MM)
                        or (math.dist(s[0], b) < FOLD_TOL_MM and math.dist(s[1], a) < FOLD_TOL_MM)), None)
            if hit is None:
                fail(card, f"{kind} fold at v = {f['v']}, x {f['x0']}..{f['x1']} is not on {layer}")
            else:
                unmatched.remove(hit)
        want = sum(f["x1"] - f["x0"] for f in expected)
        got = sum(math.dist(*s) for s in lines)
        if abs(want - got) > FOLD_TOL_MM * max(1, len(expected)):
            fail(card, f"{kind} folds: {want:.4f} mm in the report, {got:.4f} mm in the DXF")

    # Cuts: one entity per SVG cut path, same ends, same closedness, total length within tolerance.
    cuts = []
    for e in by_layer.get("CUT", []):
        if e.dxftype() == "LINE":
            cuts.append(([(e.dxf.start.x, e.dxf.start.y), (e.dxf.end.x, e.dxf.end.y)], False))
        elif e.dxftype() in ("POLYLINE", "LWPOLYLINE"):
            pts = [(p[0], p[1]) for p in e.points()] if e.dxftype() == "POLYLINE" else \
                [(p[0], p[1]) for p in e.get_points("xy")]
            cuts.append((pts, e.is_closed))
        else:
            fail(card, f"CUT: unexpected {e.dxftype()}")
    # SVG y runs down from the top edge, DXF y up from the bottom edge.
    svg_paths = svg_cuts(svg)
    theirs = [([(x, H - y) for (x, y) in pts], closed) for pts, closed, _ in svg_paths]
    # The report's node count per cut is the SVG path's, cut by cut.
    nodes = [c["nodes"] for c in rep.get("cuts", [])]
    if nodes != [n for _, _, n in svg_paths]:
        fail(card, f"report cuts[].nodes {nodes} differ from the SVG paths' {[n for _, _, n in svg_paths]}")
    if len(cuts) != len(theirs):
        fail(card, f"{len(theirs)} cut paths in the SVG, {len(cuts)} CUT entities in the DXF")
    if sum(c for _, c in cuts) != sum(c for _, c in theirs):
        fail(card, "closed cuts: SVG and DXF disagree")
    unmatched = list(cuts)
    for pts, closed in theirs:
        if closed:
            continue
        hit = next((c for c in unmatched if not c[1] and math.dist(c[0][0], pts[0]) < END_TOL_MM
                    and math.dist(c[0][-1], pts[-1]) < END_TOL_MM), None)
        if hit is None:
            fail(card, f"the SVG cut from {pts[0]} to {pts[-1]} has no CUT entity with those ends")
        else:
            unmatched.remove(hit)
    want = sum(length(p, c) for p, c in theirs)
    got = sum(length(p, c) for p, c in cuts)
    if want <= 0 or abs(want - got) > LENGTH_REL_TOL * want:
        fail(card, f"cuts: {want:.2f} mm in the SVG, {got:.2f} mm in the DXF")
    folds = len(rep["folds"])
    print(f"{card}: {len(cuts)} cuts ({got:.1f} mm, SVG {want:.1f} mm, {sum(nodes)} nodes), {folds} folds, "
          f"layers {sorted(names)}")


def main():
    if len(sys.argv) < 4:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    cli, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    for spec in sys.argv[3:]:
        name, model = spec.split("=", 1)
        orient = None
        if "@" in model:
            model, orient = model.rsplit("@", 1)
        if not os.path.exists(model):
            fail(name, f"model {model} is missing (the test set-up unpacks libcgal-demo's meshes)")
            continue
        svg, dxf, report = (os.path.join(out, f"{name}.{ext}") for ext in ("svg", "dxf", "json"))
        cmd = [cli, "generate", model, "-o", svg, "--dxf", dxf, "--report", report]
        if orient:
            cmd += ["--orient", orient]
        run = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if run.returncode != 0:
            fail(name, f"generate exited {run.returncode}:\n{run.stdout}")
            continue
        check(name, svg, dxf, report)
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
