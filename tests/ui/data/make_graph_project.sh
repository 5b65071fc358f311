#!/usr/bin/env bash
# Writes a project with N nodes (default 200) for the graph canvas's speed measurement (docs/editor.md):
# every 25th node a source (fbm, perlin, ridged, constant), the others filters and combiners reading nodes
# above them (the input one of the 16 before it, a combiner's input2 and every fifth node's mask anywhere
# above), at 129² so it evaluates quickly. The graph comes out about 22 columns wide and 9 boxes tall, the
# shape of the canvas window. No positions: the reader lays it out (core/graph_layout.hpp).
#   make_graph_project.sh OUT.xml [N]
set -eu
out=$1 n=${2:-200}
sources=(fbm perlin ridged constant)
filters=(terrace blur clamp invert power quantise sharpen remap)
combiners=(add mix max min multiply subtract)
{
  echo '<?xml version="1.0" encoding="UTF-8"?>'
  echo '<orogen-project version="2">'
  echo '  <terrain width="129" height="129" size-m="10000" max-height-m="2000" seed="1"/>'
  for ((i = 0; i < n; ++i)); do
    if (( i % 25 == 0 )); then
      t=${sources[$(( i / 25 % ${#sources[@]} ))]}
      echo "  <node id=\"n$i\" type=\"$t\" name=\"$t $i\"/>"
      continue
    fi
    h=$(( (i * 2654435761) >> 8 ))  # a hash of i
    in=$(( i - 1 - h % 16 )); (( in < 0 )) && in=0
    if (( i % 3 == 0 )); then
      t=${combiners[$(( i % ${#combiners[@]} ))]}
      links="input=\"n$in\" input2=\"n$(( (h >> 4) % i ))\""
    else
      t=${filters[$(( i % ${#filters[@]} ))]}
      links="input=\"n$in\""
    fi
    (( i % 5 == 0 )) && links="$links mask=\"n$(( (h >> 9) % i ))\""
    echo "  <node id=\"n$i\" type=\"$t\" name=\"$t $i\" $links/>"
  done
  echo '</orogen-project>'
} >"$out"
