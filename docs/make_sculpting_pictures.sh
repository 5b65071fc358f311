#!/usr/bin/env bash
# Renders the pictures of docs/sculpting.md (and the README's walkthrough) into docs/images/sculpting/ from the
# example projects in docs/examples/, with each project's own camera (its <view>):
#   valley-town-before.png    docs/examples/valley-town.xml with its sculpt node disabled (the preset's valley)
#   valley-town-after.png     the same camera with the strokes on: the town plateau, the road ramp, the scree
#   painted-erosion-mask.png  docs/examples/painted-erosion.xml: the painted mask tinted red over the result
#   painted-erosion.png       the same without the tint: gullies only where the mask was painted
#   stamps.png                docs/examples/stamps.xml: a crater and a mesa on plains
#
#   docs/make_sculpting_pictures.sh [path/to/orogen]        # default: build/orogen
#
# Exactly the commands a user would run (`orogen render PROJECT`); "before" and "untinted" are copies of the
# examples made with sed. Headless; without a GPU on Mesa's lavapipe. pngquant, if installed, shrinks them.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
orogen="${1:-$root/build/orogen}"
[[ -x "$orogen" ]] || { echo "error: $orogen is not an executable (build first, or pass the binary)" >&2; exit 2; }
ex="$root/docs/examples"
out="$root/docs/images/sculpting"
mkdir -p "$out"
lvp=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
if [[ -z "${VK_ICD_FILENAMES:-}" && -f "$lvp" ]] && ! command -v nvidia-smi > /dev/null; then export VK_ICD_FILENAMES="$lvp"; fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$tmp}"
size=(--width 640 --height 400)
sed -E 's/(type="sculpt"[^>]*)enabled="true"/\1enabled="false"/' "$ex/valley-town.xml" > "$tmp/valley-town-before.xml"
"$orogen" render "$tmp/valley-town-before.xml" "${size[@]}" -o "$out/valley-town-before.png"
"$orogen" render "$ex/valley-town.xml" "${size[@]}" -o "$out/valley-town-after.png"
"$orogen" render "$ex/painted-erosion.xml" "${size[@]}" -o "$out/painted-erosion-mask.png"
sed '/<layer name="painted"/d' "$ex/painted-erosion.xml" > "$tmp/painted-erosion.xml"
"$orogen" render "$tmp/painted-erosion.xml" "${size[@]}" -o "$out/painted-erosion.png"
"$orogen" render "$ex/stamps.xml" "${size[@]}" -o "$out/stamps.png"
if command -v pngquant > /dev/null; then
  for f in "$out"/*.png; do pngquant --force --skip-if-larger --output "$f" 256 "$f" || true; done
fi
ls -l "$out"
