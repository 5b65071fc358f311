#!/usr/bin/env bash
# generate_disk_full.sh OROGEN: a run that fails part-way (a full disk on its last export) leaves every earlier
# file exactly as it was (issue 26 item 1: each output used to replace its old version before the run failed
# and removed "its" files, so the earlier h.png and h.png.json were gone). On a real 160 KiB tmpfs this test
# mounts (as root; otherwise in a user and mount namespace of its own, `unshare -rm`), not a mock:
#   1. -o h.png: the good earlier files (h.png 33 KB, its sidecar);
#   2. --seed 2 -o h.png --export ridges=r.asc: the ASCII grid does not fit: exit 1, "write failed", and h.png,
#      h.png.json byte for byte as after 1, no r.asc, no temporary file;
#   3. the same with -o alone (it fits): h.png and its sidecar replaced, as a run that succeeds must.
# Prints "ok" when all hold.
set -u
o=$(readlink -f "$1")
if [ "$(id -u)" != 0 ] && [ -z "${OROGEN_IN_NAMESPACE:-}" ]; then
  OROGEN_IN_NAMESPACE=1 exec unshare -rm "$0" "$@"
fi
mnt=$(mktemp -d /tmp/orogen-full.XXXXXX)
cleanup() { umount "$mnt" 2>/dev/null; rmdir "$mnt" 2>/dev/null; }
trap cleanup EXIT
mount -t tmpfs -o size=160k tmpfs "$mnt" || { echo "FAIL: cannot mount a tmpfs at $mnt"; exit 1; }
bad=0
fail() { echo "FAIL: $*"; bad=1; }
gen() { "$o" generate --preset alpine --size 129 --threads 1 "$@"; }

gen -o "$mnt/h.png" >/dev/null 2>&1 || fail "the first run (-o h.png) failed: $(df -k "$mnt" | tail -1)"
before=$(cd "$mnt" && sha256sum h.png h.png.json)
out=$(gen --seed 2 -o "$mnt/h.png" --export "ridges=$mnt/r.asc" 2>&1); rc=$?
[ "$rc" = 1 ] || fail "the run that fills the disk: exit $rc, expected 1 ($out)"
case $out in *"write failed"*|*"No space"*|*"space left"*) ;; *) fail "no disk-full error: $out" ;; esac
after=$(cd "$mnt" && sha256sum h.png h.png.json 2>&1)
[ "$after" = "$before" ] || fail "the earlier files changed: before [$before] after [$after]"
left=$(ls -A "$mnt" | LC_ALL=C sort | tr '\n' ' ')
[ "$left" = "h.png h.png.json " ] || fail "the folder holds [$left], expected [h.png h.png.json ]"

gen --seed 2 -o "$mnt/h.png" >/dev/null 2>&1 || fail "the run that fits (--seed 2 -o h.png) failed"
now=$(cd "$mnt" && sha256sum h.png h.png.json)
[ "$(echo "$now" | head -1)" != "$(echo "$before" | head -1)" ] || fail "h.png was not replaced by the run that fits"
[ "$(echo "$now" | tail -1)" != "$(echo "$before" | tail -1)" ] || fail "h.png.json was not replaced by the run that fits"
[ $bad = 0 ] && echo ok
exit $bad
