#include "ui/TimelinePanel.h"

#include <algorithm>
#include <cstdio>

#include <imgui.h>

#include "ui/Tooltip.h"

namespace momask::ui {
namespace {

using Kind = TimelineAction::Kind;

TimelineAction action(Kind kind, int clip) {
    TimelineAction a;
    a.kind = kind;
    a.clip = clip;
    return a;
}

ImU32 clipColour(int i, bool selected) {
    static const ImU32 colours[] = {IM_COL32(70, 110, 170, 255), IM_COL32(90, 140, 100, 255), IM_COL32(150, 110, 70, 255),
                                    IM_COL32(120, 90, 150, 255)};
    const ImU32 c = colours[i % 4];
    return selected ? (c | IM_COL32(60, 60, 60, 0)) : c;
}

}  // namespace

void TimelinePanel::syncBuffers(const timeline::Timeline& t) {
    const int key = selectedClip_ >= 0 ? selectedClip_ : (selectedTransition_ >= 0 ? 1000 + selectedTransition_ : -1);
    if (key == bufferFor_) return;
    bufferFor_ = key;
    if (selectedClip_ >= 0 && selectedClip_ < t.clipCount()) {
        const timeline::Clip& c = t.clip(selectedClip_);
        std::snprintf(name_, sizeof name_, "%s", c.name.c_str());
        std::snprintf(prompt_, sizeof prompt_, "%s", c.settings ? c.settings->prompt.c_str() : "");
        std::snprintf(rangePrompt_, sizeof rangePrompt_, "%s", prompt_);
        rangeFrom_ = 0.0f;
        rangeTo_ = std::min(1.0f, c.motion->durationSeconds());
        trimDraft_[0] = c.trimFirst;
        trimDraft_[1] = c.trimLast;
    }
    if (selectedTransition_ >= 0 && selectedTransition_ + 1 < t.clipCount()) {
        const timeline::Transition& tr = t.transition(selectedTransition_);
        std::snprintf(transitionPrompt_, sizeof transitionPrompt_, "%s", tr.prompt ? tr.prompt->c_str() : "");
        windowDraft_ = tr.windowSeconds;
    }
}

TimelineAction TimelinePanel::draw(const timeline::Timeline& t, const timeline::RenderedTrack* track, int playheadFrame, bool busy,
                                   bool canAdd) {
    if (selectedClip_ >= t.clipCount()) selectedClip_ = t.clipCount() - 1;
    if (selectedTransition_ + 1 >= t.clipCount()) selectedTransition_ = -1;
    syncBuffers(t);
    TimelineAction result;
    ImGui::BeginDisabled(!canAdd);
    if (ImGui::Button("Add to timeline")) result = action(Kind::AddCurrent, -1);
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (t.empty()) {
        ImGui::TextDisabled("Generate or open a motion, then add it here; clips play one after another.");
        return result;
    }
    ImGui::Text("%d clip%s, %.2f s", t.clipCount(), t.clipCount() == 1 ? "" : "s", track ? track->motion.durationSeconds() : 0.0f);
    if (const TimelineAction a = drawStrip(t, track, playheadFrame); a.kind != Kind::None) result = a;
    if (selectedClip_ >= 0) {
        if (const TimelineAction a = drawClip(t, busy); a.kind != Kind::None) result = a;
    } else if (selectedTransition_ >= 0) {
        if (const TimelineAction a = drawTransition(t, busy); a.kind != Kind::None) result = a;
    }
    return result;
}

TimelineAction TimelinePanel::drawStrip(const timeline::Timeline& t, const timeline::RenderedTrack* track, int playheadFrame) {
    TimelineAction result;
    const float width = ImGui::GetContentRegionAvail().x, height = ImGui::GetTextLineHeight() * 2.2f;
    const ImVec2 o = ImGui::GetCursorScreenPos();
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const int total = track ? std::max(1, track->motion.frameCount()) : 1;
    auto xAt = [&](int frame) { return o.x + width * static_cast<float>(frame) / static_cast<float>(total); };
    for (int i = 0; i < t.clipCount(); ++i) {
        const int from = track && i < static_cast<int>(track->clipStart.size()) ? track->clipStart[i] : 0;
        const int to = track && i + 1 < static_cast<int>(track->clipStart.size()) ? track->seams[i].windowFirst : total;
        const ImVec2 a(xAt(from) + 1, o.y), b(std::max(xAt(from) + 4, xAt(to) - 1), o.y + height);
        ImGui::SetCursorScreenPos(a);
        ImGui::PushID(i);
        if (ImGui::InvisibleButton("clip", ImVec2(b.x - a.x, height))) {
            selectedClip_ = i;
            selectedTransition_ = -1;
        }
        ImGui::PopID();
        draw->AddRectFilled(a, b, clipColour(i, i == selectedClip_), 4.0f);
        if (i == selectedClip_) draw->AddRect(a, b, IM_COL32(255, 255, 255, 200), 4.0f, 0, 2.0f);
        draw->PushClipRect(a, b, true);
        draw->AddText(ImVec2(a.x + 6, a.y + 4), IM_COL32(240, 240, 240, 255), t.clip(i).name.c_str());
        draw->PopClipRect();
    }
    for (int i = 0; track && i + 1 < t.clipCount() && i < static_cast<int>(track->seams.size()); ++i) {   // transitions
        const timeline::Seam& s = track->seams[i];
        const float x0 = xAt(s.windowFirst), x1 = std::max(x0 + 10.0f, xAt(s.windowFirst + s.windowFrames));
        const ImVec2 a(x0 - 2, o.y + height * 0.55f), b(x1 + 2, o.y + height);
        ImGui::SetCursorScreenPos(a);
        ImGui::PushID(1000 + i);
        if (ImGui::InvisibleButton("transition", ImVec2(b.x - a.x, b.y - a.y))) {
            selectedTransition_ = i;
            selectedClip_ = -1;
        }
        ImGui::PopID();
        const bool missing = s.inbetweenMissing;
        draw->AddRectFilled(a, b, missing ? IM_COL32(200, 90, 60, 230) : IM_COL32(230, 200, 80, 230), 3.0f);
        if (i == selectedTransition_) draw->AddRect(a, b, IM_COL32(255, 255, 255, 230), 3.0f, 0, 2.0f);
        const char* letter = s.kind == timeline::TransitionKind::Cut ? "C" : s.kind == timeline::TransitionKind::Blend ? "B" : "M";
        draw->AddText(ImVec2(a.x + 3, a.y), IM_COL32(20, 20, 20, 255), letter);
    }
    const float px = xAt(std::clamp(playheadFrame, 0, total));
    draw->AddLine(ImVec2(px, o.y - 2), ImVec2(px, o.y + height + 2), IM_COL32(255, 80, 80, 255), 2.0f);
    ImGui::SetCursorScreenPos(ImVec2(o.x, o.y + height + 4));
    int frame = playheadFrame;
    ImGui::SetNextItemWidth(-1);
    if (ImGui::SliderInt("##timelinePlayhead", &frame, 0, total - 1, "timeline frame %d")) {
        result = action(Kind::Seek, -1);
        result.frame = frame;
    }
    return result;
}

TimelineAction TimelinePanel::drawClip(const timeline::Timeline& t, bool busy) {
    TimelineAction result;
    const int i = selectedClip_;
    const timeline::Clip& c = t.clip(i);
    ImGui::Separator();
    ImGui::SetNextItemWidth(160);
    if (ImGui::InputText("name", name_, sizeof name_, ImGuiInputTextFlags_EnterReturnsTrue)) result = action(Kind::Rename, i), result.text = name_;
    ImGui::SameLine();
    if (ImGui::Button("<")) result = action(Kind::MoveLeft, i);
    ImGui::SameLine();
    if (ImGui::Button(">")) result = action(Kind::MoveRight, i);
    ImGui::SameLine();
    if (ImGui::Button("Duplicate")) result = action(Kind::Duplicate, i);
    ImGui::SameLine();
    if (ImGui::Button("Remove")) result = action(Kind::Remove, i);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(180);
    ImGui::DragInt2("trim (frames)", trimDraft_, 1.0f, 0, c.motion->frameCount());
    tooltip("The frames the clip plays: its first frame and one past its last (drag, or Ctrl+click to type); the frames cut off are kept, not deleted.");
    if (ImGui::IsItemDeactivatedAfterEdit() && trimDraft_[1] > trimDraft_[0]) {   // one undoable edit per drag
        result = action(Kind::Trim, i);
        result.first = trimDraft_[0];
        result.last = trimDraft_[1];
    }
    ImGui::BeginDisabled(busy);
    ImGui::SetNextItemWidth(-170);
    ImGui::InputText("##clipPrompt", prompt_, sizeof prompt_);
    ImGui::SameLine();
    if (ImGui::Button("Regenerate clip")) result = action(Kind::Regenerate, i), result.text = prompt_;
    tooltip("Generate the whole clip again from this prompt, with the seed, steps and guidance of the Generate panel.");
    ImGui::SetNextItemWidth(-330);
    ImGui::InputText("##rangePrompt", rangePrompt_, sizeof rangePrompt_);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120);
    ImGui::DragFloatRange2("##range", &rangeFrom_, &rangeTo_, 0.02f, 0.0f, c.motion->durationSeconds(), "%.2f s");
    tooltip("The time range (seconds into the clip) to regenerate; the motion around it is kept and the new part joins it.");
    ImGui::SameLine();
    if (ImGui::Button("Regenerate range")) {
        result = action(Kind::RegenerateRange, i);
        result.text = rangePrompt_;
        result.from = rangeFrom_;
        result.to = rangeTo_;
    }
    ImGui::EndDisabled();
    return result;
}

TimelineAction TimelinePanel::drawTransition(const timeline::Timeline& t, bool busy) {
    TimelineAction result;
    const int i = selectedTransition_;
    timeline::Transition tr = t.transition(i);
    ImGui::Separator();
    ImGui::Text("transition %d: %s -> %s", i + 1, t.clip(i).name.c_str(), t.clip(i + 1).name.c_str());
    ImGui::SameLine();
    int kind = static_cast<int>(tr.kind);
    ImGui::SetNextItemWidth(170);
    bool changed = ImGui::Combo("##kind", &kind, "cut\0blend\0model in-between\0");
    tooltip("How this clip runs into the next: cut = the next starts right after, root-aligned; blend = the two overlap by "
            "the window and crossfade; model in-between = the model generates the window's frames from a prompt.");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120);
    ImGui::SliderFloat("window", &windowDraft_, 0.1f, 2.0f, "%.2f s");
    tooltip("Length of the overlap a blend or an in-between takes, 0.1-2 s (the timeline gets this much shorter). Unused by cut.");
    changed |= ImGui::IsItemDeactivatedAfterEdit();   // one undoable edit per drag
    if (changed) {
        tr.kind = static_cast<timeline::TransitionKind>(kind);
        tr.windowSeconds = windowDraft_;
        result = action(Kind::SetTransition, i);
        result.transition = tr;
    }
    if (tr.kind == timeline::TransitionKind::Inbetween) {
        ImGui::BeginDisabled(busy);
        ImGui::SetNextItemWidth(-220);
        ImGui::InputTextWithHint("##transitionPrompt", "prompt (default: the next clip's)", transitionPrompt_, sizeof transitionPrompt_);
        ImGui::SameLine();
        if (ImGui::Button(tr.generated ? "Regenerate in-between" : "Generate in-between")) {
            result = action(Kind::GenerateInbetween, i);
            result.text = transitionPrompt_;
        }
        ImGui::EndDisabled();
        if (!tr.generated) ImGui::TextDisabled("not generated yet: plays as a blend");
    }
    return result;
}

}  // namespace momask::ui
