#include "ui/x11_present.hpp"

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XShm.h>
#include <sys/ipc.h>
#include <sys/shm.h>

#include <cstdio>

namespace orogen::ui {

struct ShmPresenter::Segment {
  XShmSegmentInfo info{};
  bool attached = false;
};

namespace {

// X errors during XShmAttach (a remote display, no shared memory) must not end the process: Xlib's default
// handler exits. Trap them for the duration of one synchronous request.
bool gTrapped = false;
int trapHandler(Display*, XErrorEvent*) {
  gTrapped = true;
  return 0;
}

Display* dpy(void* d) { return static_cast<Display*>(d); }

}  // namespace

std::unique_ptr<ShmPresenter> ShmPresenter::create(void* display, unsigned long window, std::string& why) {
  Display* d = dpy(display);
  if (!d || !window) {
    why = "not an X11 window";
    return nullptr;
  }
  if (!XShmQueryExtension(d)) {
    why = "the X server has no MIT-SHM extension";
    return nullptr;
  }
  XWindowAttributes attrs{};
  if (!XGetWindowAttributes(d, Window(window), &attrs) || !attrs.visual) {
    why = "cannot query the window's visual";
    return nullptr;
  }
  const Visual* v = attrs.visual;
  if ((attrs.depth != 24 && attrs.depth != 32) || v->red_mask != 0xff0000 || v->green_mask != 0xff00 ||
      v->blue_mask != 0xff) {
    why = "the window's visual is not 24-bit BGRX";
    return nullptr;
  }
  std::unique_ptr<ShmPresenter> p(new ShmPresenter());
  p->display_ = d;
  p->window_ = window;
  p->visual_ = attrs.visual;
  p->depth_ = attrs.depth;
  p->gc_ = XCreateGC(d, Window(window), 0, nullptr);
  // Try a small segment now, so an unusable MIT-SHM (remote display) is found before the first frame.
  if (!p->allocate(16, 16)) {
    why = "cannot attach a shared-memory segment to the X server";
    return nullptr;
  }
  return p;
}

ShmPresenter::~ShmPresenter() {
  release();
  if (gc_) XFreeGC(dpy(display_), static_cast<GC>(gc_));
}

void ShmPresenter::release() {
  Display* d = dpy(display_);
  if (pending_) XSync(d, False);  // the server must be done with the segment before it goes
  pending_ = false;
  if (segment_ && segment_->attached) {
    XShmDetach(d, &segment_->info);
    XSync(d, False);
  }
  if (image_) {
    XImage* img = static_cast<XImage*>(image_);
    img->data = nullptr;  // the pixels are the segment's, not malloc'ed
    XDestroyImage(img);
    image_ = nullptr;
  }
  if (segment_ && segment_->info.shmaddr) shmdt(segment_->info.shmaddr);
  segment_.reset();
  width_ = height_ = 0;
}

bool ShmPresenter::allocate(std::uint32_t width, std::uint32_t height) {
  release();
  Display* d = dpy(display_);
  auto seg = std::make_unique<Segment>();
  XImage* img = XShmCreateImage(d, static_cast<Visual*>(visual_), unsigned(depth_), ZPixmap, nullptr, &seg->info,
                                width, height);
  if (!img) return false;
  image_ = img;
  if (img->bits_per_pixel != 32 || img->bytes_per_line != int(width * 4)) {
    release();
    return false;
  }
  seg->info.shmid = shmget(IPC_PRIVATE, std::size_t(img->bytes_per_line) * height, IPC_CREAT | 0600);
  if (seg->info.shmid < 0) {
    release();
    return false;
  }
  seg->info.shmaddr = img->data = static_cast<char*>(shmat(seg->info.shmid, nullptr, 0));
  if (seg->info.shmaddr == reinterpret_cast<char*>(-1)) {
    seg->info.shmaddr = nullptr;
    shmctl(seg->info.shmid, IPC_RMID, nullptr);
    segment_ = std::move(seg);
    release();
    return false;
  }
  seg->info.readOnly = False;
  gTrapped = false;
  XSync(d, False);
  auto* old = XSetErrorHandler(trapHandler);
  XShmAttach(d, &seg->info);
  XSync(d, False);
  XSetErrorHandler(old);
  shmctl(seg->info.shmid, IPC_RMID, nullptr);  // freed once both sides detach
  seg->attached = !gTrapped;
  segment_ = std::move(seg);
  if (!segment_->attached) {
    release();
    return false;
  }
  width_ = width;
  height_ = height;
  return true;
}

std::uint8_t* ShmPresenter::pixels(std::uint32_t width, std::uint32_t height) {
  if (width == 0 || height == 0) return nullptr;
  if (width != width_ || height != height_) {
    if (!allocate(width, height)) {
      static bool told = false;
      if (!told) std::fprintf(stderr, "orogen: warning: cannot make a %ux%u shared-memory frame\n", width, height);
      told = true;
      return nullptr;
    }
  } else if (pending_) {
    XSync(dpy(display_), False);  // a round trip: the server has finished the previous put
    pending_ = false;
  }
  return reinterpret_cast<std::uint8_t*>(segment_->info.shmaddr);
}

void ShmPresenter::present() {
  if (!image_ || !segment_) return;
  Display* d = dpy(display_);
  XShmPutImage(d, Window(window_), static_cast<GC>(gc_), static_cast<XImage*>(image_), 0, 0, 0, 0, width_, height_,
               False);
  XFlush(d);
  pending_ = true;
}

}  // namespace orogen::ui
