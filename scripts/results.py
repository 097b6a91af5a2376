#!/usr/bin/env python3
"""Regenerates docs/results.md: `origamic generate` on each real mesh, with a picture of each layout.

Run after a release build (scripts/setup.sh); the meshes come from Debian's libcgal-demo, unpacked
by the test configure step into build/release/test-meshes (the other animals are unpacked here).
With OLD_CLI=/path/to/an/older/origamic the "before" columns come from that binary.
"""
import collections
import json
import os
import pathlib
import platform
import re
import subprocess
import sys
import tarfile

root = pathlib.Path(__file__).resolve().parent.parent
build = root / "build" / "release"
cli = build / "app" / "origamic"
old_cli = os.environ.get("OLD_CLI")
checker_bin = build / "tests" / "checker" / "check_card_svg"
meshes = build / "test-meshes"
images = root / "docs" / "images" / "results"
images.mkdir(parents=True, exist_ok=True)
work = build / "results"
work.mkdir(parents=True, exist_ok=True)

models = [
    ("bunny", root / "resources" / "models" / "bunny.obj", "+y,+z"),
    ("cow", meshes / "cow.off", "+y,+z"),
    ("elephant", meshes / "elephant.off", "+y,+z"),
    ("dino", meshes / "dino.off", "+y,+x"),
    ("pig", meshes / "pig.off", "+y,+z"),
]
# Animals the method was not tuned for (libcgal-demo), each in both side-view orientations.
others = ["bear", "bull", "camel", "diplodocus", "elk", "lion", "triceratops", "armadillo", "bear_bis",
          "ChineseDragon-10kv"]


def run(binary, path, orient, stem, extra=()):
    svg, report = work / f"{stem}.svg", work / f"{stem}.json"
    for f in (svg, report):
        f.unlink(missing_ok=True)
    r = subprocess.run([str(binary), "generate", str(path), "--orient", orient, "-o", str(svg), "--report", str(report), *extra],
                       capture_output=True, text=True)
    rep = json.loads(report.read_text()) if report.exists() else None
    check = None
    if svg.exists():
        c = subprocess.run([str(checker_bin), str(svg)], capture_output=True, text=True)
        check = {0: "valid, rigid", 1: "invalid", 3: "valid, not rigid"}.get(c.returncode, "unreadable")
    return r, rep, check


def summary(rep):
    layers = rep["layers"]
    area = sum(l["area_mm2"] for l in layers) or 1
    # Layers of at least 1 % that are on the sheet (a hidden one lost all its area to front layers).
    large = [l for l in layers if l["area_mm2"] >= 0.01 * area and l.get("held_by", {}).get("kind") != "hidden"]
    holds = collections.Counter(l.get("held_by", {}).get("kind", "–") for l in layers)
    return {
        "first": len(rep.get("initial_layers", [])),
        "layers": len(layers),
        "large": len(large),
        "distances": len({l["distance"] for l in large}),
        "shares": ", ".join(f"{100 * l['area_mm2'] / area:.0f} %" for l in sorted(layers, key=lambda l: -l["area_mm2"])),
        "holds": ", ".join(f"{n} {k}" for k, n in holds.most_common()),
        "iou": rep["silhouette_iou"],
        "depth": rep.get("depth_agreement"),
        "vertical": sum(1 for c in rep["connections"] if c["kind"] == "vertical"),
        "rigid": rep["stability"]["rigid"],
        "ms": rep.get("times_ms", {}).get("layout+refinement", 0),
    }


def fmt_depth(v):
    return "–" if v is None else f"{v:.2f}"


rows, before_rows, hold_sections, sections, vertical_rows = [], [], [], [], []
vertical_placed = []  # (model, count) of the cards that keep a vertical connection
for name, path, orient in models:
    r, rep, check = run(cli, path, orient, name, ["--png", str(images / f"{name}.png")])
    if rep is None:
        rows.append(f"| {name} | failed (exit {r.returncode}) |" + " – |" * 9)
        continue
    s = summary(rep)
    rows.append(f"| {name} | {s['first']} | {s['layers']} | **{s['large']}** | {s['distances']} | {s['shares']} | {s['holds']} "
                f"| {s['iou']:.3f} | {fmt_depth(s['depth'])} | {check} | exit {r.returncode} |")
    if old_cli:
        ro, repo, checko = run(old_cli, path, orient, f"{name}-before")
        if repo:
            so = summary(repo)
            before_rows.append(f"| {name} | {so['first']} → {s['first']} | {so['layers']} → {s['layers']} | {so['large']} → **{s['large']}** "
                               f"| {so['distances']} → {s['distances']} | {so['iou']:.3f} → {s['iou']:.3f} | – → {fmt_depth(s['depth'])} "
                               f"| {so['ms']:.0f} → {s['ms']:.0f} |")
    lines = [f"- layer {l['id']} ({l['area_mm2']:.0f} mm², {l['distance']:g} mm in front of the backdrop): "
             + l.get("held_by", {}).get("description", l["reason"]) for l in rep["layers"]]
    hold_sections.append(f"### {name}\n\n![{name} layout](images/results/{name}.png)\n\n" + "\n".join(lines) + "\n")
    reasons = collections.Counter()
    for n in rep["notes"]:
        if n.startswith("vertical connection"):
            reasons[re.sub(r"\d+(\.\d+)?", "N", n.split(": ", 1)[1])] += 1
    if s['vertical']:
        vertical_placed.append((name, s['vertical']))
    vertical_rows.append(f"| {name} | {s['vertical']} | " + "; ".join(f"{k} ({v}×)" for k, v in reasons.most_common()) + " |")

# Other animals.
archive = pathlib.Path("/usr/share/doc/libcgal-dev/data.tar.gz")
other_rows = []
if archive.exists():
    unpacked = work / "animals"
    unpacked.mkdir(exist_ok=True)
    with tarfile.open(archive) as t:
        for a in others:
            member = f"data/meshes/{a}.off"
            try:
                f = t.extractfile(member)
            except KeyError:
                continue
            (unpacked / f"{a}.off").write_bytes(f.read())
    for a in others:
        path = unpacked / f"{a}.off"
        if not path.exists():
            other_rows.append(f"| {a} | not in the archive |" + " – |" * 6)
            continue
        for orient in ("+y,+z", "+y,+x"):
            r, rep, check = run(cli, path, orient, f"other-{a}-{orient.replace(',', '')}")
            if rep is None:
                other_rows.append(f"| {a} | `{orient}` | exit {r.returncode}: {r.stderr.strip().splitlines()[-1] if r.stderr.strip() else ''} |" + " – |" * 5)
                continue
            s = summary(rep)
            other_rows.append(f"| {a} | `{orient}` | exit {r.returncode} | {s['layers']} | **{s['large']}** | {s['distances']} "
                              f"| {s['iou']:.3f} | {fmt_depth(s['depth'])} | {check or 'no SVG (exit 3)'} |")

# Opt-in: depth bands in the shape stage and the measured depth quantization.
band_configs = [("default (`--depth-band auto --depth-mode auto`)", []),
                ("`--depth-mode rank` (the default before the mode search)", ["--depth-mode", "rank"]),
                ("`--depth-band 0`", ["--depth-band", "0"]),
                ("`--depth-band 4`", ["--depth-band", "4"]), ("`--depth-band 1`", ["--depth-band", "1"]),
                ("`--depth-band 6 --depth-mode measured`", ["--depth-band", "6", "--depth-mode", "measured"])]
band_models = list(models)
if archive.exists():
    band_models += [(f"{a} `{o}`", work / "animals" / f"{a}.off", o) for a in ("bull", "diplodocus", "elk")
                    for o in ("+y,+z", "+y,+x") if (work / "animals" / f"{a}.off").exists()]
band_rows, band_totals = [], {label: [0, 0.0, 0, 0] for label, _ in band_configs}
for name, path, orient in band_models:
    cells = []
    for label, extra in band_configs:
        r, rep, check = run(cli, path, orient, "band-" + re.sub(r"\W+", "-", name + label), extra)
        if rep is None:
            cells.append(f"exit {r.returncode}")
            continue
        s = summary(rep)
        t = band_totals[label]
        t[0] += s["large"]
        t[1] += s["depth"] or 0
        t[2] += 1
        t[3] += 0 if check == "valid, rigid" else 1
        cells.append(f"{s['large']} at {s['distances']}, IoU {s['iou']:.2f}, depth {fmt_depth(s['depth'])}"
                     + ("" if check == "valid, rigid" else f", checker: {check}"))
    band_rows.append(f"| {name} | " + " | ".join(cells) + " |")
band_rows.append("| **all** | " + " | ".join(
    f"**{t[0]}** layers ≥ 1 %, mean depth agreement {t[1] / max(1, t[2]):.2f}, {t[3]} not confirmed by the checker"
    for t in band_totals.values()) + " |")

# The light decides the bi-level shading (eq. 4.1), so it decides the pieces and the layers.
lights = ["-0.45,0.75,0.5", "-0.6,0.3,0.75", "-0.8,0.2,0.6", "-0.8,0.5,0.3", "0.8,0.2,0.6"]
light_rows = []
for light in lights:
    cells = []
    for name, path, orient in models:
        r, rep, check = run(cli, path, orient, f"{name}-light", [f"--light={light}"])
        if rep is None:
            cells.append(f"failed (exit {r.returncode})")
            continue
        s = summary(rep)
        rigid = "rigid" if s["rigid"] and r.returncode == 0 else f"not rigid (exit {r.returncode})"
        cells.append(f"{s['large']} ({rigid}, IoU {s['iou']:.2f}, depth {fmt_depth(s['depth'])})")
    light_rows.append(f"| `{light}`{' (default)' if light == lights[0] else ''} | " + " | ".join(cells) + " |")

cpu = subprocess.run(["sh", "-c", "lscpu | sed -n 's/^Model name: *//p'"], capture_output=True, text=True).stdout.strip()
doc = ["# Results on real meshes", "",
       "Produced by `scripts/results.py` from a release build: `origamic generate MODEL --orient UP,FRONT`",
       "with every other parameter at its default. *Checker* is the independent SVG checker",
       "(`tests/checker`), which reads only the SVG. IoU compares the pop-up's front view with the",
       "model's silhouette (target ≥ 0.85). *Depth agreement* is the Spearman rank correlation, over the",
       "front view's pixels, of the model's distance in front of the backdrop and the card's (target ≥ 0.5).",
       "*Layers ≥ 1 %* counts the layers of at least 1 % of the card's front view (the issue's target is",
       "4 at 3 distinct distances). The default cuts the segments five ways, quantizes each cut's layers",
       "two ways (the thesis' ranks and the paper's longest path) and keeps the best card (*Depth bands",
       "and measured depth* below).", "",
       f"Machine: {cpu}, {platform.machine()}, 2 cores; load average {os.getloadavg()[0]:.1f} when this ran.", "",
       "**How the refinement keeps layers** (`core/refinement`). Layers that the thesis' §4.2.2 would merge",
       "before any layout are kept. Slivers under `--min-layer-area` (5 mm²) join a neighbour. The loop then",
       "lays the card out and repairs each layer that moves before it merges anything: connections and",
       "shelves first, then a strip of its own to the ground through empty front view, then a support strip",
       "in front of a deeper layer (first one that splits no layer, then one that does, kept only when the",
       "linkage holds more layers with it, or as many and more layer area); a layer about to be merged is",
       "first re-ranked behind the layer it",
       "rests on, when their measured depths lie within `--rerank-steps` (1 κ), to stand on that layer's",
       "shelf. It runs from five starts (the thesis' merges, every layer lifted, the measured order, the",
       "measured order keeping every strip that loses nothing, so that layers which hold each other get",
       "their strips together, and every layer lifted with each layer that nothing holds merged into the",
       "neighbour that keeps the card's depth agreement with the model highest, not into the layer it rests",
       "on) and keeps the rigid card with IoU ≥ 0.85 that has the most layers of at least 1 %, then the most",
       "distinct distances, the highest depth agreement, the least hidden area and the least depth error.",
       "A layer merged while the layers around it still moved gets a second chance once that card stands:",
       "each layer of at least 1 % it took in is split out of it again, those whose own depth would raise",
       "the depth agreement most first (two tries in each of at most three passes), the loop runs again",
       "from there in the measured order, and the new card is kept when it is better by the same measure",
       "(the pig's snout stands on a support strip in front of its face only once the face stands). The",
       "depth bands keep a *cap*, a band in front of every band around it of at least 5 % of the",
       "silhouette, as a part of its own instead of rejoining it to the ring around it as before.",
       "Sheet pieces joined only through a neck narrower than 0.6 mm count as apart (a knife, and the",
       "SVG's fitted cuts, sever such a neck): with it the dino keeps 4 layers instead of 2 and the elk's",
       "`+y,+x` side 3 instead of 1, and a banded bunny the checker had found not rigid is now honest.", "",
       "| model | layers at first | layers | layers ≥ 1 % | distances | shares of the front view | held by | IoU | depth agreement | checker | CLI |",
       "|---|---|---|---|---|---|---|---|---|---|---|", *rows, ""]
previous = (root / "docs" / "results.md").read_text() if (root / "docs" / "results.md").exists() else ""
kept_before = re.search(r"^## Before and after the repairs\n.*?(?=^## )", previous, re.S | re.M)
if not before_rows and kept_before:  # without OLD_CLI the last comparison stays, as it was measured
    doc += [kept_before.group(0).rstrip("\n"), ""]
if before_rows:
    doc += ["## Before and after the repairs", "",
            "*Before* is the refinement that merged first (commit 2a99189), *after* this one; the last column",
            "is the layout and refinement stage's time in ms of one run each (it grows with the load).", "",
            "| model | layers at first | layers | layers ≥ 1 % | distances | IoU | depth agreement | ms |",
            "|---|---|---|---|---|---|---|---|", *before_rows, ""]
doc += ["## Vertical connections (§5.3)", "",
        ("No vertical connection is placed on these models. Every candidate is refused before placement"
         if not vertical_placed else
         "Vertical connections kept: " + ", ".join(f"{n} {c}" for n, c in vertical_placed) + " (placed where the linkage"
         " gains from them, and kept by the card that wins). Every other candidate is refused before placement"),
        "because its near-vertical border is shorter than the connection needs: the connecting part must",
        "be |D| high (the depth step between the two layers, 30 px for one κ at 5 px/mm) plus the ensuring",
        "part below it (|D|/2) and one row of eroding part, and the borders between layers here run 4–51 px.",
        "", *['The thesis does not give the ensuring part\'s height (§5.3: "eliminate the bottom side of the', 'connecting segment to ensure that the space of source layer is under the connection"); |D|/2 is this', "project's choice. Tried with 1 mm instead (5 px; a build by hand, not kept): still no vertical", "connection on any of the five models (bunny: 9 of its 10 candidates still too short, the tenth's sheet", "area taken), the other four cards the same in layers, connections, IoU and depth agreement, and the dino's card changed to", '8 layers with a depth agreement of −0.15 (from 4 and 0.52). So the borders are short because |D|', 'itself, one κ step of 6 mm, is 30 px: a side connection must be as tall as the depth it bridges, and', "an animal's borders between layers of different depth are rarely that long and near vertical."],
        "", "| model | placed | why the others were not (count) |", "|---|---|---|", *vertical_rows, ""]
if other_rows:
    doc += ["## Animals the method was not tuned for", "",
            "Meshes of Debian's `libcgal-demo`, each in both orientations whose front view is a side of the",
            "model, every parameter at its default. Every one tried is listed, failures included. Six of these",
            "cards were *invalid* SVGs before this change, also with the refinement before it: a fold",
            "0.2–0.6 mm long lay on a cut of the drawing. Folds shorter than the cut fit's tolerance at both",
            "ends plus the narrowest bridge (0.6 mm) are now cuts (`rebuildSheet`). The elk's `+y,+z` view ended with exit 3 (every",
            "layer rigid, but a connection and a loose piece of backdrop flapped); such a connection is now",
            "taken off the card. The elk's `+y,+x` card was an invalid SVG until a cut that meets a fold at",
            "a grazing angle kept its pixel steps near the fold (its fitted curve had crossed the fold",
            "line, so two folds disagreed on a face's position).", "",
            "| model | orientation | CLI | layers | layers ≥ 1 % | distances | IoU | depth agreement | checker |",
            "|---|---|---|---|---|---|---|---|---|", *other_rows, "", "With the refinement's fifth start (22 December 2026, commit 1441f8f) five of these cards changed: camel `+y,+x` 3 → 4 layers of at least 1 % (depth agreement 0.32 → 0.42), diplodocus `+y,+z` 2 → 3 (0.66 → 0.35, IoU 0.971 → 0.867), armadillo `+y,+z` 5 → 6 (0.61 → 0.69), lion `+y,+z` 3 as before (0.71 → 0.78), bear `+y,+x` and camel `+y,+z` 2 as before with a lower IoU (0.964 → 0.882, 0.931 → 0.887) and a higher agreement (0.30 → 0.34, 0.16 → 0.25); armadillo `+y,+x` the same but its IoU 0.859 → 0.852. No card lost a layer of at least 1 %.", "", "With the depth bands' caps and the second chance for merged layers (22 December 2026, after commit 041d6d3) eleven of these cards changed: bear `+y,+z` 3 → 5 layers of at least 1 % (depth agreement 0.28 → 0.60, IoU 0.982 → 0.922), elk `+y,+x` 3 → 5 (0.72 → 0.64), bull `+y,+z` 4 → 5 (0.21 → 0.24, IoU 0.931 → 0.883), triceratops `+y,+x` 2 → 3 (0.50 → 0.53), bear `+y,+x` 2 as before (0.34 → 0.40), diplodocus `+y,+x` 3 as before (0.36 → 0.52, IoU 0.934 → 0.893), lion `+y,+x` 3 as before at 3 distances instead of 2 (0.54 → 0.50), lion `+y,+z` 3 as before (0.78 → 0.49); three lost a layer: **diplodocus `+y,+z` 3 → 2** (0.35 → 0.66, IoU 0.867 → 0.971: the card it had before the fifth start), **camel `+y,+x` 4 → 3** (0.42 → 0.62) and **armadillo `+y,+z` 6 → 5** (at 5 distances instead of 3, 0.69 → 0.61). All sixteen: 57 → 60 layers of at least 1 %, mean depth agreement 0.47 → 0.51.", "", "Measured again on 25 December 2026 (commit 07bdc23, every card of this table run again with the checker): the same as above but for **bear `+y,+z`, 4 layers of at least 1 %, not 5** (depth agreement 0.46, not 0.60; IoU 0.947; the same bytes in two runs). Its row had not been measured again after some change since the caps; which one was not looked for. All sixteen: 59 layers of at least 1 %, mean depth agreement 0.50.", ""]
# The notes on single cards of the table, written by hand after it (25 December 2026), stay as they were.
kept_other_notes = re.search(r"^The last four rows were added.*?(?=^## )", previous, re.S | re.M)
if other_rows and kept_other_notes:
    doc += [kept_other_notes.group(0).rstrip("\n"), ""]
# The card sizes and resolutions were measured by hand (22 December 2026); that section stays as it was.
kept_sizes = re.search(r"^## Other card sizes and resolutions\n.*?(?=^## )", previous, re.S | re.M)
if kept_sizes:
    doc += [kept_sizes.group(0).rstrip("\n"), ""]
doc += ["## Depth bands and measured depth", "",
        "A smooth body that no shading or depth edge closes is one segment however deep it is: the cow's",
        "side is one segment holding 97 % of the silhouette. `--depth-band MM` cuts every segment whose",
        "depths (5th to 95th percentile) span more than MM along lines of equal depth MM apart; a band",
        "piece under 1 % of the silhouette, or thinner than a band (a rim where the surface turns more",
        "than 45° from the view), rejoins its neighbouring band. `--depth-mode measured` puts each layer",
        "at the model's own depth in steps of κ (steps no layer stands at are dropped) and joins",
        "neighbours in one step into one layer. Layers of at least 1 % at their distinct distances, the",
        "silhouette IoU and the depth agreement, each with every other parameter at its default:", "",
        "| model | " + " | ".join(label for label, _ in band_configs) + " |",
        "|---|" + "---|" * len(band_configs), *band_rows, "",
        "Which cut keeps most layers rigid depends on the model, not on one band: the thesis' segments",
        "suit the dino and the elephant, 1 mm bands the bunny, 2 mm bands the cow and the pig, and a fixed band that helps one model",
        "flattens another. So the default (`--depth-band auto`, `pipeline/Stages.cpp`) makes the card of",
        "each cut in turn, the thesis' segments first, then 6, 4, 2 and 1 mm bands, and keeps the best by",
        "the refinement's own measure (rigid with IoU ≥ 0.85, then layers of at least 1 %, distinct",
        "distances, and depth agreement before hidden area and depth error). A cut whose refinement",
        "merges below the layers of the best card so far is abandoned there, and a cut with the same",
        "segments as an earlier one is not made again. The report's refinement log says what each cut",
        "gave. Each cut's layers are also quantized two ways (`--depth-mode auto`): in the thesis' ranks",
        "(eq. 4.4), which give every layer a distance of its own, and along the paper's longest path",
        "(eq. 4), which leaves side by side on one plane layers that no path orders; the better card is",
        "kept by the same measure, rank first. The elephant is the model it changes: 4 layers at 3",
        "distances and depth agreement 0.54 in the longest path, against 3 layers and 0.22 in ranks.",
        "The price is time: the bands' refinements are several times the thesis' segments' one, and the",
        "second quantization about doubles it (the `shape.band-search` time in the report;",
        "`docs/performance.md`).", ""]
doc += ["## The light decides the layers", "",
        "Layers of at least 1 % of the front view with `--light X,Y,Z` (the direction towards the light in",
        "card space) and every other parameter at its default. The studio's light handle is the first thing",
        "to try when a card comes out flat.", "",
        "| light | " + " | ".join(name for name, _, _ in models) + " |",
        "|---|" + "---|" * len(models), *light_rows, "",
        ]
# The suggestion search's section comes from scripts/suggest_results.py; it stays as it was measured.
kept_suggest = re.search(r"^## Suggestions: .*?(?=^## )", previous, re.S | re.M)
if kept_suggest:
    doc += [kept_suggest.group(0).rstrip("\n"), ""]
doc += ["## What holds each layer", "", *hold_sections]
(root / "docs" / "results.md").write_text("\n".join(doc) + "\n")
print("\n".join(rows + before_rows + other_rows))
sys.exit(0)
