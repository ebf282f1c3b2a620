#include "ui/StudioApp.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <thread>

#include <imgui.h>

#include "engine/lexicon/PromptReworder.h"
#include "engine/motion/Bvh.h"
#include "engine/motion/ForwardKinematics.h"
#include "engine/util/AssetPaths.h"
#include "engine/util/Error.h"
#include "ui/ModelLicence.h"
#include "ui/RestPose.h"
#include "ui/Shortcuts.h"
#include "ui/Tooltip.h"

namespace momask::ui {
namespace {

// Side and bottom panels resize from their inner edge (StudioApp reads their size back each frame).
constexpr ImGuiWindowFlags kPanelFlags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoBringToFrontOnFocus;

struct PanelRects { ImVec2 leftPos, leftSize, rightPos, rightSize, bottomPos, bottomSize, viewPos, viewSize; };

float uiScale() { return ImGui::GetFontSize() / 13.0f; }

PanelRects layout(const PanelSizes& panels) {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    const float s = uiScale();
    const ImVec2 o = vp->WorkPos, size = vp->WorkSize;
    const float left = panels.left * s, right = panels.right * s, bottom = panels.bottom * s;
    PanelRects r;
    r.leftPos = o;
    r.leftSize = ImVec2(left, size.y - bottom);
    r.rightPos = ImVec2(o.x + size.x - right, o.y);
    r.rightSize = ImVec2(right, size.y - bottom);
    r.bottomPos = ImVec2(o.x, o.y + size.y - bottom);
    r.bottomSize = ImVec2(size.x, bottom);
    r.viewPos = ImVec2(o.x + left, o.y);
    r.viewSize = ImVec2(std::max(1.0f, size.x - left - right), std::max(1.0f, size.y - bottom));
    return r;
}

std::filesystem::path shippedModel() {
    try {
        return findAsset("models/default");
    } catch (const std::exception&) {
        return {};   // the generation job reports the missing model when it is used
    }
}

std::filesystem::path modelsFolderBeside(const std::filesystem::path& settingsFile) {
    return (settingsFile.empty() ? std::filesystem::current_path() : settingsFile.parent_path()) / "models";
}

// The file choosers to try (FileChooser::orderFromEnvironment); a bad MOMASK_FILE_DIALOG is reported.
std::vector<FileChooserKind> fileChooserOrder(Notifications& notifications) {
    std::string warning;
    std::vector<FileChooserKind> order = FileChooser::orderFromEnvironment(warning);
    if (!warning.empty()) notifications.push(Notifications::Kind::Error, warning);
    return order;
}

int defaultGenerationThreads() {
    const unsigned cores = std::thread::hardware_concurrency();
    return cores > 1 ? static_cast<int>(cores) - 1 : 1;
}

}  // namespace

StudioApp::StudioApp(const StudioOptions& options)
    : settingsFile_(options.settingsFile),
      viewport_(notifications_),
      job_(options.modelDir, options.generationThreads > 0 ? options.generationThreads : defaultGenerationThreads()),
      timeline_(notifications_, options.settingsFile.empty() ? std::filesystem::path() : options.settingsFile.parent_path()),
      annotation_(notifications_),
      fineTune_(notifications_, modelsFolderBeside(options.settingsFile)),
      fileMenu_(*this, fileChooserOrder(notifications_)),
      examplePrompts_(notifications_) {
    shippedModel_ = shippedModel();
    modelDir_ = options.modelDir.empty() ? shippedModel_ : options.modelDir;
    if (viewport_.character()) {
        restPose_.emplace(restPose(viewport_.character()->mesh()));
        viewport_.setTrack(&*restPose_);
        viewport_.frameCharacter(0);
    }
    modelsFolder_ = modelsFolderBeside(options.settingsFile);
    std::snprintf(modelPath_, sizeof modelPath_, "%s", modelDir_.c_str());
    if (settingsFile_.empty()) return;
    timeline_.recoverAutosave();
    std::string warning;
    settings_ = StudioSettings::load(settingsFile_, warning);
    if (!warning.empty()) notifications_.push(Notifications::Kind::Error, warning);
    viewport_.options() = settings_.view;
    const std::string prompt = promptPanel_.settings().prompt;
    promptPanel_.settings() = settings_.prompt;
    promptPanel_.settings().prompt = prompt;
}

void StudioApp::saveSettings() {
    if (settingsFile_.empty()) return;
    settings_.view = viewport_.options();
    settings_.prompt = promptPanel_.settings();
    try {
        settings_.save(settingsFile_);
    } catch (const std::exception& e) {
        notifications_.push(Notifications::Kind::Error, e.what());
    }
}

// The size the user dragged a panel to, back into the remembered sizes (unscaled pixels).
void StudioApp::readPanelSize(float PanelSizes::*member, bool height) {
    const ImVec2 size = ImGui::GetWindowSize();
    settings_.panels.*member = (height ? size.y : size.x) / uiScale();
    settings_.panels.clamp();
}

void StudioApp::showMotion(motion::Motion m, std::string name) {
    showingTimeline_ = false;
    track_.emplace(std::move(m));
    motionName_ = std::move(name);
    playback_.setDuration(track_->motion().durationSeconds(), track_->motion().fps());
    playback_.seek(0.0f);
    playback_.setPlaying(true);
    viewport_.setTrack(&*track_);
    viewport_.frameCharacter(0);
}

bool StudioApp::openBvh(const std::string& path) {
    try {
        showMotion(motion::readBvh(path), std::filesystem::path(path).filename().string());
        variants_.clear();
        shownSettings_.reset();
        shownMotionModel_.clear();
        std::snprintf(openPath_, sizeof openPath_, "%s", path.c_str());
        settings_.recent.add(path);
        notifications_.push(Notifications::Kind::Info, "Opened " + motionName_);
        return true;
    } catch (const std::exception& e) {
        notifications_.push(Notifications::Kind::Error, e.what());
        return false;
    }
}

bool StudioApp::useModel(const std::filesystem::path& dir) {
    if (!job_.setModelDirectory(dir)) {
        notifications_.push(Notifications::Kind::Error, "A generation is running; switch models when it ends");
        return false;
    }
    modelDir_ = dir;
    std::snprintf(modelPath_, sizeof modelPath_, "%s", dir.c_str());
    notifications_.push(Notifications::Kind::Info, "Generating with " + dir.filename().string() + " (it loads with the next generation)");
    return true;
}

bool StudioApp::startGeneration() {
    if (!job_.start(promptPanel_.settings().request())) {
        notifications_.push(Notifications::Kind::Error, "A generation is already running; cancel it first");
        return false;
    }
    jobForTimeline_ = false;
    progressPanel_.reset();
    // Not job_.state(): a fast worker may already have finished, and the next poll must still see
    // that change (and show the result).
    seenState_ = generate::JobState::Loading;
    return true;
}

void StudioApp::cancelGeneration() { job_.cancel(); }

bool StudioApp::startRewrite() {
    rewrite::DurationLimits limits;
    if (job_.maxSeconds() > 0) limits.maxSeconds = job_.maxSeconds();
    if (!rewriteJob_.start(rewrite::PromptRewriter(settings_.rewrite, limits), promptPanel_.settings().prompt)) {
        notifications_.push(Notifications::Kind::Error, "A rewrite is already on its way");
        return false;
    }
    seenRewrite_ = rewriteJob_.state();
    return true;
}

void StudioApp::pollRewrite() {
    const rewrite::RewriteState state = rewriteJob_.state();
    if (state == seenRewrite_) return;
    seenRewrite_ = state;
    if (state == rewrite::RewriteState::Finished) {
        if (std::optional<rewrite::PromptRewrite> r = rewriteJob_.takeResult()) promptPanel_.offerRewrite(*r);
    } else if (state == rewrite::RewriteState::Failed) {
        notifications_.push(Notifications::Kind::Error, "Prompt rewriting failed: " + rewriteJob_.error());
    }
}

bool StudioApp::openProject(const std::string& path) {
    std::optional<timeline::CharacterBinding> character;
    if (!timeline_.open(path, character)) return false;
    if (character) viewport_.loadCharacter(character->file.string(), character->centimetresPerUnit, character->jointMap);
    std::snprintf(projectPath_, sizeof projectPath_, "%s", path.c_str());
    settings_.recent.add(path);
    showTimelineTrack();
    return true;
}

// The rendered timeline in the viewport, keeping the playhead where it was.
void StudioApp::showTimelineTrack() {
    shownRevision_ = timeline_.revision();
    const timeline::RenderedTrack* rendered = timeline_.rendered();
    if (!rendered) {
        showingTimeline_ = false;
        return;
    }
    const float time = showingTimeline_ ? playback_.time() : 0.0f;
    const bool playing = playback_.playing();
    track_.emplace(rendered->motion);
    motionName_ = "timeline";
    playback_.setDuration(track_->motion().durationSeconds(), track_->motion().fps());
    playback_.seek(time);
    playback_.setPlaying(playing);
    viewport_.setTrack(&*track_);
    if (!showingTimeline_) viewport_.frameCharacter(playback_.frame());
    showingTimeline_ = true;
}

void StudioApp::handleTimelineAction(const TimelineAction& a) {
    using Kind = TimelineAction::Kind;
    if (a.kind == Kind::None) return;
    if (a.kind == Kind::Seek) {
        if (!showingTimeline_) showTimelineTrack();
        playback_.setPlaying(false);
        playback_.seek(static_cast<float>(a.frame) / playback_.fps());
        return;
    }
    if (a.kind == Kind::Regenerate || a.kind == Kind::RegenerateRange || a.kind == Kind::GenerateInbetween) {
        generate::GenerationTask task = timeline_.taskFor(a, promptPanel_.settings(), pending_);
        if (!task) return;
        if (!job_.start(std::move(task))) {
            notifications_.push(Notifications::Kind::Error, "A generation is already running; cancel it first");
            return;
        }
        jobForTimeline_ = true;
        progressPanel_.reset();
        seenState_ = generate::JobState::Loading;   // as in startGeneration
        return;
    }
    const motion::Motion* current = track_ && !showingTimeline_ ? &track_->motion() : nullptr;
    timeline_.apply(a, current, motionName_, shownSettings_);
}

void StudioApp::pollGeneration() {
    progressPanel_.update(job_.progress());
    const generate::JobState state = job_.state();
    if (state == seenState_) return;
    seenState_ = state;
    if (state == generate::JobState::Finished && jobForTimeline_) {
        if (std::optional<generate::GenerationResult> result = job_.takeResult()) {
            const double ms = result->timings.totalMs();
            timeline_.finish(pending_, std::move(*result));
            timelinePanel_.forget();
            notifications_.push(Notifications::Kind::Info, "The model finished in " + std::to_string(static_cast<int>(ms)) + " ms");
        }
    } else if (state == generate::JobState::Finished) {
        if (std::optional<generate::GenerationResult> result = job_.takeResult()) {
            const PromptSettings& s = promptPanel_.settings();
            shownSettings_ = timeline::GenerationSettings{s.prompt, s.seconds, static_cast<std::uint64_t>(s.seed), s.steps, s.guidance};
            variants_ = std::move(result->motions);
            variant_ = 0;
            shownMotionModel_ = modelDir_;   // models are not switched while a generation runs
            if (!variants_.empty()) showMotion(variants_[0].motion, "variant 1");
            char text[160];
            std::snprintf(text, sizeof text, "Generated %zu variant%s of %.1f s in %.0f ms", variants_.size(),
                          variants_.size() == 1 ? "" : "s", variants_.empty() ? 0.0 : variants_[0].motion.durationSeconds(),
                          result->timings.totalMs());
            notifications_.push(Notifications::Kind::Info, text);
            const std::string note = result->readings.empty() ? "" : lexicon::readingNote(result->readings.front());
            if (!note.empty()) notifications_.push(Notifications::Kind::Info, "Prompt " + note);
        }
    } else if (state == generate::JobState::Failed) {
        notifications_.push(Notifications::Kind::Error, "Generation failed: " + job_.error());
    } else if (state == generate::JobState::Cancelled) {
        notifications_.push(Notifications::Kind::Info, "Generation cancelled; the previous motion is kept");
    }
}

void StudioApp::handleShortcuts() {
    for (const ShortcutAction action : pressedShortcuts()) {
        switch (action) {
            case ShortcutAction::Generate:
                if (!job_.busy() && promptPanel_.canGenerate()) startGeneration();
                break;
            case ShortcutAction::PlayPause: playback_.togglePlay(); break;
            case ShortcutAction::NextFrame: playback_.step(1); break;
            case ShortcutAction::PreviousFrame: playback_.step(-1); break;
            case ShortcutAction::FrameCharacter: viewport_.frameCharacter(playback_.frame()); break;
            case ShortcutAction::Undo:
                timeline_.undo();
                timelinePanel_.forget();
                break;
            case ShortcutAction::Redo:
                timeline_.redo();
                timelinePanel_.forget();
                break;
            case ShortcutAction::NewProject: fileMenu_.run(FileMenu::Command::New); break;
            case ShortcutAction::Open: fileMenu_.run(FileMenu::Command::Open); break;
            case ShortcutAction::Save: fileMenu_.run(FileMenu::Command::Save); break;
            case ShortcutAction::SaveAs: fileMenu_.run(FileMenu::Command::SaveAs); break;
            case ShortcutAction::ExportTimeline: fileMenu_.run(FileMenu::Command::ExportTimeline); break;
            case ShortcutAction::ExportClip: fileMenu_.run(FileMenu::Command::ExportClip); break;
            case ShortcutAction::Quit: fileMenu_.run(FileMenu::Command::Quit); break;
        }
    }
}

void StudioApp::drawMenu() {
    if (!ImGui::BeginMainMenuBar()) return;
    fileMenu_.drawMenu();
    if (ImGui::BeginMenu("Data")) {
        ImGui::MenuItem("Annotate takes...", nullptr, &showAnnotation_);
        ImGui::MenuItem("Fine-tune...", nullptr, &showFineTune_);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
        ViewOptions& o = viewport_.options();
        ImGui::MenuItem("Character", nullptr, &o.character);
        ImGui::MenuItem("Stick figure", nullptr, &o.figure);
        ImGui::MenuItem("Side by side", nullptr, &o.sideBySide);
        ImGui::MenuItem("Follow character", nullptr, &o.follow);
        ImGui::MenuItem("Root trail", nullptr, &o.trail);
        ImGui::MenuItem("Foot contacts", nullptr, &o.contacts);
        if (ImGui::MenuItem("Frame character", "F")) viewport_.frameCharacter(playback_.frame());
        ImGui::EndMenu();
    }
    drawHelpMenu();
    ImGui::EndMainMenuBar();
}

void StudioApp::drawHelpMenu() {
    if (!ImGui::BeginMenu("Help")) return;
    ImGui::MenuItem("Keyboard shortcuts", nullptr, &showShortcuts_);
    ImGui::MenuItem("Example prompts", nullptr, &showExamplePrompts_);
    ImGui::Separator();
    ImGui::MenuItem("About MoMask Studio", nullptr, &showAbout_);
    ImGui::EndMenu();
}

void StudioApp::drawHelpWindows() {
    shortcutsWindow_.draw(&showShortcuts_);
    if (std::optional<ExamplePrompt> p = examplePrompts_.draw(&showExamplePrompts_)) promptPanel_.usePrompt(p->prompt, p->seconds);
    about_.draw(&showAbout_, modelDir_, usingDefaultModel());
}

// Over the viewport while there is no motion yet: what to do first, and the example prompts.
void StudioApp::drawFirstRunHint() {
    const ImGuiStyle& style = ImGui::GetStyle();
    ImGui::SetCursorPos(ImVec2(style.ItemSpacing.x * 2.0f, style.ItemSpacing.y * 2.0f));
    ImGui::BeginGroup();
    ImGui::TextUnformatted("Describe a motion in the prompt box on the left, then press Generate (Ctrl+Enter).");
    if (ImGui::Button("Example prompts")) showExamplePrompts_ = true;
    tooltip("Prompts the shipped model is measured to obey; one click puts a prompt and its duration into the prompt box");
    ImGui::SameLine();
    ImGui::TextDisabled("also in Help > Example prompts; Help > Keyboard shortcuts lists every key");
    ImGui::EndGroup();
}

void StudioApp::drawGenerationSection() {
    const bool busy = job_.busy();
    const PromptPanel::Action action = promptPanel_.draw(busy, job_.maxSeconds(), settings_.rewrite.enabled,
                                                         rewriteJob_.state() == rewrite::RewriteState::Running);
    if (action == PromptPanel::Action::Generate) startGeneration();
    if (action == PromptPanel::Action::Cancel) cancelGeneration();
    if (action == PromptPanel::Action::Rewrite) startRewrite();
    if (action == PromptPanel::Action::CancelRewrite) rewriteJob_.cancel();
    const generate::JobState state = job_.state();
    if (state != generate::JobState::Idle) ImGui::TextDisabled("%s", generate::jobStateName(state));
    if (ImGui::CollapsingHeader("Decoding progress", ImGuiTreeNodeFlags_DefaultOpen)) progressPanel_.draw(variant_);
}

void StudioApp::drawVariants() {
    if (variants_.size() < 2 || !ImGui::CollapsingHeader("Variants", ImGuiTreeNodeFlags_DefaultOpen)) return;
    for (size_t i = 0; i < variants_.size(); ++i) {
        char label[32];
        std::snprintf(label, sizeof label, "variant %zu", i + 1);
        if (ImGui::RadioButton(label, variant_ == static_cast<int>(i)) && variant_ != static_cast<int>(i)) {
            variant_ = static_cast<int>(i);
            showMotion(variants_[i].motion, label);
        }
        if ((i + 1) % 4 != 0 && i + 1 < variants_.size()) ImGui::SameLine();
    }
}

void StudioApp::drawModelSection() {
    if (!ImGui::CollapsingHeader("Model")) return;
    const std::filesystem::path shipped = shippedModel();
    std::vector<std::filesystem::path> models = {shipped};
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(modelsFolder_, error))
        if (std::filesystem::exists(entry.path() / "config.json")) models.push_back(entry.path());
    std::sort(models.begin() + 1, models.end());
    for (const std::filesystem::path& dir : models) {
        const std::string label = dir == shipped ? "default" : dir.filename().string();
        if (ImGui::RadioButton(label.c_str(), dir == modelDir_) && dir != modelDir_) useModel(dir);
        tooltip(dir == shipped ? "The shipped model (trained on the Bandai Namco data, CC BY-NC 4.0: non-commercial use). "
                                 "The next generation uses the model picked here."
                               : "A model fine-tuned in this app (Data > Fine-tune); the next generation uses it.");
    }
    ImGui::SetNextItemWidth(-ImGui::CalcTextSize("Use").x - 2 * ImGui::GetStyle().FramePadding.x - ImGui::GetStyle().ItemSpacing.x);
    ImGui::InputTextWithHint("##model", "model directory", modelPath_, sizeof modelPath_);
    tooltip("Any model folder (config.json, *.safetensors, tokenizer.model, MODEL.md), e.g. one made by momask finetune.");
    ImGui::SameLine();
    if (ImGui::Button("Use")) useModel(modelPath_);
}

void StudioApp::showAnnotated(AnnotationPanel::Shown shown) {
    variants_.clear();
    shownSettings_.reset();
    shownMotionModel_.clear();
    showMotion(std::move(shown.motion), shown.name);
}

bool StudioApp::showAnnotatedTake(int take) {
    std::optional<AnnotationPanel::Shown> shown = annotation_.select(take);
    if (shown) showAnnotated(std::move(*shown));
    return shown.has_value();
}

void StudioApp::drawDataWindows() {
    if (std::optional<AnnotationPanel::Shown> shown = annotation_.draw(&showAnnotation_)) showAnnotated(std::move(*shown));
    const std::string takes = annotation_.set() ? annotation_.set()->root().string() : std::string();
    if (std::optional<std::filesystem::path> use = fineTune_.draw(&showFineTune_, modelDir_, takes)) useModel(*use);
}

void StudioApp::drawLeftPanel() {
    const PanelRects r = layout(settings_.panels);
    ImGui::SetNextWindowPos(r.leftPos);
    ImGui::SetNextWindowSize(r.leftSize);
    ImGui::Begin("Generate", nullptr, kPanelFlags);
    readPanelSize(&PanelSizes::left, false);
    drawGenerationSection();
    drawVariants();
    drawModelSection();
    if (ImGui::CollapsingHeader("Prompt rewriting")) promptPanel_.drawRewriteSettings(settings_.rewrite);
    if (ImGui::CollapsingHeader("Open BVH", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::TextWrapped("A BVH file path (or drop a file on the window)");
        ImGui::SetNextItemWidth(-1);
        const bool enter = ImGui::InputText("##path", openPath_, sizeof openPath_, ImGuiInputTextFlags_EnterReturnsTrue);
        if (ImGui::Button("Open") || enter) openBvh(openPath_);
    }
    ImGui::End();
}

void StudioApp::drawRightPanel() {
    const PanelRects r = layout(settings_.panels);
    ImGui::SetNextWindowPos(r.rightPos);
    ImGui::SetNextWindowSize(r.rightSize);
    ImGui::Begin("Properties", nullptr, kPanelFlags);
    readPanelSize(&PanelSizes::right, false);
    if (track_) {
        const motion::Motion& m = track_->motion();
        ImGui::Text("%s", motionName_.c_str());
        ImGui::Text("%d joints, %d frames at %.0f fps", m.jointCount(), m.frameCount(), m.fps());
        ImGui::Text("%.2f s", m.durationSeconds());
    } else {
        ImGui::TextDisabled("No motion loaded");
    }
    viewport_.drawProperties();
    drawProjectSection();
    ImGui::End();
}

// The shown clip came from the default model; for the timeline, it holds generated clips while the
// default model is in use (clips do not record their model).
bool StudioApp::defaultModelMade(bool timeline) const {
    if (!timeline) return !showingTimeline_ && !shownMotionModel_.empty() && shownMotionModel_ == shippedModel_;
    const timeline::Timeline& t = timeline_.timeline();
    for (int i = 0; i < t.clipCount(); ++i)
        if (t.clip(i).settings) return usingDefaultModel();
    return false;
}

bool StudioApp::saveProject(const std::filesystem::path& file) {
    if (!timeline_.save(file, viewport_.character() ? viewport_.character()->binding() : std::nullopt)) return false;
    settings_.recent.add(file);
    std::snprintf(projectPath_, sizeof projectPath_, "%s", file.c_str());
    return true;
}

void StudioApp::newProject() {
    timeline_.clear();
    showingTimeline_ = false;
    projectPath_[0] = '\0';
}

bool StudioApp::canExportClip() const { return track_ && !showingTimeline_ && viewport_.character(); }

bool StudioApp::canExportTimeline() const { return timeline_.rendered() && viewport_.character(); }

bool StudioApp::exportClip(const std::filesystem::path& file) {
    if (!canExportClip()) {
        notifications_.push(Notifications::Kind::Error, "No clip to export: open or generate a motion first");
        return false;
    }
    return exportShown(file);
}

bool StudioApp::exportTimeline(const std::filesystem::path& file) {
    if (!canExportTimeline()) {
        notifications_.push(Notifications::Kind::Error, "No timeline to export: add a clip to it first");
        return false;
    }
    if (!showingTimeline_) showTimelineTrack();   // attaches the character's rig to the timeline's motion
    return exportShown(file);
}

bool StudioApp::exportShown(const std::filesystem::path& file) {
    exportOptions_.units = exportMetres_ ? timeline::LengthUnit::Metres : timeline::LengthUnit::Centimetres;
    const CharacterView& c = *viewport_.character();   // the rig is the one attached to the shown motion
    return timeline_.exportMotion(track_->motion(), file, exportOptions_, c.mesh(), c.rig());
}

void StudioApp::drawExportOptions(bool timeline) {
    ImGui::Checkbox("metres", &exportMetres_);
    tooltip("Write lengths in metres (Blender, glTF's unit); off: centimetres, as the model makes them.");
    ImGui::SameLine();
    bool inPlace = !exportOptions_.rootMotion;
    if (ImGui::Checkbox("in place", &inPlace)) exportOptions_.rootMotion = !inPlace;
    tooltip("Hold the root's floor position (X, Z) at its first frame's for the whole motion; its height and turning "
            "still move. For engines that move the character themselves. Off: the root travels as generated.");
    ImGui::SameLine();
    ImGui::Checkbox("plant feet", &exportOptions_.footSkateCleanup);
    tooltip("Foot-skate cleanup: while an ankle touches the floor it is held where the contact began, the legs "
            "solved by two-bone IK and eased out over 4 frames, so feet do not slide.");
    if (track_ && defaultModelMade(timeline)) {
        ImGui::TextWrapped("%s", kDefaultModelLicenceShort);
        tooltip(kDefaultModelLicenceNote);
    }
}

void StudioApp::drawProjectSection() {
    if (!ImGui::CollapsingHeader("Project and export", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ImGui::SetNextItemWidth(-1);
    ImGui::InputTextWithHint("##project", "project.momask", projectPath_, sizeof projectPath_);
    if (ImGui::Button("Open")) openProject(projectPath_);
    ImGui::SameLine();
    if (ImGui::Button(timeline_.modified() ? "Save *" : "Save")) saveProject(projectPath_);
    ImGui::SameLine();
    if (ImGui::Button("New")) newProject();
    ImGui::BeginDisabled(!track_);
    ImGui::SetNextItemWidth(-1);
    ImGui::InputTextWithHint("##export", "out.glb or out.bvh", exportPath_, sizeof exportPath_);
    drawExportOptions(showingTimeline_);
    if (ImGui::Button(showingTimeline_ ? "Export timeline" : "Export this clip") && viewport_.character() && track_) exportShown(exportPath_);
    ImGui::EndDisabled();
}

void StudioApp::drawTimeline() {
    const bool busy = job_.busy();
    const TimelineAction a = timelinePanel_.draw(timeline_.timeline(), timeline_.rendered(), showingTimeline_ ? playback_.frame() : 0, busy,
                                                 track_.has_value() && !showingTimeline_);
    handleTimelineAction(a);
    if (timeline_.rendered() && !showingTimeline_) {
        ImGui::SameLine();
        if (ImGui::SmallButton("Play timeline")) showTimelineTrack();
    }
}

void StudioApp::drawBottomPanel() {
    const PanelRects r = layout(settings_.panels);
    ImGui::SetNextWindowPos(r.bottomPos);
    ImGui::SetNextWindowSize(r.bottomSize);
    ImGui::Begin("Playback and timeline", nullptr, kPanelFlags);
    readPanelSize(&PanelSizes::bottom, true);
    if (ImGui::Button(playback_.playing() ? "Pause" : "Play")) playback_.togglePlay();
    ImGui::SameLine();
    ImGui::Checkbox("Loop", &playback_.loop());
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120);
    ImGui::SliderFloat("Speed", &playback_.speed(), 0.1f, 2.0f, "%.2fx");
    ImGui::SameLine();
    ImGui::Text("frame %d / %d   %.2f s / %.2f s", playback_.frame(), std::max(0, playback_.frameCount() - 1), playback_.time(),
                playback_.duration());
    float t = playback_.time();
    ImGui::SetNextItemWidth(-1);
    if (ImGui::SliderFloat("##scrub", &t, 0.0f, std::max(0.0f, playback_.duration()), "%.2f s")) {
        playback_.setPlaying(false);
        playback_.seek(t);
    }
    ImGui::Separator();
    drawTimeline();
    ImGui::End();
}

void StudioApp::drawViewport() {
    const PanelRects r = layout(settings_.panels);
    ImGui::SetNextWindowPos(r.viewPos);
    ImGui::SetNextWindowSize(r.viewSize);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::Begin("Viewport", nullptr, kPanelFlags | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
    viewport_.draw(track_ ? playback_.frame() : 0);
    if (!track_) drawFirstRunHint();
    ImGui::End();
    ImGui::PopStyleVar();
}

bool StudioApp::animating() const {
    const generate::JobState job = job_.state();
    return (playback_.playing() && (track_.has_value() || showingTimeline_)) || job == generate::JobState::Loading ||
           job == generate::JobState::Running || rewriteJob_.state() == rewrite::RewriteState::Running ||
           fineTune_.running();
}

void StudioApp::frame(float dt, double now) {
    pollGeneration();
    pollRewrite();
    if (showingTimeline_ && shownRevision_ != timeline_.revision()) showTimelineTrack();
    timeline_.autosaveIfDue(now);
    playback_.advance(dt);
    handleShortcuts();
    drawMenu();
    drawLeftPanel();
    drawRightPanel();
    drawBottomPanel();
    drawViewport();
    drawDataWindows();
    drawHelpWindows();
    fileMenu_.draw();
    notifications_.draw(now);
}

}  // namespace momask::ui
