#pragma once
// `momask-studio --benchmark OUT.json`: is the UI still smooth while the model generates?
//
// Script (frames paced at 60 Hz like a vsynced window; each frame's work time is measured from the
// start of the frame to after the buffer swap):
//   startup      process start -> first frame on screen
//   warm-up      one generation (loads the model; not measured)
//   idle         180 frames playing the generated motion
//   generating   frames while `rounds` generations of the same request run on the worker
//   still        playback paused, nothing running, no input, for kStillSeconds: the process's CPU
//                time (all threads, getrusage) over that wall time, and the frames drawn (the
//                FramePacer draws only on events and wake-ups then)
// Results: frame-time mean / p95 / max per phase, the ratio generating/idle of the means, frames
// over 100 ms, RSS with the model loaded (VmRSS) and its peak (VmHWM), generation wall time, and
// the still phase's CPU use in % of one core.
#include <chrono>
#include <string>
#include <vector>

namespace momask::ui {
class StudioApp;
}

namespace momask::studio {

class FrameBenchmark {
public:
    FrameBenchmark(std::string output, double seconds, int rounds);

    // Called once per frame after the swap with that frame's work time; drives the app (starts the
    // generations). Returns false once the benchmark is finished and written.
    bool afterFrame(ui::StudioApp& app, double frameMs);
    // In the still phase the main loop must not ask for frames: the pacer decides.
    bool still() const { return phase_ == Phase::Still; }

private:
    enum class Phase { Startup, WarmUp, Idle, Generating, Still, Done };
    static constexpr double kStillSeconds = 6.0;
    void write() const;

    std::string output_;
    double seconds_;
    int rounds_;
    Phase phase_ = Phase::Startup;
    double startupMs_ = 0.0, rssMb_ = 0.0, peakRssMb_ = 0.0;
    int roundsDone_ = 0;
    std::vector<double> idle_, generating_, generationMs_;
    std::chrono::steady_clock::time_point generationStart_, stillStart_;
    double stillCpuStart_ = 0.0, stillCpuPercent_ = 0.0;
    int stillFrames_ = 0;
};

}  // namespace momask::studio
