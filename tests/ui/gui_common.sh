# Sourced by the GUI tests (gui_smoke.sh, gui_resize.sh, gui_camera.sh): the environment every run of the real
# editor gets, and the check of how frames reach the window.
#   gui_env OUT_DIR      lavapipe pinned, validation on, config and runtime folders under OUT_DIR
#   gui_xvfb SECONDS SCREEN CMD ARGS...
#                        runs CMD under a fresh Xvfb (SCREEN: WxHxDEPTH) with a timeout; first, in the same X
#                        session, gui_shm_probe ($OROGEN_SHM_PROBE, set by ctest) records in OUT_DIR/shm_probe.txt
#                        whether this server lets this process present through MIT-SHM
#   check_present LOG    says which present path was tested ("present path tested: mit-shm|swapchain ...") and
#                        fails unless it is the right one: the swapchain with OROGEN_PRESENT=swapchain (ctest runs
#                        both: gui.*_swapchain); else MIT-SHM on lavapipe under X11, where the probe says the
#                        server allows it. Only where the probe says the server cannot (no extension, attach
#                        refused, as in some containers) is orogen's stated swapchain fallback accepted, and
#                        said so. The caller defines fail().
gui_env() {
  export VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
  export OROGEN_VALIDATION=1
  export OROGEN_CONFIG_DIR="$1/config"
  export XDG_RUNTIME_DIR="$1/runtime" && mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
  GUI_OUT=$1
  # Run by hand (not by ctest): the probe next to gui_shot_check, when the script was given that.
  if [ -z "${OROGEN_SHM_PROBE:-}" ] && [ -n "${CHECK:-}" ] && [ -x "$(dirname "$CHECK")/gui_shm_probe" ]; then
    export OROGEN_SHM_PROBE="$(dirname "$CHECK")/gui_shm_probe"
  fi
}

# gui_scripted NAME PROJECT STEPS [ARGS...]: the editor on PROJECT for 3 frames after STEPS of real X11 input
# (OROGEN_TEST_INPUT) in a 1600x900 window, its output in $GUI_OUT/NAME.txt; fails (the caller's `fail`) when
# it exits non-zero or the validation layer spoke. $BIN is the caller's orogen.
gui_scripted() {
  local name=$1 project=$2 steps=$3 log=$GUI_OUT/$1.txt
  shift 3
  OROGEN_TEST_INPUT="$steps" timeout 120 xvfb-run -a -s "-screen 0 1600x900x24" "$BIN" "$project" --frames 3 \
    --window-width 1600 --window-height 900 "$@" >"$log" 2>&1 || { cat "$log"; fail "$name: orogen failed"; }
  ! grep -q '^vulkan:' "$log" || { cat "$log"; fail "$name: validation messages"; }
}

gui_xvfb() {
  local secs=$1 screen=$2
  shift 2
  rm -f "$GUI_OUT/shm_probe.txt"
  timeout "$secs" xvfb-run -a -s "-screen 0 $screen ${GUI_XVFB_ARGS:-}" bash -c '
    if [ -n "${OROGEN_SHM_PROBE:-}" ]; then "$OROGEN_SHM_PROBE" >"$0" 2>&1; fi
    exec "$@"' "$GUI_OUT/shm_probe.txt" "$@"
}

check_present() {
  local log=$1 probe=$GUI_OUT/shm_probe.txt why
  if [ "${OROGEN_PRESENT:-}" = swapchain ]; then
    ! grep -q 'presenting through MIT-SHM' "$log" || fail "OROGEN_PRESENT=swapchain did not use the swapchain"
    echo "present path tested: swapchain (OROGEN_PRESENT=swapchain)"
    return 0
  fi
  [ -s "$probe" ] || fail "no MIT-SHM probe result in $probe (set OROGEN_SHM_PROBE to gui_shm_probe; run orogen through gui_xvfb)"
  echo "X server MIT-SHM probe: $(cat "$probe")"
  if grep -q 'presenting through MIT-SHM' "$log"; then
    echo "present path tested: mit-shm"
    return 0
  fi
  why=$(sed -n 's/.*(no MIT-SHM present: \(.*\))$/\1/p' "$log" | head -n 1)
  [ -n "$why" ] || fail "orogen said neither 'presenting through MIT-SHM' nor why it did not"
  grep -q '^mit-shm: unavailable: ' "$probe" ||
    fail "this X server allows MIT-SHM from here (probe: $(cat "$probe")), but orogen fell back to the swapchain: $why"
  echo "present path tested: swapchain, as a fallback: the MIT-SHM path was NOT tested, this X server cannot do it" \
    "(probe: $(cat "$probe"); orogen: $why)"
}
