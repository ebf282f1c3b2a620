#include "ui/FileMenu.h"

#include <cctype>
#include <system_error>

#include <imgui.h>

#include "ui/Shortcuts.h"
#include "ui/StudioApp.h"

namespace momask::ui {
namespace fs = std::filesystem;
namespace {

constexpr const char* kUnsaved = "Unsaved changes###file-menu-unsaved";
constexpr const char* kExport = "Export###file-menu-export";

const FileFilter kProjectFilter{"MoMask project", {".momask"}};
const FileFilter kBvhFilter{"BVH motion", {".bvh"}};
const FileFilter kCharacterFilter{"glTF character", {".glb", ".gltf"}};
const FileFilter kGlbFilter{"glTF binary", {".glb"}};
const FileFilter kAllFilter{"All files", {}};
const FileFilter kOpenableFilter{"Projects, motions, characters", {".momask", ".bvh", ".glb", ".gltf"}};   // what Open... opens
constexpr float kGltfCentimetresPerUnit = 100.0f;   // glTF lengths are metres

std::string lowerExtension(const fs::path& file) {
    std::string ext = file.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

FileDialogRequest request(FileDialogMode mode, std::string title, std::vector<FileFilter> filters, fs::path folder, std::string name = {}) {
    return FileDialogRequest{mode, std::move(title), std::move(filters), std::move(folder), std::move(name)};
}

}  // namespace

FileMenu::FileMenu(StudioApp& app, std::vector<FileChooserKind> order) : app_(app), chooser_(std::move(order)) {}

std::string FileMenu::windowTitle() const {
    const std::optional<fs::path>& project = app_.timeline().projectPath();
    const std::string name = project ? project->filename().string() : "Untitled";
    return name + (app_.timeline().modified() ? "*" : "") + " - MoMask Studio";
}

// The folder of the most recent file, else the working folder.
fs::path FileMenu::startFolder() const {
    const std::vector<fs::path>& recent = app_.recentFiles().files();
    return recent.empty() ? fs::path() : recent.front().parent_path();
}

// The items' shortcut texts come from the one shortcut table (ui/Shortcuts.h).
void FileMenu::drawMenu() {
    if (!ImGui::BeginMenu("File")) return;
    const bool idle = !chooser_.isOpen();
    if (ImGui::MenuItem("New", shortcutText(ShortcutAction::NewProject).c_str(), false, idle)) run(Command::New);
    if (ImGui::MenuItem("Open...", shortcutText(ShortcutAction::Open).c_str(), false, idle)) run(Command::Open);
    const std::vector<fs::path> recent = app_.recentFiles().files();   // opening one reorders the list
    if (ImGui::BeginMenu("Open Recent", idle && !recent.empty())) {
        for (size_t i = 0; i < recent.size(); ++i) {
            ImGui::PushID(static_cast<int>(i));
            if (ImGui::MenuItem(recent[i].filename().c_str())) openRecent(i);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", recent[i].c_str());
            ImGui::PopID();
        }
        ImGui::Separator();
        if (ImGui::MenuItem("Clear list")) app_.recentFiles().clear();
        ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Save", shortcutText(ShortcutAction::Save).c_str(), false, idle)) run(Command::Save);
    if (ImGui::MenuItem("Save As...", shortcutText(ShortcutAction::SaveAs).c_str(), false, idle)) run(Command::SaveAs);
    ImGui::Separator();
    if (ImGui::MenuItem("Import BVH...", nullptr, false, idle)) run(Command::ImportBvh);
    if (ImGui::MenuItem("Import character...", nullptr, false, idle)) run(Command::ImportCharacter);
    ImGui::Separator();
    if (ImGui::MenuItem("Export clip...", shortcutText(ShortcutAction::ExportClip).c_str(), false, idle && app_.canExportClip())) run(Command::ExportClip);
    if (ImGui::MenuItem("Export timeline...", shortcutText(ShortcutAction::ExportTimeline).c_str(), false, idle && app_.canExportTimeline())) run(Command::ExportTimeline);
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", shortcutText(ShortcutAction::Quit).c_str(), false, idle)) run(Command::Quit);
    ImGui::EndMenu();
}

void FileMenu::run(Command command) {
    if (chooser_.isOpen() || asking_ != Guarded::None || exporting_) {   // like a modal dialog, it has to be answered first
        app_.notifications().push(Notifications::Kind::Error, "Finish the open file dialog first");
        return;
    }
    switch (command) {
        case Command::New: guard(Guarded::New); break;
        case Command::Open:   // asks about unsaved changes once the answer is a project (open())
            choose(Purpose::Open, request(FileDialogMode::Open, "Open", {kOpenableFilter, kProjectFilter, kBvhFilter, kCharacterFilter, kAllFilter}, startFolder()));
            break;
        case Command::Save: save(); break;
        case Command::SaveAs: {
            const std::optional<fs::path>& project = app_.timeline().projectPath();
            choose(Purpose::SaveAs, request(FileDialogMode::Save, "Save project as", {kProjectFilter},
                                            project ? project->parent_path() : startFolder(),
                                            project ? project->filename().string() : "untitled.momask"));
            break;
        }
        case Command::ImportBvh:
            choose(Purpose::ImportBvh, request(FileDialogMode::Open, "Import BVH", {kBvhFilter, kAllFilter}, startFolder()));
            break;
        case Command::ImportCharacter:
            choose(Purpose::ImportCharacter, request(FileDialogMode::Open, "Import character", {kCharacterFilter, kAllFilter}, startFolder()));
            break;
        case Command::ExportClip:
        case Command::ExportTimeline: {
            const bool clip = command == Command::ExportClip;
            if (clip ? !app_.canExportClip() : !app_.canExportTimeline()) {
                app_.notifications().push(Notifications::Kind::Error, clip ? "No clip to export: open or generate a motion first"
                                                                           : "No timeline to export: add a clip to it first");
                return;
            }
            exporting_ = clip ? Purpose::ExportClip : Purpose::ExportTimeline;
            break;
        }
        case Command::Quit: guard(Guarded::Quit); break;
    }
}

void FileMenu::open(const fs::path& file) {
    const std::string ext = lowerExtension(file);
    if (ext == ".bvh") {
        app_.openBvh(file.string());
    } else if (ext == ".glb" || ext == ".gltf") {
        if (app_.viewport().loadCharacter(file.string(), kGltfCentimetresPerUnit)) app_.recentFiles().add(file);
    } else {
        guard(Guarded::OpenFile, file);
    }
}

void FileMenu::openRecent(size_t index) {
    const std::vector<fs::path>& recent = app_.recentFiles().files();
    if (index >= recent.size()) return;
    const fs::path file = recent[index];
    std::error_code error;
    if (!fs::exists(file, error)) {
        app_.notifications().push(Notifications::Kind::Error, file.string() + ": no longer exists (removed from Open Recent)");
        app_.recentFiles().remove(file);
        return;
    }
    open(file);
}

void FileMenu::guard(Guarded action, fs::path file) {
    guardedFile_ = std::move(file);
    if (app_.timeline().modified()) asking_ = action;
    else proceed(action, guardedFile_);
}

void FileMenu::proceed(Guarded action, const fs::path& file) {
    switch (action) {
        case Guarded::None: break;
        case Guarded::New: app_.newProject(); break;
        case Guarded::OpenFile: app_.openProject(file.string()); break;
        case Guarded::Quit: quit_ = true; break;
    }
}

bool FileMenu::save() {
    if (const std::optional<fs::path>& project = app_.timeline().projectPath()) return app_.saveProject(*project);
    run(Command::SaveAs);
    return false;
}

void FileMenu::choose(Purpose purpose, FileDialogRequest r) {
    purpose_ = purpose;
    chooser_.open(std::move(r), FileBrowserModel::placesFor(app_.recentFiles().files()));
}

void FileMenu::answered(Purpose purpose, const fs::path& chosen) {
    fs::path file = chosen;
    switch (purpose) {
        case Purpose::Open: open(file); break;
        case Purpose::SaveAs:
            if (file.extension().empty()) file += ".momask";
            if (app_.saveProject(file) && afterSave_ != Guarded::None) proceed(afterSave_, guardedFile_);
            afterSave_ = Guarded::None;
            break;
        case Purpose::ImportBvh: app_.openBvh(file.string()); break;
        case Purpose::ImportCharacter:   // whatever the filter, the answer is a character
            if (app_.viewport().loadCharacter(file.string(), kGltfCentimetresPerUnit)) app_.recentFiles().add(file);
            break;
        case Purpose::ExportClip:
        case Purpose::ExportTimeline:
            if (file.extension().empty()) file += ".glb";
            if (purpose == Purpose::ExportClip) app_.exportClip(file);
            else app_.exportTimeline(file);
            break;
    }
}

void FileMenu::drawUnsavedQuestion() {
    if (asking_ != Guarded::None && !ImGui::IsPopupOpen(kUnsaved)) ImGui::OpenPopup(kUnsaved);
    if (!ImGui::BeginPopupModal(kUnsaved, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    const std::optional<fs::path>& project = app_.timeline().projectPath();
    ImGui::Text("%s has unsaved changes.", project ? project->filename().c_str() : "The timeline");
    ImGui::Text("Save them first?");
    const Guarded action = asking_;
    if (ImGui::Button("Save")) {
        asking_ = Guarded::None;
        ImGui::CloseCurrentPopup();
        if (save()) proceed(action, guardedFile_);
        else if (!app_.timeline().projectPath()) afterSave_ = action;   // continues after Save As
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard")) {
        asking_ = Guarded::None;
        ImGui::CloseCurrentPopup();
        proceed(action, guardedFile_);
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
        asking_ = Guarded::None;
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

void FileMenu::drawExportOptions() {
    if (exporting_ && !ImGui::IsPopupOpen(kExport)) ImGui::OpenPopup(kExport);
    if (!ImGui::BeginPopupModal(kExport, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    const bool clip = exporting_ == Purpose::ExportClip;
    ImGui::Text("%s", clip ? "Export the shown clip" : "Export the whole timeline");
    app_.drawExportOptions(!clip);
    if (ImGui::Button("Choose file...")) {
        const Purpose purpose = *exporting_;
        exporting_.reset();
        ImGui::CloseCurrentPopup();
        choose(purpose, request(FileDialogMode::Save, clip ? "Export clip" : "Export timeline", {kGlbFilter, kBvhFilter}, startFolder(),
                                clip ? "clip.glb" : "timeline.glb"));
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
        exporting_.reset();
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

void FileMenu::draw() {
    drawUnsavedQuestion();
    drawExportOptions();
    if (std::optional<fs::path> file = chooser_.poll()) {
        if (!file->empty()) answered(purpose_, *file);
        else afterSave_ = Guarded::None;   // cancelled
    }
}

}  // namespace momask::ui
