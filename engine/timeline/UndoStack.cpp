#include "engine/timeline/UndoStack.h"

#include "engine/util/Error.h"

namespace momask::timeline {

UndoStack::UndoStack(Timeline initial, int depthLimit) : depthLimit_(depthLimit) {
    if (depthLimit < 1) throw Error("undo stack: the depth limit must be at least 1, got " + std::to_string(depthLimit));
    reset(std::move(initial));
}

void UndoStack::reset(Timeline timeline) {
    entries_.clear();
    entries_.push_back({std::move(timeline), "", nextId_++});
    position_ = 0;
    savedId_ = entries_[0].id;
}

const Timeline& UndoStack::apply(const std::string& label, const std::function<void(Timeline&)>& edit) {
    Timeline next = current();
    edit(next);
    return push(label, std::move(next));
}

const Timeline& UndoStack::push(const std::string& label, Timeline next) {
    entries_.erase(entries_.begin() + static_cast<std::ptrdiff_t>(position_) + 1, entries_.end());
    entries_.push_back({std::move(next), label, nextId_++});
    ++position_;
    while (static_cast<int>(entries_.size()) - 1 > depthLimit_) {
        entries_.pop_front();
        --position_;
    }
    return current();
}

std::string UndoStack::undoLabel() const { return canUndo() ? entries_[position_].label : std::string(); }
std::string UndoStack::redoLabel() const { return canRedo() ? entries_[position_ + 1].label : std::string(); }

const Timeline& UndoStack::undo() {
    if (!canUndo()) throw Error("undo: nothing to undo");
    --position_;
    return current();
}

const Timeline& UndoStack::redo() {
    if (!canRedo()) throw Error("redo: nothing to redo");
    ++position_;
    return current();
}

}  // namespace momask::timeline
