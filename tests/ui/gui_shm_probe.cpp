// gui_shm_probe: can this process present through MIT-SHM on the X server $DISPLAY, the way orogen's software
// present path does (ui/x11_present.cpp)? Independent of orogen, so the GUI tests can tell "the server
// cannot" from "orogen did not". Prints one line:
//   mit-shm: attach ok
//   mit-shm: unavailable: WHY   (no display, no extension, a visual that is not 24-bit BGRX, attach refused)
// Exit status 0 when attach works, 1 when not.
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XShm.h>
#include <sys/ipc.h>
#include <sys/shm.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

namespace {

bool gFailed = false;
int gCode = 0;
int trap(Display*, XErrorEvent* e) {
  gFailed = true;
  gCode = e->error_code;
  return 0;
}

int unavailable(const char* why) {
  std::printf("mit-shm: unavailable: %s\n", why);
  return 1;
}

}  // namespace

int main() {
  Display* d = XOpenDisplay(nullptr);
  if (!d) return unavailable("cannot open the display");
  if (!XShmQueryExtension(d)) return unavailable("the X server has no MIT-SHM extension");
  const Visual* v = DefaultVisual(d, DefaultScreen(d));
  const int depth = DefaultDepth(d, DefaultScreen(d));
  if ((depth != 24 && depth != 32) || v->red_mask != 0xff0000 || v->green_mask != 0xff00 || v->blue_mask != 0xff)
    return unavailable("the default visual is not 24-bit BGRX");
  XShmSegmentInfo info{};
  info.shmid = shmget(IPC_PRIVATE, 64 * 64 * 4, IPC_CREAT | 0600);
  if (info.shmid < 0) return unavailable((std::string("shmget: ") + std::strerror(errno)).c_str());
  info.shmaddr = static_cast<char*>(shmat(info.shmid, nullptr, 0));
  if (info.shmaddr == reinterpret_cast<char*>(-1)) {
    shmctl(info.shmid, IPC_RMID, nullptr);
    return unavailable((std::string("shmat: ") + std::strerror(errno)).c_str());
  }
  info.readOnly = False;
  XSync(d, False);
  auto* old = XSetErrorHandler(trap);
  const Bool sent = XShmAttach(d, &info);
  XSync(d, False);
  XSetErrorHandler(old);
  shmctl(info.shmid, IPC_RMID, nullptr);
  if (!sent || gFailed) {
    shmdt(info.shmaddr);
    char why[96];
    std::snprintf(why, sizeof why, "the X server cannot attach this process's shared memory (X error %d)", gCode);
    return unavailable(why);
  }
  XShmDetach(d, &info);
  XSync(d, False);
  shmdt(info.shmaddr);
  XCloseDisplay(d);
  std::printf("mit-shm: attach ok\n");
  return 0;
}
