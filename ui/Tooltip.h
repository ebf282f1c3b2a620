#pragma once
// The hover help of the item just drawn (also when it is disabled, which is when a user most wants
// to know what it does). Dear ImGui 1.86 has no SetItemTooltip yet.
#include <imgui.h>

namespace momask::ui {

inline void tooltip(const char* text) {
    if (!ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) return;
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28.0f);
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
}

}  // namespace momask::ui
