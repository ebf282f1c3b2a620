#include "ui/FineTunePanel.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <vector>

#include <imgui.h>
#include <malloc.h>

#include "engine/util/AssetPaths.h"
#include "ui/Tooltip.h"

namespace momask::ui {

namespace fs = std::filesystem;

namespace {

fs::path freshModelFolder(const fs::path& parent) {
    for (int n = 1;; ++n)
        if (fs::path candidate = parent / ("finetune-" + std::to_string(n)); !fs::exists(candidate)) return candidate;
}

void pathField(const char* label, const char* hint, char* buffer, size_t size) {
    ImGui::SetNextItemWidth(-ImGui::CalcTextSize("evaluator").x - ImGui::GetStyle().ItemInnerSpacing.x - 4);
    ImGui::InputTextWithHint(label, hint, buffer, size);
}

void scoreRow(const char* where, const train::ModelScores& s) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::Text("%s (%d clips)", where, s.clips);
    ImGui::TableNextColumn();
    ImGui::Text("%.4f", s.base.loss);
    ImGui::TableNextColumn();
    ImGui::Text("%.4f", s.tuned.loss);
    ImGui::TableNextColumn();
    ImGui::Text("%+.1f %%", 100.0 * (s.tuned.loss - s.base.loss) / s.base.loss);
}

}  // namespace

FineTunePanel::FineTunePanel(Notifications& notifications, fs::path modelsFolder)
    : notifications_(notifications), modelsFolder_(std::move(modelsFolder)) {
    std::snprintf(out, sizeof out, "%s", freshModelFolder(modelsFolder_).c_str());
    try {
        std::snprintf(evaluator, sizeof evaluator, "%s", findAsset("models/evaluator").c_str());
    } catch (const std::exception&) {
        // no shipped evaluator: generated motions are not scored unless the user names one
    }
}

bool FineTunePanel::start(const fs::path& baseModel, bool resume) {
    train::FineTuneRequest r;
    r.base = baseModel;
    r.data = data;
    r.out = out;
    r.replay = replay;
    r.evaluator = evaluator;
    r.replayShare = replayShare;
    r.steps = steps;
    r.minutes = minutes;
    r.resume = resume;
    if (r.data.empty() || r.out.empty()) {
        notifications_.push(Notifications::Kind::Error, "Fine-tune: choose the folder of takes and the new model's folder");
        return false;
    }
    if (!job_.start(std::move(r))) {
        notifications_.push(Notifications::Kind::Error, "A fine-tune is already running");
        return false;
    }
    report_.reset();
    // Not job_.state(): a fine-tune that fails at once (a missing base model) may already have ended,
    // and the next poll must still see that change (and say why).
    seen_ = train::FineTuneState::Running;
    return true;
}

void FineTunePanel::poll() {
    const train::FineTuneState state = job_.state();
    if (state == seen_) return;
    seen_ = state;
    // Training freed its batches and activations, but glibc keeps freed memory for reuse: without
    // handing it back the app stayed at 0.9-1.8 GB resident after a fine-tune of the default model
    // (docs/SOAK.md), with 120 MB in use.
    if (state == train::FineTuneState::Finished || state == train::FineTuneState::Failed) malloc_trim(0);
    if (state == train::FineTuneState::Finished) {
        report_ = job_.takeResult();
        if (report_)
            notifications_.push(Notifications::Kind::Info, "Fine-tune " + std::string(train::stopReasonName(report_->stage.result.reason)) +
                                                               ": " + report_->card.parent_path().string());
    } else if (state == train::FineTuneState::Failed) {
        notifications_.push(Notifications::Kind::Error, "Fine-tune failed: " + job_.error());
    }
}

void FineTunePanel::drawProgress() {
    const std::vector<train::TrainingProgress> history = job_.history();
    std::vector<float> losses;
    for (const train::TrainingProgress& p : history)
        if (std::isfinite(p.loss)) losses.push_back(static_cast<float>(p.loss));
    char overlay[64] = "waiting for the first steps";
    if (!history.empty()) {
        const train::TrainingProgress& last = history.back();
        std::snprintf(overlay, sizeof overlay, "loss %.3f  step %lld/%lld", last.loss, static_cast<long long>(last.step),
                      static_cast<long long>(last.totalSteps));
        ImGui::ProgressBar(last.totalSteps > 0 ? static_cast<float>(last.step) / static_cast<float>(last.totalSteps) : 0.0f,
                           ImVec2(-1, 0), std::isfinite(last.etaSeconds) ? ("ETA " + train::formatDuration(last.etaSeconds)).c_str() : "ETA -");
    }
    ImGui::PlotLines("##loss", losses.data(), static_cast<int>(losses.size()), 0, overlay, FLT_MAX, FLT_MAX, ImVec2(-1, 90));
}

void FineTunePanel::drawReport() {
    const train::FineTuneReport& r = *report_;
    ImGui::Text("%s at step %lld in %s", train::stopReasonName(r.stage.result.reason), static_cast<long long>(r.stage.result.step),
                train::formatDuration(r.stage.result.seconds).c_str());
    if (ImGui::BeginTable("scores", 4, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchProp)) {
        ImGui::TableSetupColumn("validation loss on");
        ImGui::TableSetupColumn("parent");
        ImGui::TableSetupColumn("fine-tuned");
        ImGui::TableSetupColumn("change");
        ImGui::TableHeadersRow();
        scoreRow("your held-out takes", r.local);
        if (r.baseTest) scoreRow("parent's test split", *r.baseTest);
        ImGui::EndTable();
    }
    if (!r.generated.is_null())
        for (const nlohmann::json& row : r.generated.at("rows"))
            ImGui::Text("generated, %s: matching %.3f, R@1 %.2f", row.at("name").get<std::string>().c_str(),
                        row.at("metrics").at("matching").at("mean").get<double>(), row.at("metrics").at("top1").at("mean").get<double>());
    ImGui::TextDisabled("%s", r.card.c_str());
}

std::optional<fs::path> FineTunePanel::draw(bool* visible, const fs::path& baseModel, const std::string& takes) {
    poll();
    if (!*visible) return std::nullopt;
    if (data[0] == '\0' && !takes.empty()) std::snprintf(data, sizeof data, "%s", takes.c_str());
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(viewport->WorkPos.x + viewport->WorkSize.x - 540, viewport->WorkPos.y + 300), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(520, 470), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Fine-tune", visible)) {
        ImGui::End();
        return std::nullopt;
    }
    const bool running = job_.state() == train::FineTuneState::Running;
    ImGui::TextWrapped("Teaches the model in use your takes: its transformer trains on them, mixed with its own data so that it "
                       "keeps what it knew. The result is a new model folder.");
    ImGui::TextDisabled("base: %s", baseModel.c_str());
    ImGui::BeginDisabled(running);
    pathField("takes", "folder of takes on the model skeleton", data, sizeof data);
    pathField("new model", "folder for the fine-tuned model", out, sizeof out);
    pathField("base data", "the base model's data (default: the folder it records)", replay, sizeof replay);
    pathField("evaluator", "to score generated motions (optional)", evaluator, sizeof evaluator);
    ImGui::SetNextItemWidth(120);
    ImGui::InputInt("steps", &steps, 50);
    tooltip("Training steps (batches) of the fine-tune; it stops at this count or at the time budget, whichever comes first.");
    steps = std::max(1, steps);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120);
    ImGui::SliderFloat("minutes", &minutes, 1.0f, 120.0f, "%.0f");
    tooltip("Time budget of the training, 1-120 minutes; then the model is validated and saved.");
    ImGui::SetNextItemWidth(120);
    ImGui::SliderFloat("share of base data per batch", &replayShare, 0.0f, 0.9f, "%.2f");
    tooltip("Fraction of every batch drawn from the base model's own data (0-0.9), so the model learns your takes without "
            "forgetting what it knew; 0 trains on your takes alone.");
    if (ImGui::Button("Start")) start(baseModel, false);
    ImGui::SameLine();
    if (ImGui::Button("Resume")) start(baseModel, true);
    tooltip("Continue a stopped fine-tune in the new model's folder");
    ImGui::EndDisabled();
    std::optional<fs::path> use;
    if (running) {
        ImGui::SameLine();
        ImGui::BeginDisabled(job_.cancelling());
        if (ImGui::Button(job_.cancelling() ? "Stopping..." : "Cancel")) job_.cancel();
        ImGui::EndDisabled();
    }
    ImGui::Separator();
    if (running || !job_.history().empty()) drawProgress();
    if (running && job_.history().empty()) ImGui::TextDisabled("Preparing the data...");
    if (report_) {
        drawReport();
        if (ImGui::Button("Generate with this model")) use = report_->card.parent_path();
        ImGui::SameLine();
        if (ImGui::Button("New fine-tune")) {
            report_.reset();
            std::snprintf(out, sizeof out, "%s", freshModelFolder(modelsFolder_).c_str());
        }
    }
    ImGui::End();
    return use;
}

}  // namespace momask::ui
