#include "engine/train/FineTuneJob.h"

#include <condition_variable>
#include <mutex>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace momask::train {

namespace {
constexpr int kWorkerNice = 10;
}

const char* fineTuneStateName(FineTuneState state) {
    switch (state) {
        case FineTuneState::Idle: return "idle";
        case FineTuneState::Running: return "training";
        case FineTuneState::Finished: return "finished";
        case FineTuneState::Failed: return "failed";
    }
    return "?";
}

struct FineTuneJob::Shared {
    mutable std::mutex mutex;
    std::condition_variable changed;
    FineTuneState state = FineTuneState::Idle;
    std::vector<TrainingProgress> history;
    std::optional<FineTuneReport> result;
    std::string error;

    void finish(FineTuneState s) {
        {
            std::lock_guard<std::mutex> lock(mutex);
            state = s;
        }
        changed.notify_all();
    }
};

FineTuneJob::FineTuneJob() : shared_(std::make_shared<Shared>()) {}

FineTuneJob::~FineTuneJob() {
    cancel();
    if (worker_.joinable()) worker_.join();
}

bool FineTuneJob::start(FineTuneRequest request) {
    {
        std::lock_guard<std::mutex> lock(shared_->mutex);
        if (shared_->state == FineTuneState::Running) return false;
        shared_->state = FineTuneState::Running;
        shared_->history.clear();
        shared_->result.reset();
        shared_->error.clear();
    }
    if (worker_.joinable()) worker_.join();
    cancel_ = false;
    request.cancel = &cancel_;
    request.console = nullptr;
    request.onProgress = [shared = shared_](const TrainingProgress& p) {
        std::lock_guard<std::mutex> lock(shared->mutex);
        shared->history.push_back(p);
    };
    worker_ = std::thread([shared = shared_, request = std::move(request)] {
        setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), kWorkerNice);
        try {
            FineTuneReport report = fineTune(request);
            std::lock_guard<std::mutex> lock(shared->mutex);
            shared->result = std::move(report);
        } catch (const std::exception& e) {
            {
                std::lock_guard<std::mutex> lock(shared->mutex);
                shared->error = e.what();
            }
            shared->finish(FineTuneState::Failed);
            return;
        }
        shared->finish(FineTuneState::Finished);
    });
    return true;
}

void FineTuneJob::cancel() { cancel_ = true; }

void FineTuneJob::wait() {
    std::unique_lock<std::mutex> lock(shared_->mutex);
    shared_->changed.wait(lock, [this] { return shared_->state != FineTuneState::Running; });
}

FineTuneState FineTuneJob::state() const {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    return shared_->state;
}

std::vector<TrainingProgress> FineTuneJob::history() const {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    return shared_->history;
}

std::optional<FineTuneReport> FineTuneJob::takeResult() {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    std::optional<FineTuneReport> r = std::move(shared_->result);
    shared_->result.reset();
    return r;
}

std::string FineTuneJob::error() const {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    return shared_->error;
}

}  // namespace momask::train
