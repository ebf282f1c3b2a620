#pragma once
// Help ▸ Example prompts: the shipped example prompts (ui/ExamplePrompts.h) by category; clicking
// one hands it back, for the prompt box.
#include <optional>
#include <string>
#include <vector>

#include "ui/ExamplePrompts.h"
#include "ui/Notifications.h"

namespace momask::ui {

class ExamplePromptsWindow {
public:
    // Reads the shipped list (assets/prompts/example-prompts.json); a missing or broken one leaves
    // the window empty and says why in `notifications`.
    explicit ExamplePromptsWindow(Notifications& notifications);

    const std::vector<ExamplePrompt>& prompts() const { return prompts_; }
    // Draws the window while *open; the prompt clicked this frame, if any.
    std::optional<ExamplePrompt> draw(bool* open);

private:
    std::vector<ExamplePrompt> prompts_;
    std::string error_;
};

}  // namespace momask::ui
