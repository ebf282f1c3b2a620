#pragma once
// A fine-tune (FineTune.h) on a worker thread, for the app's fine-tune panel: the UI starts it and
// reads its progress every frame; it never waits on it. No torch in this header.
//
//   job.start(request);      // returns at once; false while one runs
//   each frame: job.state(), job.history() (every progress record so far: the loss plot, ETA)
//   job.cancel();            // the loop stops after its current step with a checkpoint; the
//                            // model at that step is still exported and measured, and a request
//                            // with `resume` continues it
//   job.takeResult();        // the report once, after Finished
// The worker runs at nice 10 (the UI first). The destructor cancels and joins it. Methods are called
// from one thread; the worker touches the shared state behind a mutex.
#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "engine/train/FineTune.h"

namespace momask::train {

enum class FineTuneState { Idle, Running, Finished, Failed };
const char* fineTuneStateName(FineTuneState state);   // "idle", "training", "finished", "failed"

class FineTuneJob {
public:
    FineTuneJob();
    ~FineTuneJob();
    FineTuneJob(const FineTuneJob&) = delete;
    FineTuneJob& operator=(const FineTuneJob&) = delete;

    // `request.cancel`, `onProgress` and `console` are the job's own (set here).
    bool start(FineTuneRequest request);
    void cancel();
    // Blocks until the job is not Running (tests).
    void wait();

    FineTuneState state() const;
    bool cancelling() const { return cancel_; }
    std::vector<TrainingProgress> history() const;
    std::optional<FineTuneReport> takeResult();
    std::string error() const;   // of the last failure

private:
    struct Shared;
    std::shared_ptr<Shared> shared_;
    std::atomic<bool> cancel_{false};
    std::thread worker_;
};

}  // namespace momask::train
