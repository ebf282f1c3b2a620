#pragma once
// The fine-tune panel, a window of the app: fine-tunes the model in use (FineTune.h) on a folder
// of takes on a FineTuneJob worker. While it trains: a live plot of the training loss, the step,
// the ETA and Cancel (the model at that step is still exported; Resume continues it). Afterwards:
// the before/after table and "Generate with this model", which switches the app's model.
#include <filesystem>
#include <optional>
#include <string>

#include "engine/train/FineTuneJob.h"
#include "ui/Notifications.h"

namespace momask::ui {

class FineTunePanel {
public:
    // modelsFolder: where new models are proposed (a numbered "finetune-N" below it).
    FineTunePanel(Notifications& notifications, std::filesystem::path modelsFolder);

    // Draws the window while `visible`. `baseModel`: the model in use; `takes`: a folder to propose
    // (the annotation panel's). Returns a model directory to switch to when the user asks.
    std::optional<std::filesystem::path> draw(bool* visible, const std::filesystem::path& baseModel, const std::string& takes);

    // What the Start (resume = false) and Resume buttons do; false with a notification when refused.
    bool start(const std::filesystem::path& baseModel, bool resume);
    train::FineTuneJob& job() { return job_; }
    bool running() const { return job_.state() == train::FineTuneState::Running; }
    const std::optional<train::FineTuneReport>& report() const { return report_; }

    char data[1024] = {}, out[1024] = {}, replay[1024] = {}, evaluator[1024] = {};
    // Start with the defaults of `momask finetune` (FineTuneRequest).
    int steps = static_cast<int>(train::FineTuneRequest{}.steps);
    float minutes = static_cast<float>(train::FineTuneRequest{}.minutes);
    float replayShare = static_cast<float>(train::FineTuneRequest{}.replayShare);

private:
    void poll();
    void drawProgress();
    void drawReport();

    Notifications& notifications_;
    std::filesystem::path modelsFolder_;
    train::FineTuneJob job_;
    train::FineTuneState seen_ = train::FineTuneState::Idle;
    std::optional<train::FineTuneReport> report_;
};

}  // namespace momask::ui
