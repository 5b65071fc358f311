#!/usr/bin/env bash
# The editor takes generate's document flags (issue 16 item 5): `orogen --preset fbm --size 65 --seed 5
# --set fbm.octaves=3 --frames 2 --export E.r16` opens that document (its export is bit for bit what `orogen
# generate` writes with the same flags), modified ('*' in the title, one undo step back to the preset); bad
# values get generate's one-line errors and exit 2 before any window opens; `--preset alpine --size 4097`
# is accepted (without a display: the editor's own no-display line).
#   gui_document_flags.sh OROGEN OUT_DIR
set -u
BIN=$1 OUT=$2
rm -rf "$OUT" && mkdir -p "$OUT"
. "$(dirname "$0")/gui_common.sh"
gui_env "$OUT"
fail() { echo "gui_document_flags: FAIL: $*"; exit 1; }
FLAGS=(--preset fbm --size 65 --seed 5 --sea-level 300 --set fbm.octaves=3 --set fbm.persistence=0.4)

"$BIN" generate "${FLAGS[@]}" --no-sidecar -o "$OUT/generate.r16" || fail "generate failed"
gui_xvfb 120 1024x640x24 "$BIN" "${FLAGS[@]}" --frames 2 --export "$OUT/editor.r16" \
  --window-width 640 --window-height 400 >"$OUT/log.txt" 2>&1
rc=$?
cat "$OUT/log.txt"
[ "$rc" -eq 0 ] || fail "the editor exited with $rc"
! grep -q '^vulkan:' "$OUT/log.txt" || fail "validation messages"
cmp "$OUT/generate.r16" "$OUT/editor.r16" || fail "the editor's export differs from orogen generate with the same flags"
grep -q '^orogen: window title untitled\* - Orogen$' "$OUT/log.txt" || fail "the title does not show the document modified"
grep -q 'edits 0; undo steps 1;' "$OUT/log.txt" || fail "the flags are not one undo step"
# Without the flags the same export differs (so the comparison above means something).
gui_xvfb 120 1024x640x24 "$BIN" --preset fbm --frames 2 --export "$OUT/plain.r16" \
  --window-width 640 --window-height 400 >"$OUT/log-plain.txt" 2>&1 || fail "the editor without flags failed"
grep -q '^orogen: window title untitled - Orogen$' "$OUT/log-plain.txt" || fail "an unchanged preset shows as modified"
! cmp -s "$OUT/generate.r16" "$OUT/plain.r16" || fail "the flags made no difference"

# Bad values: the same line as generate's, exit 2, no window (no display needed).
for bad in "--size 0" "--size 99999999999999999999" "--seed -1" "--sea-level nan" "--set fbm.octaves=99" \
           "--set nope.x=1" "--preset atlantis"; do
  # shellcheck disable=SC2086
  want=$(env -u DISPLAY "$BIN" generate --preset fbm $bad -o "$OUT/x.png" 2>&1)
  # shellcheck disable=SC2086
  got=$(env -u DISPLAY -u WAYLAND_DISPLAY "$BIN" --preset fbm $bad --frames 1 2>&1)
  rc=$?
  [ "$rc" -eq 2 ] || fail "orogen $bad: exit $rc, expected 2 ($got)"
  [ "$got" = "$want" ] || fail "orogen $bad: '$got', generate says '$want'"
done
# A big size is no longer refused: it gets as far as the display.
got=$(env -u DISPLAY -u WAYLAND_DISPLAY "$BIN" --preset alpine --size 4097 2>&1)
rc=$?
[ "$rc" -eq 1 ] && [[ "$got" == "orogen: no display"* ]] || fail "orogen --preset alpine --size 4097: exit $rc: $got"
echo "gui_document_flags: ok"
