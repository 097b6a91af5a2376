#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to a working Origamic Studio:
#   scripts/setup.sh          install what is missing, build, run the main job on the bundled bunny
#                             (the studio when a display is available, else the command-line tool)
#   scripts/setup.sh --test   the same, then run every test (what CI runs)
#   scripts/setup.sh --fuzz   install clang-15 and libFuzzer too, build the fuzz targets (fuzz preset,
#                             build/fuzz/tests/fuzz/) and replay their corpora once (tests/fuzz/README.md)
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
mode="run"
case "${1:-}" in
  "" | --run) mode="run" ;;
  --test) mode="test" ;;
  --fuzz) mode="fuzz" ;;
  -h | --help) sed -n '2,7p' "$0"; exit 0 ;;
  *) echo "setup.sh: unknown argument '$1' (use --test, --fuzz or nothing)" >&2; exit 2 ;;
esac

# Debian packages the build, the tests and the studio need (Qt 6, VTK 9.1, OpenCV 4.6, Boost 1.74).
packages=(
  build-essential cmake pkg-config git
  qt6-base-dev libqt6opengl6-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools libgl-dev
  libvtk9-dev libopencv-dev libboost-graph-dev libeigen3-dev
  libcairo2-dev libdime-dev nlohmann-json3-dev libpugixml-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  fonts-noto-cjk qt6-translations-l10n
)
if [ "$mode" = test ]; then
  # Real meshes for the tests (shared/DATA.md), a virtual display for GUI tests, CJK fonts; the package
  # test validates the desktop entry, the metainfo and the MIME type it installs; ezdxf reads our DXF
  # back (under Debian's /usr/bin/python3), Inkscape opens and renders our SVG.
  packages+=(libcgal-demo xvfb xauth libglx-mesa0 libgl1-mesa-dri librsvg2-bin poppler-utils
             desktop-file-utils appstream shared-mime-info libglib2.0-bin python3-ezdxf inkscape)
fi
if [ "$mode" = fuzz ]; then
  # Only the fuzz build needs them; CI builds with GCC and replays the corpora without libFuzzer.
  packages+=(clang-15 libfuzzer-15-dev)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then
    if ! command -v sudo >/dev/null; then
      echo "setup.sh: ${#missing[@]} Debian packages are missing (${missing[*]}); installing them needs root, but sudo is not" >&2
      echo "installed: run this script as root once, or install sudo (apt-get install sudo, as root)." >&2
      exit 1
    fi
    sudo_cmd=(sudo)
  fi
  echo "== installing ${#missing[@]} Debian packages: ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq "${missing[@]}" >/dev/null
fi

if [ "$mode" = fuzz ]; then
  echo "== configuring and building the fuzz targets (fuzz preset, clang-15)"
  cmake --preset fuzz >/dev/null
  cmake --build --preset fuzz -j "$(nproc)" --target fuzz_obj fuzz_ply fuzz_stl fuzz_off fuzz_gltf fuzz_project \
    fuzz_cli_lists fuzz_svg_checker
  echo "== replaying every corpus once (fuzzing itself: tests/fuzz/README.md)"
  exec ctest --preset fuzz
fi

echo "== configuring and building (release preset)"
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"

out="$here/build/release/sample"
mkdir -p "$out"
if [ "$mode" = run ]; then
  if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
    echo "== main job: Origamic Studio on the bundled bunny"
    exec build/release/app/origamic-studio resources/models/bunny.obj
  fi
  echo "== main job (no display): the command-line tool on the bundled bunny, writing $out"
  build/release/app/origamic segment resources/models/bunny.obj -o "$out/bunny-segments.png" \
    --debug-dir "$out/bunny-stages"
  build/release/app/origamic generate resources/models/bunny.obj -o "$out/bunny-card.svg" \
    --pdf "$out/bunny-card.pdf" --dxf "$out/bunny-card.dxf" --png "$out/bunny-card.png" --report "$out/bunny-card.json"
  exit 0
fi

echo "== tests"
ctest --preset release -j "$(nproc)"
