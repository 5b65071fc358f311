#!/usr/bin/env bash
# Renders the pictures of docs/erosion.md into docs/images/erosion/: each erosion preset before (its erosion
# nodes disabled) and after, with the preset's own view, and the river network of river-valleys (the
# stream-power node's `flow` port).
#
#   docs/make_erosion_pictures.sh [path/to/orogen]        # default: build/orogen
#
# Exactly the commands a user would run: `orogen render --preset NAME` (and on a copy of the preset with
# enabled="false" on the hydraulic, thermal and stream-power nodes for "before"), `orogen generate --export
# stream-power:flow=...`. Headless; without a GPU on Mesa's lavapipe. pngquant, if installed, shrinks them.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
orogen="${1:-$root/build/orogen}"
[[ -x "$orogen" ]] || { echo "error: $orogen is not an executable (build first, or pass the binary)" >&2; exit 2; }
out="$root/docs/images/erosion"
mkdir -p "$out"
lvp=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
if [[ -z "${VK_ICD_FILENAMES:-}" && -f "$lvp" ]] && ! command -v nvidia-smi > /dev/null; then export VK_ICD_FILENAMES="$lvp"; fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$tmp}"
for p in eroded-alps badlands river-valleys alluvial-fans; do
  "$orogen" render --preset "$p" --width 480 --height 300 -o "$out/$p-after.png"
  sed -E 's/(type="(hydraulic|thermal|stream-power)"[^>]*)enabled="true"/\1enabled="false"/' \
    "$root/assets/presets/$p.xml" > "$tmp/$p-before.xml"
  "$orogen" render "$tmp/$p-before.xml" --width 480 --height 300 -o "$out/$p-before.png"
done
"$orogen" generate --preset river-valleys --size 513 --export stream-power:flow="$out/river-valleys-flow.png" \
  --export stream-power:erosion="$tmp/erosion.png" --no-sidecar
if command -v pngquant > /dev/null; then
  for f in "$out"/*.png; do pngquant --force --skip-if-larger --output "$f" 256 "$f" || true; done
fi
ls -l "$out"
