#include "ui/AnnotationPanel.h"

#include <cstdio>
#include <cstring>

#include <imgui.h>

#include "ui/Tooltip.h"

namespace momask::ui {

namespace {
constexpr int kDraftsPerRequest = 3;
}

bool AnnotationPanel::open(const std::filesystem::path& folder) {
    try {
        data::AnnotationSet opened = data::AnnotationSet::open(folder);
        if (set_ && selected_ >= 0) save(selected_);
        set_ = std::move(opened);
        selected_ = -1;
        buffers_.clear();
        std::snprintf(folder_, sizeof folder_, "%s", folder.c_str());
        notifications_.push(Notifications::Kind::Info,
                            "Opened " + std::to_string(set_->size()) + " takes for annotation from " + folder.string());
        return true;
    } catch (const std::exception& e) {
        notifications_.push(Notifications::Kind::Error, e.what());
        return false;
    }
}

bool AnnotationPanel::save(int take) {
    if (!set_->takes()[static_cast<size_t>(take)].modified) return true;
    try {
        set_->save(take);
        return true;
    } catch (const std::exception& e) {
        notifications_.push(Notifications::Kind::Error, e.what());
        return false;
    }
}

void AnnotationPanel::loadBuffers() {
    buffers_.clear();
    if (selected_ < 0) return;
    for (const std::string& caption : set_->takes()[static_cast<size_t>(selected_)].captions) {
        std::array<char, kCaptionBytes> b{};
        std::snprintf(b.data(), b.size(), "%s", caption.c_str());
        buffers_.push_back(b);
    }
}

std::optional<AnnotationPanel::Shown> AnnotationPanel::select(int take) {
    if (!set_ || take < 0 || take >= set_->size()) return std::nullopt;
    if (selected_ >= 0 && selected_ != take && !save(selected_)) return std::nullopt;
    try {
        Shown shown{set_->motion(take), set_->takes()[static_cast<size_t>(take)].relative};
        selected_ = take;
        loadBuffers();
        return shown;
    } catch (const std::exception& e) {
        notifications_.push(Notifications::Kind::Error, e.what());
        return std::nullopt;
    }
}

void AnnotationPanel::drawCaptions() {
    ImGui::TextDisabled("Captions (one motion description each; saved to the take's .txt)");
    int remove = -1;
    for (size_t i = 0; i < buffers_.size(); ++i) {
        ImGui::PushID(static_cast<int>(i));
        const float width = ImGui::GetContentRegionAvail().x - ImGui::GetFrameHeight() - ImGui::GetStyle().ItemSpacing.x;
        if (ImGui::InputTextMultiline("##caption", buffers_[i].data(), buffers_[i].size(),
                                      ImVec2(width, ImGui::GetTextLineHeight() * 3.5f), ImGuiInputTextFlags_NoHorizontalScroll))
            set_->setCaption(selected_, static_cast<int>(i), buffers_[i].data());
        ImGui::SameLine();
        if (ImGui::SmallButton("x")) remove = static_cast<int>(i);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("Remove this caption");
        ImGui::PopID();
    }
    if (remove >= 0) {
        set_->removeCaption(selected_, remove);
        loadBuffers();
    }
    if (ImGui::Button("Add caption")) {
        set_->addCaption(selected_, "");
        loadBuffers();
    }
}

void AnnotationPanel::drawDrafts() {
    ImGui::SameLine();
    if (ImGui::Button("Draft captions")) {
        try {
            set_->draft(selected_, kDraftsPerRequest, draftSeed_++);
        } catch (const std::exception& e) {
            notifications_.push(Notifications::Kind::Error, e.what());
        }
    }
    tooltip("Describe what the motion measurably does; accept the ones that fit");
    const std::vector<std::string>& drafts = set_->takes()[static_cast<size_t>(selected_)].drafts;
    int accept = -1;
    for (size_t i = 0; i < drafts.size(); ++i) {
        ImGui::PushID(1000 + static_cast<int>(i));
        if (ImGui::SmallButton("Accept")) accept = static_cast<int>(i);
        ImGui::SameLine();
        ImGui::TextWrapped("%s", drafts[i].c_str());
        ImGui::PopID();
    }
    if (accept >= 0) {
        set_->acceptDraft(selected_, accept);
        loadBuffers();
    }
}

std::optional<AnnotationPanel::Shown> AnnotationPanel::draw(bool* visible) {
    if (!*visible) return std::nullopt;
    const ImVec2 origin = ImGui::GetMainViewport()->WorkPos;
    ImGui::SetNextWindowPos(ImVec2(origin.x + 8, origin.y + 30), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(560, 500), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Annotate takes", visible)) {
        ImGui::End();
        return std::nullopt;
    }
    ImGui::SetNextItemWidth(-ImGui::CalcTextSize("Open").x - 2 * ImGui::GetStyle().FramePadding.x - ImGui::GetStyle().ItemSpacing.x);
    const bool enter = ImGui::InputTextWithHint("##folder", "folder of takes (momask dataset import --out)", folder_, sizeof folder_,
                                                ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if (ImGui::Button("Open") || enter) open(folder_);
    std::optional<Shown> shown;
    if (set_) {
        ImGui::Text("%d takes, %d with unsaved edits", set_->size(), set_->modifiedCount());
        ImGui::SameLine();
        ImGui::BeginDisabled(set_->modifiedCount() == 0);
        if (ImGui::SmallButton("Save all"))
            for (int i = 0; i < set_->size(); ++i) save(i);
        ImGui::EndDisabled();
        ImGui::BeginChild("takes", ImVec2(190, 0), true);
        for (int i = 0; i < set_->size(); ++i) {
            const data::AnnotatedTake& t = set_->takes()[static_cast<size_t>(i)];
            char label[512];
            std::snprintf(label, sizeof label, "%s%s  (%zu)%s##%d", t.modified ? "* " : "", t.relative.c_str(), t.captions.size(),
                          t.flagged ? " flagged" : "", i);
            if (ImGui::Selectable(label, selected_ == i) && selected_ != i) shown = select(i);
        }
        ImGui::EndChild();
        ImGui::SameLine();
        ImGui::BeginChild("take", ImVec2(0, 0), false);
        if (selected_ >= 0) {
            const data::AnnotatedTake& t = set_->takes()[static_cast<size_t>(selected_)];
            ImGui::Text("%s", t.relative.c_str());
            if (t.labels) ImGui::TextDisabled("labels: %s%s%s", t.labels->content.c_str(), t.labels->style.empty() ? "" : " / ",
                                              t.labels->style.c_str());
            bool flagged = t.flagged;
            if (ImGui::Checkbox("Flag as bad (left out of training)", &flagged)) set_->setFlagged(selected_, flagged);
            tooltip("A flagged take stays in the folder but dataset building and fine-tuning skip it.");
            ImGui::SameLine();
            ImGui::BeginDisabled(!t.modified);
            if (ImGui::Button("Save")) save(selected_);
            ImGui::EndDisabled();
            ImGui::Separator();
            drawCaptions();
            drawDrafts();
        } else {
            ImGui::TextDisabled("Select a take to play it and edit its captions");
        }
        ImGui::EndChild();
    }
    ImGui::End();
    return shown;
}

}  // namespace momask::ui
