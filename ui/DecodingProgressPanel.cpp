#include "ui/DecodingProgressPanel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

namespace momask::ui {
namespace {

// One colour per scale, coarse first (curves and legend).
ImU32 scaleColor(size_t scale) {
    static const ImU32 colors[] = {IM_COL32(240, 160, 60, 255), IM_COL32(90, 190, 240, 255), IM_COL32(140, 220, 110, 255),
                                   IM_COL32(230, 100, 160, 255), IM_COL32(200, 200, 90, 255), IM_COL32(170, 140, 240, 255)};
    return colors[scale % (sizeof colors / sizeof colors[0])];
}

// A stable, well-spread colour for a code (golden-ratio hue walk).
ImU32 codeColor(int32_t code) {
    const float hue = std::fmod(0.13f + 0.61803398875f * static_cast<float>(code), 1.0f);
    float r = 0, g = 0, b = 0;
    ImGui::ColorConvertHSVtoRGB(hue, 0.55f, 0.95f, r, g, b);
    return ImGui::ColorConvertFloat4ToU32(ImVec4(r, g, b, 1.0f));
}

}  // namespace

void DecodingProgressPanel::reset() {
    latest_.reset();
    history_.clear();
}

void DecodingProgressPanel::update(const std::shared_ptr<const generate::GenerationProgress>& progress) {
    if (!progress || (latest_ && progress->step <= latest_->step)) return;
    latest_ = progress;
    std::vector<std::vector<double>> row;
    for (const generate::PromptProgress& p : progress->prompts) row.push_back(p.scaleFraction);
    // Steps the UI did not see (it polls once per frame) keep the curve honest: repeat the last known.
    while (static_cast<int>(history_.size()) < progress->step) history_.push_back(history_.empty() ? row : history_.back());
    history_.push_back(std::move(row));
}

void DecodingProgressPanel::draw(int motion) const {
    if (!latest_ || latest_->prompts.empty()) {
        ImGui::TextDisabled("No generation yet");
        return;
    }
    motion = std::clamp(motion, 0, static_cast<int>(latest_->prompts.size()) - 1);
    ImGui::Text("step %d / %d   %.0f %% of tokens fixed", latest_->step + 1, latest_->steps,
                100.0 * latest_->promptFraction(static_cast<size_t>(motion)));
    drawCurves(motion);
    drawTokenGrid(motion);
}

void DecodingProgressPanel::drawCurves(int motion) const {
    const float width = ImGui::GetContentRegionAvail().x, height = ImGui::GetTextLineHeight() * 8.0f;
    const ImVec2 o = ImGui::GetCursorScreenPos();
    ImGui::Dummy(ImVec2(width, height));
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const float pad = ImGui::GetTextLineHeight() * 0.4f;
    const ImVec2 lo(o.x + pad, o.y + pad), hi(o.x + width - pad, o.y + height - pad);
    draw->AddRectFilled(o, ImVec2(o.x + width, o.y + height), IM_COL32(30, 32, 38, 255));
    for (int i = 0; i <= 4; ++i) {   // ratio gridlines every 25 %
        const float y = hi.y - (hi.y - lo.y) * i / 4.0f;
        draw->AddLine(ImVec2(lo.x, y), ImVec2(hi.x, y), IM_COL32(70, 74, 84, 255));
    }
    const int steps = std::max(1, latest_->steps);
    auto at = [&](int step, double fraction) {   // step 0-based -> x at (step + 1) / L
        return ImVec2(lo.x + (hi.x - lo.x) * static_cast<float>(step + 1) / steps,
                      hi.y - (hi.y - lo.y) * static_cast<float>(fraction));
    };
    const size_t scales = latest_->prompts[motion].scaleFraction.size();
    for (size_t s = 0; s < scales; ++s) {
        std::vector<ImVec2> points{ImVec2(lo.x, hi.y)};
        for (size_t t = 0; t < history_.size(); ++t) points.push_back(at(static_cast<int>(t), history_[t][motion][s]));
        draw->AddPolyline(points.data(), static_cast<int>(points.size()), scaleColor(s), 0, 2.0f);
    }
    for (size_t s = 0; s < scales; ++s) {   // legend: scale 1 is the coarsest
        char label[64];
        std::snprintf(label, sizeof label, "scale %zu (%zu)", s + 1, latest_->prompts[motion].scaleTokens[s].size());
        ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(scaleColor(s)), "%s", label);
        if (s + 1 < scales) ImGui::SameLine();
    }
}

void DecodingProgressPanel::drawTokenGrid(int motion) const {
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const float width = ImGui::GetContentRegionAvail().x;
    const float cell = std::max(4.0f, ImGui::GetTextLineHeight() * 0.6f), gap = 1.0f;
    const int perRow = std::max(1, static_cast<int>(width / (cell + gap)));
    for (const std::vector<int32_t>& tokens : latest_->prompts[motion].scaleTokens) {
        const int n = static_cast<int>(tokens.size());
        const int rows = (n + perRow - 1) / perRow;
        const ImVec2 o = ImGui::GetCursorScreenPos();
        ImGui::Dummy(ImVec2(width, rows * (cell + gap)));
        for (int i = 0; i < n; ++i) {
            const ImVec2 p(o.x + (i % perRow) * (cell + gap), o.y + (i / perRow) * (cell + gap));
            draw->AddRectFilled(p, ImVec2(p.x + cell, p.y + cell), tokens[i] >= 0 ? codeColor(tokens[i]) : IM_COL32(55, 58, 66, 255));
        }
        ImGui::Spacing();
    }
}

}  // namespace momask::ui
