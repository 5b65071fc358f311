#!/usr/bin/env bash
# The Blender add-on test (ctest label blender): run_blender_test.sh OROGEN ZIP
# Writes the CLI's reference exports, then runs test_addon.py in a headless Blender with a temporary user
# folder (the add-on is installed from ZIP into it). Exit 77 (ctest: skipped) with a message when Blender is
# not installed or the zip was built without the orogen Python module; any failed check exits non-zero.
set -euo pipefail
orogen=$1 zip=$2
here=$(cd "$(dirname "$0")" && pwd)
blender=${BLENDER:-blender}  # the Blender to run ($BLENDER: another one)
if ! command -v "$blender" >/dev/null; then
  echo "SKIPPED: $blender is not installed (Debian package 'blender'; ./build.sh installs it)"
  exit 77
fi
if [ ! -f "$zip" ]; then
  echo "error: $zip is missing: build the orogen_blender_addon target" >&2
  exit 1
fi
has_module() { python3 -c 'import sys, zipfile; n = zipfile.ZipFile(sys.argv[1]).namelist()
sys.exit(not any(f.startswith("orogen_terrain/lib/orogen") and f.endswith(".so") for f in n))' "$zip"; }
if ! has_module && [ -z "${OROGEN_PYTHONPATH:-}" ]; then
  echo "SKIPPED: $zip has no orogen Python module (built without OROGEN_WITH_PYTHON: pybind11-dev, python3-dev, python3-numpy)"
  exit 77
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/ref" "$tmp/out" "$tmp/config" "$tmp/scripts"
args=(generate --preset alpine --size 129 --seed 3)
"$orogen" "${args[@]}" -o "$tmp/ref/ref.asc" >/dev/null
"$orogen" "${args[@]}" -o "$tmp/ref/ref.png" >/dev/null
"$orogen" "${args[@]}" --set ridges.octaves=6 -o "$tmp/ref/ref-octaves6.asc" >/dev/null
BLENDER_USER_CONFIG=$tmp/config BLENDER_USER_SCRIPTS=$tmp/scripts \
  "$blender" -b --factory-startup --python-exit-code 1 --python "$here/test_addon.py" -- "$zip" "$tmp/ref" "$tmp/out"
