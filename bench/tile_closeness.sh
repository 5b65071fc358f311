#!/usr/bin/env bash
# tile_closeness.sh OROGEN OUTDIR [SIZE] [TILES] [OVERLAPS...]: how far the seam pass's tiles of each global node
# type are from the whole world (docs/tiles.md, "How close to the whole world"). For every global type (fbm into
# the type at its defaults, with a sea for coast, strokes for lsystem, points for path) and the river-valleys
# and eroded-alps presets: SIZE² over 10 km (default 257), TILES x TILES tiles (default 2), each overlap (default
# 32 64 127: a quarter tile of 129, half, the most), pass 1 then the seam pass for every tile, against the whole
# world: RMSE and max in metres and as % of the whole world's relief. Prints one line per type and overlap.
set -eu
o=$1; d=$2; size=${3:-257}; n=${4:-2}; shift $(( $# < 4 ? $# : 4 ))
overlaps=${*:-32 64 127}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$d"
project() {  # project NAME TERRAIN-ATTRS NODE-LINE
  { echo '<?xml version="1.0" encoding="UTF-8"?>'
    echo '<orogen-project version="3">'
    echo "  <terrain width=\"$size\" height=\"$size\" size-m=\"10000\" max-height-m=\"2000\" seed=\"3\" $2/>"
    echo '  <node id="base" type="fbm"/>'
    echo "  $3"
    echo '</orogen-project>'; } >"$d/$1.xml"
}
project hydraulic '' '<node id="subject" type="hydraulic" input="base"/>'
project thermal '' '<node id="subject" type="thermal" input="base"/>'
project stream-power '' '<node id="subject" type="stream-power" input="base"/>'
project coast 'sea-level-m="600"' '<node id="subject" type="coast" input="base"/>'
project lsystem '' '<node id="subject" type="lsystem" input="base"><param key="axiom" value="X"/><param key="rules" value="X=F[+X]F[-X]+X"/><param key="step" value="900"/><param key="width" value="200"/><param key="falloff" value="300"/><param key="start_y" value="9500"/><param key="depth" value="-150"/></node>'
project path '' '<node id="subject" type="path" input="base"><param key="points" value="800 900, 4000 6000, 9200 3500"/><param key="width" value="150"/><param key="bank" value="300"/></node>'
project fill '' '<node id="subject" type="fill" input="base"/>'
project flow '' '<node id="subject" type="flow" input="base"/>'
project rivers '' '<node id="subject" type="rivers" input="base"/>'
for name in hydraulic thermal stream-power coast lsystem path fill flow rivers preset:river-valleys preset:eroded-alps; do
  if [[ $name == preset:* ]]; then src=(--preset "${name#preset:}" --size "$size"); else src=("$d/$name.xml"); fi
  w=$d/${name#preset:}
  mkdir -p "$w"
  "$o" generate "${src[@]}" --threads 2 -o "$w/whole.asc" --no-sidecar >/dev/null
  relief=$(python3 -c 'import sys; v=[float(x) for l in open(sys.argv[1]).readlines()[6:] for x in l.split()]; print(max(v)-min(v))' "$w/whole.asc")
  for ov in $overlaps; do
    rm -rf "$w/ov" "$w"/t_*; mkdir -p "$w/ov"
    for ((j = 0; j < n; j++)); do for ((i = 0; i < n; i++)); do
      "$o" generate "${src[@]}" --threads 2 --tiles $n,$n --tile $i,$j --overlap "$ov" --pass overlap --overlap-dir "$w/ov" >/dev/null
    done; done
    for ((j = 0; j < n; j++)); do for ((i = 0; i < n; i++)); do
      "$o" generate "${src[@]}" --threads 2 --tiles $n,$n --tile $i,$j --overlap "$ov" --pass seam --overlap-dir "$w/ov" -o "$w/t_${i}_${j}.asc" >/dev/null
    done; done
    python3 "$here/../tests/app/tile_compare.py" --rmse 1e30 --total "$w/whole.asc" "$w"/t_*.asc |
      python3 -c 'import sys
name, ov, relief = sys.argv[1], sys.argv[2], float(sys.argv[3])
_, worst, rmse = sys.stdin.read().split("\n")[-2].split()
worst, rmse = float(worst), float(rmse)
print(f"{name:14s} overlap {ov:>4s}: RMSE {rmse:7.2f} m ({100 * rmse / relief:5.2f} %), max {worst:7.2f} m ({100 * worst / relief:5.1f} %) of {relief:.0f} m relief")' \
        "${name#preset:}" "$ov" "$relief"
  done
done
