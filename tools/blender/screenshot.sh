#!/usr/bin/env bash
# tools/blender/screenshot.sh [OUT.png]: renders docs/images/blender-terrain.png headless (screenshot.py) from
# build/orogen_terrain.zip, with a temporary Blender user folder.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$(readlink -f "${1:-$root/docs/images/blender-terrain.png}")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
BLENDER_USER_CONFIG=$tmp/config BLENDER_USER_SCRIPTS=$tmp/scripts \
  blender -b --factory-startup --python-exit-code 1 --python "$root/tools/blender/screenshot.py" -- \
  "$root/build/orogen_terrain.zip" "$out"
