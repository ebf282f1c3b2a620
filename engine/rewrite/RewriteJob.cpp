#include "engine/rewrite/RewriteJob.h"

#include <utility>

namespace momask::rewrite {

RewriteJob::~RewriteJob() {
    cancel();
    if (worker_.joinable()) worker_.join();
}

bool RewriteJob::start(PromptRewriter rewriter, std::string prompt) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (state_ == RewriteState::Running) return false;
        state_ = RewriteState::Running;
        result_.reset();
        error_.clear();
    }
    if (worker_.joinable()) worker_.join();   // the previous worker has finished
    cancel_ = false;
    worker_ = std::thread([this, rewriter = std::move(rewriter), prompt = std::move(prompt)] {
        try {
            PromptRewrite r = rewriter.rewrite(prompt, &cancel_);
            finish(RewriteState::Finished, std::move(r), {});
        } catch (const std::exception& e) {
            finish(cancel_ ? RewriteState::Cancelled : RewriteState::Failed, std::nullopt, e.what());
        }
    });
    return true;
}

void RewriteJob::finish(RewriteState state, std::optional<PromptRewrite> result, std::string error) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        state_ = state;
        result_ = std::move(result);
        error_ = std::move(error);
    }
    changed_.notify_all();
}

void RewriteJob::cancel() { cancel_ = true; }

void RewriteJob::wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return state_ != RewriteState::Running; });
}

RewriteState RewriteJob::state() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return state_;
}

std::optional<PromptRewrite> RewriteJob::takeResult() {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::exchange(result_, std::nullopt);
}

std::string RewriteJob::error() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return error_;
}

}  // namespace momask::rewrite
