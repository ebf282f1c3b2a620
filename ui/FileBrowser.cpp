#include "ui/FileBrowser.h"

#include <cstdio>
#include <string>

#include <imgui.h>

namespace momask::ui {
namespace {

constexpr const char* kPopup = "###file-browser";
constexpr const char* kOverwrite = "Replace file?###file-browser-overwrite";

std::string sizeText(std::uintmax_t bytes) {
    char text[32];
    if (bytes < 1024) std::snprintf(text, sizeof text, "%ju B", bytes);
    else if (bytes < 1024 * 1024) std::snprintf(text, sizeof text, "%.1f KB", static_cast<double>(bytes) / 1024.0);
    else std::snprintf(text, sizeof text, "%.1f MB", static_cast<double>(bytes) / (1024.0 * 1024.0));
    return text;
}

}  // namespace

void FileBrowser::open(FileDialogRequest request, std::vector<FileBrowserModel::Place> places) {
    model_.emplace(std::move(request), std::move(places));
    setField(model_->request().mode == FileDialogMode::Save ? model_->request().fileName : std::string());
    focusField_ = true;
}

void FileBrowser::setField(const std::string& text) { std::snprintf(field_, sizeof field_, "%s", text.c_str()); }

void FileBrowser::drawPlaces() {
    ImGui::BeginChild("places", ImVec2(ImGui::GetFontSize() * 10.0f, -ImGui::GetFrameHeightWithSpacing() * 2.2f), true);
    ImGui::TextDisabled("Places");
    for (size_t i = 0; i < model_->places().size(); ++i) {
        const FileBrowserModel::Place& place = model_->places()[i];
        ImGui::PushID(static_cast<int>(i));
        if (ImGui::Selectable(place.label.c_str(), place.folder == model_->folder())) model_->enter(place.folder);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", place.folder.c_str());
        ImGui::PopID();
    }
    ImGui::EndChild();
}

void FileBrowser::drawEntries() {
    ImGui::BeginChild("entries", ImVec2(0, -ImGui::GetFrameHeightWithSpacing() * 2.2f), true);
    const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp;
    if (ImGui::BeginTable("files", 2, flags)) {
        ImGui::TableSetupColumn("Name", ImGuiTableColumnFlags_WidthStretch, 4.0f);
        ImGui::TableSetupColumn("Size", ImGuiTableColumnFlags_WidthStretch, 1.0f);
        const std::vector<FileBrowserModel::Entry> entries = model_->entries();   // a click may re-list the folder
        for (const FileBrowserModel::Entry& e : entries) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            const std::string label = e.folder ? "[" + e.name + "]" : e.name;
            const bool selected = !e.folder && e.name == field_;
            if (ImGui::Selectable(label.c_str(), selected, ImGuiSelectableFlags_SpanAllColumns | ImGuiSelectableFlags_AllowDoubleClick)) {
                if (e.folder) {
                    model_->enter(model_->folder() / e.name);
                } else {
                    setField(e.name);
                    if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) model_->submit(e.name);
                }
            }
            ImGui::TableNextColumn();
            if (!e.folder) ImGui::TextDisabled("%s", sizeText(e.bytes).c_str());
        }
        ImGui::EndTable();
    }
    if (model_->entries().empty()) ImGui::TextDisabled("(no matching files)");
    ImGui::EndChild();
}

bool FileBrowser::drawOverwriteQuestion() {
    if (model_->overwritePending() && !ImGui::IsPopupOpen(kOverwrite)) ImGui::OpenPopup(kOverwrite);
    bool confirmed = false;
    if (ImGui::BeginPopupModal(kOverwrite, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::Text("%s already exists.", model_->overwritePending() ? model_->overwritePending()->filename().c_str() : "");
        ImGui::Text("Replace it?");
        if (ImGui::Button("Replace")) {
            model_->confirmOverwrite();
            confirmed = true;
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
            model_->cancelOverwrite();
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }
    return confirmed;
}

std::optional<FileDialogAnswer> FileBrowser::draw() {
    if (!model_) return std::nullopt;
    const FileDialogRequest& request = model_->request();
    const bool save = request.mode == FileDialogMode::Save;
    const std::string title = (request.title.empty() ? std::string(save ? "Save" : "Open") : request.title) + kPopup;
    if (!ImGui::IsPopupOpen(title.c_str())) ImGui::OpenPopup(title.c_str());
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + vp->WorkSize.y * 0.5f), ImGuiCond_Appearing,
                            ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(vp->WorkSize.x * 0.6f, vp->WorkSize.y * 0.6f), ImGuiCond_Appearing);
    std::optional<FileDialogAnswer> answer;
    if (!ImGui::BeginPopupModal(title.c_str(), nullptr, ImGuiWindowFlags_NoSavedSettings)) return answer;

    if (ImGui::Button("Up")) model_->up();
    ImGui::SameLine();
    ImGui::TextUnformatted(model_->folder().c_str());
    drawPlaces();
    ImGui::SameLine();
    drawEntries();

    const float buttons = ImGui::CalcTextSize("Cancel").x + ImGui::CalcTextSize(save ? "Save" : "Open").x +
                          ImGui::GetStyle().FramePadding.x * 4 + ImGui::GetStyle().ItemSpacing.x * 2;
    ImGui::SetNextItemWidth(-buttons);
    if (focusField_) ImGui::SetKeyboardFocusHere();
    focusField_ = false;
    const bool enter = ImGui::InputTextWithHint("##path", save ? "file name or path" : "file name or path (Enter)", field_, sizeof field_,
                                                ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
    ImGui::SameLine();
    const bool submitted = enter || ImGui::Button(save ? "Save" : "Open");
    ImGui::SameLine();
    const bool cancel = ImGui::Button("Cancel") || (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)) && !model_->overwritePending());
    if (submitted) {
        const std::filesystem::path before = model_->folder();
        model_->submit(field_);
        if (model_->folder() != before) setField("");   // a typed folder was entered
        focusField_ = enter;   // Enter let go of the field: back to it next frame, to keep typing
    }
    if (!request.filters.empty()) {
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 30.0f);   // wide enough for "Name (*.a *.b *.c *.d)"
        if (ImGui::BeginCombo("Filter", request.filters[model_->filter()].label().c_str())) {
            for (size_t i = 0; i < request.filters.size(); ++i)
                if (ImGui::Selectable(request.filters[i].label().c_str(), static_cast<int>(i) == model_->filter()))
                    model_->setFilter(static_cast<int>(i));
            ImGui::EndCombo();
        }
        ImGui::SameLine();
    }
    if (!model_->error().empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", model_->error().c_str());
    drawOverwriteQuestion();

    if (model_->chosen()) answer = FileDialogAnswer{FileDialogAnswer::Status::Chosen, *model_->chosen(), {}};
    else if (cancel) answer = FileDialogAnswer{FileDialogAnswer::Status::Cancelled, {}, {}};
    if (answer) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    if (answer) model_.reset();
    return answer;
}

}  // namespace momask::ui
