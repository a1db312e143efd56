#!/usr/bin/env bash
# The installed programs work from outside the source tree and hold no path into it:
# `cmake --install` to a temporary prefix, then `sightline-cli demo D` and `info D` run from
# another folder; sightline-cli's lean programs are under libexec/sightline/, not on PATH.
# With --deb, also `cpack -G DEB`: the package holds usr/bin/sightline, sightline-cli's
# programs, a desktop entry and an icon, and its Depends come from dpkg-shlibdeps.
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
pacs=$("$tmp/prefix/bin/sightline-cli" pacs 2>&1 || true)
grep -q "^error: missing subcommand" <<<"$pacs" || fail "installed sightline-cli pacs did not reach sightline-pacs: $pacs"
programs="sightline-pacs sightline-info sightline-imaging"
for p in $programs; do
  [ -x "$tmp/prefix/libexec/sightline/$p" ] || fail "$p is not installed under libexec/sightline/"
  [ ! -e "$tmp/prefix/bin/$p" ] || fail "$p is on PATH (bin/)"
done
for program in "$tmp"/prefix/bin/* "$tmp"/prefix/libexec/sightline/*; do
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
           ./usr/share/icons/hicolor/scalable/apps/sightline.svg ./usr/libexec/sightline/sightline-pacs \
           ./usr/libexec/sightline/sightline-info ./usr/libexec/sightline/sightline-imaging; do
    grep -q -F " $f" <<<"$contents" || fail "$(basename "$deb") lacks $f"
  done
  # The packaged dispatcher finds its packaged programs (unpacked, not installed).
  dpkg-deb -x "$deb" "$tmp/root"
  info=$("$tmp/root/usr/bin/sightline-cli" info "$tmp/demo" --json)
  grep -q '"modality": "CT"' <<<"$info" || fail "the packaged sightline-cli info did not read the demo: $info"
  depends=$(dpkg-deb -f "$deb" Depends)
  for lib in libvtk9.1 libqt5widgets5 libgdcm; do
    grep -q "$lib" <<<"$depends" || fail "Depends lacks $lib: $depends"
  done
  echo "check_install: $(basename "$deb"): programs, desktop entry, icon; Depends: $depends"
fi
