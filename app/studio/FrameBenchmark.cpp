#include "app/studio/FrameBenchmark.h"

#include <algorithm>
#include <cstdio>
#include <numeric>

#include <sys/resource.h>

#include <nlohmann/json.hpp>

#include "app/studio/ProcStatus.h"
#include "engine/util/AtomicFile.h"
#include "ui/StudioApp.h"

namespace momask::studio {
namespace {

constexpr int kIdleFrames = 180;

struct Stats {
    double mean = 0.0, p95 = 0.0, max = 0.0;
    int over100 = 0;
    size_t frames = 0;
};

Stats stats(std::vector<double> ms) {
    Stats s;
    s.frames = ms.size();
    if (ms.empty()) return s;
    std::sort(ms.begin(), ms.end());
    s.mean = std::accumulate(ms.begin(), ms.end(), 0.0) / ms.size();
    s.p95 = ms[std::min(ms.size() - 1, static_cast<size_t>(0.95 * ms.size()))];
    s.max = ms.back();
    s.over100 = static_cast<int>(std::count_if(ms.begin(), ms.end(), [](double v) { return v > 100.0; }));
    return s;
}

// CPU seconds of this process so far, all threads, user + system.
double cpuSeconds() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

nlohmann::json toJson(const Stats& s) {
    return {{"frames", s.frames}, {"mean_ms", s.mean}, {"p95_ms", s.p95}, {"max_ms", s.max}, {"frames_over_100ms", s.over100}};
}

}  // namespace

FrameBenchmark::FrameBenchmark(std::string output, double seconds, int rounds)
    : output_(std::move(output)), seconds_(seconds), rounds_(std::max(1, rounds)) {}

bool FrameBenchmark::afterFrame(ui::StudioApp& app, double frameMs) {
    const bool busy = app.generationState() == generate::JobState::Loading || app.generationState() == generate::JobState::Running;
    switch (phase_) {
        case Phase::Startup:
            startupMs_ = frameMs;   // main passes the time since process start for the first frame
            app.promptSettings().prompt = "a person walks forward, turns around and walks back";
            app.promptSettings().seconds = static_cast<float>(seconds_);
            app.startGeneration();
            phase_ = Phase::WarmUp;
            break;
        case Phase::WarmUp:
            if (!busy) {
                if (app.generationState() != generate::JobState::Finished) {
                    std::fprintf(stderr, "momask-studio: benchmark: the warm-up generation %s: %s\n",
                                 generate::jobStateName(app.generationState()), app.generation().error().c_str());
                    phase_ = Phase::Done;
                    return false;
                }
                rssMb_ = procStatusMb("VmRSS");
                phase_ = Phase::Idle;
            }
            break;
        case Phase::Idle:
            idle_.push_back(frameMs);
            if (static_cast<int>(idle_.size()) == kIdleFrames) {
                app.startGeneration();
                generationStart_ = std::chrono::steady_clock::now();
                phase_ = Phase::Generating;
            }
            break;
        case Phase::Generating:
            generating_.push_back(frameMs);
            if (!busy) {
                generationMs_.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - generationStart_).count());
                if (++roundsDone_ == rounds_) {
                    peakRssMb_ = procStatusMb("VmHWM");
                    app.playback().setPlaying(false);
                    stillStart_ = std::chrono::steady_clock::now();
                    stillCpuStart_ = cpuSeconds();
                    phase_ = Phase::Still;
                    break;
                }
                app.startGeneration();
                generationStart_ = std::chrono::steady_clock::now();
            }
            break;
        case Phase::Still: {
            ++stillFrames_;
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - stillStart_).count();
            if (wall >= kStillSeconds) {
                stillCpuPercent_ = 100.0 * (cpuSeconds() - stillCpuStart_) / wall;
                write();
                phase_ = Phase::Done;
                return false;
            }
            break;
        }
        case Phase::Done:
            return false;
    }
    return true;
}

void FrameBenchmark::write() const {
    const Stats idle = stats(idle_), gen = stats(generating_);
    const double ratio = idle.mean > 0 ? gen.mean / idle.mean : 0.0;
    const nlohmann::json j = {{"startup_to_first_frame_ms", startupMs_},
                              {"clip_seconds", seconds_},
                              {"generations", rounds_},
                              {"generation_wall_ms", generationMs_},
                              {"idle", toJson(idle)},
                              {"generating", toJson(gen)},
                              {"frame_time_ratio_generating_to_idle", ratio},
                              {"rss_model_loaded_mb", rssMb_},
                              {"peak_rss_mb", peakRssMb_},
                              {"still", {{"seconds", kStillSeconds}, {"frames", stillFrames_}, {"cpu_percent_of_one_core", stillCpuPercent_}}}};
    writeFileAtomically(output_, j.dump(2) + "\n");
    std::printf("startup to first frame   %.0f ms\n", startupMs_);
    std::printf("frame time idle          mean %.1f ms, p95 %.1f ms, max %.1f ms (%zu frames)\n", idle.mean, idle.p95, idle.max, idle.frames);
    std::printf("frame time generating    mean %.1f ms, p95 %.1f ms, max %.1f ms (%zu frames, %d over 100 ms)\n", gen.mean, gen.p95,
                gen.max, gen.frames, gen.over100);
    std::printf("ratio generating / idle  %.2f\n", ratio);
    std::printf("RSS with model loaded    %.0f MB (peak %.0f MB)\n", rssMb_, peakRssMb_);
    std::printf("still (paused, no input) %.1f %% of one core, %d frames in %.0f s\n", stillCpuPercent_, stillFrames_, kStillSeconds);
    std::printf("wrote %s\n", output_.c_str());
}

}  // namespace momask::studio
