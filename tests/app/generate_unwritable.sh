#!/usr/bin/env bash
# generate_unwritable.sh OROGEN OUTDIR: an output folder we cannot write to gives exit 1 and leaves nothing.
set -u
o=$1; d=$2/ro
rm -rf "$d"; mkdir -p "$d"; chmod 555 "$d"
if touch "$d/probe" 2>/dev/null; then  # root ignores permissions: use a folder nobody can create files in
  rm -f "$d/probe"; target=/proc/self/orogen-x.png; d=/proc/self/fdinfo
else
  target=$d/x.png
fi
out=$("$o" generate --preset fbm --size 33 -o "$target" 2>&1); rc=$?
left=$(ls -A "$2/ro" | wc -l)
chmod 755 "$2/ro"
echo "$out"
echo "rc=$rc left=$left"
