#!/usr/bin/env bash
# The files that make Keypose Studio a desktop citizen, checked by the freedesktop tools when they
# are installed (a check whose tool is missing is skipped, saying so; all missing = exit 77, which
# ctest reports as skipped):
#   - the .desktop entry: desktop-file-validate prints nothing (no error, warning or hint);
#   - the AppStream metainfo: appstreamcli validate --no-net accepts it;
#   - the shared-mime-info XML: update-mime-database compiles it, and GIO then names the real test
#     files (C3D, BVH, ASF/AMC, a session) with our types;
#   - `cmake --install` puts all three where the desktop looks for them.
# Usage: validate_desktop_files.sh SOURCE_DIR BUILD_DIR SHARED_DATA_DIR
set -u
src=$1 build=$2 data=$3
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
failures=0 ran=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
skip() { echo "skipped: $*"; }

desktop=$src/resources/keypose-studio.desktop
metainfo=$src/resources/keypose-studio.metainfo.xml
mime=$src/resources/keypose-studio-mime.xml

if command -v desktop-file-validate >/dev/null; then
  ran=$((ran + 1))
  out=$(desktop-file-validate "$desktop" 2>&1)
  [[ $? -eq 0 && -z $out ]] || fail "desktop-file-validate: $out"
  grep -q '^MimeType=.*application/x-c3d;' "$desktop" || fail "no MimeType for C3D in $desktop"
else
  skip "desktop-file-validate is not installed (Debian: desktop-file-utils)"
fi

if command -v appstreamcli >/dev/null; then
  ran=$((ran + 1))
  appstreamcli validate --no-net "$metainfo" || fail "appstreamcli validate --no-net $metainfo"
else
  skip "appstreamcli is not installed (Debian: appstream)"
fi

if command -v update-mime-database >/dev/null; then
  ran=$((ran + 1))
  mkdir -p "$scratch/mime/packages"
  cp "$mime" "$scratch/mime/packages/"
  out=$(XDG_DATA_HOME=$scratch update-mime-database "$scratch/mime" 2>&1)
  [[ -z $out ]] || fail "update-mime-database: $out"
  if command -v gio >/dev/null && [[ -d $data ]]; then
    printf '{\n  "schema": "keypose.session/1",\n  "annotations": {}\n}\n' >"$scratch/review.json"
    check_type() {  # FILE EXPECTED
      local got
      got=$(XDG_DATA_HOME=$scratch XDG_DATA_DIRS=/usr/share gio info -a standard::content-type "$1" \
        | sed -n 's/^ *standard::content-type: //p')
      [[ $got == "$2" ]] || fail "$1 is '$got', expected '$2'"
    }
    check_type "$(find "$data/c3d" -name '*.c3d' | head -1)" application/x-c3d
    check_type "$(find "$data/bvh" -name '*.bvh' | head -1)" application/x-bvh
    check_type "$(find "$data/asf_amc" -name '*.asf' | head -1)" text/x-acclaim-asf
    check_type "$(find "$data/asf_amc" -name '*.amc' | head -1)" text/x-acclaim-amc
    check_type "$scratch/review.json" application/x-keypose-session
  else
    skip "the content types of real files (needs gio and $data)"
  fi
else
  skip "update-mime-database is not installed (Debian: shared-mime-info)"
fi

# cmake --install into a scratch prefix: every file where the desktop looks.
if cmake --install "$build" --prefix "$scratch/prefix" >"$scratch/install.log" 2>&1; then
  for f in share/applications/keypose-studio.desktop \
    share/metainfo/org.keyposestudio.KeyposeStudio.metainfo.xml \
    share/mime/packages/keypose-studio.xml share/icons/hicolor/scalable/apps/keypose-studio.svg; do
    [[ -f $scratch/prefix/$f ]] || fail "cmake --install did not install $f"
  done
else
  fail "cmake --install failed: $(tail -3 "$scratch/install.log")"
fi

[[ $failures -eq 0 ]] || exit 1
[[ $ran -gt 0 ]] || exit 77  # no validator installed: only the installation was checked
echo "the installation and all $ran validators passed"
