#include "ui/Playback.h"

#include <algorithm>
#include <cmath>

namespace momask::ui {

void Playback::setDuration(float seconds, float fps) {
    duration_ = std::max(0.0f, seconds);
    fps_ = fps > 0 ? fps : 30.0f;
    time_ = std::clamp(time_, 0.0f, lastFrameTime());
}

float Playback::lastFrameTime() const { return std::max(0.0f, (frameCount() - 1) / fps_); }

void Playback::advance(float dt) {
    if (!playing_ || duration_ <= 0.0f) return;
    time_ += dt * speed_;
    const float end = lastFrameTime();
    if (time_ > end || time_ < 0.0f) {
        if (loop_ && end > 0.0f) {
            time_ = std::fmod(std::fmod(time_, end) + end, end);
        } else {
            time_ = std::clamp(time_, 0.0f, end);
            playing_ = false;
        }
    }
}

void Playback::step(int frames) {
    playing_ = false;
    seek((frame() + frames) / fps_);
}

void Playback::seek(float seconds) { time_ = std::clamp(seconds, 0.0f, lastFrameTime()); }

int Playback::frameCount() const { return static_cast<int>(std::lround(duration_ * fps_)); }

int Playback::frame() const {
    const int n = frameCount();
    return n <= 0 ? 0 : std::clamp(static_cast<int>(std::lround(time_ * fps_)), 0, n - 1);
}

}  // namespace momask::ui
