#include "ui/ShortcutsWindow.h"

#include <imgui.h>

#include "ui/Shortcuts.h"

namespace momask::ui {
namespace {

// ViewportPanel's mouse handling, which is not a key chord.
constexpr const char* kMouse[][2] = {
    {"Left-drag", "Orbit the camera"},
    {"Right- or middle-drag", "Pan the camera"},
    {"Wheel", "Zoom"},
    {"Drop a .bvh file", "Open it"},
};

}  // namespace

std::vector<ShortcutRow> shortcutRows() {
    std::vector<ShortcutRow> rows;
    for (const Shortcut& s : shortcuts()) {
        ShortcutRow row{"", s.label, scopeText(s.scope)};
        for (const KeyChord& c : s.chords) row.keys += (row.keys.empty() ? "" : ", ") + c.text();
        rows.push_back(std::move(row));
    }
    return rows;
}

void ShortcutsWindow::draw(bool* open) {
    if (!*open) return;
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + vp->WorkSize.y * 0.4f), ImGuiCond_Appearing,
                            ImVec2(0.5f, 0.5f));
    if (!ImGui::Begin("Keyboard shortcuts", open, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse)) {
        ImGui::End();
        return;
    }
    constexpr ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingFixedFit;
    if (ImGui::BeginTable("keys", 3, flags)) {
        ImGui::TableSetupColumn("Keys");
        ImGui::TableSetupColumn("Does");
        ImGui::TableSetupColumn("Works");
        ImGui::TableHeadersRow();
        for (const ShortcutRow& row : shortcutRows()) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(row.keys.c_str());
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(row.action.c_str());
            ImGui::TableNextColumn();
            ImGui::TextDisabled("%s", row.where.c_str());
        }
        ImGui::EndTable();
    }
    ImGui::Spacing();
    ImGui::TextUnformatted("Mouse");
    if (ImGui::BeginTable("mouse", 2, flags)) {
        for (const auto& [gesture, does] : kMouse) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(gesture);
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(does);
        }
        ImGui::EndTable();
    }
    ImGui::End();
}

}  // namespace momask::ui
