#include "engine/generate/GenerationJob.h"

#include <condition_variable>
#include <mutex>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include "engine/generate/Generator.h"
#include "engine/model/MotionModel.h"

namespace momask::generate {

const char* jobStateName(JobState state) {
    switch (state) {
        case JobState::Idle: return "idle";
        case JobState::Loading: return "loading model";
        case JobState::Running: return "generating";
        case JobState::Finished: return "finished";
        case JobState::Cancelled: return "cancelled";
        case JobState::Failed: return "failed";
    }
    return "?";
}

namespace {
constexpr int kWorkerNice = 10;
}

struct GenerationJob::Shared {
    std::filesystem::path requestedDir;
    int threads = 0;
    std::atomic<bool> cancel{false};

    mutable std::mutex mutex;
    std::condition_variable changed;
    JobState state = JobState::Idle;
    std::shared_ptr<const GenerationProgress> progress;
    std::optional<GenerationResult> result;
    std::string error;
    std::filesystem::path loadedDir;
    double maxSeconds = 0.0;
    std::shared_ptr<Generator> generator;   // touched by the worker only, after the first load

    void set(JobState s) {
        {
            std::lock_guard<std::mutex> lock(mutex);
            state = s;
        }
        changed.notify_all();
    }

    void load() {
        const std::filesystem::path dir =
            requestedDir.empty() ? model::defaultModelDirectory(model::executableDirectory()) : requestedDir;
        auto loaded = std::make_shared<model::MotionModel>(model::MotionModel::load(dir));
        generator = std::make_shared<Generator>(loaded);
        std::lock_guard<std::mutex> lock(mutex);
        loadedDir = dir;
        maxSeconds = loaded->maxFrames() / static_cast<double>(loaded->fps());
    }

    void run(const GenerationTask& task) {
        // The UI thread (and the GL driver's threads) come first: the worker, and the torch threads
        // it starts, run at a lower priority (Linux nice is per thread and inherited), so frames stay
        // smooth while the model uses the idle cores.
        setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), kWorkerNice);
        try {
            if (threads > 0) torch::set_num_threads(threads);
            if (!generator) load();
            set(JobState::Running);
            GenerationResult r = task(
                *generator,
                [this](std::shared_ptr<const GenerationProgress> p) {
                    std::lock_guard<std::mutex> lock(mutex);
                    progress = std::move(p);
                },
                &cancel);
            std::lock_guard<std::mutex> lock(mutex);
            if (r.status == DecodeStatus::Cancelled) {
                state = JobState::Cancelled;
            } else {
                result = std::move(r);
                state = JobState::Finished;
            }
        } catch (const std::exception& e) {
            std::lock_guard<std::mutex> lock(mutex);
            error = e.what();
            state = JobState::Failed;
        }
        changed.notify_all();
    }
};

GenerationJob::GenerationJob(std::filesystem::path modelDir, int threads) : shared_(std::make_shared<Shared>()) {
    shared_->requestedDir = std::move(modelDir);
    shared_->threads = threads;
}

GenerationJob::~GenerationJob() {
    cancel();
    if (worker_.joinable()) worker_.join();
}

bool GenerationJob::start(GenerationRequest request) {
    return start([request = std::move(request)](Generator& g, const ProgressCallback& onStep, const std::atomic<bool>* cancel) {
        return g.generate(request, onStep, cancel);
    });
}

bool GenerationJob::start(GenerationTask task) {
    {
        std::lock_guard<std::mutex> lock(shared_->mutex);
        if (shared_->state == JobState::Loading || shared_->state == JobState::Running) return false;
        shared_->state = shared_->generator ? JobState::Running : JobState::Loading;
        shared_->progress.reset();
        shared_->result.reset();
        shared_->error.clear();
    }
    if (worker_.joinable()) worker_.join();   // the previous run has ended: its state was not busy
    shared_->cancel = false;
    worker_ = std::thread([shared = shared_, task = std::move(task)] { shared->run(task); });
    return true;
}

bool GenerationJob::setModelDirectory(std::filesystem::path modelDir) {
    {
        std::lock_guard<std::mutex> lock(shared_->mutex);
        if (shared_->state == JobState::Loading || shared_->state == JobState::Running) return false;
    }
    if (worker_.joinable()) worker_.join();   // not busy: the worker has finished or is returning
    std::lock_guard<std::mutex> lock(shared_->mutex);
    shared_->requestedDir = std::move(modelDir);
    shared_->generator.reset();
    shared_->loadedDir.clear();
    shared_->maxSeconds = 0.0;
    return true;
}

void GenerationJob::cancel() { shared_->cancel = true; }

void GenerationJob::wait() {
    std::unique_lock<std::mutex> lock(shared_->mutex);
    shared_->changed.wait(lock, [this] { return shared_->state != JobState::Loading && shared_->state != JobState::Running; });
}

JobState GenerationJob::state() const {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    return shared_->state;
}

bool GenerationJob::busy() const {
    const JobState s = state();
    return s == JobState::Loading || s == JobState::Running;
}

std::shared_ptr<const GenerationProgress> GenerationJob::progress() const {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    return shared_->progress;
}

std::optional<GenerationResult> GenerationJob::takeResult() {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    std::optional<GenerationResult> r = std::move(shared_->result);
    shared_->result.reset();
    return r;
}

std::string GenerationJob::error() const {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    return shared_->error;
}

std::filesystem::path GenerationJob::modelDirectory() const {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    return shared_->loadedDir;
}

double GenerationJob::maxSeconds() const {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    return shared_->maxSeconds;
}

}  // namespace momask::generate
