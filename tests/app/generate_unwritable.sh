#!/usr/bin/env bash
# generate_unwritable.sh OROGEN OUTDIR: outputs that cannot be written give exit 1, one
# error line, and leave nothing behind exactly where the write was aimed (atomic saves put a temporary file
# beside the target, io/atomic_file.cpp). Tests run as root, where permissions stop nothing, so the cases are
# ones no permission bit decides:
#   parent-is-file  -o F/x.png where F is a regular file;
#   no-temp-name    -o DIR/<240 chars>.png: the target's name is legal, its temporary file's is too long, so
#                   the temporary file cannot be created in DIR;
#   sidecar-blocked -o DIR/x.png where DIR/x.png.json is a folder: the heightmap and the sidecar's temporary
#                   file are written, then the sidecar cannot replace the folder: nothing of the run may
#                   stay, x.png included (an export is the file and its sidecar), and no temporary file;
#   read-only       (only when not root) -o DIR/x.png where DIR is mode 555.
# Prints one line per case and "ok" when all pass.
set -u
o=$1; root=$2/unwritable
rm -rf "$root"; mkdir -p "$root"
bad=0
fail() { echo "FAIL: $*"; bad=1; }
listing() { ls -A "$1" | LC_ALL=C sort | tr '\n' ' ' | sed 's/ $//'; }

# run CASE DIR TARGET: runs orogen on TARGET, checks exit 1 and one error line; leaves DIR's listing in $left.
run() {
  local name=$1 dir=$2 target=$3 out rc
  out=$("$o" generate --preset fbm --size 33 -o "$target" 2>&1); rc=$?
  left=$(listing "$dir")
  echo "$name: rc=$rc left=[$left] $out"
  [ "$rc" = 1 ] || fail "$name: exit code $rc, expected 1"
  [ "$(printf '%s\n' "$out" | grep -c '')" = 1 ] || fail "$name: expected one line of output"
  printf '%s\n' "$out" | grep -q '^error: ' || fail "$name: the output is not an error line"
  case $out in *.tmp-*) fail "$name: the error names a temporary file, not the target" ;; esac
}

d=$root/parent-is-file; mkdir -p "$d"; printf keep >"$d/file"
run parent-is-file "$d" "$d/file/x.png"
[ "$left" = file ] || fail "parent-is-file: $d holds [$left], expected [file]"
[ -f "$d/file" ] && [ "$(cat "$d/file")" = keep ] || fail "parent-is-file: the file in the way was changed"

d=$root/no-temp-name; mkdir -p "$d"
long=$(printf 'n%.0s' $(seq 1 240))
run no-temp-name "$d" "$d/$long.png"
[ -z "$left" ] || fail "no-temp-name: $d holds [$left], expected nothing"

d=$root/sidecar-blocked; mkdir -p "$d/x.png.json"; printf keep >"$d/x.png.json/inside"
run sidecar-blocked "$d" "$d/x.png"
case " $left " in *.tmp-*) fail "sidecar-blocked: a temporary file was left: [$left]" ;; esac
[ "$(listing "$d/x.png.json")" = inside ] && [ "$(cat "$d/x.png.json/inside")" = keep ] ||
  fail "sidecar-blocked: the folder in the way was changed"
[ "$left" = x.png.json ] || fail "sidecar-blocked: $d holds [$left], expected [x.png.json] (nothing of this run)"

d=$root/read-only; mkdir -p "$d"; chmod 555 "$d"
if touch "$d/probe" 2>/dev/null; then
  rm -f "$d/probe"
  echo "read-only: not run (this user writes to mode 555 folders: root)"
else
  run read-only "$d" "$d/x.png"
  [ -z "$left" ] || fail "read-only: $d holds [$left], expected nothing"
fi
chmod 755 "$d"

[ "$bad" = 0 ] && echo ok
