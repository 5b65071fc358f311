#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cassert>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <random>

namespace orogen::io {
namespace fs = std::filesystem;

namespace {

std::atomic<bool> gFailForTesting{false};
std::atomic<WriteBatch*> gOpenBatch{nullptr};

fs::path temporaryPathFor(const fs::path& path) {
  std::random_device rd;
  const auto tag = std::to_string(rd()) + std::to_string(::getpid());
  fs::path tmp = path;
  tmp += ".tmp-" + tag;
  return tmp;
}

Status syncFile(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return Error(std::string("cannot reopen to flush: ") + std::strerror(errno)).inFile(path.string());
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) return Error(std::string("cannot flush to disk: ") + std::strerror(errno)).inFile(path.string());
  return {};
}

Status replaceWith(const fs::path& path, const fs::path& tmp, const AtomicWriteOptions& options);

Status finish(const fs::path& path, const fs::path& tmp, const AtomicWriteOptions& options) {
  std::error_code ec;
  if (auto st = syncFile(tmp); !st) {
    fs::remove(tmp, ec);
    return st;
  }
  if (gFailForTesting.load()) {
    fs::remove(tmp, ec);
    return Error("simulated failure before rename").inFile(path.string());
  }
  if (WriteBatch* batch = gOpenBatch.load(); batch && !options.outsideBatch) {
    batch->stage({path, tmp, options});
    return {};
  }
  return replaceWith(path, tmp, options);
}

}  // namespace

WriteBatch::WriteBatch() {
  WriteBatch* none = nullptr;
  [[maybe_unused]] const bool first = gOpenBatch.compare_exchange_strong(none, this);
  assert(first && "one WriteBatch at a time");
}

WriteBatch::~WriteBatch() {
  WriteBatch* self = this;
  gOpenBatch.compare_exchange_strong(self, nullptr);
  if (done_) return;
  std::error_code ec;
  for (const Staged& s : staged_) fs::remove(s.tmp, ec);
}

void WriteBatch::stage(Staged s) {
  std::lock_guard lock(mutex_);
  staged_.push_back(std::move(s));
}

std::vector<fs::path> WriteBatch::targets() const {
  std::lock_guard lock(mutex_);
  std::vector<fs::path> t;
  for (const Staged& s : staged_) t.push_back(s.target);
  return t;
}

Status WriteBatch::commit() {
  WriteBatch* self = this;
  gOpenBatch.compare_exchange_strong(self, nullptr);  // later writes go straight to their files
  std::lock_guard lock(mutex_);
  done_ = true;
  // Each target that exists keeps its previous file as a hard link until every rename has succeeded.
  struct Landed {
    fs::path target, previous;  // previous: empty when the target was new
  };
  std::vector<Landed> landed;
  std::error_code ec;
  const auto undo = [&] {
    std::error_code ignored;
    for (auto it = landed.rbegin(); it != landed.rend(); ++it) {
      if (it->previous.empty()) fs::remove(it->target, ignored);
      else fs::rename(it->previous, it->target, ignored);
    }
  };
  for (std::size_t i = 0; i < staged_.size(); ++i) {
    const Staged& s = staged_[i];
    Landed l{s.target, {}};
    if (fs::is_regular_file(s.target, ec)) {
      fs::path previous = temporaryPathFor(s.target);
      previous += ".prev";
      if (::link(s.target.c_str(), previous.c_str()) == 0) l.previous = previous;
    }
    Status st = replaceWith(s.target, s.tmp, s.options);
    if (!st) {
      std::error_code ignored;
      if (!l.previous.empty()) fs::remove(l.previous, ignored);
      undo();
      for (std::size_t j = i + 1; j < staged_.size(); ++j) fs::remove(staged_[j].tmp, ignored);
      return st;
    }
    landed.push_back(std::move(l));
  }
  for (const Landed& l : landed)
    if (!l.previous.empty()) fs::remove(l.previous, ec);
  return {};
}

namespace {

Status replaceWith(const fs::path& path, const fs::path& tmp, const AtomicWriteOptions& options) {
  std::error_code ec;
  if (options.keepBackup && fs::exists(path, ec)) {
    fs::path bak = path;
    bak += ".bak";
    fs::copy_file(path, bak, fs::copy_options::overwrite_existing, ec);
    if (ec) {
      fs::remove(tmp, ec);
      return Error("cannot keep a backup as " + bak.string() + ": " + ec.message()).inFile(path.string());
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    return Error("cannot replace the file: " + ec.message()).inFile(path.string());
  }
  return {};
}

}  // namespace

void setAtomicWriteFailureForTesting(bool fail) { gFailForTesting.store(fail); }

Status writePathAtomically(const fs::path& path, const std::function<Status(const fs::path&)>& write,
                           const AtomicWriteOptions& options) {
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    return Error("cannot write: folder " + dir.string() + " does not exist").inFile(path.string());
  const fs::path tmp = temporaryPathFor(path);
  Status st = write(tmp);
  if (!st) {
    fs::remove(tmp, ec);
    const Error& e = st.error();
    if (e.context().file == tmp.string()) {
      // The writer named the file it was given: the user knows the target, never the temporary name.
      Error named(e.message(), e.kind());
      named.inFile(path.string(), e.context().line).inNode(e.context().node).forParameter(e.context().parameter);
      return named;
    }
    st.error().inFile(path.string());
    return st;
  }
  if (!fs::exists(tmp, ec)) return Error("the writer produced no file").inFile(path.string());
  return finish(path, tmp, options);
}

Status writeFileAtomically(const fs::path& path, const std::function<Status(std::ostream&)>& write,
                           const AtomicWriteOptions& options) {
  return writePathAtomically(
      path,
      [&](const fs::path& tmp) -> Status {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) return Error(std::string("cannot create file: ") + std::strerror(errno)).inFile(path.string());
        OROGEN_TRY(write(out));
        out.flush();
        if (!out) return Error("write failed (disk full?)").inFile(path.string());
        return {};
      },
      options);
}

}  // namespace orogen::io
