#!/usr/bin/env bash
# The installed programs work from outside the source tree and hold no path into it:
# `cmake --install` to a temporary prefix, then `sightline-cli demo D` and `info D` run from
# another folder. With --deb, also `cpack -G DEB`: the package holds usr/bin/sightline, a
# desktop entry and an icon, and its Depends come from dpkg-shlibdeps.
#   check_install.sh BUILD_DIR SOURCE_DIR [--deb]
set -euo pipefail
build=$(realpath "$1")
source=$(realpath "$2")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "check_install: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
cd "$tmp"
"$tmp/prefix/bin/sightline-cli" demo "$tmp/demo" >/dev/null
info=$("$tmp/prefix/bin/sightline-cli" info "$tmp/demo" --json)
grep -q '"modality": "CT"' <<<"$info" || fail "installed sightline-cli info did not read the demo: $info"
for program in "$tmp"/prefix/bin/*; do
  if grep -a -q -F "$source" "$program" || grep -a -q -F "$build" "$program"; then
    fail "$(basename "$program") holds a source or build path"
  fi
done
echo "check_install: installed programs run from $tmp and hold no source-tree path"

if [ "${3:-}" = "--deb" ]; then
  (cd "$build" && cpack -G DEB -B "$tmp/deb" >/dev/null)
  deb=$(ls "$tmp"/deb/*.deb)
  contents=$(dpkg-deb -c "$deb")
  for f in ./usr/bin/sightline ./usr/bin/sightline-cli ./usr/share/applications/sightline.desktop \
           ./usr/share/icons/hicolor/scalable/apps/sightline.svg; do
    grep -q -F " $f" <<<"$contents" || fail "$(basename "$deb") lacks $f"
  done
  depends=$(dpkg-deb -f "$deb" Depends)
  for lib in libvtk9.1 libqt5widgets5 libgdcm; do
    grep -q "$lib" <<<"$depends" || fail "Depends lacks $lib: $depends"
  done
  echo "check_install: $(basename "$deb"): programs, desktop entry, icon; Depends: $depends"
fi
