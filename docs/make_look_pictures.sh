#!/usr/bin/env bash
# Renders the pictures of docs/rendering.md's "The look" section and the README's headline render with the
# built orogen (headless; lavapipe when its ICD file exists):
#   docs/images/look/alpine-plain.png  alpine without the look: palette shading, no shadows, AO or sky (before)
#   docs/images/look/alpine-look.png   alpine as it ships: material layers, shadows, AO, sky and haze (after)
#   docs/images/look/alpine-dusk.png   the same at 18:00 (a low, warm sun from the west, long shadows)
#   docs/images/look/volcanic-island-look.png
#   docs/images/render-alpine.png      1280x720, the README's picture
#   docs/make_look_pictures.sh [path/to/orogen]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
orogen="${1:-$root/build/orogen}"
[[ -x "$orogen" ]] || { echo "error: $orogen is not an executable (build first, or pass the binary)" >&2; exit 2; }
lvp=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
[[ -z "${VK_ICD_FILENAMES:-}" && -f "$lvp" ]] && export VK_ICD_FILENAMES="$lvp"
[[ -z "${XDG_RUNTIME_DIR:-}" ]] && export XDG_RUNTIME_DIR="$(mktemp -d)"
out="$root/docs/images/look"
mkdir -p "$out"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
# The plain project: alpine without its material layers (the palette), with shadows, AO and sky off.
"$orogen" generate --preset alpine --size 33 --save-project "$tmp/alpine.xml" -o "$tmp/x.png" > /dev/null
sed -e '/<materials>/,/<\/materials>/d' -e 's/width="33" height="33"/width="1025" height="1025"/' "$tmp/alpine.xml" > "$tmp/plain.xml"
off=(--view sun.shadows=false --view sun.ambient-occlusion=false --view sun.sky=false)
"$orogen" render "$tmp/plain.xml" "${off[@]}" --width 640 --height 360 -o "$out/alpine-plain.png"
"$orogen" render --preset alpine --width 640 --height 360 -o "$out/alpine-look.png"
"$orogen" render --preset alpine --view sun.azimuth=262 --view sun.elevation=8 --width 640 --height 360 \
  -o "$out/alpine-dusk.png"
"$orogen" render --preset volcanic-island --width 640 --height 360 -o "$out/volcanic-island-look.png"
"$orogen" render --preset alpine --width 1280 --height 720 -o "$root/docs/images/render-alpine.png"
echo "wrote $out and docs/images/render-alpine.png"
