#include "app/studio/SoakRun.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include "app/studio/ProcStatus.h"
#include "engine/model/MotionModel.h"
#include "engine/util/AtomicFile.h"
#include "ui/StudioApp.h"

namespace momask::studio {
namespace {

namespace fs = std::filesystem;
using generate::JobState;

const char* const kPrompts[] = {
    "a person walks forward",
    "someone jogs forward and slows down",
    "a person waves with the right hand",
    "a man jumps up and down",
    "a person turns around and walks back",
    "a woman steps to the left and crouches",
};
constexpr int kPromptCount = static_cast<int>(sizeof kPrompts / sizeof kPrompts[0]);

constexpr double kMinSeconds = 2.0;
constexpr int kMaxCancelFrames = 30;
constexpr double kCancelLimitMs = 30'000.0;    // a cancelled generation still busy after this is stuck
constexpr double kFineTuneCancelLimitMs = 600'000.0;   // a fine-tune (it still exports and measures its model)
constexpr double kJobLimitMs = 300'000.0;      // an uncancelled one
constexpr int kWatchdogSeconds = 120;          // a UI loop without a frame this long is deadlocked
constexpr double kMaxRssGrowthPercent = 5.0;
constexpr int kMinRoundsAfterBaseline = 50;    // fewer measure the allocator settling, not leaks
constexpr long kMaxThreadGrowth = 16;
constexpr int kMaxFdGrowth = 16;
constexpr int kSettleFrames = 2;               // frames after a fine-tune ends for its panel to report it

const char* kindName(int kind) {
    switch (kind) {
        case 0: return "generate";
        case 1: return "inpaint";
        default: return "finetune";
    }
}

bool busy(JobState s) { return s == JobState::Loading || s == JobState::Running; }

int64_t nowNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

nlohmann::json meanMax(const std::vector<double>& v) {
    if (v.empty()) return {{"mean", nullptr}, {"max", nullptr}, {"count", 0}};
    return {{"mean", std::accumulate(v.begin(), v.end(), 0.0) / v.size()},
            {"max", *std::max_element(v.begin(), v.end())},
            {"count", v.size()}};
}

void fill(char* buffer, size_t size, const std::string& text) { std::snprintf(buffer, size, "%s", text.c_str()); }

}  // namespace

SoakRun::SoakRun(SoakOptions options) : o_(std::move(options)), rng_(o_.seed) {
    o_.rounds = std::max(1, o_.rounds);
    o_.maxSeconds = std::max(kMinSeconds, o_.maxSeconds);
    if (o_.cancels < 0) o_.cancels = o_.rounds / 5;
    o_.cancels = std::min(o_.cancels, o_.rounds - 1);
    if (o_.fineTuneData.empty()) o_.fineTuneCancels = 0;
    scratch_ = fs::temp_directory_path() / ("momask-soak-" + std::to_string(getpid()));
    started_ = Clock::now();
    watchdog_ = std::thread([this] {
        std::unique_lock<std::mutex> lock(watchdogMutex_);
        while (!watchdogWake_.wait_for(lock, std::chrono::seconds(1), [this] { return stopWatchdog_; })) {
            const int64_t beat = heartbeat_.load();
            if (beat != 0 && nowNs() - beat > int64_t{kWatchdogSeconds} * 1'000'000'000) {
                std::fprintf(stderr, "momask-studio: soak: no frame for %d s: the UI thread is stuck (deadlock?)\n", kWatchdogSeconds);
                std::fflush(stderr);
                std::_Exit(3);
            }
        }
    });
}

SoakRun::~SoakRun() {
    {
        std::lock_guard<std::mutex> lock(watchdogMutex_);
        stopWatchdog_ = true;
    }
    watchdogWake_.notify_all();
    if (watchdog_.joinable()) watchdog_.join();
    std::error_code ignored;
    fs::remove_all(scratch_, ignored);
}

double SoakRun::sinceMs(Clock::time_point t) const { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

void SoakRun::error(std::string text) {
    std::fprintf(stderr, "momask-studio: soak: %s\n", text.c_str());
    errors_.push_back(std::move(text));
}

void SoakRun::plan() {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    plans_.resize(o_.rounds);
    for (int i = 0; i < o_.rounds; ++i) {
        RoundPlan& p = plans_[i];
        p.kind = i >= 1 && unit(rng_) < 0.25 ? Kind::Inpaint : Kind::Generate;
        p.prompt = static_cast<int>(rng_() % kPromptCount);
        p.seed = static_cast<int>(rng_() % 100000);
        p.lengthShare = unit(rng_);
        p.windowSeconds = 0.5 + unit(rng_);
        p.windowStart = unit(rng_);
    }
    plans_[0].lengthShare = 0.0;   // 2 s: fits any model; its motion becomes the timeline's clip
    // The cancelled rounds: a random subset of rounds 2..N.
    std::vector<int> candidates(o_.rounds - 1);
    std::iota(candidates.begin(), candidates.end(), 1);
    std::shuffle(candidates.begin(), candidates.end(), rng_);
    candidates.resize(o_.cancels);
    int inpaints = 0;
    for (int i : candidates) {
        plans_[i].cancelAfterFrames = unit(rng_) < 0.25 ? 0 : 1 + static_cast<int>(rng_() % kMaxCancelFrames);
        inpaints += plans_[i].kind == Kind::Inpaint;
    }
    // One cancel in the frame the job starts, which must take effect (the worker checks before its first step).
    if (!candidates.empty() && std::none_of(candidates.begin(), candidates.end(), [&](int i) { return plans_[i].cancelAfterFrames == 0; }))
        plans_[candidates.back()].cancelAfterFrames = 0;
    if (candidates.size() >= 2 && inpaints == 0) plans_[candidates[0]].kind = Kind::Inpaint;
    if (candidates.size() >= 2 && inpaints == static_cast<int>(candidates.size())) plans_[candidates[0]].kind = Kind::Generate;

    baselineRound_ = o_.rounds >= 2 ? std::min(50, o_.rounds / 2) : 0;
    fineTunesAfter_.assign(o_.rounds + 1, 0);
    for (int k = 0; k < o_.fineTuneCancels; ++k) {
        int after = std::max(1, static_cast<int>((k + 0.5) * o_.rounds / o_.fineTuneCancels));
        if (k == 0 && baselineRound_ > 0) after = std::min(after, std::max(1, baselineRound_ - 1));   // allocations settle first
        ++fineTunesAfter_[std::min(after, o_.rounds)];
    }
}

bool SoakRun::afterFrame(ui::StudioApp& app) {
    heartbeat_ = nowNs();
    collectNotifications(app);
    switch (phase_) {
        case Phase::Setup:
            originalModel_ = app.modelDirectory();
            fs::create_directories(scratch_);
            plan();
            startRound(app);
            break;
        case Phase::StartRound: startRound(app); break;
        case Phase::WaitRound: waitRound(app); break;
        case Phase::StartFineTune: startFineTune(app); break;
        case Phase::WaitFineTune: waitFineTune(app); break;
        case Phase::ModelLoss: modelLossFrame(app); break;
        case Phase::Done: return false;
    }
    if (phase_ == Phase::Done) {
        write();
        return false;
    }
    return true;
}

// The notifications pushed since the last frame: Notifications keeps its last 50 in a deque, whose
// elements keep their addresses while others are added or dropped, so the new ones are those after
// the one that was last last frame (fewer than 50 arrive in one frame).
void SoakRun::collectNotifications(ui::StudioApp& app) {
    const auto& log = app.notifications().recent();
    std::vector<const std::pair<ui::Notifications::Kind, std::string>*> fresh;
    for (auto it = log.rbegin(); it != log.rend() && static_cast<const void*>(&*it) != lastNotification_; ++it) fresh.push_back(&*it);
    lastNotification_ = log.empty() ? nullptr : static_cast<const void*>(&log.back());
    for (auto it = fresh.rbegin(); it != fresh.rend(); ++it) {
        if ((*it)->first != ui::Notifications::Kind::Error) continue;
        freshErrors_.push_back((*it)->second);
        if (collectErrors_) error("error notification: " + (*it)->second);
    }
    if (collectErrors_) freshErrors_.clear();   // only the model-loss check reads them
}

void SoakRun::startRound(ui::StudioApp& app) {
    ++round_;
    const RoundPlan& p = plans_[round_ - 1];
    const timeline::Timeline& timeline = app.timeline().timeline();
    kind_ = p.kind == Kind::Inpaint && timeline.clipCount() == 0 ? Kind::Generate : p.kind;
    const double modelMax = app.generation().maxSeconds();   // 0 until the model is loaded
    const double top = modelMax > 0 ? std::min(o_.maxSeconds, modelMax) : kMinSeconds;
    const double low = std::min(kMinSeconds, top);
    ui::PromptSettings& settings = app.promptSettings();
    settings.seed = p.seed;
    bool started = false;
    if (kind_ == Kind::Generate) {
        settings.prompt = kPrompts[p.prompt];
        settings.seconds = static_cast<float>(std::round(10.0 * (low + p.lengthShare * (top - low))) / 10.0);
        started = app.startGeneration();
    } else {
        const double clipSeconds = timeline.clip(0).motion->durationSeconds();
        const double window = std::min(p.windowSeconds, 0.5 * clipSeconds);
        ui::TimelineAction a;
        a.kind = ui::TimelineAction::Kind::RegenerateRange;
        a.clip = 0;
        a.text = kPrompts[p.prompt];
        a.from = static_cast<float>(p.windowStart * (clipSeconds - window));
        a.to = static_cast<float>(a.from + window);
        app.handleTimelineAction(a);
        started = busy(app.generationState());
    }
    ++roundsByKind_[kind_];
    if (!started) {
        error("round " + std::to_string(round_) + ": the " + kindName(static_cast<int>(kind_)) + " could not start");
        phase_ = round_ < o_.rounds ? Phase::StartRound : Phase::Done;
        if (phase_ == Phase::Done) endOfRounds(app);
        return;
    }
    framesSinceStart_ = 0;
    jobStart_ = Clock::now();
    cancelledAt_.reset();
    phase_ = Phase::WaitRound;
    if (p.cancelAfterFrames == 0) {
        ++cancels_[kind_].tried;
        cancelledAt_ = Clock::now();
        app.cancelGeneration();
    }
}

void SoakRun::waitRound(ui::StudioApp& app) {
    ++framesSinceStart_;
    const RoundPlan& p = plans_[round_ - 1];
    const JobState state = app.generationState();
    const bool running = busy(state);
    const bool cancelDue = p.cancelAfterFrames > 0 && !cancelledAt_ && (framesSinceStart_ >= p.cancelAfterFrames || !running);
    if (cancelDue) {
        // Also when the job ended before its cancel moment: Cancel on an idle job must not touch the next.
        ++cancels_[kind_].tried;
        if (running) cancelledAt_ = Clock::now();
        app.cancelGeneration();
    }
    const std::string what = "round " + std::to_string(round_) + " (" + kindName(static_cast<int>(kind_)) + ")";
    if (running) {
        const std::string still = what + ": still " + generate::jobStateName(state);
        if (cancelledAt_ && sinceMs(*cancelledAt_) > kCancelLimitMs) stuck(still + " 30 s after Cancel");
        if (!cancelledAt_ && sinceMs(jobStart_) > kJobLimitMs) stuck(still + " after 300 s");
        return;
    }
    const double ms = sinceMs(jobStart_);
    if (p.cancelAfterFrames >= 0) {
        CancelStats& c = cancels_[kind_];
        if (cancelledAt_) c.latencyMs.push_back(sinceMs(*cancelledAt_));
        if (state == JobState::Cancelled) ++c.cancelled;
        else if (state == JobState::Finished) ++c.finished;
        else {
            ++c.failed;
            error(what + ": cancelled, it ended " + generate::jobStateName(state) + ": " + app.generation().error());
        }
    } else if (state != JobState::Finished) {
        error(what + ": ended " + std::string(generate::jobStateName(state)) + ": " + app.generation().error());
    }
    if (state == JobState::Finished) {
        ++finished_;
        roundMs_.push_back(ms);
    }
    if (round_ == 1) firstRoundMs_ = ms;
    if (round_ == baselineRound_) {
        rssBaseline_ = procStatusMb("VmRSS");
        heapBaseline_ = heapInUseMb();
        threadsBaseline_ = procStatusCount("Threads");
        fdsBaseline_ = openFileDescriptors();
    }
    if (kind_ == Kind::Generate && state == JobState::Finished && app.timeline().timeline().clipCount() == 0 && app.hasMotion()) {
        ui::TimelineAction add;
        add.kind = ui::TimelineAction::Kind::AddCurrent;
        app.handleTimelineAction(add);   // what the timeline's "Add" does: the inpaint rounds work on this clip
        if (app.timeline().timeline().clipCount() != 1) error(what + ": its motion could not be added to the timeline");
    }
    if (round_ % 50 == 0 || round_ == o_.rounds) {
        std::printf("soak: round %d/%d, %d finished, RSS %.0f MB\n", round_, o_.rounds, finished_, procStatusMb("VmRSS"));
        std::fflush(stdout);
    }
    afterRound(app);
}

void SoakRun::afterRound(ui::StudioApp& app) {
    if (fineTunesAfter_[round_] > 0) {
        --fineTunesAfter_[round_];
        phase_ = Phase::StartFineTune;
    } else if (round_ < o_.rounds) {
        phase_ = Phase::StartRound;
    } else {
        endOfRounds(app);
    }
}

void SoakRun::endOfRounds(ui::StudioApp& app) {
    rssEnd_ = procStatusMb("VmRSS");
    heapEnd_ = heapInUseMb();
    threadsEnd_ = procStatusCount("Threads");
    fdsEnd_ = openFileDescriptors();
    peakRss_ = procStatusMb("VmHWM");
    rssTrimmed_ = rssAfterTrimMb();   // after the measurements above: it changes the RSS
    if (o_.modelLoss) {
        buildLossSteps();
        collectErrors_ = false;
        phase_ = Phase::ModelLoss;
    } else {
        phase_ = Phase::Done;
    }
}

void SoakRun::startFineTune(ui::StudioApp& app) {
    ++fineTuneTrial_;
    fineTuneOut_ = scratch_ / ("finetune-" + std::to_string(fineTuneTrial_));
    ui::FineTunePanel& panel = app.fineTune();
    fill(panel.data, sizeof panel.data, o_.fineTuneData.string());
    fill(panel.out, sizeof panel.out, fineTuneOut_.string());
    fill(panel.replay, sizeof panel.replay, "");
    fill(panel.evaluator, sizeof panel.evaluator, "");
    panel.replayShare = 0.0f;
    panel.steps = 100000;
    panel.minutes = 120.0f;
    ++cancels_[Kind::FineTune].tried;
    if (!panel.start(app.modelDirectory(), false)) {
        error("fine-tune trial " + std::to_string(fineTuneTrial_) + ": Start was refused");
        phase_ = round_ < o_.rounds ? Phase::StartRound : Phase::Done;
        if (phase_ == Phase::Done) endOfRounds(app);
        return;
    }
    cancelDelaySeconds_ = std::uniform_real_distribution<double>(0.0, o_.fineTuneMaxDelay)(rng_);
    jobStart_ = Clock::now();
    cancelledAt_.reset();
    fineTuneStepAtCancel_ = -1;
    framesSinceStart_ = -1;   // frames since it stopped, once it has
    phase_ = Phase::WaitFineTune;
}

void SoakRun::waitFineTune(ui::StudioApp& app) {
    ui::FineTunePanel& panel = app.fineTune();
    const train::FineTuneState state = panel.job().state();
    const std::string what = "fine-tune trial " + std::to_string(fineTuneTrial_);
    if (framesSinceStart_ < 0) {
        if (state == train::FineTuneState::Running) {
            if (!cancelledAt_ && sinceMs(jobStart_) >= 1000.0 * cancelDelaySeconds_) {
                cancelledAt_ = Clock::now();
                const std::vector<train::TrainingProgress> history = panel.job().history();
                fineTuneStepAtCancel_ = history.empty() ? -1 : static_cast<long long>(history.back().step);
                panel.job().cancel();   // what the window's Cancel does
            }
            if (cancelledAt_ && sinceMs(*cancelledAt_) > kFineTuneCancelLimitMs) {
                const std::vector<train::TrainingProgress> history = panel.job().history();
                stuck(what + ": still running 600 s after Cancel (pressed " + std::to_string(cancelDelaySeconds_) +
                      " s after Start, at step " +
                      std::to_string(fineTuneStepAtCancel_) + "; last reported step " +
                      (history.empty() ? std::string("none") : std::to_string(history.back().step)) + ")");
            }
            return;
        }
        fineTuneLatencyMs_ = cancelledAt_ ? sinceMs(*cancelledAt_) : 0.0;
        if (cancelledAt_) cancels_[Kind::FineTune].latencyMs.push_back(fineTuneLatencyMs_);
        framesSinceStart_ = 0;
    }
    if (++framesSinceStart_ < kSettleFrames) return;   // the panel's poll reports it (and any error notification)
    CancelStats& c = cancels_[Kind::FineTune];
    char line[256];
    const std::string atCancel =
        fineTuneStepAtCancel_ < 0 ? "no step reported yet" : "step " + std::to_string(fineTuneStepAtCancel_) + " reported";
    std::snprintf(line, sizeof line, "Cancel %.1f s after Start (%s), ended %.0f ms later: %s", cancelDelaySeconds_, atCancel.c_str(),
                  fineTuneLatencyMs_,
                  panel.report() ? (std::string(train::stopReasonName(panel.report()->stage.result.reason)) + " at step " +
                                    std::to_string(panel.report()->stage.result.step)).c_str()
                                 : train::fineTuneStateName(state));
    c.trials.push_back(line);
    std::printf("soak: %s: %s\n", what.c_str(), line);
    std::fflush(stdout);
    if (state == train::FineTuneState::Finished && panel.report()) {
        const std::string reason = train::stopReasonName(panel.report()->stage.result.reason);
        ++c.stopReasons[reason];
        if (panel.report()->stage.result.reason == train::StopReason::Cancelled) ++c.cancelled;
        else ++c.finished;
    } else {
        ++c.failed;
        error(what + ": ended " + train::fineTuneStateName(state) + ": " + panel.job().error());
    }
    checkFineTuneFolder(fineTuneOut_);
    std::error_code ignored;
    fs::remove_all(fineTuneOut_, ignored);
    afterRound(app);
}

// A fine-tune's new model folder is there whole (it loads) or not at all, and nothing partial is
// left beside it.
void SoakRun::checkFineTuneFolder(const fs::path& out) {
    CancelStats& c = cancels_[Kind::FineTune];
    const std::string what = "fine-tune trial " + std::to_string(fineTuneTrial_);
    if (!fs::exists(out)) {
        ++c.outputAbsent;
    } else {
        std::string why;
        if (!fs::is_regular_file(out / "MODEL.md")) why = "no MODEL.md";
        try {
            model::MotionModel::load(out);
        } catch (const std::exception& e) {
            why += (why.empty() ? "" : "; ") + std::string(e.what());
        }
        if (why.empty()) ++c.outputComplete;
        else error(what + ": " + out.string() + " is half-written: " + why);
    }
    const std::string partial = "." + out.filename().string() + ".partial";
    std::error_code e;
    for (const auto& entry : fs::directory_iterator(out.parent_path(), e))
        if (entry.path().filename().string().rfind(partial, 0) == 0) error(what + ": a partial folder is left: " + entry.path().string());
}

void SoakRun::buildLossSteps() {
    modelCopy_ = scratch_ / "model-copy";
    const auto generate = [](ui::StudioApp& a) {
        ui::PromptSettings& s = a.promptSettings();
        s.prompt = "a person walks forward";
        s.seconds = static_cast<float>(kMinSeconds);
        s.seed = 3;
        return a.startGeneration();
    };
    const auto restore = [this] {
        std::error_code ignored;
        fs::remove_all(modelCopy_, ignored);
        fs::copy(originalModel_, modelCopy_, fs::copy_options::recursive);
    };
    const auto reloadAndGenerate = [this, generate](ui::StudioApp& a) { return a.useModel(modelCopy_) && generate(a); };
    const auto step = [this](std::string name, std::string expected, std::function<bool(ui::StudioApp&)> act) {
        LossStep s;
        s.name = std::move(name);
        s.expected = std::move(expected);
        s.act = std::move(act);
        lossSteps_.push_back(std::move(s));
    };

    step("a copy of the model in use generates", "finished", [restore, reloadAndGenerate](ui::StudioApp& a) {
        restore();
        return reloadAndGenerate(a);
    });
    step("its weights deleted: the loaded model still generates", "finished", [this, generate](ui::StudioApp& a) {
        for (const auto& entry : fs::directory_iterator(modelCopy_))
            if (entry.path().extension() == ".safetensors") fs::remove(entry.path());
        return generate(a);
    });
    step("its weights deleted, reloaded", "failed", reloadAndGenerate);
    step("the whole folder deleted, reloaded", "failed", [this, reloadAndGenerate](ui::StudioApp& a) {
        fs::remove_all(modelCopy_);
        return reloadAndGenerate(a);
    });
    if (!o_.fineTuneData.empty()) {
        step("a fine-tune of the deleted folder", "failed", [this](ui::StudioApp& a) {
            ui::FineTunePanel& panel = a.fineTune();
            fill(panel.data, sizeof panel.data, o_.fineTuneData.string());
            fill(panel.out, sizeof panel.out, (scratch_ / "finetune-of-lost").string());
            fill(panel.replay, sizeof panel.replay, "");
            fill(panel.evaluator, sizeof panel.evaluator, "");
            panel.replayShare = 0.0f;
            panel.steps = 100000;
            return panel.start(modelCopy_, false);
        });
        lossSteps_.back().fineTune = true;
    }
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(originalModel_))
        if (entry.is_regular_file() && entry.path().extension() != ".md" && entry.path().extension() != ".txt")
            files.push_back(entry.path().filename());
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files)
        step(file.string() + " truncated to half, reloaded", "failed", [this, restore, reloadAndGenerate, file](ui::StudioApp& a) {
            restore();
            fs::resize_file(modelCopy_ / file, fs::file_size(modelCopy_ / file) / 2);
            return reloadAndGenerate(a);
        });
    if (fs::exists(originalModel_ / "transformer.safetensors"))
        step("transformer.safetensors missing its last byte, reloaded", "failed", [this, restore, reloadAndGenerate](ui::StudioApp& a) {
            restore();
            const fs::path file = modelCopy_ / "transformer.safetensors";
            fs::resize_file(file, fs::file_size(file) - 1);
            return reloadAndGenerate(a);
        });
    step("the folder deleted while the generation loads it", "either", [this, restore, reloadAndGenerate](ui::StudioApp& a) {
        restore();
        const bool started = reloadAndGenerate(a);
        fs::remove_all(modelCopy_);
        return started;
    });
    step("the folder deleted while it generates", "finished", [restore, reloadAndGenerate](ui::StudioApp& a) {
        restore();
        return reloadAndGenerate(a);
    });
    lossSteps_.back().whileBusy = [this](ui::StudioApp& a) {
        if (a.generationState() != JobState::Running || !fs::exists(modelCopy_)) return;
        fs::remove_all(modelCopy_);
        lossSteps_[lossStep_].note = "deleted while it was generating";
    };
    step("restored, reloaded", "finished", [restore, reloadAndGenerate](ui::StudioApp& a) {
        restore();
        return reloadAndGenerate(a);
    });
    step("back on the original model", "finished",
         [this, generate](ui::StudioApp& a) { return a.useModel(originalModel_) && generate(a); });
}

void SoakRun::modelLossFrame(ui::StudioApp& app) {
    if (lossStep_ >= lossSteps_.size()) {
        std::error_code ignored;
        fs::remove_all(modelCopy_, ignored);
        phase_ = Phase::Done;
        return;
    }
    LossStep& s = lossSteps_[lossStep_];
    if (!lossStarted_) {
        freshErrors_.clear();
        bool started = false;
        try {
            started = s.act(app);
        } catch (const std::exception& e) {
            s.message = e.what();
        }
        if (!started) {
            s.outcome = "not started";
            lossPassed_ = false;
            std::fprintf(stderr, "momask-studio: soak: model loss, %s: not started %s\n", s.name.c_str(), s.message.c_str());
            ++lossStep_;
            return;
        }
        lossStarted_ = true;
        jobStart_ = Clock::now();
        framesSinceStart_ = -1;
        return;
    }
    std::string outcome, message;
    if (s.fineTune) {
        const train::FineTuneState state = app.fineTune().job().state();
        if (state == train::FineTuneState::Running) {
            if (sinceMs(jobStart_) > kCancelLimitMs) app.fineTune().job().cancel();
            if (sinceMs(jobStart_) > kCancelLimitMs + kFineTuneCancelLimitMs) stuck("model loss, " + s.name + ": still training");
            return;
        }
        if (framesSinceStart_ < 0) framesSinceStart_ = 0;
        if (++framesSinceStart_ < kSettleFrames) return;
        outcome = train::fineTuneStateName(state);
        message = app.fineTune().job().error();
        if (fs::exists(scratch_ / "finetune-of-lost")) {
            outcome = "left a folder";
            std::error_code ignored;
            fs::remove_all(scratch_ / "finetune-of-lost", ignored);
        }
    } else {
        const JobState state = app.generationState();
        if (busy(state)) {
            if (s.whileBusy) s.whileBusy(app);
            if (sinceMs(jobStart_) > kJobLimitMs) stuck("model loss, " + s.name + ": still " + generate::jobStateName(state));
            return;
        }
        outcome = state == JobState::Finished ? "finished" : state == JobState::Failed ? "failed" : generate::jobStateName(state);
        message = app.generation().error();
    }
    s.outcome = outcome;
    s.message = outcome == "failed" ? message : s.note;
    for (const std::string& n : freshErrors_)
        if (n.find("failed") != std::string::npos) {
            s.notification = n;
            break;
        }
    const bool failedWithNote = outcome == "failed" && !s.notification.empty();
    const bool ok = s.expected == "finished" ? outcome == "finished" && s.notification.empty()
                    : s.expected == "failed" ? failedWithNote
                                             : outcome == "finished" || failedWithNote;
    if (!ok) {
        lossPassed_ = false;
        std::fprintf(stderr, "momask-studio: soak: model loss, %s: expected %s, got %s (%s) notification '%s'\n", s.name.c_str(),
                     s.expected.c_str(), outcome.c_str(), message.c_str(), s.notification.c_str());
    }
    lossStarted_ = false;
    ++lossStep_;
}

[[noreturn]] void SoakRun::stuck(const std::string& what) {
    error("stuck: " + what);
    rssEnd_ = procStatusMb("VmRSS");
    peakRss_ = procStatusMb("VmHWM");
    write();
    std::error_code ignored;
    fs::remove_all(scratch_, ignored);   // the destructor will not run
    std::fflush(stdout);
    std::fflush(stderr);
    std::_Exit(2);
}

bool SoakRun::rssChecked() const { return baselineRound_ > 0 && o_.rounds - baselineRound_ >= kMinRoundsAfterBaseline; }

int SoakRun::exitCode() const {
    if (!errors_.empty() || !lossPassed_) return 1;
    if (rssChecked() && rssBaseline_ > 0 && 100.0 * (rssEnd_ - rssBaseline_) / rssBaseline_ > kMaxRssGrowthPercent) return 1;
    if (baselineRound_ > 0 && (threadsEnd_ - threadsBaseline_ > kMaxThreadGrowth || fdsEnd_ - fdsBaseline_ > kMaxFdGrowth)) return 1;
    return 0;
}

void SoakRun::write() {
    const double growth = rssBaseline_ > 0 ? 100.0 * (rssEnd_ - rssBaseline_) / rssBaseline_ : 0.0;
    nlohmann::json cancels = nlohmann::json::object();
    double maxLatency = 0.0;
    for (Kind k : {Kind::Generate, Kind::Inpaint, Kind::FineTune}) {
        const CancelStats& c = cancels_[k];
        nlohmann::json j = {{"tried", c.tried}, {"cancelled", c.cancelled}, {"finished", c.finished}, {"failed", c.failed},
                            {"latency_ms", meanMax(c.latencyMs)}};
        if (k == Kind::FineTune) {
            if (o_.fineTuneData.empty()) {
                j = {{"skipped", "no --soak-finetune-data"}};
            } else {
                j["output_absent"] = c.outputAbsent;
                j["output_complete"] = c.outputComplete;
                j["stop_reasons"] = c.stopReasons;
                j["trials"] = c.trials;
            }
        }
        if (k != Kind::FineTune)
            for (double ms : c.latencyMs) maxLatency = std::max(maxLatency, ms);
        cancels[kindName(static_cast<int>(k))] = j;
    }
    nlohmann::json steps = nlohmann::json::array();
    for (const LossStep& s : lossSteps_)
        steps.push_back({{"name", s.name}, {"expected", s.expected}, {"outcome", s.outcome}, {"message", s.message},
                         {"notification", s.notification}});
    const int code = exitCode();
    const nlohmann::json j = {
        {"rounds", round_},
        {"rounds_planned", o_.rounds},
        {"seed", o_.seed},
        {"max_clip_seconds", o_.maxSeconds},
        {"wall_seconds", sinceMs(started_) / 1000.0},
        {"rounds_by_kind", {{"generate", roundsByKind_[Kind::Generate]}, {"inpaint", roundsByKind_[Kind::Inpaint]}}},
        {"generations_finished", finished_},
        {"round_ms", meanMax(roundMs_)},
        {"first_round_ms", firstRoundMs_},
        {"memory",
         {{"baseline_round", baselineRound_},
          {"rss_mb_at_baseline", rssBaseline_},
          {"rss_mb_at_end", rssEnd_},
          {"rss_growth_percent", growth},
          {"rss_growth_checked", rssChecked()},
          {"peak_rss_mb", peakRss_},
          {"heap_in_use_mb_at_baseline", heapBaseline_},
          {"heap_in_use_mb_at_end", heapEnd_},
          {"rss_mb_at_end_after_malloc_trim", rssTrimmed_},
          {"threads_at_baseline", threadsBaseline_},
          {"threads_at_end", threadsEnd_},
          {"fds_at_baseline", fdsBaseline_},
          {"fds_at_end", fdsEnd_}}},
        {"cancels", cancels},
        {"max_cancel_latency_ms", maxLatency},
        {"model_loss",
         {{"run", o_.modelLoss}, {"passed", o_.modelLoss ? nlohmann::json(lossPassed_) : nlohmann::json(nullptr)}, {"steps", steps}}},
        {"errors", errors_},
        {"passed", code == 0}};
    writeFileAtomically(o_.output, j.dump(2) + "\n");
    std::printf("soak: %d rounds (%d finished) in %.0f s\n", round_, finished_, sinceMs(started_) / 1000.0);
    std::printf("soak: RSS %.1f MB after round %d, %.1f MB at the end (%+.2f %%), peak %.1f MB; heap in use %.1f -> %.1f MB; "
                "RSS after malloc_trim %.1f MB\n",
                rssBaseline_, baselineRound_, rssEnd_, growth, peakRss_, heapBaseline_, heapEnd_, rssTrimmed_);
    for (Kind k : {Kind::Generate, Kind::Inpaint, Kind::FineTune}) {
        const CancelStats& c = cancels_[k];
        std::printf("soak: cancels of %-8s %d tried: %d cancelled, %d finished first, %d failed\n", kindName(static_cast<int>(k)), c.tried,
                    c.cancelled, c.finished, c.failed);
    }
    const std::vector<double>& ft = cancels_[Kind::FineTune].latencyMs;
    std::printf("soak: longest cancel %.0f ms (generate, inpaint), %.0f ms (fine-tune); model-loss check %s; %zu errors; %s\n", maxLatency,
                ft.empty() ? 0.0 : *std::max_element(ft.begin(), ft.end()),
                o_.modelLoss ? (lossPassed_ ? "passed" : "FAILED") : "not run", errors_.size(), code == 0 ? "passed" : "FAILED");
    std::printf("wrote %s\n", o_.output.c_str());
    std::fflush(stdout);
}

}  // namespace momask::studio
