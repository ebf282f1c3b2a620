#pragma once
// A prompt rewrite on a worker thread, for the app (the UI never waits on the network):
//
//   RewriteJob job;
//   job.start(PromptRewriter(settings, limits), prompt);   // returns at once
//   each UI frame: job.state(); once Finished, job.takeResult(); once Failed, job.error()
//   job.cancel();                                         // the request stops within about 0.1 s
//
// One rewrite at a time: start() refuses while one runs. The destructor cancels and joins the
// worker. All methods are called from one thread (the UI's).
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "engine/rewrite/PromptRewriter.h"

namespace momask::rewrite {

enum class RewriteState {
    Idle,        // nothing started yet
    Running,     // the request is on its way
    Finished,    // a rewrite is ready (takeResult), or was taken
    Cancelled,   // cancel() took effect
    Failed,      // error() says why; the job can be started again
};

class RewriteJob {
public:
    RewriteJob() = default;
    ~RewriteJob();
    RewriteJob(const RewriteJob&) = delete;
    RewriteJob& operator=(const RewriteJob&) = delete;

    // False (and nothing changes) while a rewrite runs.
    bool start(PromptRewriter rewriter, std::string prompt);
    void cancel();
    void wait();   // blocks until the job is not Running (tests)

    RewriteState state() const;
    std::optional<PromptRewrite> takeResult();   // the finished rewrite, handed over once
    std::string error() const;                   // the message of the last failure

private:
    void finish(RewriteState state, std::optional<PromptRewrite> result, std::string error);

    std::atomic<bool> cancel_{false};
    mutable std::mutex mutex_;   // guards the three below, written by the worker
    std::condition_variable changed_;
    RewriteState state_ = RewriteState::Idle;
    std::optional<PromptRewrite> result_;
    std::string error_;
    std::thread worker_;
};

}  // namespace momask::rewrite
