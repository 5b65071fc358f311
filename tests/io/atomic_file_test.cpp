#include "io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace orogen::io {
namespace {
namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct AtomicFile : ::testing::Test {
  fs::path dir;
  void SetUp() override {
    dir = fs::temp_directory_path() / ("orogen-atomic-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override {
    setAtomicWriteFailureForTesting(false);
    fs::remove_all(dir);
  }
  std::size_t fileCount() const {
    return std::size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
  }
};

Status writeText(const fs::path& p, const std::string& text, AtomicWriteOptions o = {}) {
  return writeFileAtomically(
      p,
      [&](std::ostream& out) -> Status {
        out << text;
        return {};
      },
      o);
}

TEST_F(AtomicFile, WritesAndReplaces) {
  const auto p = dir / "a.txt";
  ASSERT_TRUE(writeText(p, "one"));
  EXPECT_EQ(slurp(p), "one");
  ASSERT_TRUE(writeText(p, "two", {.keepBackup = true}));
  EXPECT_EQ(slurp(p), "two");
  EXPECT_EQ(slurp(dir / "a.txt.bak"), "one");
  EXPECT_EQ(fileCount(), 2u) << "no temporary files left behind";
}

TEST_F(AtomicFile, FailureBeforeRenameKeepsOldFile) {
  const auto p = dir / "a.txt";
  ASSERT_TRUE(writeText(p, "precious"));
  setAtomicWriteFailureForTesting(true);
  auto st = writeText(p, "half-written");
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().context().file, p.string());
  EXPECT_EQ(slurp(p), "precious");
  EXPECT_EQ(fileCount(), 1u);
}

TEST_F(AtomicFile, WriterErrorKeepsOldFile) {
  const auto p = dir / "a.txt";
  ASSERT_TRUE(writeText(p, "precious"));
  auto st = writeFileAtomically(p, [](std::ostream& out) -> Status {
    out << "partial";
    return Error("encoder failed");
  });
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().describe(), p.string() + ": encoder failed");
  EXPECT_EQ(slurp(p), "precious");
  EXPECT_EQ(fileCount(), 1u);
}

TEST_F(AtomicFile, WriterErrorsNameTheTargetNotTheTemporaryFile) {
  const auto p = dir / "a.png";
  fs::path given;
  auto st = writePathAtomically(p, [&](const fs::path& tmp) -> Status {
    given = tmp;
    std::ofstream(tmp) << "partial";
    return Error("cannot create file: File name too long").inFile(tmp.string());  // as the PNG writer does
  });
  ASSERT_FALSE(st);
  EXPECT_NE(given, p) << "the writer gets a temporary path beside the target";
  EXPECT_EQ(given.parent_path(), p.parent_path());
  EXPECT_EQ(st.error().describe(), p.string() + ": cannot create file: File name too long");
  EXPECT_EQ(fileCount(), 0u) << "the temporary file is removed";
}

TEST_F(AtomicFile, MissingFolderIsAClearError) {
  auto st = writeText(dir / "no" / "such" / "a.txt", "x");
  ASSERT_FALSE(st);
  EXPECT_NE(st.error().message().find("does not exist"), std::string::npos);
}

// issue 26 item 1: the files of one run land together, or none does.
TEST_F(AtomicFile, BatchLandsOnlyAtCommit) {
  ASSERT_TRUE(writeText(dir / "a.txt", "old a"));
  {
    WriteBatch batch;
    ASSERT_TRUE(writeText(dir / "a.txt", "new a"));
    ASSERT_TRUE(writeText(dir / "b.txt", "new b"));
    EXPECT_EQ(slurp(dir / "a.txt"), "old a") << "a staged write must not replace the file before commit()";
    EXPECT_FALSE(fs::exists(dir / "b.txt"));
    EXPECT_EQ(batch.targets().size(), 2u);
    ASSERT_TRUE(batch.commit());
  }
  EXPECT_EQ(slurp(dir / "a.txt"), "new a");
  EXPECT_EQ(slurp(dir / "b.txt"), "new b");
  EXPECT_EQ(fileCount(), 2u) << "no temporary or previous-version files left behind";
}

TEST_F(AtomicFile, BatchWithoutCommitKeepsEveryOldFile) {
  ASSERT_TRUE(writeText(dir / "a.txt", "precious"));
  {
    WriteBatch batch;
    ASSERT_TRUE(writeText(dir / "a.txt", "replacement"));
    ASSERT_TRUE(writeText(dir / "new.txt", "never lands"));
    // the run fails here: the batch goes out of scope uncommitted
  }
  EXPECT_EQ(slurp(dir / "a.txt"), "precious");
  EXPECT_FALSE(fs::exists(dir / "new.txt"));
  EXPECT_EQ(fileCount(), 1u) << "the staged temporary files are removed";
  // Writes after the batch go straight to their files again.
  ASSERT_TRUE(writeText(dir / "a.txt", "direct"));
  EXPECT_EQ(slurp(dir / "a.txt"), "direct");
}

TEST_F(AtomicFile, BatchRenameFailureRestoresTheFilesItReplaced) {
  ASSERT_TRUE(writeText(dir / "a.txt", "old a"));
  fs::create_directories(dir / "blocked.json" / "inside");  // a folder where a file must go: its rename fails
  WriteBatch batch;
  ASSERT_TRUE(writeText(dir / "a.txt", "new a"));
  ASSERT_TRUE(writeText(dir / "fresh.txt", "fresh"));
  ASSERT_TRUE(writeText(dir / "blocked.json", "sidecar"));
  auto st = batch.commit();
  ASSERT_FALSE(st);
  EXPECT_NE(st.error().message().find("cannot replace"), std::string::npos) << st.error().describe();
  EXPECT_EQ(st.error().context().file, (dir / "blocked.json").string());
  EXPECT_EQ(slurp(dir / "a.txt"), "old a") << "a file the batch had already replaced gets its old version back";
  EXPECT_FALSE(fs::exists(dir / "fresh.txt")) << "a new file of the failed batch is removed";
  EXPECT_TRUE(fs::is_directory(dir / "blocked.json" / "inside"));
  EXPECT_EQ(fileCount(), 2u) << "a.txt and the folder, nothing else";
}

}  // namespace
}  // namespace orogen::io
