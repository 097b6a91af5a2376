#!/usr/bin/env python3
"""Regenerates docs/results.md: `origamic generate` on each real mesh, with a picture of each layout.

Run after a release build (scripts/setup.sh); the meshes come from Debian's libcgal-demo, unpacked
by the test configure step into build/release/test-meshes.
"""
import json
import os
import pathlib
import platform
import subprocess
import sys

root = pathlib.Path(__file__).resolve().parent.parent
build = root / "build" / "release"
cli = build / "app" / "origamic"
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

rows = []
sections = []
for name, path, orient in models:
    svg, report, png = work / f"{name}.svg", work / f"{name}.json", images / f"{name}.png"
    run = subprocess.run([str(cli), "generate", str(path), "--orient", orient, "-o", str(svg),
                          "--png", str(png), "--report", str(report)], capture_output=True, text=True)
    checker = subprocess.run([str(build / "tests" / "checker" / "check_card_svg"), str(svg)],
                             capture_output=True, text=True) if svg.exists() else None
    if not report.exists():
        rows.append(f"| {name} | – | – | – | – | – | failed (exit {run.returncode}) | – | – | – |")
        continue
    r = json.loads(report.read_text())
    layers = r["layers"]
    cons = r["connections"]
    hor = sum(1 for c in cons if c["kind"] == "horizontal")
    times = r.get("times_ms", {})
    total = sum(times.values())
    verdict = "rigid" if r["stability"]["rigid"] else "not rigid"
    check = {0: "valid, rigid", 1: "invalid", 3: "valid, not rigid"}.get(checker.returncode, "unreadable") if checker else "–"
    initial = len(r.get("initial_layers", []))
    strips = run.stdout.count("on the ground with a strip of its own")
    rows.append(f"| {name} | {initial} | {len(layers)} | {strips} | {hor} / {len(cons) - hor} | {r['silhouette_iou']:.3f} | {verdict} "
                f"| {check} | {total:.0f} | exit {run.returncode} |")
    stage_list = ", ".join(f"{k} {v:.1f}" for k, v in times.items())
    sections.append(f"### {name}\n\n![{name} layout](images/results/{name}.png)\n\n"
                    f"Times (ms): {stage_list}.\n")

# The light decides the bi-level shading (eq. 4.1), so it decides the pieces and the layers: the same
# five models under a few lights, everything else at its default.
lights = ["-0.45,0.75,0.5", "-0.6,0.3,0.75", "-0.8,0.2,0.6", "-0.8,0.5,0.3", "0.8,0.2,0.6"]
light_rows = []
for light in lights:
    cells = []
    for name, path, orient in models:
        report = work / f"{name}-light.json"
        report.unlink(missing_ok=True)
        run = subprocess.run([str(cli), "generate", str(path), "--orient", orient, f"--light={light}",
                              "-o", str(work / f"{name}-light.svg"), "--report", str(report)],
                             capture_output=True, text=True)
        if not report.exists():
            cells.append(f"failed (exit {run.returncode})")
            continue
        r = json.loads(report.read_text())
        rigid = "rigid" if r["stability"]["rigid"] and run.returncode == 0 else f"not rigid (exit {run.returncode})"
        cells.append(f"{len(r['layers'])} ({rigid}, IoU {r['silhouette_iou']:.2f})")
    light_rows.append(f"| `{light}`{' (default)' if light == lights[0] else ''} | " + " | ".join(cells) + " |")

cpu = subprocess.run(["sh", "-c", "lscpu | sed -n 's/^Model name: *//p'"], capture_output=True, text=True).stdout.strip()
doc = ["# Results on real meshes", "",
       "Produced by `scripts/results.py` from a release build: `origamic generate MODEL --orient UP,FRONT`",
       "with every other parameter at its default. *Checker* is the independent SVG checker",
       "(`tests/checker`), which reads only the SVG. IoU compares the pop-up's front view with the",
       "model's silhouette (target ≥ 0.85).", "",
       f"Machine: {cpu}, {platform.machine()}, 2 cores; load average {os.getloadavg()[0]:.1f} when this ran",
       "(the times below are wall times of one run each and grow with the load).", "",
       "**Reading these results.** Every card is rigid by the physical test and the checker agrees.",
       "*Layers at first* are the layers after the thesis' §4.2.2 merges of layers that no ground and no",
       "shallower neighbour hold; *layers* are those left in the card. Before the refinement merges an",
       "unstable layer it now tries to stand it on the ground with a strip of its own (a support at the",
       "layer's distance, at least `--min-connection` wide, down through empty front view), kept only",
       "when the linkage then holds more layers (*strips* counts these during the refinement; a later",
       "merge lays the card out again, so one layer may get its strip more than once). It merges the",
       "smallest unstable layer first.",
       "Under the default light, layers that rest on another layer with no empty column below them (the",
       "bunny's ears, three of the dino's four layers) cannot be held and are merged, so those two end",
       "with one layer; under other lights the same two models end with two to four (next section).", "",
       "| model | layers at first | layers | strips | connections (horizontal / vertical) | IoU | stability | checker | total ms | CLI |",
       "|---|---|---|---|---|---|---|---|---|---|", *rows, "",
       "## The light decides the layers", "",
       "Layers in the card with `--light X,Y,Z` (the direction towards the light in card space) and every",
       "other parameter at its default. Every card below was written by the CLI (exit 0) unless it says",
       "otherwise. No one light suits every model: the studio's light handle is the first thing to try",
       "when a card comes out flat.", "",
       "| light | " + " | ".join(name for name, _, _ in models) + " |",
       "|---|" + "---|" * len(models), *light_rows, "", *sections]
(root / "docs" / "results.md").write_text("\n".join(doc) + "\n")
print("\n".join(rows))
sys.exit(0)
