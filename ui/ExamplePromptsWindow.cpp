#include "ui/ExamplePromptsWindow.h"

#include <imgui.h>

#include "engine/util/AssetPaths.h"

namespace momask::ui {

ExamplePromptsWindow::ExamplePromptsWindow(Notifications& notifications) {
    try {
        prompts_ = loadExamplePrompts(findAsset("prompts/example-prompts.json"));
    } catch (const std::exception& e) {
        error_ = e.what();
        notifications.push(Notifications::Kind::Error, error_);
    }
}

std::optional<ExamplePrompt> ExamplePromptsWindow::draw(bool* open) {
    if (!*open) return std::nullopt;
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + vp->WorkSize.y * 0.45f), ImGuiCond_Appearing,
                            ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(ImGui::GetFontSize() * 40.0f, vp->WorkSize.y * 0.7f), ImGuiCond_Appearing);
    std::optional<ExamplePrompt> clicked;
    if (ImGui::Begin("Example prompts", open, ImGuiWindowFlags_NoCollapse)) {
        ImGui::TextWrapped("Prompts the shipped model obeyed in at least 2 of 3 tries (the prompt checks). Click one to put it and "
                           "its duration into the prompt box.");
        if (!error_.empty()) ImGui::TextWrapped("%s", error_.c_str());
        constexpr ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_ScrollY;
        if (ImGui::BeginTable("prompts", 3, flags)) {
            ImGui::TableSetupScrollFreeze(0, 1);
            ImGui::TableSetupColumn("Prompt", ImGuiTableColumnFlags_WidthStretch);
            ImGui::TableSetupColumn("Length", ImGuiTableColumnFlags_WidthFixed);
            ImGui::TableSetupColumn("Kind", ImGuiTableColumnFlags_WidthFixed);
            ImGui::TableHeadersRow();
            for (size_t i = 0; i < prompts_.size(); ++i) {
                const ExamplePrompt& p = prompts_[i];
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                // A whole-row selectable as tall as the wrapped prompt, and the prompt drawn over it.
                const ImVec2 at = ImGui::GetCursorPos();
                const float height = ImGui::CalcTextSize(p.prompt.c_str(), nullptr, false, ImGui::GetContentRegionAvail().x).y;
                ImGui::PushID(static_cast<int>(i));
                if (ImGui::Selectable("##prompt", false, ImGuiSelectableFlags_SpanAllColumns | ImGuiSelectableFlags_AllowItemOverlap,
                                      ImVec2(0.0f, height)))
                    clicked = p;
                ImGui::PopID();
                ImGui::SetCursorPos(at);
                ImGui::PushTextWrapPos(0.0f);
                ImGui::TextUnformatted(p.prompt.c_str());
                ImGui::PopTextWrapPos();
                ImGui::TableNextColumn();
                ImGui::Text("%.0f s", p.seconds);
                ImGui::TableNextColumn();
                ImGui::TextDisabled("%s", p.category.c_str());
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
    return clicked;
}

}  // namespace momask::ui
