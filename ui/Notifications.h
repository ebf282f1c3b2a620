#pragma once
// Non-blocking notifications (errors, confirmations) shown in a corner and fading after a while.
#include <deque>
#include <string>

namespace momask::ui {

class Notifications {
public:
    enum class Kind { Info, Error };
    void push(Kind kind, std::string text);
    // Draws the live notifications (ImGui) and drops the expired ones; `now` in seconds.
    void draw(double now);
    const std::deque<std::pair<Kind, std::string>>& recent() const { return log_; }

private:
    struct Item { Kind kind; std::string text; double shownAt = -1.0; };
    std::deque<Item> live_;
    std::deque<std::pair<Kind, std::string>> log_;   // the last 50, for the log window and tests
};

}  // namespace momask::ui
