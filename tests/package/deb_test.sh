#!/usr/bin/env bash
# deb_test.sh CPACK CPACK_CONFIG VERSION BIN[,BIN...]: builds the .deb, checks its control fields and files,
# installs it, runs the installed tool on the installed bunny, purges it and checks nothing is left.
# Exit 77 (ctest SKIP) when it cannot run here: not root, no dpkg, or the package is already installed.
set -euo pipefail
cpack="$1" config="$2" version="$3"
IFS=, read -r -a binaries <<< "$4"
pkg=origamic-studio

skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAILED: $*" >&2; exit 1; }
[ "$(id -u)" -eq 0 ] || skip "installing a .deb needs root (run ctest as root to test the package)"
command -v dpkg >/dev/null || skip "dpkg not found: not a Debian system"

# Another build tree's ctest may be in this test too: dpkg has one database per machine.
exec 9> /tmp/origamic-package-test.lock
flock -w 600 9 || fail "another package test held /tmp/origamic-package-test.lock for 10 minutes"
if dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -Eq "(^| )installed$"; then
  skip "$pkg is already installed on this machine; the test would replace it (dpkg -P $pkg to allow it)"
fi

work="$(mktemp -d /tmp/origamic-package-test.XXXXXX)"
installed=0
cleanup() {
  if [ "$installed" -eq 1 ]; then dpkg -P "$pkg" >/dev/null 2>&1 || true; fi
  rm -rf "$work"
}
trap cleanup EXIT
now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }

# --- build the package
t0=$(now)
"$cpack" --config "$config" -G DEB -B "$work/out" > "$work/cpack.log" 2>&1 || { cat "$work/cpack.log"; fail "cpack"; }
echo "cpack: $(since "$t0") s"
debs=("$work"/out/*.deb)
[ "${#debs[@]}" -eq 1 ] && [ -f "${debs[0]}" ] || fail "expected one .deb in $work/out, found: ${debs[*]}"
deb="${debs[0]}"
echo "package: $(basename "$deb"), $(stat -c %s "$deb") bytes"

# --- control fields
field() { dpkg-deb -f "$deb" "$1"; }
[ "$(field Package)" = "$pkg" ] || fail "Package is '$(field Package)', expected $pkg"
[ "$(field Version)" = "$version" ] || fail "Version is '$(field Version)', expected $version"
[ "$(field Architecture)" = "$(dpkg --print-architecture)" ] || fail "Architecture is '$(field Architecture)'"
[ "$(field Section)" = graphics ] || fail "Section is '$(field Section)', expected graphics"
depends="$(field Depends)"
echo "Depends: $depends"
# dpkg-shlibdeps must have found the libraries the binaries link, each with a version bound.
names="$(sed 's/ ([^)]*)//g' <<< "$depends" | tr ',' '\n' | sed 's/^ *//')"
for lib in libc6 libstdc++6 libqt6core6 libqt6gui6 libcairo2 libopencv-imgproc406; do
  grep -qxF "$lib" <<< "$names" || fail "Depends lacks $lib"
done
synopsis="$(field Description | sed -n 1p)"
[[ "$synopsis" == *"pop-up cards"* ]] || fail "Description synopsis: $synopsis"

# --- file list
dpkg-deb -c "$deb" | awk '{ print $6 }' | sed 's|^\./|/|' > "$work/files"
expected=(
  /usr/share/origamic-studio/models/bunny.obj
  /usr/share/applications/origamic-studio.desktop
  /usr/share/metainfo/io.github.origamic.studio.metainfo.xml
  /usr/share/mime/packages/origamic-studio.xml
  /usr/share/icons/hicolor/scalable/apps/origamic-studio.svg
  /usr/share/doc/origamic-studio/README.md
  /usr/share/doc/origamic-studio/README.zh-CN.md
  /usr/share/doc/origamic-studio/README.bunny.md
  /usr/share/doc/origamic-studio/copyright
  /usr/share/doc/origamic-studio/NOTICE
)
for b in "${binaries[@]}"; do expected+=("/usr/bin/$b"); done
for s in 16 22 24 32 48 64 128 256 512; do expected+=("/usr/share/icons/hicolor/${s}x${s}/apps/origamic-studio.png"); done
for f in "${expected[@]}"; do grep -qx "$f" "$work/files" || fail "the package lacks $f"; done
! grep -v '^/usr/' "$work/files" | grep -v '^/$' | grep -q . || fail "files outside /usr: $(grep -v '^/usr/' "$work/files")"
echo "files: ${#expected[@]} expected ones present, $(grep -vc '/$' "$work/files") files in all"

# --- install and use it from the installed paths only
t1=$(now)
# A test machine need not survive a power cut: no fsync in dpkg nor in update-mime-database's trigger.
export PKGSYSTEM_ENABLE_FSYNC=0
dpkg --force-unsafe-io -i "$deb" > "$work/dpkg-i.log" 2>&1 || { cat "$work/dpkg-i.log"; installed=1; fail "dpkg -i"; }
installed=1
echo "dpkg -i: $(since "$t1") s"
dpkg-query -W -f='${Status}' "$pkg" | grep -q "install ok installed" || fail "dpkg does not list $pkg as installed"
desktop-file-validate /usr/share/applications/origamic-studio.desktop || fail "desktop-file-validate"
appstreamcli validate --no-net /usr/share/metainfo/io.github.origamic.studio.metainfo.xml > "$work/as.log" 2>&1 \
  || { cat "$work/as.log"; fail "appstreamcli validate"; }
# shared-mime-info's dpkg trigger compiled the MIME package into the database.
[ -f /usr/share/mime/application/x-origamic-project.xml ] || fail "update-mime-database did not register application/x-origamic-project"
grep -q 'application/x-origamic-project' /usr/share/mime/globs2 || fail "*.oaproj glob missing from the MIME database"
# desktop-file-utils' trigger: the studio is the application for projects (what a double click opens).
grep -q '^application/x-origamic-project=.*origamic-studio.desktop' /usr/share/applications/mimeinfo.cache \
  || fail "update-desktop-database did not associate application/x-origamic-project with origamic-studio.desktop"
# What a file manager sees: by name (*.oaproj), and by content for a project saved without the extension.
printf '{\n  "format": "origamic-project",\n  "version": 1\n}\n' > "$work/card.oaproj"
cp "$work/card.oaproj" "$work/untitled"
for f in card.oaproj untitled; do
  type="$(cd "$work" && env -i PATH=/usr/bin:/bin HOME="$work" gio info -a standard::content-type "$f" | sed -n 's/.*content-type: //p')"
  [ "$type" = application/x-origamic-project ] || fail "gio sees $f as '$type', expected application/x-origamic-project"
done

run() { (cd "$work" && env -i PATH=/usr/bin:/bin HOME="$work" ORIGAMIC_LANGUAGE=en "$@"); }
out="$(run /usr/bin/origamic --version)" || fail "installed origamic --version exited $?"
[ "$out" = "origamic $version" ] || fail "origamic --version printed '$out'"
# No MODEL: the tool must find the bunny next to itself, in /usr/share/origamic-studio, not in the build tree.
t2=$(now)
out="$(run /usr/bin/origamic generate -o "$work/card.svg" --pdf "$work/card.pdf" 2>&1)" || { echo "$out"; fail "origamic generate exited non-zero"; }
echo "origamic generate: $(since "$t2") s"
grep -q "using the bundled Stanford bunny (/usr/share/origamic-studio/models/bunny.obj)" <<< "$out" \
  || { echo "$out"; fail "generate did not use the installed bunny"; }
[ -s "$work/card.svg" ] && grep -q '<svg' "$work/card.svg" || fail "card.svg is empty or not SVG"
grep -q 'id="cut"' "$work/card.svg" || fail "card.svg has no cut layer"
head -c 5 "$work/card.pdf" | grep -q '%PDF-' || fail "card.pdf is not a PDF"
echo "card.svg: $(stat -c %s "$work/card.svg") bytes"

# --- remove it: every file of the package must be gone
t3=$(now)
dpkg --force-unsafe-io -P "$pkg" > "$work/dpkg-p.log" 2>&1 || { cat "$work/dpkg-p.log"; fail "dpkg -P"; }
installed=0
echo "dpkg -P: $(since "$t3") s"
status="$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)"
[ -z "$status" ] || [[ "$status" == *" not-installed" ]] || fail "dpkg still lists $pkg as '$status'"
while read -r f; do
  [ "$f" = / ] || [ -d "$f" ] || [ ! -e "$f" ] || fail "$f is still there after dpkg -P"
done < "$work/files"
for d in /usr/share/origamic-studio /usr/share/doc/origamic-studio; do [ ! -e "$d" ] || fail "$d is still there"; done
[ ! -e /usr/share/mime/application/x-origamic-project.xml ] || fail "the MIME type is still registered"
echo "package test passed in $(since "$t0") s"
