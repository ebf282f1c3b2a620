#pragma once
// Playback clock of the viewport: time in seconds over a clip of `duration` seconds.
namespace momask::ui {

class Playback {
public:
    void setDuration(float seconds, float fps);
    // Advances by wall-clock dt (seconds) times speed when playing; wraps when looping, else stops at the end.
    void advance(float dt);
    void togglePlay() { playing_ = !playing_; }
    void setPlaying(bool playing) { playing_ = playing; }
    // Steps whole frames (negative = back), pausing playback.
    void step(int frames);
    void seek(float seconds);

    bool playing() const { return playing_; }
    bool& loop() { return loop_; }
    float& speed() { return speed_; }
    float time() const { return time_; }
    float duration() const { return duration_; }
    float fps() const { return fps_; }
    // The frame shown at the current time, in [0, frameCount).
    int frame() const;
    int frameCount() const;

private:
    float lastFrameTime() const;
    float time_ = 0.0f, duration_ = 0.0f, fps_ = 30.0f, speed_ = 1.0f;
    bool playing_ = false, loop_ = true;
};

}  // namespace momask::ui
