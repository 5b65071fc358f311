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

#include "core/hash.hpp"
#include "ui/edit_commands.hpp"
#include "ui/editor_model.hpp"
#include "ui/project_codec.hpp"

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

}  // namespace
}  // namespace orogen::ui
