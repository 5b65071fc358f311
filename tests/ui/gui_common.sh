# Sourced by the GUI tests (gui_smoke.sh, gui_resize.sh, gui_camera.sh): the environment every run of the real
# editor gets, and the check of how frames reach the window.
#   gui_env OUT_DIR      lavapipe pinned, validation on, config and runtime folders under OUT_DIR
#   check_present LOG    MIT-SHM on lavapipe under X11, or the swapchain with OROGEN_PRESENT=swapchain
#                        (ctest runs both: gui.*_swapchain); the caller defines fail()
gui_env() {
  export VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
  export OROGEN_VALIDATION=1
  export OROGEN_CONFIG_DIR="$1/config"
  export XDG_RUNTIME_DIR="$1/runtime" && mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
}

check_present() {
  if [ "${OROGEN_PRESENT:-}" = swapchain ]; then
    ! grep -q 'presenting through MIT-SHM' "$1" || fail "OROGEN_PRESENT=swapchain did not use the swapchain"
  elif grep -q 'no MIT-SHM present:' "$1"; then
    echo "note: this X server/container cannot share memory with orogen; the swapchain path was tested instead"
  else
    grep -q 'presenting through MIT-SHM' "$1" || fail "lavapipe on X11 did not present through MIT-SHM"
  fi
}
