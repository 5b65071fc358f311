// Undoable edits of a Document.
//
// Every change the editor makes to the document is an EditCommand: a description for the Edit menu, an
// optional merge key, and a function that edits a copy of the document. The stack keeps the document before
// and after each step (mementos: documents are small plain data), so undo and redo are exact whatever the
// command did. Consecutive commands with the same non-empty merge key collapse into one step until
// closeMerge() is called: a slider drag sends one command per frame and ends up as one undo step.
//
// Threads: single-threaded (the UI thread); workers get copies of document().
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/document.hpp"
#include "core/error.hpp"

namespace orogen::ui {

struct EditCommand {
  std::string description;  // "Set fBm: Octaves", shown as "Undo Set fBm: Octaves"
  std::string mergeKey;     // non-empty: merges with the previous step if it has the same key and is open
  std::function<Status(Document&)> apply;  // edits the document; an error leaves the document unchanged
};

class CommandStack {
 public:
  explicit CommandStack(Document initial = {}, std::size_t limit = 1000);

  const Document& document() const { return current_; }

  // Applies the command to a copy; on success the copy becomes the document and a step is recorded (or
  // merged). A command that changes nothing records nothing. Clears the redo steps.
  Status execute(const EditCommand& command);
  // Ends the current merge window: the next command starts a new undo step (call when a drag ends).
  void closeMerge() { mergeOpen_ = false; }

  bool canUndo() const { return position_ > 0; }
  bool canRedo() const { return position_ < steps_.size(); }
  bool undo();
  bool redo();
  // "" when there is nothing to undo / redo.
  std::string undoDescription() const;
  std::string redoDescription() const;
  std::size_t undoCount() const { return position_; }
  std::size_t redoCount() const { return steps_.size() - position_; }

  // Replaces the document and forgets the history (New, Open, restore from recovery). The new document is
  // "saved" unless markClean is false (a recovered document has unsaved changes).
  void reset(Document document, bool markClean = true);

  // Revision: changes whenever the document changes (edit, merge, undo, redo, reset). Equal revisions mean
  // equal documents; a caller polls it to know when to re-evaluate or autosave.
  std::uint64_t revision() const { return revision_; }
  // Dirty: the document differs from the last markSaved() state (undoing back to it makes it clean again).
  bool dirty() const { return stateId() != savedStateId_; }
  void markSaved() { savedStateId_ = stateId(); mergeOpen_ = false; }

 private:
  struct Step {
    std::string description;
    std::string mergeKey;
    Document before;
    Document after;
    std::uint64_t stateId;  // identifies the state "after"
  };
  std::uint64_t stateId() const { return position_ == 0 ? baseStateId_ : steps_[position_ - 1].stateId; }

  Document current_;
  std::vector<Step> steps_;
  std::size_t position_ = 0;  // steps_[0, position_) are applied
  std::size_t limit_;
  bool mergeOpen_ = false;
  std::uint64_t nextStateId_ = 1;
  std::uint64_t baseStateId_ = 0;   // state id when no step is applied
  std::uint64_t savedStateId_ = 0;  // state id at the last save (~0 = never matches)
  std::uint64_t revision_ = 0;
};

}  // namespace orogen::ui
