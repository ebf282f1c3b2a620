#pragma once
// Undo/redo for every timeline edit: a stack of whole-Timeline snapshots. Cheap because clips share
// their motions (a snapshot copies clip records and shared pointers, never frames).
//
// Use: stack.apply("trim wave", [&](Timeline& t) { t.trim(1, 10, 80); }) copies the current timeline,
// runs the edit on the copy and pushes it only when the edit returns (an edit that throws changes
// nothing and the error propagates). push() does the same with a ready timeline. Any push drops the
// redo branch. At most `depthLimit` undo steps are kept (the oldest are forgotten).
// Saved state: markSaved() remembers the current snapshot; modified() is true whenever the current
// snapshot is another one (after an edit, or after undoing past the save).
#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "engine/timeline/Timeline.h"

namespace momask::timeline {

class UndoStack {
public:
    explicit UndoStack(Timeline initial = Timeline(), int depthLimit = 200);

    const Timeline& current() const { return entries_[position_].timeline; }
    // Pushes the edited copy; returns the new current timeline.
    const Timeline& apply(const std::string& label, const std::function<void(Timeline&)>& edit);
    const Timeline& push(const std::string& label, Timeline next);

    bool canUndo() const { return position_ > 0; }
    bool canRedo() const { return position_ + 1 < entries_.size(); }
    // Label of the edit that undo() / redo() would revert / repeat ("" when none).
    std::string undoLabel() const;
    std::string redoLabel() const;
    // Return the new current timeline; momask::Error when there is nothing to undo / redo.
    const Timeline& undo();
    const Timeline& redo();

    // Forgets all history (e.g. after opening a project); the new state counts as saved.
    void reset(Timeline timeline);
    int undoDepth() const { return static_cast<int>(position_); }
    int redoDepth() const { return static_cast<int>(entries_.size() - 1 - position_); }
    int depthLimit() const { return depthLimit_; }

    void markSaved() { savedId_ = entries_[position_].id; }
    bool modified() const { return entries_[position_].id != savedId_; }

private:
    struct Entry {
        Timeline timeline;
        std::string label;   // the edit that produced this state
        std::uint64_t id = 0;
    };
    std::deque<Entry> entries_;
    size_t position_ = 0;
    int depthLimit_ = 200;
    std::uint64_t nextId_ = 1, savedId_ = 0;
};

}  // namespace momask::timeline
