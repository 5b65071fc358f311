#!/usr/bin/env bash
# Scratch memory of every node type (NodeType::scratchBytesPerSample): the peak RSS of a fresh
# `orogen generate` of fbm -> TYPE at N² (default 2049), less that of fbm -> clamp (two maps, no scratch),
# per sample. Usage: bench/node_memory.sh [ORIGEN_BINARY] [N]
set -euo pipefail
O=${1:-build/orogen}
N=${2:-2049}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
types=$("$O" generate --help >/dev/null && grep -o '^### `[a-z0-9-]*`' "$(dirname "$0")/../docs/nodes.md" | tr -d '#` ')
peak() {  # TYPE -> peak RSS in KiB
  local slot2=""
  case $1 in mix|lerp|add|subtract|multiply|min|max|join) slot2=' input2="base"' ;; esac
  cat >"$T/p.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="3">
  <terrain width="$N" height="$N" size-m="10000" max-height-m="2000" seed="1"/>
  <node id="base" type="fbm"/>
  <node id="n" type="$1" input="base"$slot2/>
</orogen-project>
XML
  /usr/bin/time -f %M "$O" generate "$T/p.xml" --no-sidecar -o "$T/x.r16" 2>&1 >/dev/null | tail -1
}
base=$(peak clamp)
printf '%-16s %10s %14s\n' type peak_MiB scratch_B/sample
for t in $types; do
  p=$(peak "$t" 2>/dev/null) || { printf '%-16s %10s\n' "$t" failed; continue; }
  awk -v t="$t" -v p="$p" -v b="$base" -v n="$N" 'BEGIN { s = (p - b) * 1024 / (n * n); if (s < 0) s = 0; printf "%-16s %10.1f %14.2f\n", t, p / 1024, s }'
done
