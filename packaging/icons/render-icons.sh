#!/usr/bin/env bash
# Renders the PNG icon sizes from origamic-studio.svg (needs rsvg-convert, Debian librsvg2-bin).
# The PNGs are committed so that building the package needs no SVG renderer; rerun after editing the SVG.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
for size in 16 22 24 32 48 64 128 256 512; do
  mkdir -p "${size}x${size}"
  rsvg-convert -w "$size" -h "$size" origamic-studio.svg -o "${size}x${size}/origamic-studio.png"
done
