#pragma once
// Live masked-decoding progress (the paper's Fig. 5, drawn as it happens): for one motion of the
// batch, the completion ratio of every token scale after each step (fixed / valid tokens, y in
// [0, 1] over x = step 1..L), and a grid per scale where each token lights up in a colour of its
// code once it is fixed. Fed with the job's snapshots; draws into the current ImGui window.
#include <memory>
#include <vector>

#include "engine/generate/GenerationProgress.h"

namespace momask::ui {

class DecodingProgressPanel {
public:
    // Forgets the previous run.
    void reset();
    // Records a snapshot (the same or an older step is ignored).
    void update(const std::shared_ptr<const generate::GenerationProgress>& progress);
    // motion: which motion of the batch to show (clamped to the batch).
    void draw(int motion) const;

    bool empty() const { return history_.empty(); }
    // Steps recorded so far and the run's total L (0 before the first snapshot).
    int stepsSeen() const { return static_cast<int>(history_.size()); }
    int stepsTotal() const { return latest_ ? latest_->steps : 0; }

private:
    void drawCurves(int motion) const;
    void drawTokenGrid(int motion) const;

    std::shared_ptr<const generate::GenerationProgress> latest_;
    // [steps seen][batch][scales] fraction fixed after that step.
    std::vector<std::vector<std::vector<double>>> history_;
};

}  // namespace momask::ui
