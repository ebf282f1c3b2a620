#pragma once
// The prompt panel: what to generate (text, duration, seed, steps, guidance, variants) and the
// Generate / Cancel button; with prompt rewriting on, a Rewrite button and the rewrite it brought
// back, editable, to accept (into the prompt and the duration) or discard. It only edits settings
// and reports the buttons; StudioApp starts the jobs (and handles Ctrl+Enter, ui/Shortcuts.h).
#include <optional>
#include <string>

#include "engine/rewrite/PromptRewriter.h"
#include "engine/generate/GenerationRequest.h"
#include "ui/PromptSettings.h"

namespace momask::ui {

class PromptPanel {
public:
    enum class Action { None, Generate, Cancel, Rewrite, CancelRewrite };

    PromptSettings& settings() { return settings_; }
    // The prompt has text to generate (what enables Generate and Ctrl+Enter).
    bool canGenerate() const;
    // Puts `prompt` and its duration into the prompt box (what clicking an example prompt does).
    void usePrompt(const std::string& prompt, float seconds);
    // Draws into the current ImGui window. busy: a generation is loading or running (the button
    // reads Cancel); maxSeconds: the model's longest clip (0 while unknown); rewriteEnabled: show
    // the Rewrite button; rewriting: a rewrite is on its way (a spinner and its Cancel instead).
    Action draw(bool busy, double maxSeconds, bool rewriteEnabled, bool rewriting);
    // Shows `rewrite` under the buttons until it is accepted or discarded (replacing any shown one).
    void offerRewrite(const rewrite::PromptRewrite& rewrite);
    bool hasOffer() const { return offer_.has_value(); }
    // The prompt rewriting settings (on/off, endpoint, model, timeout) into the current window.
    void drawRewriteSettings(rewrite::RewriteSettings& settings);

private:
    void drawOffer(float maxSeconds);

    PromptSettings settings_;
    char text_[2048] = {};
    bool textSynced_ = false;   // text_ holds settings_.prompt
    std::optional<rewrite::PromptRewrite> offer_;   // the rewrite shown; description edited in offerText_
    char offerText_[2048] = {};
    char baseUrl_[512] = {}, model_[256] = {};   // the settings' text fields while edited
    bool rewriteSynced_ = false;                  // baseUrl_ and model_ hold the settings'
};

}  // namespace momask::ui
