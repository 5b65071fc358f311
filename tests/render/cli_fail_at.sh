#!/usr/bin/env bash
# cli_fail_at.sh OROGEN OUTDIR: `orogen render --validate` with OROGEN_TEST_FAIL_AT=N (the N-th Vulkan object
# creation fails, render/vk_handle.hpp) for N = 1, 2, ... until a run succeeds. Each failing run must exit 1
# with exactly one "error: ..." line naming the failed step, print no "vulkan:" validation message (a leaked
# object is reported at vkDestroyDevice / vkDestroyInstance) and nothing else but "orogen: " notes; it must
# not crash (a signal gives another exit code). Then the same by step name.
set -uo pipefail
orogen=$1; out=$2
mkdir -p "$out"
fail() { echo "FAIL: $*" >&2; exit 1; }

# check_failed_run LABEL RC STDERR-FILE [REGEX the error line must match]
check_failed_run() {
  local label=$1 rc=$2 err=$3 want=${4:-}
  [ "$rc" = 1 ] || { cat "$err" >&2; fail "$label: exit code $rc, expected 1"; }
  local errors vulkan other
  errors=$(grep -c '^error: ' "$err")
  vulkan=$(grep -c '^vulkan: ' "$err")
  other=$(grep -v -e '^error: ' -e '^orogen: ' "$err" | grep -c '')
  [ "$errors" = 1 ] || { cat "$err" >&2; fail "$label: $errors 'error:' lines, expected 1"; }
  [ "$vulkan" = 0 ] || { cat "$err" >&2; fail "$label: $vulkan validation message(s): something leaked"; }
  [ "$other" = 0 ] || { cat "$err" >&2; fail "$label: unexpected output"; }
  grep '^error: ' "$err" | grep -Eq 'VK_ERROR_[A-Z_]+.*vk(Create|Allocate)|vk(Create|Allocate)[A-Za-z]*.*VK_ERROR_' ||
    { cat "$err" >&2; fail "$label: the error line does not name the failed step and its VkResult"; }
  if [ -n "$want" ]; then
    grep '^error: ' "$err" | grep -Eq -- "$want" || { cat "$err" >&2; fail "$label: the error line does not match /$want/"; }
  fi
}

render() {  # small and quick; --validate also fails the run on any validation message
  "$orogen" render --validate --size 33 --width 32 --height 24 -o "$out/fail.png" "$@"
}

points=0
for n in $(seq 1 200); do
  rm -f "$out/fail.png"
  OROGEN_TEST_FAIL_AT=$n render >"$out/stdout" 2>"$out/stderr"
  rc=$?
  if [ "$rc" = 0 ]; then
    [ -s "$out/fail.png" ] || fail "OROGEN_TEST_FAIL_AT=$n: exit 0 but no picture"
    grep -q '^vulkan: ' "$out/stderr" && fail "OROGEN_TEST_FAIL_AT=$n: validation messages in a successful run"
    break
  fi
  check_failed_run "OROGEN_TEST_FAIL_AT=$n" "$rc" "$out/stderr"
  [ -e "$out/fail.png" ] && fail "OROGEN_TEST_FAIL_AT=$n: a picture was written although the render failed"
  echo "OROGEN_TEST_FAIL_AT=$n: $(grep '^error: ' "$out/stderr")"
  points=$((points + 1))
done
[ "$rc" = 0 ] || fail "no run succeeded up to OROGEN_TEST_FAIL_AT=$n"
[ "$points" -ge 30 ] || fail "only $points failure points before the run succeeded (expected 30 or more)"

for step in vkCreateInstance vkCreateDevice vkCreateGraphicsPipelines vkCreateFramebuffer; do
  OROGEN_TEST_FAIL_AT=$step render >"$out/stdout" 2>"$out/stderr"
  check_failed_run "OROGEN_TEST_FAIL_AT=$step" "$?" "$out/stderr" "$step"
done
echo "ok: $points failure points, each one error line and no validation message"
