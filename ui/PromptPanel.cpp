#include "ui/PromptPanel.h"

#include <algorithm>
#include <cstdio>

#include <imgui.h>

namespace momask::ui {

generate::GenerationRequest PromptSettings::request() const {
    generate::GenerationRequest r;
    r.prompts = {prompt};
    r.seconds = seconds;
    r.options.decoding.steps = steps;
    r.options.decoding.guidanceScale = guidance;
    r.options.decoding.seed = static_cast<uint64_t>(seed);
    r.options.samplesPerPrompt = variants;
    return r;
}

PromptPanel::Action PromptPanel::draw(bool busy, double maxSeconds) {
    if (!textSynced_) {
        std::snprintf(text_, sizeof text_, "%s", settings_.prompt.c_str());
        textSynced_ = true;
    }
    ImGui::TextUnformatted("Describe the motion");
    const float lines = ImGui::GetTextLineHeight() * 5.0f;
    if (ImGui::InputTextMultiline("##prompt", text_, sizeof text_, ImVec2(-1, lines), ImGuiInputTextFlags_NoHorizontalScroll))
        settings_.prompt = text_;

    const float top = maxSeconds > 0 ? static_cast<float>(maxSeconds) : 10.0f;
    ImGui::SetNextItemWidth(-90);
    ImGui::SliderFloat("seconds", &settings_.seconds, 0.5f, top, "%.1f s");
    settings_.seconds = std::clamp(settings_.seconds, 0.5f, top);
    ImGui::SetNextItemWidth(-90);
    ImGui::InputInt("seed", &settings_.seed);
    ImGui::SetNextItemWidth(-90);
    ImGui::SliderInt("steps", &settings_.steps, 1, 48);
    ImGui::SetNextItemWidth(-90);
    ImGui::SliderFloat("guidance", &settings_.guidance, 1.0f, 8.0f, "%.1f");
    ImGui::SetNextItemWidth(-90);
    ImGui::SliderInt("variants", &settings_.variants, 1, 8);
    settings_.steps = std::max(1, settings_.steps);
    settings_.variants = std::clamp(settings_.variants, 1, 8);

    const bool empty = settings_.prompt.find_first_not_of(" \t\r\n") == std::string::npos;
    Action action = Action::None;
    if (busy) {
        if (ImGui::Button("Cancel", ImVec2(-1, 0))) action = Action::Cancel;
    } else {
        ImGui::BeginDisabled(empty);
        if (ImGui::Button("Generate  (Ctrl+Enter)", ImVec2(-1, 0))) action = Action::Generate;
        ImGui::EndDisabled();
        const ImGuiIO& io = ImGui::GetIO();
        if (!empty && io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter))) action = Action::Generate;
    }
    return action;
}

}  // namespace momask::ui
