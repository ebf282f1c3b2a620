#pragma once
// `momask-studio --soak OUT.json`: does one long session stay healthy? (issue 16; docs/SOAK.md)
//
// Script: one app session, frames paced at 60 Hz, every action through the path its button takes.
//   rounds      --soak-rounds N (default 500), one job each on the generation worker: a generation
//               started like the Generate button (StudioApp::startGeneration), or, about 1 round in
//               4 once the timeline has a clip, an inpaint of a random 0.5-1.5 s range of clip 1
//               started like the timeline's Regenerate range (StudioApp::handleTimelineAction with
//               RegenerateRange). Prompts from a fixed handful, seeds random, lengths uniform in
//               [2 s, --soak-max-seconds (default 6)], capped at the model's longest clip; round 1
//               is a 2 s generation, never cancelled, whose motion is then added to the timeline.
//   cancels     --soak-cancels rounds (default N / 5; drawn from --soak-seed, never round 1; at least
//               one generation and one inpaint when there are two) are cancelled like the Cancel
//               button (StudioApp::cancelGeneration) 0-30 frames after their start (1 in 4 in the
//               frame they start, at least one). The job must end Cancelled, or Finished when it was
//               done before the cancel, and the next round must start.
//   fine-tune   with --soak-finetune-data TAKES: --soak-finetune-cancels trials (default 10) between
//               rounds, spread over the session (the first before the RSS baseline): the fine-tune
//               window's Start (FineTunePanel::start; base: the model in use, no replay, no
//               evaluator, 100000 steps) and its Cancel 0 to --soak-finetune-max-delay (default 4) s
//               later. The job must end (after Cancel it still exports and measures the model at
//               that step: FineTuneJob.h), and its new model folder must be absent or complete
//               (MODEL.md, and MotionModel::load reads it) with no partial folder left beside it.
//               Without TAKES these trials are skipped.
//   memory      VmRSS, malloc'd bytes in use (mallinfo2), threads and open file descriptors after
//               round min(50, N / 2) (the baseline) and after the last round; VmHWM (peak RSS) at
//               the end, and last the RSS after malloc_trim (what of the RSS is free memory kept).
//   model loss  with --soak-model-loss, after the rounds: the model in use is copied to a scratch
//               folder and used from there (StudioApp::useModel), then, one step each (a generation
//               after every change; "reload" = useModel again, so that it must be read again):
//               generates; its weights deleted: still generates (the loaded model is in memory);
//               reload: fails; whole folder deleted, reload: fails (and, with TAKES, a fine-tune of
//               it fails); restored with one file truncated to half, for every file but *.md and
//               *.txt, and with transformer.safetensors one byte short, reload: fails; folder
//               deleted right after the generation starts to load it: either outcome; deleted while
//               it generates: finishes; restored, reload: generates; back on the original model:
//               generates. Every failure must show an error
//               notification ("Generation failed: ..." / "Fine-tune failed: ...") and the app goes on.
// Scratch files live in TMPDIR/momask-soak-PID (removed at the end).
//
// OUT.json: {"rounds", "seed", "wall_seconds", "rounds_by_kind": {"generate", "inpaint"},
//   "generations_finished", "round_ms": {"mean", "max"} (finished rounds), "first_round_ms" (it
//   loads the model), "memory": {"baseline_round", "rss_mb_at_baseline", "rss_mb_at_end",
//   "rss_growth_percent", "rss_growth_checked", "peak_rss_mb", "heap_in_use_mb_at_baseline",
//   "heap_in_use_mb_at_end", "rss_mb_at_end_after_malloc_trim", "threads_at_baseline",
//   "threads_at_end", "fds_at_baseline", "fds_at_end"}, "cancels": {"generate" | "inpaint" |
//   "finetune": {"tried", "cancelled", "finished" (it was done first), "failed", "latency_ms":
//   {"mean", "max"} (Cancel to the job's end); "finetune" also "output_absent", "output_complete",
//   "stop_reasons", "trials" (a line each: when Cancel came, the step it had reported (it reports
//   every 10 steps), how it ended), or "skipped"}}, "max_cancel_latency_ms" (generate and
//   inpaint), "model_loss": {"run", "passed", "steps": [{"name", "expected", "outcome", "message",
//   "notification"}]}, "errors": [...], "passed"}.
// Exit status (exitCode): 0 when passed; 1 when the RSS grew more than 5 % from the baseline to the
// end (checked with at least 50 rounds after the baseline: fewer measure the allocator settling),
// threads or file descriptors grew by more than 16, any error happened (a job failed or an error
// notification came outside the model-loss check, a start was refused, a fine-tune folder was
// half-written) or a model-loss step went otherwise than expected. A generation or inpaint still
// busy 30 s after its cancel (300 s after its start without one), or a fine-tune still running
// 600 s after its Cancel, is stuck: the JSON is written and the process exits with 2 at once (its
// worker cannot be joined). A UI loop that finishes no frame for 120 s (a deadlock): a watchdog
// thread says so and exits with 3.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "engine/generate/GenerationJob.h"

namespace momask::ui {
class StudioApp;
}

namespace momask::studio {

struct SoakOptions {
    std::string output;                   // OUT.json
    int rounds = 500;
    uint64_t seed = 1;
    int cancels = -1;                     // rounds cancelled; -1: rounds / 5
    double maxSeconds = 6.0;              // longest generated clip (at least 2 s)
    std::filesystem::path fineTuneData;   // takes for the fine-tune trials; empty: none
    int fineTuneCancels = 10;
    double fineTuneMaxDelay = 4.0;        // seconds from Start to Cancel: uniform in [0, this]
    bool modelLoss = false;
};

class SoakRun {
public:
    explicit SoakRun(SoakOptions options);
    ~SoakRun();   // stops the watchdog and removes the scratch folder
    SoakRun(const SoakRun&) = delete;
    SoakRun& operator=(const SoakRun&) = delete;

    // Called once per frame after the swap; drives the app. False once finished and written.
    bool afterFrame(ui::StudioApp& app);
    int exitCode() const;

private:
    using Clock = std::chrono::steady_clock;
    enum class Kind { Generate, Inpaint, FineTune };
    enum class Phase { Setup, StartRound, WaitRound, StartFineTune, WaitFineTune, ModelLoss, Done };
    struct RoundPlan {
        Kind kind = Kind::Generate;
        int cancelAfterFrames = -1;   // -1: not cancelled
        int prompt = 0, seed = 1;
        double lengthShare = 0.0;     // of [2 s, max seconds]
        double windowSeconds = 1.0, windowStart = 0.0;   // inpaint: length, start as a share of the free room
    };
    struct CancelStats {
        int tried = 0, cancelled = 0, finished = 0, failed = 0;
        std::vector<double> latencyMs;
        int outputAbsent = 0, outputComplete = 0;   // fine-tune
        std::map<std::string, int> stopReasons;     // fine-tune
        std::vector<std::string> trials;            // fine-tune: one line each
    };
    // One step of the model-loss check: `act` changes the folder and starts the job(s).
    struct LossStep {
        std::string name;
        std::string expected;   // "finished", "failed" or "either"
        std::function<bool(ui::StudioApp&)> act;   // false: could not start (recorded as the outcome)
        bool fineTune = false;                      // the job is the fine-tune's, not the generation's
        std::function<void(ui::StudioApp&)> whileBusy;   // called every frame while the job runs
        std::string outcome, message, notification;
        std::string note;   // what whileBusy did (the message when the job did not fail)
    };

    void plan();
    bool rssChecked() const;   // the RSS limit applies (at least 50 rounds after the baseline)
    void startRound(ui::StudioApp& app);
    void waitRound(ui::StudioApp& app);
    void afterRound(ui::StudioApp& app);   // the fine-tune trial due after this round, the next round, or the end
    void endOfRounds(ui::StudioApp& app);
    void startFineTune(ui::StudioApp& app);
    void waitFineTune(ui::StudioApp& app);
    void checkFineTuneFolder(const std::filesystem::path& out);
    void buildLossSteps();
    void modelLossFrame(ui::StudioApp& app);
    void collectNotifications(ui::StudioApp& app);
    void error(std::string text);
    [[noreturn]] void stuck(const std::string& what);
    void write();
    double sinceMs(Clock::time_point t) const;

    SoakOptions o_;
    std::mt19937_64 rng_;
    std::filesystem::path scratch_;
    Phase phase_ = Phase::Setup;
    Clock::time_point started_;
    std::vector<RoundPlan> plans_;
    std::vector<int> fineTunesAfter_;   // [rounds + 1] trials to run after round r (index r)
    int baselineRound_ = 0;

    // The round (or trial) in progress.
    int round_ = 0;   // 1-based, the last started
    Kind kind_ = Kind::Generate;
    int framesSinceStart_ = 0;
    Clock::time_point jobStart_;
    std::optional<Clock::time_point> cancelledAt_;
    double cancelDelaySeconds_ = 0.0;   // fine-tune
    int fineTuneTrial_ = 0;
    std::filesystem::path fineTuneOut_;
    long long fineTuneStepAtCancel_ = -1;   // the last reported training step when Cancel was pressed
    double fineTuneLatencyMs_ = 0.0;

    std::map<Kind, int> roundsByKind_;
    std::map<Kind, CancelStats> cancels_;
    int finished_ = 0;
    std::vector<double> roundMs_;
    double firstRoundMs_ = 0.0;   // it loads the model
    double rssBaseline_ = 0.0, rssEnd_ = 0.0, peakRss_ = 0.0;
    double heapBaseline_ = 0.0, heapEnd_ = 0.0, rssTrimmed_ = 0.0;
    long threadsBaseline_ = 0, threadsEnd_ = 0;
    int fdsBaseline_ = 0, fdsEnd_ = 0;
    std::vector<std::string> errors_;
    bool collectErrors_ = true;   // error notifications are errors (not during the model-loss check)
    const void* lastNotification_ = nullptr;
    std::vector<std::string> freshErrors_;   // error notifications of this frame

    std::vector<LossStep> lossSteps_;
    size_t lossStep_ = 0;
    bool lossStarted_ = false;
    std::filesystem::path originalModel_, modelCopy_;
    bool lossPassed_ = true;

    std::atomic<int64_t> heartbeat_{0};   // steady-clock ns of the last frame
    std::mutex watchdogMutex_;
    std::condition_variable watchdogWake_;
    bool stopWatchdog_ = false;
    std::thread watchdog_;
};

}  // namespace momask::studio
