// The terrain history (ui/history.hpp) through EditorModel, with io's real project format: entries per
// evaluation, restore as one undo step from the result cache, persistence beside the project, caps, a damaged
// folder set aside.
#include "ui/history.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include "core/hash.hpp"
#include "ui/edit_commands.hpp"
#include "ui/editor_model.hpp"
#include "ui/project_codec.hpp"
#include "test_gate.hpp"

namespace fs = std::filesystem;

namespace orogen::ui {
namespace {

fs::path freshDir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("orogen-history-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

Document fbmDoc() {
  Document d;
  d.terrain.width = d.terrain.height = 65;
  EXPECT_TRUE(d.addNode("fbm").ok());
  return d;
}

std::uint64_t heightsHash(const Heightmap& h) {
  Hasher x;
  x.add(std::uint64_t(h.width())).add(std::uint64_t(h.height()));
  for (float v : h.data()) {
    std::uint32_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    x.add(std::uint64_t(bits));
  }
  return x.value();
}

// One edit of fbm's frequency per step, waited for; returns the heights' hash after each (index 0: before).
std::vector<std::uint64_t> tenEdits(EditorModel& m) {
  std::vector<std::uint64_t> hashes{heightsHash(*m.terrain().heightmap)};
  for (int i = 1; i <= 10; ++i) {
    EXPECT_TRUE(m.execute(cmd::setParam("fbm", "frequency", 1.0 + 0.25 * i)).ok());
    m.waitForTerrain();
    EXPECT_TRUE(m.terrainUpToDate());
    hashes.push_back(heightsHash(*m.terrain().heightmap));
  }
  return hashes;
}

TEST(History, TenEditsMakeTenEntries) {
  EditorModel m(projectCodecFromIo(), {});
  m.newDocument(fbmDoc());
  m.waitForTerrain();
  ASSERT_EQ(m.terrainHistory().entries().size(), 1u);
  tenEdits(m);
  const auto& entries = m.terrainHistory().entries();
  ASSERT_EQ(entries.size(), 11u);  // the first terrain and one per edit
  std::set<std::uint64_t> keys;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    EXPECT_EQ(entries[i].id, i + 1);
    EXPECT_EQ(entries[i].width, 65);
    EXPECT_EQ(entries[i].thumbnail.width, kHistoryThumbnailSize);
    EXPECT_EQ(entries[i].thumbnail.grey.size(), std::size_t(kHistoryThumbnailSize * kHistoryThumbnailSize));
    EXPECT_GT(entries[i].unixMilliseconds, 0);
    keys.insert(entries[i].contentKey);
  }
  EXPECT_EQ(keys.size(), 11u);
  // The newest entry's document is the current one; its key is the shown terrain's.
  EXPECT_NE(entries.back().documentText.find("key=\"frequency\" value=\"3.5\""), std::string::npos) << entries.back().documentText;
  EXPECT_EQ(entries.back().contentKey, m.terrain().historyKey);
  // The same terrain again is not a new entry.
  m.evaluateAgain();
  m.waitForTerrain();
  EXPECT_EQ(m.terrainHistory().entries().size(), 11u);
  // Previews are not recorded.
  m.setInteracting(true);
  ASSERT_TRUE(m.execute(cmd::setParam("fbm", "frequency", 9.0, cmd::Merge::Drag)).ok());
  m.waitForTerrain();
  EXPECT_EQ(m.terrain().quality, EvalQuality::Preview);
  EXPECT_EQ(m.terrainHistory().entries().size(), 11u);
  m.endInteraction();
  m.waitForTerrain();
  EXPECT_EQ(m.terrainHistory().entries().size(), 12u);
}

TEST(History, RestoreIsOneUndoStepAndReproducesTheContentKeyFromTheCache) {
  EditorModel m(projectCodecFromIo(), {});
  m.newDocument(fbmDoc());
  m.waitForTerrain();
  const std::vector<std::uint64_t> hashes = tenEdits(m);
  const HistoryEntry third = m.terrainHistory().entries()[3];  // after the third edit
  const std::size_t undoBefore = m.history().undoCount();
  const std::uint64_t jobsBefore = m.evalStatus().jobsStarted;
  const Document before = m.document();

  ASSERT_TRUE(m.restoreHistoryEntry(third.id).ok());
  EXPECT_EQ(m.history().undoCount(), undoBefore + 1);
  EXPECT_EQ(m.history().undoDescription(), "Restore history entry 4");
  EXPECT_EQ(m.document().nodes[0].params.get("frequency"), 1.75);
  m.waitForTerrain();
  ASSERT_TRUE(m.terrainUpToDate());
  EXPECT_TRUE(m.terrain().fromCache);
  EXPECT_EQ(m.evalStatus().jobsStarted, jobsBefore);  // no evaluation
  EXPECT_EQ(m.terrain().historyKey, third.contentKey);
  EXPECT_EQ(m.terrain().contentKey, third.contentKey);  // EvalResult::contentKey (no image nodes here)
  EXPECT_EQ(heightsHash(*m.terrain().heightmap), hashes[3]);
  // What is on screen is recorded as the newest entry (a copy of entry 4), once.
  ASSERT_EQ(m.terrainHistory().entries().size(), 12u);
  EXPECT_EQ(m.terrainHistory().newest()->contentKey, third.contentKey);
  EXPECT_EQ(m.terrainHistory().newest()->documentText, third.documentText);

  // One undo returns to the document and terrain before the restore.
  ASSERT_TRUE(m.undo());
  EXPECT_EQ(m.document(), before);
  m.waitForTerrain();
  EXPECT_EQ(heightsHash(*m.terrain().heightmap), hashes[10]);

  // Without the cache, the entry is evaluated again, to the same heights.
  m.settings().historyCacheMiB = 0;
  m.applyHistorySettings();
  EXPECT_EQ(m.resultCache().size(), 0u);
  ASSERT_TRUE(m.restoreHistoryEntry(2).ok());
  m.waitForTerrain();
  EXPECT_FALSE(m.terrain().fromCache);
  EXPECT_GT(m.evalStatus().jobsStarted, jobsBefore);
  EXPECT_EQ(heightsHash(*m.terrain().heightmap), hashes[1]);
  EXPECT_EQ(m.terrain().historyKey, m.terrainHistory().find(2)->contentKey);
  EXPECT_EQ(m.terrain().contentKey, m.terrainHistory().find(2)->contentKey);
}

TEST(History, ViewingAnEntryShowsItsTerrainWithoutChangingTheDocument) {
  EditorModel m(projectCodecFromIo(), {});
  m.newDocument(fbmDoc());
  m.waitForTerrain();
  const std::vector<std::uint64_t> hashes = tenEdits(m);
  const std::uint64_t rev = m.history().revision();
  ASSERT_TRUE(m.viewHistoryEntry(5).ok());  // cached: at once
  EXPECT_EQ(m.viewedHistoryEntry(), 5u);
  EXPECT_FALSE(m.historyViewPending());
  EXPECT_EQ(heightsHash(*m.terrain().heightmap), hashes[4]);
  EXPECT_EQ(m.history().revision(), rev);
  EXPECT_TRUE(m.terrainUpToDate());  // the document's own terrain is still the latest
  const std::uint64_t viewSerial = m.terrain().serial;
  m.stopViewingHistory();
  EXPECT_GT(m.terrain().serial, viewSerial);
  EXPECT_EQ(heightsHash(*m.terrain().heightmap), hashes[10]);

  // Not cached: evaluated on the worker, the document untouched.
  m.settings().historyCacheMiB = 0;
  m.applyHistorySettings();
  ASSERT_TRUE(m.viewHistoryEntry(2).ok());
  EXPECT_TRUE(m.historyViewPending());
  m.waitForTerrain();
  EXPECT_FALSE(m.historyViewPending());
  EXPECT_EQ(heightsHash(*m.terrain().heightmap), hashes[1]);
  EXPECT_EQ(m.history().revision(), rev);
  // An edit goes back to the document.
  ASSERT_TRUE(m.execute(cmd::setParam("fbm", "frequency", 7.0)).ok());
  m.waitForTerrain();
  EXPECT_EQ(m.viewedHistoryEntry(), 0u);
  EXPECT_TRUE(m.terrainUpToDate());
  EXPECT_EQ(m.terrain().revision, m.history().revision());
}

TEST(History, ReloadsAfterARestart) {
  const fs::path dir = freshDir("restart");
  const fs::path project = dir / "peaks.xml";
  std::vector<HistoryEntry> saved;
  std::vector<std::uint64_t> hashes;
  {
    EditorModel m(projectCodecFromIo(), {});
    m.newDocument(fbmDoc());
    m.waitForTerrain();
    ASSERT_TRUE(m.saveAs(project).ok());  // the untitled history moves beside the project
    hashes = tenEdits(m);
    saved = m.terrainHistory().entries();
    ASSERT_EQ(saved.size(), 11u);
    m.flushHistory();  // the editor calls it at the end of each frame
    m.waitForHistoryWrites();  // written on the history's writer thread
    EXPECT_TRUE(fs::exists(dir / "peaks.history" / "index.json"));
    EXPECT_TRUE(fs::exists(dir / "peaks.history" / "1.xml"));
    EXPECT_TRUE(fs::exists(dir / "peaks.history" / "11.thumb"));
  }
  EditorModel m(projectCodecFromIo(), {});
  ASSERT_TRUE(m.open(project).ok());
  EXPECT_FALSE(m.statusIsError()) << m.statusMessage();
  const auto& loaded = m.terrainHistory().entries();
  ASSERT_EQ(loaded.size(), saved.size());
  for (std::size_t i = 0; i < saved.size(); ++i) {
    EXPECT_EQ(loaded[i].id, saved[i].id);
    EXPECT_EQ(loaded[i].contentKey, saved[i].contentKey);
    EXPECT_EQ(loaded[i].unixMilliseconds, saved[i].unixMilliseconds);
    EXPECT_EQ(loaded[i].documentText, saved[i].documentText);
    EXPECT_EQ(loaded[i].thumbnail.grey, saved[i].thumbnail.grey);
    EXPECT_EQ(loaded[i].evalMilliseconds, saved[i].evalMilliseconds);
  }
  // The newest kHeightsKept entries' heights were saved: entry 7's come from the disk, no evaluation.
  int files = 0;
  for (const auto& f : fs::directory_iterator(dir / "peaks.history" / "heights")) files += f.path().extension() == ".orc";
  EXPECT_EQ(files, int(kHeightsKept));
  m.waitForTerrain();  // the project reopened at its saved state (entry 1's document)
  const std::uint64_t jobs = m.evalStatus().jobsStarted;
  ASSERT_TRUE(m.restoreHistoryEntry(7).ok());
  m.waitForTerrain();
  EXPECT_TRUE(m.terrain().fromCache);
  EXPECT_EQ(m.evalStatus().jobsStarted, jobs);
  EXPECT_EQ(heightsHash(*m.terrain().heightmap), hashes[6]);
  EXPECT_EQ(m.terrain().historyKey, saved[6].contentKey);
  EXPECT_EQ(m.terrain().contentKey, saved[6].contentKey);
  // Entry 2's were not kept (older than the newest 8): it evaluates again, to the same heights.
  ASSERT_TRUE(m.restoreHistoryEntry(2).ok());
  m.waitForTerrain();
  EXPECT_FALSE(m.terrain().fromCache);
  EXPECT_EQ(heightsHash(*m.terrain().heightmap), hashes[1]);
  // New entries continue the ids: 12 the reopened project's terrain (entry 1's), 13 entry 7's, 14 entry 2's,
  // 15 an edit.
  ASSERT_TRUE(m.execute(cmd::setParam("fbm", "frequency", 6.0)).ok());
  m.waitForTerrain();
  ASSERT_EQ(m.terrainHistory().entries().size(), 15u);
  EXPECT_EQ(m.terrainHistory().find(12)->contentKey, saved[0].contentKey);
  EXPECT_EQ(m.terrainHistory().find(13)->contentKey, saved[6].contentKey);
  EXPECT_EQ(m.terrainHistory().find(14)->contentKey, saved[1].contentKey);
  EXPECT_EQ(m.terrainHistory().newest()->id, 15u);
  m.waitForHistoryWrites();  // the heights files are written on a thread of their own
  fs::remove_all(dir);
}

TEST(History, TheCapsEvictTheOldest) {
  const fs::path dir = freshDir("caps");
  EditorModel m(projectCodecFromIo(), {});
  m.settings().historyMaxEntries = 3;
  m.applyHistorySettings();
  m.newDocument(fbmDoc());
  ASSERT_TRUE(m.saveAs(dir / "c.xml").ok());
  m.waitForTerrain();
  tenEdits(m);
  m.flushHistory();
  m.waitForHistoryWrites();  // the files are written on the history's writer thread
  const auto& e = m.terrainHistory().entries();
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0].id, 9u);
  EXPECT_EQ(e[2].id, 11u);
  EXPECT_FALSE(fs::exists(dir / "c.history" / "8.xml"));
  EXPECT_FALSE(fs::exists(dir / "c.history" / "1.thumb"));
  EXPECT_TRUE(fs::exists(dir / "c.history" / "9.xml"));

  // Bytes: a cap of two entries' worth keeps the newest two.
  TerrainHistory h;
  HistoryEntry big;
  big.documentText = std::string(1000, 'x');
  big.thumbnail.width = big.thumbnail.height = 8;
  big.thumbnail.grey.assign(64, 7);
  HistoryLimits limits;
  limits.maxDiskBytes = 2 * (1000 + 8 + 16 + 64);
  h.setLimits(limits);
  for (std::uint64_t k = 1; k <= 4; ++k) {
    big.contentKey = k;
    ASSERT_NE(h.record(big), nullptr);
  }
  ASSERT_EQ(h.entries().size(), 2u);
  EXPECT_EQ(h.entries()[0].id, 3u);
  EXPECT_EQ(h.diskBytes(), limits.maxDiskBytes);
  big.contentKey = 4;
  EXPECT_EQ(h.record(big), nullptr);  // the newest's key again

  // The result cache: least recently used out first, by bytes.
  ResultCache cache(3 * 65 * 65 * sizeof(float));
  const auto item = [](std::uint64_t key) {
    ResultCache::Item i;
    i.key = key;
    i.heightmap = std::make_shared<Heightmap>(65, 65);
    return i;
  };
  for (std::uint64_t k = 1; k <= 3; ++k) cache.put(item(k));
  ASSERT_NE(cache.find(1), nullptr);  // 1 is now the most recently used
  cache.put(item(4));
  EXPECT_EQ(cache.size(), 3u);
  EXPECT_FALSE(cache.contains(2));
  EXPECT_TRUE(cache.contains(1));
  EXPECT_EQ(cache.bytes(), 3u * 65 * 65 * sizeof(float));
  m.waitForHistoryWrites();  // the heights files are written on a thread of their own
  fs::remove_all(dir);
}

TEST(History, ADamagedFolderIsSetAsideWithOneWarningAndTheProjectOpens) {
  const fs::path dir = freshDir("damaged");
  {
    EditorModel m(projectCodecFromIo(), {});
    m.newDocument(fbmDoc());
    ASSERT_TRUE(m.saveAs(dir / "d.xml").ok());
    m.waitForTerrain();
    ASSERT_EQ(m.terrainHistory().entries().size(), 1u);
  }
  {
    std::ofstream(dir / "d.history" / "index.json") << "{\"format\":\"orogen-history\",\"version\":1,\"next_id\":";
  }
  EditorModel m(projectCodecFromIo(), {});
  ASSERT_TRUE(m.open(dir / "d.xml").ok());
  EXPECT_TRUE(m.statusIsError());
  EXPECT_NE(m.statusMessage().find("could not be read"), std::string::npos) << m.statusMessage();
  EXPECT_EQ(m.statusMessage().find('\n'), std::string::npos);
  EXPECT_TRUE(m.terrainHistory().entries().empty());
  int aside = 0;
  for (const auto& f : fs::directory_iterator(dir))
    if (f.path().filename().string().starts_with("d.history.damaged-")) {
      ++aside;
      EXPECT_TRUE(fs::exists(f.path() / "1.xml"));  // kept, not deleted
    }
  EXPECT_EQ(aside, 1);
  EXPECT_FALSE(fs::exists(dir / "d.history"));
  // The project works and starts a new history in its place.
  m.waitForTerrain();
  EXPECT_TRUE(m.terrainUpToDate());
  EXPECT_EQ(m.terrainHistory().entries().size(), 1u);
  m.flushHistory();
  m.waitForHistoryWrites();
  EXPECT_TRUE(fs::exists(dir / "d.history" / "index.json"));

  // A missing entry file is damage too.
  fs::remove(dir / "d.history" / "1.thumb");
  EditorModel m2(projectCodecFromIo(), {});
  ASSERT_TRUE(m2.open(dir / "d.xml").ok());
  EXPECT_NE(m2.statusMessage().find("1.thumb"), std::string::npos) << m2.statusMessage();
  EXPECT_TRUE(m2.terrainHistory().entries().empty());
  m2.waitForHistoryWrites();  // the heights files are written on a thread of their own
  fs::remove_all(dir);
}

TEST(History, ExportOfAnEntryWritesItsHeightmap) {
  const fs::path dir = freshDir("export");
  EditorModel m(projectCodecFromIo(), {});
  m.newDocument(fbmDoc());
  m.waitForTerrain();
  tenEdits(m);
  m.settings().historyCacheMiB = 0;  // entry 2 must be evaluated first
  m.applyHistorySettings();
  ASSERT_TRUE(m.exportHistoryEntry(2, dir / "e2.r16", {}).ok());
  m.waitForTerrain();
  m.waitForExport();
  auto st = m.takeExportResult();
  ASSERT_TRUE(st && *st) << (st ? st->error().describe() : "no export");
  EXPECT_EQ(fs::file_size(dir / "e2.r16"), 65u * 65u * 2u);
  m.waitForHistoryWrites();  // the heights files are written on a thread of their own
  fs::remove_all(dir);
}

// ---- The UI thread does not wait (issue 26 item 10). Each worker is held at a gate (test_gate.hpp) while the
// test checks that the UI-thread call returned; the old code did the work in that call (or waited for it).

using testing::Gate;

std::shared_ptr<Heightmap> rampMap(int side, float k) {
  auto h = std::make_shared<Heightmap>(side, side, TerrainSettings{}.extent(), 0.0f);
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) h->at(x, y) = k * float(x + y) / float(2 * side);
  return h;
}

HistoryEntry entryWithHeights(std::uint64_t key, float k) {
  HistoryEntry e;
  e.contentKey = key;
  e.width = e.height = 33;
  e.documentText = "<orogen/>";
  e.thumbnail = makeThumbnail(*rampMap(33, k), kHistoryThumbnailSize);
  e.heights = rampMap(33, k);
  e.heightStats.min = 0.0f;
  e.heightStats.max = k;
  return e;
}

// flush() (each frame's autosave) hands the heights to the writer and returns while the previous write is
// still running; what comes meanwhile is written after it (coalesced), and the destructor's wait writes all.
TEST(HistoryWrites, FlushDoesNotWaitForThePreviousHeightsWrite) {
  const fs::path dir = freshDir("flushwait");
  Gate gate;
  {
    TerrainHistory h;
    h.setDeferredWrites(true);
    ASSERT_FALSE(h.load(dir / "p.history").has_value());
    h.setWriterHookForTesting([&gate] { gate.pass(); });
    ASSERT_TRUE(h.record(entryWithHeights(0x11, 1.0f)));
    ASSERT_TRUE(h.flush().ok());  // starts the writer: it waits at the gate
    gate.waitEntered();
    ASSERT_TRUE(h.record(entryWithHeights(0x22, 0.5f)));
    ASSERT_TRUE(h.record(entryWithHeights(0x33, 0.25f)));
    ASSERT_TRUE(h.flush().ok());
    EXPECT_EQ(gate.finished, 0) << "flush() waited for the previous heights write";
    EXPECT_TRUE(h.writing());
    EXPECT_FALSE(fs::exists(dir / "p.history" / "3.xml"));  // the entries' files too wait for the writer
    EXPECT_TRUE(h.flush().ok());  // another frame: still nothing waits
    EXPECT_EQ(gate.finished, 0);
    EXPECT_EQ(gate.enteredCount(), 1);  // one writer at a time
    gate.release();
    h.waitForWrites();
    EXPECT_FALSE(h.writing());
    EXPECT_EQ(gate.enteredCount(), 2);  // the queued two in one more batch
    EXPECT_TRUE(fs::exists(dir / "p.history" / "3.xml"));
    for (std::uint64_t key : {0x11, 0x22, 0x33}) {
      auto r = h.readHeights(key);
      ASSERT_TRUE(r.ok());
      ASSERT_TRUE(r->has_value()) << key;
      EXPECT_EQ((*r)->heightmap.width(), 33);
    }
  }
  fs::remove_all(dir);
}

// A project whose history has heights on disk only (a restart): reopened with the read held at a gate.
struct SavedHistory {
  fs::path dir, project;
  std::vector<std::uint64_t> hashes, keys;
};

SavedHistory saveTenEdits(const std::string& name) {
  SavedHistory s;
  s.dir = freshDir(name);
  s.project = s.dir / "peaks.xml";
  EditorModel m(projectCodecFromIo(), {});
  m.newDocument(fbmDoc());
  m.waitForTerrain();
  EXPECT_TRUE(m.saveAs(s.project).ok());
  s.hashes = tenEdits(m);
  for (const HistoryEntry& e : m.terrainHistory().entries()) s.keys.push_back(e.contentKey);
  m.flushHistory();
  m.waitForHistoryWrites();
  return s;
}

// Viewing an entry whose heights are only on disk: viewHistoryEntry() and update() return while the read (and
// its checksum) is held on the worker; the banner says loading; the terrain comes once the read is done,
// without an evaluation. The old code read the 64 MiB file (at 4097²) inside viewHistoryEntry().
TEST(HistoryWrites, ViewingReadsTheSavedHeightsOnAWorker) {
  const SavedHistory saved = saveTenEdits("viewread");
  Gate gate;
  EditorModel::Options o;
  o.heightsReadHook = [&gate] { gate.pass(); };
  EditorModel m(projectCodecFromIo(), o);
  ASSERT_TRUE(m.open(saved.project).ok());
  m.waitForTerrain();  // entry 1's document (the saved project); not on disk: evaluated
  const std::uint64_t jobs = m.evalStatus().jobsStarted;
  const std::uint64_t serial = m.terrain().serial;
  ASSERT_TRUE(m.viewHistoryEntry(7).ok());
  EXPECT_EQ(gate.finished, 0) << "viewHistoryEntry() read the heights on the UI thread";
  EXPECT_EQ(m.viewedHistoryEntry(), 7u);
  EXPECT_TRUE(m.historyLoading());
  EXPECT_TRUE(m.historyViewPending());
  gate.waitEntered();
  (void)m.update();  // a frame meanwhile: returns, shows the document's terrain still
  EXPECT_EQ(gate.finished, 0);
  EXPECT_EQ(m.terrain().serial, serial);
  gate.release();
  m.waitForTerrain();
  EXPECT_FALSE(m.historyLoading());
  EXPECT_EQ(m.viewedHistoryEntry(), 7u);
  EXPECT_TRUE(m.terrain().fromCache);
  EXPECT_EQ(heightsHash(*m.terrain().heightmap), saved.hashes[6]);
  EXPECT_EQ(m.evalStatus().jobsStarted, jobs);  // from the disk, no evaluation
  fs::remove_all(saved.dir);
}

// Restoring such an entry (a new document revision whose terrain is on disk): the same, through update().
TEST(HistoryWrites, RestoringReadsTheSavedHeightsOnAWorker) {
  const SavedHistory saved = saveTenEdits("restoreread");
  Gate gate;
  EditorModel::Options o;
  o.heightsReadHook = [&gate] { gate.pass(); };
  EditorModel m(projectCodecFromIo(), o);
  ASSERT_TRUE(m.open(saved.project).ok());
  m.waitForTerrain();
  const std::uint64_t jobs = m.evalStatus().jobsStarted;
  ASSERT_TRUE(m.restoreHistoryEntry(8).ok());
  (void)m.update();  // the frame after the restore: starts the read, returns
  EXPECT_EQ(gate.finished, 0) << "update() read the heights on the UI thread";
  EXPECT_TRUE(m.heightsReadPending());
  EXPECT_FALSE(m.terrainUpToDate());
  (void)m.update();
  EXPECT_EQ(gate.finished, 0);
  gate.release();
  m.waitForTerrain();
  EXPECT_TRUE(m.terrainUpToDate());
  EXPECT_TRUE(m.terrain().fromCache);
  EXPECT_EQ(m.evalStatus().jobsStarted, jobs);
  EXPECT_EQ(heightsHash(*m.terrain().heightmap), saved.hashes[7]);
  EXPECT_EQ(m.terrain().historyKey, saved.keys[7]);
  // A damaged file: read on the worker too, then evaluated to the same heights, with one warning.
  {
    std::fstream f(saved.dir / "peaks.history" / "heights" / io::resultCacheFile({}, saved.keys[6]).filename(),
                   std::ios::in | std::ios::out | std::ios::binary);
    ASSERT_TRUE(f.good());
    f.seekp(200);
    f.put('\x5a');
  }
  ASSERT_TRUE(m.restoreHistoryEntry(7).ok());
  m.waitForTerrain();
  EXPECT_TRUE(m.terrainUpToDate()) << m.statusMessage() << " rev " << m.terrain().revision << " " << m.history().revision();
  EXPECT_FALSE(m.terrain().fromCache);
  EXPECT_EQ(heightsHash(*m.terrain().heightmap), saved.hashes[6]);
  EXPECT_GT(m.evalStatus().jobsStarted, jobs);
  fs::remove_all(saved.dir);
}

// autosave(), called at the end of every frame, neither waits for the history's heights writer nor writes the
// recovery file itself: both run on their own threads; while one write runs the newest text waits (coalesced).
TEST(HistoryWrites, AutosaveNeverWaitsForAWrite) {
  const fs::path dir = freshDir("autosave");
  Gate heights, recovery;
  EditorModel::Options o;
  o.configDir = dir / "config";
  o.autosaveQuiet = std::chrono::milliseconds(1000);
  o.historyWriteHook = [&heights] { heights.pass(); };
  o.recoveryWriteHook = [&recovery] { recovery.pass(); };
  {
    EditorModel m(projectCodecFromIo(), o);
    m.newDocument(fbmDoc());
    ASSERT_TRUE(m.saveAs(dir / "p.xml").ok());  // removes the recovery file: on the writer, held at the gate
    recovery.waitEntered();
    m.waitForTerrain();
    (void)m.autosave();  // writes entry 1's files, hands its heights to the writer
    heights.waitEntered();
    for (int i = 1; i <= 2; ++i) {
      ASSERT_TRUE(m.execute(cmd::setParam("fbm", "frequency", 1.0 + i)).ok());
      m.waitForTerrain();
      const auto now = EvalClock::now();
      (void)m.autosave(now);  // the timer takes note of the change
      EXPECT_TRUE(m.autosave(now + std::chrono::seconds(30 * i)));
      EXPECT_EQ(heights.finished, 0) << "autosave() waited for the heights write";
      EXPECT_EQ(recovery.finished, 0) << "autosave() wrote the recovery file on the UI thread";
    }
    EXPECT_EQ(recovery.enteredCount(), 1);  // the two texts wait for the running removal; the second replaced the first
    heights.release();
    recovery.release();
    m.waitForRecoveryWrites();
    m.waitForHistoryWrites();
    EXPECT_EQ(recovery.enteredCount(), 2);
    RecoveryFile r(o.configDir);
    auto text = r.read();
    ASSERT_TRUE(text.ok()) << text.error().describe();
    EXPECT_NE(text->text.find("key=\"frequency\" value=\"3\""), std::string::npos) << text->text;  // the newest
    for (const HistoryEntry& e : m.terrainHistory().entries()) {
      auto h = m.terrainHistory().heightsFolder();
      EXPECT_TRUE(fs::exists(io::resultCacheFile(h, e.contentKey))) << e.id;
    }
    m.shutdown();
  }
  fs::remove_all(dir);
}

// The history entry's thumbnail is the one the worker made (the output node's, shared, not made again on the
// UI thread); with the output node disabled the worker makes one of the final terrain; a terrain from the
// cache takes its entry's.
TEST(HistoryWrites, TheEntryThumbnailComesFromTheWorker) {
  EditorModel m(projectCodecFromIo(), {});
  m.newDocument(fbmDoc());
  m.waitForTerrain();
  ASSERT_TRUE(m.terrain().thumbnail);
  EXPECT_EQ(m.terrain().thumbnail.get(), m.terrain().thumbnails.at("fbm").get());  // the same object
  EXPECT_EQ(m.terrainHistory().newest()->thumbnail, *m.terrain().thumbnail);
  EXPECT_EQ(*m.terrain().thumbnail, makeThumbnail(*m.terrain().heightmap, kHistoryThumbnailSize));
  ASSERT_TRUE(m.addNode("terrace").ok());
  ASSERT_TRUE(m.execute(cmd::setEnabled(m.document().nodes.back().id, false)).ok());
  ASSERT_TRUE(m.execute(cmd::setParam("fbm", "frequency", 2.0)).ok());
  m.waitForTerrain();
  ASSERT_TRUE(m.terrain().thumbnail);
  EXPECT_EQ(m.terrain().thumbnails.count(m.document().nodes.back().id), 0u);  // the disabled node made none
  EXPECT_EQ(*m.terrain().thumbnail, makeThumbnail(*m.terrain().heightmap, kHistoryThumbnailSize));
  EXPECT_EQ(m.terrainHistory().newest()->thumbnail, *m.terrain().thumbnail);
  const std::uint64_t firstKey = m.terrainHistory().entries().front().contentKey;
  ASSERT_TRUE(m.restoreHistoryEntry(1).ok());
  m.waitForTerrain();
  ASSERT_TRUE(m.terrain().fromCache);
  EXPECT_EQ(m.terrain().historyKey, firstKey);
  EXPECT_EQ(m.terrainHistory().newest()->thumbnail, m.terrainHistory().entries().front().thumbnail);
}

}  // namespace
}  // namespace orogen::ui
