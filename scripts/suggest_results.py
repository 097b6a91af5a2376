#!/usr/bin/env python3
"""The suggestions section of docs/results.md: for each model, the default card (`origamic generate`)
against `origamic suggest`'s best, and whether the independent checker accepts every suggestion.

Run after a release build; prints the Markdown table. SUGGEST_ARGS adds options to every suggest run.
"""
import json
import os
import pathlib
import shlex
import subprocess
import time

root = pathlib.Path(__file__).resolve().parent.parent
build = root / "build" / "release"
cli = build / "app" / "origamic"
checker = build / "tests" / "checker" / "check_card_svg"
meshes = build / "test-meshes"
work = build / "suggest-results"
models = [
    ("bunny", root / "resources" / "models" / "bunny.obj", "+y,+z"),
    ("cow", meshes / "cow.off", "+y,+z"),
    ("elephant", meshes / "elephant.off", "+y,+z"),
    ("dino", meshes / "dino.off", "+y,+x"),
    ("pig", meshes / "pig.off", "+y,+z"),
]


def large_layers(report):
    """Layers of at least 1 % of the card's layer area that are on the sheet, and their distinct distances."""
    layers = report["layers"]
    area = sum(l["area_mm2"] for l in layers) or 1
    large = [l for l in layers if l["area_mm2"] >= 0.01 * area and l.get("held_by", {}).get("kind") != "hidden"]
    return len(large), len({l["distance"] for l in large})


def check(svg):
    c = subprocess.run([str(checker), str(svg)], capture_output=True, text=True)
    return {0: "valid, rigid", 1: "invalid", 3: "valid, not rigid"}.get(c.returncode, "unreadable")


rows = []
for name, path, orient in models:
    out = work / name
    subprocess.run(["rm", "-rf", str(out)], check=True)
    out.mkdir(parents=True)
    g = subprocess.run([str(cli), "generate", str(path), "--orient", orient, "-o", str(out / "default.svg"),
                        "--report", str(out / "default.json")], capture_output=True, text=True)
    default = large_layers(json.loads((out / "default.json").read_text())) if g.returncode == 0 else None
    started = time.monotonic()
    s = subprocess.run([str(cli), "suggest", str(path), "--orient", orient, "-o", str(out / "s"),
                        *shlex.split(os.environ.get("SUGGEST_ARGS", ""))], capture_output=True, text=True)
    seconds = time.monotonic() - started
    suggestions = sorted((p for p in (out / "s").glob("[0-9]*") if p.is_dir()), key=lambda p: int(p.name))
    checks = [check(p / "card.svg") for p in suggestions]
    best = json.loads((suggestions[0] / "suggestion.json").read_text()) if suggestions else None
    best_large = large_layers(json.loads((suggestions[0] / "report.json").read_text())) if suggestions else None
    rows.append((name, orient, default, best, best_large, checks, seconds, s.returncode))

print("| model | default: layers ≥ 1 % at distances | best suggestion: layers ≥ 1 % at distances | gain | its parameters "
      "| depth agreement | IoU | checker on every suggestion | suggest |")
print("|---|---|---|---|---|---|---|---|---|")
for name, orient, default, best, best_large, checks, seconds, code in rows:
    d = f"{default[0]} at {default[1]}" if default else "no card"
    if best is None:
        print(f"| {name} | {d} | none (exit {code}) | – | – | – | – | – | {seconds:.0f} s |")
        continue
    b = f"{best_large[0]} at {best_large[1]}"
    gain = best_large[0] - default[0] if default else "–"
    light = ",".join(f"{v:g}" for v in best["light"])
    params = f"`--light {light} --k {best['k']:g} --rotate 0,{best['turn_deg']:g},0 --depth-mode {best['depth_mode']} --kappa {best['kappa_mm']:g}`"
    ok = sum(1 for c in checks if c == "valid, rigid")
    verdict = f"{ok} of {len(checks)} valid, rigid" + ("" if ok == len(checks) else
                                                        " (" + ", ".join(f"{i + 1}: {c}" for i, c in enumerate(checks) if c != "valid, rigid") + ")")
    print(f"| {name} `{orient}` | {d} | {b} | {gain:+d} | {params} | {best['score']['depth_agreement']:.2f} "
          f"| {best['score']['silhouette_iou']:.2f} | {verdict} | {seconds:.0f} s |")
