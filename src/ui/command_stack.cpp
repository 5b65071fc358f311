#include "ui/command_stack.hpp"

#include <cassert>

namespace orogen::ui {

CommandStack::CommandStack(Document initial, std::size_t limit) : current_(std::move(initial)), limit_(limit) {
  assert(limit_ > 0 && "CommandStack: the undo limit must be at least 1");
}

Status CommandStack::execute(const EditCommand& command) {
  assert(command.apply && "EditCommand::apply must be set");
  Document next = current_;
  OROGEN_TRY(command.apply(next));
  if (next == current_) return {};
  OROGEN_TRY(next.validate());  // no command may leave a document the evaluator rejects

  const bool merge = mergeOpen_ && !command.mergeKey.empty() && position_ > 0 && position_ == steps_.size() &&
                     steps_.back().mergeKey == command.mergeKey;
  steps_.resize(position_);  // drop the redo steps
  if (merge) {
    Step& top = steps_.back();
    top.after = next;
    top.description = command.description;
    top.stateId = nextStateId_++;
    if (top.after == top.before) {  // dragged back to where it started: the step is a no-op
      steps_.pop_back();
      --position_;
    }
  } else {
    steps_.push_back({command.description, command.mergeKey, current_, next, nextStateId_++});
    ++position_;
    if (steps_.size() > limit_) {
      baseStateId_ = steps_.front().stateId;
      steps_.erase(steps_.begin());
      --position_;
    }
  }
  current_ = std::move(next);
  mergeOpen_ = !command.mergeKey.empty();
  ++revision_;
  return {};
}

bool CommandStack::undo() {
  if (!canUndo()) return false;
  --position_;
  current_ = steps_[position_].before;
  mergeOpen_ = false;
  ++revision_;
  return true;
}

bool CommandStack::redo() {
  if (!canRedo()) return false;
  current_ = steps_[position_].after;
  ++position_;
  mergeOpen_ = false;
  ++revision_;
  return true;
}

std::string CommandStack::undoDescription() const {
  return canUndo() ? steps_[position_ - 1].description : std::string();
}

std::string CommandStack::redoDescription() const {
  return canRedo() ? steps_[position_].description : std::string();
}

void CommandStack::reset(Document document, bool markClean) {
  current_ = std::move(document);
  steps_.clear();
  position_ = 0;
  mergeOpen_ = false;
  baseStateId_ = nextStateId_++;
  savedStateId_ = markClean ? baseStateId_ : ~std::uint64_t(0);
  ++revision_;
}

}  // namespace orogen::ui
