#include "ui/TimelineController.h"

#include <cmath>
#include <cstdio>

#include "engine/generate/Generator.h"
#include "engine/generate/Inbetweening.h"
#include "engine/timeline/Autosave.h"
#include "engine/timeline/ProjectFile.h"
#include "engine/util/Error.h"

namespace momask::ui {
namespace {

using Kind = TimelineAction::Kind;
constexpr double kAutosaveSeconds = 30.0;

generate::GenerationOptions optionsOf(const PromptSettings& knobs) {
    generate::GenerationOptions o;
    o.decoding.steps = knobs.steps;
    o.decoding.guidanceScale = knobs.guidance;
    o.decoding.seed = static_cast<uint64_t>(knobs.seed);
    return o;
}

}  // namespace

TimelineController::TimelineController(Notifications& notifications, std::filesystem::path autosaveDir)
    : notifications_(notifications), autosaveDir_(std::move(autosaveDir)) {}

void TimelineController::changed() {
    ++revision_;
    rendered_.reset();
    if (!timeline().empty()) {
        rendered_ = timeline().render();
        for (const std::string& note : rendered_->notes) notifications_.push(Notifications::Kind::Info, note);
    }
}

void TimelineController::edit(const std::string& label, const std::function<void(timeline::Timeline&)>& change) {
    try {
        undo_.apply(label, change);
        changed();
    } catch (const std::exception& e) {
        notifications_.push(Notifications::Kind::Error, e.what());
    }
}

void TimelineController::apply(const TimelineAction& a, const motion::Motion* current, const std::string& currentName,
                               const std::optional<timeline::GenerationSettings>& currentSettings) {
    switch (a.kind) {
        case Kind::AddCurrent:
            if (!current) return;
            edit("add " + currentName, [&](timeline::Timeline& t) {
                if (t.empty()) t.setFps(current->fps());
                timeline::Clip clip = timeline::Clip::fromMotion(std::make_shared<const motion::Motion>(*current), currentName,
                                                                 currentSettings ? currentSettings->prompt : currentName);
                clip.settings = currentSettings;
                t.add(std::move(clip));
            });
            break;
        case Kind::Remove: edit("remove clip", [&](timeline::Timeline& t) { t.remove(a.clip); }); break;
        case Kind::MoveLeft:
            if (a.clip > 0) edit("move clip", [&](timeline::Timeline& t) { t.move(a.clip, a.clip - 1); });
            break;
        case Kind::MoveRight:
            if (a.clip + 1 < timeline().clipCount()) edit("move clip", [&](timeline::Timeline& t) { t.move(a.clip, a.clip + 1); });
            break;
        case Kind::Duplicate: edit("duplicate clip", [&](timeline::Timeline& t) { t.duplicate(a.clip); }); break;
        case Kind::Trim: edit("trim clip", [&](timeline::Timeline& t) { t.trim(a.clip, a.first, a.last); }); break;
        case Kind::Rename: edit("rename clip", [&](timeline::Timeline& t) { t.rename(a.clip, a.text); }); break;
        case Kind::SetTransition: edit("change transition", [&](timeline::Timeline& t) { t.setTransition(a.clip, a.transition); }); break;
        default: break;
    }
}

generate::GenerationTask TimelineController::taskFor(const TimelineAction& a, const PromptSettings& knobs, PendingTimelineEdit& pending) {
    const timeline::Timeline snapshot = timeline();
    if (a.clip < 0 || a.clip >= snapshot.clipCount()) return {};
    pending = PendingTimelineEdit{};
    pending.kind = a.kind;
    pending.clipId = snapshot.clip(a.clip).id;
    const generate::GenerationOptions options = optionsOf(knobs);
    if (a.kind == Kind::Regenerate) {
        const timeline::Clip& clip = snapshot.clip(a.clip);
        generate::GenerationRequest r;
        r.prompts = {a.text};
        r.seconds = clip.motion->durationSeconds();
        r.options = options;
        pending.settings = timeline::GenerationSettings{a.text, static_cast<float>(r.seconds), r.options.decoding.seed, knobs.steps,
                                                        knobs.guidance};
        return [r](generate::Generator& g, const generate::ProgressCallback& onStep, const std::atomic<bool>* cancel) {
            return g.generate(r, onStep, cancel);
        };
    }
    if (a.kind == Kind::RegenerateRange) {
        const timeline::Clip& clip = snapshot.clip(a.clip);
        generate::InpaintRequest r;
        r.clip = *clip.motion;
        r.firstFrame = static_cast<int>(std::lround(a.from * clip.motion->fps()));
        r.lastFrame = static_cast<int>(std::lround(a.to * clip.motion->fps()));
        r.prompt = a.text;
        r.options = options;
        pending.settings = clip.settings;
        return [r](generate::Generator& g, const generate::ProgressCallback& onStep, const std::atomic<bool>* cancel) {
            return g.inpaint(r, onStep, cancel);
        };
    }
    if (a.kind == Kind::GenerateInbetween) {
        if (a.clip + 1 >= snapshot.clipCount()) return {};
        pending.nextClipId = snapshot.clip(a.clip + 1).id;
        if (!a.text.empty()) pending.transitionPrompt = a.text;
        timeline::Timeline withPrompt = snapshot;
        timeline::Transition tr = withPrompt.transition(a.clip);
        tr.kind = timeline::TransitionKind::Inbetween;
        tr.generated.reset();
        tr.prompt = pending.transitionPrompt;
        withPrompt.setTransition(a.clip, tr);
        const int transition = a.clip;
        return [withPrompt, transition, options](generate::Generator& g, const generate::ProgressCallback& onStep,
                                                 const std::atomic<bool>* cancel) {
            generate::GenerationResult result;
            const auto window = generate::generateInbetween(g, withPrompt, transition, options, onStep, cancel);
            result.status = window ? generate::DecodeStatus::Completed : generate::DecodeStatus::Cancelled;
            if (window) result.motions.push_back({0, 0, *window});
            return result;
        };
    }
    return {};
}

void TimelineController::finish(const PendingTimelineEdit& pending, generate::GenerationResult result) {
    if (result.motions.empty()) return;
    const int index = timeline().indexOf(pending.clipId);
    if (index < 0) {
        notifications_.push(Notifications::Kind::Error, "The clip was removed while the model worked; its result is dropped");
        return;
    }
    auto motion = std::make_shared<const motion::Motion>(std::move(result.motions.front().motion));
    if (pending.kind == Kind::Regenerate || pending.kind == Kind::RegenerateRange) {
        edit(pending.kind == Kind::Regenerate ? "regenerate clip" : "regenerate range",
             [&](timeline::Timeline& t) { t.replaceMotion(index, motion, pending.settings); });
    } else if (pending.kind == Kind::GenerateInbetween) {
        if (index + 1 >= timeline().clipCount() || timeline().clip(index + 1).id != pending.nextClipId) {
            notifications_.push(Notifications::Kind::Error, "The clips around the transition changed; the in-between is dropped");
            return;
        }
        edit("generate in-between", [&](timeline::Timeline& t) {
            timeline::Transition tr = t.transition(index);
            tr.kind = timeline::TransitionKind::Inbetween;
            tr.prompt = pending.transitionPrompt;
            tr.generated = motion;
            t.setTransition(index, tr);
        });
    }
}

void TimelineController::undo() {
    if (!undo_.canUndo()) return;
    const std::string label = undo_.undoLabel();
    undo_.undo();
    changed();
    notifications_.push(Notifications::Kind::Info, "Undid " + label);
}

void TimelineController::redo() {
    if (!undo_.canRedo()) return;
    undo_.redo();
    changed();
    notifications_.push(Notifications::Kind::Info, "Redid " + undo_.undoLabel());
}

bool TimelineController::open(const std::filesystem::path& file, std::optional<timeline::CharacterBinding>& character) {
    try {
        timeline::Project project = timeline::loadProject(file);
        character = project.character;
        if (character && character->file.is_relative()) character->file = file.parent_path() / character->file;
        undo_.reset(std::move(project.timeline));
        projectPath_ = file;
        changed();
        autosavedRevision_ = revision_;
        if (timeline::hasNewerAutosave(file))
            notifications_.push(Notifications::Kind::Info, "A newer autosave of this project exists: " +
                                                               timeline::autosavePath(file, autosaveDir_).string());
        notifications_.push(Notifications::Kind::Info, "Opened " + file.filename().string());
        return true;
    } catch (const std::exception& e) {
        notifications_.push(Notifications::Kind::Error, e.what());
        return false;
    }
}

bool TimelineController::save(const std::filesystem::path& file, const std::optional<timeline::CharacterBinding>& character) {
    try {
        timeline::Project project;
        project.timeline = timeline();
        project.character = character;
        timeline::saveProject(project, file);
        projectPath_ = file;
        undo_.markSaved();
        timeline::discardAutosave(autosaveFile());
        notifications_.push(Notifications::Kind::Info, "Saved " + file.string());
        return true;
    } catch (const std::exception& e) {
        notifications_.push(Notifications::Kind::Error, e.what());
        return false;
    }
}

void TimelineController::clear() {
    undo_.reset(timeline::Timeline());
    projectPath_.reset();
    changed();
}

bool TimelineController::exportMotion(const motion::Motion& motion, const std::filesystem::path& file, const timeline::ExportOptions& options,
                                      const character::SkinnedMesh& mesh, const character::CharacterRig* rig) {
    try {
        if (file.extension() == ".glb") timeline::exportGlb(mesh, rig, motion, file, options);
        else if (file.extension() == ".bvh") timeline::exportBvh(motion, file, options);
        else throw Error(file.string() + ": export needs a .bvh or .glb file name");
        notifications_.push(Notifications::Kind::Info, "Exported " + file.string());
        return true;
    } catch (const std::exception& e) {
        notifications_.push(Notifications::Kind::Error, e.what());
        return false;
    }
}

std::filesystem::path TimelineController::autosaveFile() const { return timeline::autosavePath(projectPath_, autosaveDir_); }

void TimelineController::autosaveIfDue(double now) {
    if (autosaveDir_.empty() || revision_ == autosavedRevision_ || now - lastAutosave_ < kAutosaveSeconds) return;
    lastAutosave_ = now;
    autosavedRevision_ = revision_;
    try {
        timeline::Project project;
        project.timeline = timeline();
        timeline::saveAutosave(project, autosaveFile());
    } catch (const std::exception& e) {
        notifications_.push(Notifications::Kind::Error, std::string("Autosave failed: ") + e.what());
    }
}

void TimelineController::recoverAutosave() {
    if (autosaveDir_.empty()) return;
    const std::filesystem::path file = timeline::autosavePath(std::nullopt, autosaveDir_);
    if (!std::filesystem::exists(file)) return;
    try {
        timeline::Project project = timeline::recover(file);
        if (project.timeline.empty()) return;
        undo_.reset(timeline::Timeline());
        undo_.push("recover autosave", std::move(project.timeline));
        changed();
        autosavedRevision_ = revision_;
        notifications_.push(Notifications::Kind::Info, "Recovered the unsaved timeline of the last session (" +
                                                           std::to_string(timeline().clipCount()) + " clips) from " + file.string());
    } catch (const std::exception& e) {
        notifications_.push(Notifications::Kind::Error, std::string("Could not recover the autosave: ") + e.what());
    }
}

}  // namespace momask::ui
