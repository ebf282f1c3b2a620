#include "ui/Notifications.h"

#include <imgui.h>

namespace momask::ui {
namespace {
constexpr double kLifetime = 6.0;   // seconds on screen
}

void Notifications::push(Kind kind, std::string text) {
    log_.emplace_back(kind, text);
    if (log_.size() > 50) log_.pop_front();
    live_.push_back({kind, std::move(text), -1.0});
}

void Notifications::draw(double now) {
    while (!live_.empty() && live_.front().shownAt >= 0 && now - live_.front().shownAt > kLifetime) live_.pop_front();
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    float y = vp->WorkPos.y + vp->WorkSize.y - 10.0f;
    int index = 0;
    for (auto it = live_.rbegin(); it != live_.rend(); ++it, ++index) {
        if (it->shownAt < 0) it->shownAt = now;
        ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x - 10.0f, y), ImGuiCond_Always, ImVec2(1.0f, 1.0f));
        ImGui::SetNextWindowBgAlpha(0.9f);
        const std::string id = "##note" + std::to_string(index);
        ImGui::Begin(id.c_str(), nullptr,
                     ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                         ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove);
        const ImVec4 color = it->kind == Kind::Error ? ImVec4(1.0f, 0.45f, 0.4f, 1.0f) : ImVec4(0.7f, 0.9f, 1.0f, 1.0f);
        ImGui::PushTextWrapPos(420.0f);
        ImGui::TextColored(color, "%s", it->text.c_str());
        ImGui::PopTextWrapPos();
        y -= ImGui::GetWindowHeight() + 6.0f;
        ImGui::End();
    }
}

}  // namespace momask::ui
