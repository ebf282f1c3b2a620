#pragma once
// Text to motion on a worker thread, for the app (ARCHITECTURE: the UI starts jobs and reads their
// progress; it never waits on one). No torch in this header.
//
//   GenerationJob job(modelDir, threads);   // nothing loads yet
//   job.start(request);                     // returns at once; the worker loads the model the first
//                                           // time (about a second), then runs Generator::generate
//   each UI frame: job.state(), job.progress() (latest per-step snapshot), job.takeResult()
//   job.cancel();                           // the worker stops before its next decoding step
//
// One generation at a time: start() refuses while one is loading or running. The loaded model is
// kept for later requests. The worker runs at nice 10 (the UI first). The destructor cancels and joins the worker. All methods are called from
// one thread (the UI's); the worker only touches the shared state behind a mutex.
#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "engine/generate/GenerationProgress.h"
#include "engine/generate/GenerationRequest.h"

namespace momask::generate {

class Generator;

// A piece of work for the worker: anything that runs the loaded generator (generate, inpaint,
// in-betweening) and reports like Generator::generate.
using GenerationTask = std::function<GenerationResult(Generator&, const ProgressCallback&, const std::atomic<bool>*)>;

enum class JobState {
    Idle,        // nothing started yet
    Loading,     // the worker is loading the model directory
    Running,     // decoding; progress() advances every step
    Finished,    // a result is ready (takeResult), or was taken
    Cancelled,   // cancel() took effect; the previous result, if any, is untouched
    Failed,      // error() says why; the job can be started again
};
const char* jobStateName(JobState state);

class GenerationJob {
public:
    // modelDir: a model directory; empty = the shipped default next to the executable.
    // threads: CPU threads for generation (0 = torch's default). The app leaves one core to the UI.
    GenerationJob(std::filesystem::path modelDir, int threads);
    ~GenerationJob();
    GenerationJob(const GenerationJob&) = delete;
    GenerationJob& operator=(const GenerationJob&) = delete;

    // False (and nothing changes) while a generation is loading or running.
    bool start(GenerationRequest request);
    bool start(GenerationTask task);
    void cancel();
    // Blocks until the job is not Loading or Running (scripted screenshots and tests).
    void wait();

    JobState state() const;
    bool busy() const;
    // The snapshot after the latest decoding step of the current or last run; null before the first.
    std::shared_ptr<const GenerationProgress> progress() const;
    // The finished result, handed over once; nullopt otherwise.
    std::optional<GenerationResult> takeResult();
    std::string error() const;   // the message of the last failure
    // Switches to another model directory (empty: the shipped default), loaded by the next start().
    // False (and nothing changes) while a generation is loading or running.
    bool setModelDirectory(std::filesystem::path modelDir);
    // The model directory once loaded (empty before) and its frame rate / longest clip in seconds.
    std::filesystem::path modelDirectory() const;
    double maxSeconds() const;   // 0 before the model is loaded

private:
    struct Shared;
    std::shared_ptr<Shared> shared_;
    std::thread worker_;
};

}  // namespace momask::generate
