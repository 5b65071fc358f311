#!/usr/bin/env bash
# Renders every built-in preset with the built orogen into docs/images/presets/NAME.png and writes
# docs/presets.md, a gallery table (picture + what the preset's algorithm is).
#
#   docs/make_presets_gallery.sh [path/to/orogen]        # default: build/orogen
#
# Pictures: `orogen render --preset NAME` with the preset's default view, 480x270 (the same picture a user
# gets at first sight, smaller). Rendering works headless; without a GPU it uses Mesa's lavapipe (pinned
# here when its ICD file exists). If pngquant is installed the PNGs are palette-reduced (a few times
# smaller); without it they are written as rendered.
#
# Descriptions: the project format has no description field, so they live in the table below; a preset
# without one is described by its node names. Run from anywhere; re-running replaces the pictures and page.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
orogen="${1:-$root/build/orogen}"
[[ -x "$orogen" ]] || { echo "error: $orogen is not an executable (build first, or pass the binary)" >&2; exit 2; }
presets="$root/assets/presets"
images="$root/docs/images/presets"
page="$root/docs/presets.md"
width=480
height=270

lvp=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
if [[ -z "${VK_ICD_FILENAMES:-}" && -f "$lvp" ]] && ! command -v nvidia-smi > /dev/null; then
  export VK_ICD_FILENAMES="$lvp"
fi
if [[ -z "${XDG_RUNTIME_DIR:-}" ]]; then
  XDG_RUNTIME_DIR="$(mktemp -d)"
  export XDG_RUNTIME_DIR
  trap 'rm -rf "$XDG_RUNTIME_DIR"' EXIT
fi

declare -A about=(
  [alpine]="Ridged multifractal mountains over fBm foothills: sharp crests, snow on the peaks (the default terrain)."
  [diamond-square]="Diamond-square subdivision (Fournier, Fussell & Carpenter): rough, self-similar relief from random displacements that shrink level by level; the four seeded corners set the large-scale tilt."
  [fbm]="Fractal Brownian motion: six octaves of Perlin noise summed, the classic rounded fractal landscape."
  [inverse-ridged]="Inverse ridged multifractal: the ridged field upside down, branching valley networks cut into high ground."
  [marble-canyon]="Domain-warped simplex ridges, inverted into canyons, quantised into strata, softened and swirled by a warp."
  [mesas]="Voronoi plateaus with fBm erosion, terraced into flat-topped mesas and stepped cliffs."
  [midpoint]="Square midpoint displacement: like diamond-square, but each edge midpoint only from its two endpoints, so the grid's axes show."
  [perlin]="A single octave of Perlin gradient noise: smooth, regularly spaced round hills and hollows."
  [rice-terraces]="fBm hillsides cut into many narrow terraces: paddy-field steps following the contours."
  [ridged]="Ridged multifractal (Musgrave): sharp, branching mountain crests with smooth valleys."
  [ridgelines]="Worley F2-F1 cell borders, inverted and sharpened into crest lines, with fBm rock detail."
  [eroded-alps]="The alpine ridges weathered: raised where they are high and eroded for 0.4 of their response time, they keep their crests and main valleys and gain rounded spurs and floored valleys (docs/erosion.md)."
  [badlands]="Gullied ridged relief on 3 km, dissected by stream power with steep (45°) nonlinear hillslopes, in bare ochre clay (docs/erosion.md)."
  [alluvial-fans]="A ridged mountain block standing on a plain: its valleys open onto alluvial fans that join into a bajada, the gravel layer where stream power laid sediment down (docs/erosion.md)."
  [river-valleys]="Stream-power landscape evolution on gentle fBm uplands: a dendritic river network whose main rivers run on flat valley floors (docs/erosion.md)."
  [rolling-hills]="Low-octave fBm with a little Perlin detail: gentle green hills, no peaks."
  [terrace]="fBm terraced into a few tall steps: flat benches separated by steep rock risers."
  [volcanic-island]="Radial island and volcano cone with ridged flanks and a crater, in a sea at 60 m (the terrain's sea level): sand beaches, depth-tinted water."
  [lake-district]="Fells and hills with their basins filled into lakes (fill:water over the restored beds), rivers between them and a sea at 180 m (docs/water-and-paths.md)."
  [river-coast]="Stream-power river valleys with river channels carrying water, drowned by a sea at 390 m into a ria coast (docs/water-and-paths.md)."
  [ski-resort]="A mountain with three descend-only ski runs (60, 40 and 30 % maximum grade) carved as U-shaped beds by path nodes (docs/paths.md)."
)

mkdir -p "$images"
rows=()
for xml in "$presets"/*.xml; do
  name="$(basename "$xml" .xml)"
  png="$images/$name.png"
  echo "rendering $name" >&2
  "$orogen" render --preset "$name" --width "$width" --height "$height" -o "$png"
  if command -v pngquant > /dev/null; then
    pngquant --force --skip-if-larger --quality 70-95 --speed 1 --strip --output "$png" -- "$png" || true
  fi
  desc="${about[$name]:-}"
  if [[ -z "$desc" ]]; then
    nodes="$(grep -o 'name="[^"]*"' "$xml" | sed 's/name="\(.*\)"/\1/' | paste -sd, - | sed 's/,/, /g')"
    desc="Nodes: $nodes."
  fi
  rows+=("| \`$name\` | ![$name](images/presets/$name.png) | $desc |")
done

{
  echo "# Presets"
  echo
  echo "The built-in example terrains (\`assets/presets/NAME.xml\`), each as \`orogen render --preset NAME\` draws it"
  echo "with its default view. Open one in the editor with \`orogen --preset NAME\`, or start from"
  echo "one on the command line: \`orogen generate --preset NAME -o out.png\`."
  echo
  echo "Generated by [make_presets_gallery.sh](make_presets_gallery.sh) (\`docs/make_presets_gallery.sh build/orogen\`);"
  echo "re-run it after changing a preset or the renderer."
  echo
  echo "| preset | picture | what it shows |"
  echo "| --- | --- | --- |"
  printf '%s\n' "${rows[@]}"
} > "$page"
echo "wrote $page and ${#rows[@]} pictures in $images" >&2
