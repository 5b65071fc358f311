// The longest UI-thread call while the editor model does its slow work (issue 26 item 10). Not a test (no
// pass/fail, numbers only); the ctest guards are the gated tests in history_test.cpp and comparison_test.cpp.
//   ui_wait_timing [SIZE]   (default 4097; fbm at SIZE², files in $TMPDIR)
// Prints, in milliseconds:
//   1. autosave() at the end of the frame that shows a second terrain while the first one's heights (64 MiB
//      at 4097²) are still being written;
//   2. a history restore whose heights are only on disk: restoreHistoryEntry() and each update() + autosave()
//      "frame" until the terrain is on screen (the longest call, the number of frames, the total);
//   3. a compare started twice in a row (a file-like side evaluated at SIZE², the other the current terrain):
//      the second request() and each poll() until the comparison is on screen.
// Built from the old sources (the std::future Comparison API) with cmake -DOROGEN_WAIT_TIMING_OLD_API=ON for
// the baseline.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <future>
#include <string>
#include <thread>

#include "ui/comparison.hpp"
#include "ui/edit_commands.hpp"
#include "ui/editor_model.hpp"
#include "ui/project_codec.hpp"

namespace fs = std::filesystem;
using namespace orogen;
using namespace orogen::ui;
using Clock = std::chrono::steady_clock;

namespace {

struct Longest {
  double ms = 0.0;
  std::string what;
  int calls = 0;
  template <class F>
  void time(const std::string& label, F&& f) {
    const auto t0 = Clock::now();
    f();
    const double d = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    ++calls;
    if (d > ms) {
      ms = d;
      what = label;
    }
  }
};

double since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

}  // namespace

int main(int argc, char** argv) {
  const int size = argc > 1 ? std::atoi(argv[1]) : 4097;
  const fs::path dir = fs::temp_directory_path() / ("orogen-wait-timing-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  Document doc;
  doc.terrain.width = doc.terrain.height = size;
  if (!doc.addNode("fbm").ok()) return 1;
  std::printf("fbm %dx%d, %s\n", size, size, dir.c_str());

  // 1. Two terrains in a row; their heights go to NAME.history/heights/.
  {
    EditorModel::Options o;
    o.configDir = dir / "config";
    EditorModel m(projectCodecFromIo(), o);
    m.newDocument(doc);
    if (!m.saveAs(dir / "p.xml").ok()) return 1;
    m.waitForTerrain();
    Longest first, second;
    first.time("autosave", [&] { (void)m.autosave(); });  // hands terrain 1's heights to the writer
    if (!m.execute(cmd::setParam("fbm", "frequency", 2.0)).ok()) return 1;
    (void)m.update();
    m.scheduler().waitIdle();  // the evaluation takes longer than the first write at 4097²? not always: see below
    (void)m.update();
    second.time("autosave", [&] { (void)m.autosave(); });
    std::printf("1. autosave after terrain 1: %.1f ms; after terrain 2 (writer of terrain 1 %s): %.1f ms\n", first.ms,
                "possibly still running", second.ms);
    // The same with the previous write surely running: a third terrain right after the second's hand-over.
    if (!m.execute(cmd::setParam("fbm", "frequency", 3.0)).ok()) return 1;
    (void)m.update();
    m.scheduler().waitIdle();
    (void)m.update();
    Longest third;
    third.time("autosave", [&] { (void)m.autosave(); });
    std::printf("   autosave after terrain 3 (right after terrain 2's hand-over): %.1f ms\n", third.ms);
    m.waitForHistoryWrites();
  }

  // 2. Reopen (the saved document: entry 1, its heights read from the disk), restore entry 2 (on disk only).
  {
    EditorModel m(projectCodecFromIo(), {});
    if (!m.open(dir / "p.xml").ok()) return 1;
    m.waitForTerrain();
    Longest l;
    const auto t0 = Clock::now();
    l.time("restoreHistoryEntry(2)", [&] { (void)m.restoreHistoryEntry(2); });
    int frames = 0;
    while (!m.terrainUpToDate() && frames < 100000) {
      l.time("update()", [&] { (void)m.update(); });
      l.time("autosave()", [&] { (void)m.autosave(); });
      ++frames;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));  // the rest of a frame
    }
    std::printf("2. restore from disk: on screen after %.1f ms, %d frames; longest UI-thread call %.1f ms (%s); from cache: %s\n",
                since(t0), frames, l.ms, l.what.c_str(), m.terrain().fromCache ? "yes" : "no");
  }

  // 3. Compare started twice: A = the document at frequency 3 evaluated (as a project file's side), B = the
  // current terrain.
  {
    EditorModel m(projectCodecFromIo(), {});
    Document d = doc;
    m.newDocument(d);
    m.waitForTerrain();
    ComparisonSide cur;
    cur.label = "Current";
    cur.heights = m.terrain().heightmap;
    cur.terrain = m.terrain().terrainSettings;
    Document other = doc;
    (void)other.applySetting(other.nodes.back().id + ".frequency=3");
    Comparison c;
    Longest req, polls;
    const auto t0 = Clock::now();
#ifdef OROGEN_OLD_COMPARISON_API
    const auto side = [other] { return std::async(std::launch::async, [other] { return evaluateSide(other, "other"); }); };
    req.time("request 1", [&] { c.request(side(), cur); });
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    req.time("request 2", [&] { c.request(side(), cur); });
#else
    const auto side = [other](const CancelToken& cancel) { return evaluateSide(other, "other", 0, &cancel); };
    req.time("request 1", [&] { c.request(side, Comparison::ready(cur)); });
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    req.time("request 2", [&] { c.request(side, Comparison::ready(cur)); });
#endif
    std::optional<Status> st;
    int frames = 0;
    while (!st && frames < 100000) {
      polls.time("poll()", [&] { st = c.poll(); });
      ++frames;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    std::printf("3. compare twice: on screen after %.1f ms, %d frames; longest request() %.1f ms (%s), longest poll() %.1f ms; %s\n",
                since(t0), frames, req.ms, req.what.c_str(), polls.ms, st && *st ? "ok" : "failed");
  }
  fs::remove_all(dir);
  return 0;
}
