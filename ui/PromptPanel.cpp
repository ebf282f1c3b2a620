#include "ui/PromptPanel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <imgui.h>

#include "ui/Tooltip.h"

namespace momask::ui {

generate::GenerationRequest PromptSettings::request() const {
    generate::GenerationRequest r;
    r.prompts = {prompt};
    r.seconds = seconds;
    r.options.decoding.steps = steps;
    r.options.decoding.guidanceScale = guidance;
    r.options.decoding.seed = static_cast<uint64_t>(seed);
    r.options.samplesPerPrompt = variants;
    return r;
}

PromptPanel::Action PromptPanel::draw(bool busy, double maxSeconds, bool rewriteEnabled, bool rewriting) {
    if (!textSynced_) {
        std::snprintf(text_, sizeof text_, "%s", settings_.prompt.c_str());
        textSynced_ = true;
    }
    ImGui::TextUnformatted("Describe the motion");
    const float lines = ImGui::GetTextLineHeight() * 5.0f;
    if (ImGui::InputTextMultiline("##prompt", text_, sizeof text_, ImVec2(-1, lines), ImGuiInputTextFlags_NoHorizontalScroll))
        settings_.prompt = text_;

    const float top = maxSeconds > 0 ? static_cast<float>(maxSeconds) : 10.0f;
    ImGui::SetNextItemWidth(-90);
    ImGui::SliderFloat("seconds", &settings_.seconds, 0.5f, top, "%.1f s");
    tooltip("Length of the motion, 0.5 s up to the model's longest clip (Ctrl+click to type a value).");
    settings_.seconds = std::clamp(settings_.seconds, 0.5f, top);
    ImGui::SetNextItemWidth(-90);
    ImGui::InputInt("seed", &settings_.seed);
    tooltip("Random seed of the decoding: the same prompt, seed and settings give the same motion; "
            "change it for another take.");
    ImGui::SetNextItemWidth(-90);
    ImGui::SliderInt("steps", &settings_.steps, 1, 48);
    tooltip("Decoding steps L (1-48): how many rounds the transformer fixes tokens in. More steps refine the "
            "motion and take proportionally longer; 16 is the default.");
    ImGui::SetNextItemWidth(-90);
    ImGui::SliderFloat("guidance", &settings_.guidance, 1.0f, 8.0f, "%.1f");
    tooltip("Classifier-free guidance scale (1-8): how strongly the motion follows the text. 1 = off (the model's "
            "unconditioned taste), 4 = default; high values follow the words harder but can look stiff.");
    ImGui::SetNextItemWidth(-90);
    ImGui::SliderInt("variants", &settings_.variants, 1, 8);
    tooltip("Motions generated together for this prompt (1-8), from one batch: pick one under Variants. "
            "Each extra variant adds to the generation time.");
    settings_.steps = std::max(1, settings_.steps);
    settings_.variants = std::clamp(settings_.variants, 1, 8);

    const bool empty = !canGenerate();
    Action action = Action::None;
    if (rewriteEnabled) {
        const ImGuiStyle& style = ImGui::GetStyle();
        const ImVec2 size(ImGui::CalcTextSize("Cancel rewrite |").x + 2.0f * style.FramePadding.x, 0.0f);
        if (rewriting) {
            char label[48];
            std::snprintf(label, sizeof label, "Cancel rewrite %c###rewrite", "|/-\\"[static_cast<int>(ImGui::GetTime() * 8.0) % 4]);
            if (ImGui::Button(label, size)) action = Action::CancelRewrite;
        } else {
            ImGui::BeginDisabled(empty);
            if (ImGui::Button("Rewrite###rewrite", size)) action = Action::Rewrite;
            ImGui::EndDisabled();
            tooltip("Ask the language model to describe the motion in detail and propose a duration");
        }
        ImGui::SameLine();
    }
    if (busy) {
        if (ImGui::Button("Cancel", ImVec2(-1, 0))) action = Action::Cancel;
    } else {
        ImGui::BeginDisabled(empty);
        if (ImGui::Button("Generate  (Ctrl+Enter)", ImVec2(-1, 0))) action = Action::Generate;
        ImGui::EndDisabled();
    }
    if (rewriting) ImGui::TextDisabled("rewriting the prompt...");
    if (offer_) drawOffer(top);
    return action;
}

void PromptPanel::usePrompt(const std::string& prompt, float seconds) {
    settings_.prompt = prompt;
    settings_.seconds = seconds;
    textSynced_ = false;
}

bool PromptPanel::canGenerate() const { return settings_.prompt.find_first_not_of(" \t\r\n") != std::string::npos; }

void PromptPanel::offerRewrite(const rewrite::PromptRewrite& rewrite) {
    offer_ = rewrite;
    std::snprintf(offerText_, sizeof offerText_, "%s", rewrite.description.c_str());
}

void PromptPanel::drawOffer(float maxSeconds) {
    ImGui::Separator();
    ImGui::TextUnformatted("Rewritten prompt (edit, then accept)");
    const float lines = ImGui::GetTextLineHeight() * 7.0f;
    ImGui::InputTextMultiline("##rewritten", offerText_, sizeof offerText_, ImVec2(-1, lines), ImGuiInputTextFlags_NoHorizontalScroll);
    float seconds = static_cast<float>(offer_->seconds);
    ImGui::SetNextItemWidth(-90);
    if (ImGui::SliderFloat("duration", &seconds, 0.5f, maxSeconds, "%.1f s")) offer_->seconds = std::clamp(seconds, 0.5f, maxSeconds);
    if (std::abs(offer_->proposedSeconds - offer_->seconds) > 0.05)
        ImGui::TextDisabled("the model proposed %.1f s", offer_->proposedSeconds);
    const bool empty = std::string(offerText_).find_first_not_of(" \t\r\n") == std::string::npos;
    ImGui::BeginDisabled(empty);
    if (ImGui::Button("Accept")) {
        settings_.prompt = offerText_;
        settings_.seconds = std::clamp(static_cast<float>(offer_->seconds), 0.5f, maxSeconds);
        textSynced_ = false;
        offer_.reset();
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Discard")) offer_.reset();
}

void PromptPanel::drawRewriteSettings(rewrite::RewriteSettings& settings) {
    if (!rewriteSynced_) {
        std::snprintf(baseUrl_, sizeof baseUrl_, "%s", settings.baseUrl.c_str());
        std::snprintf(model_, sizeof model_, "%s", settings.model.c_str());
        rewriteSynced_ = true;
    }
    ImGui::Checkbox("Rewrite button", &settings.enabled);
    tooltip("Show a Rewrite button beside Generate that sends the prompt to the language model below.");
    ImGui::TextWrapped("A language model rewrites casual prompts into detailed motion descriptions, over any "
                       "OpenAI-compatible endpoint on plain http:// (e.g. llama.cpp's llama-server).");
    ImGui::SetNextItemWidth(-90);
    if (ImGui::InputText("base URL", baseUrl_, sizeof baseUrl_)) settings.baseUrl = baseUrl_;
    tooltip("The endpoint up to /v1, e.g. http://127.0.0.1:8080/v1; the app posts to its /chat/completions.");
    ImGui::SetNextItemWidth(-90);
    if (ImGui::InputTextWithHint("model", "(the server's)", model_, sizeof model_)) settings.model = model_;
    tooltip("The language model's name as the endpoint knows it; empty: whatever model the server runs.");
    float timeout = static_cast<float>(settings.timeoutSeconds);
    ImGui::SetNextItemWidth(-90);
    if (ImGui::SliderFloat("timeout", &timeout, 1.0f, 300.0f, "%.0f s", ImGuiSliderFlags_Logarithmic))
        settings.timeoutSeconds = std::clamp(timeout, 1.0f, 300.0f);
    tooltip("How long to wait for the endpoint's answer, 1-300 s, before the rewrite fails.");
    const char* key = std::getenv(rewrite::kApiKeyVariable);
    ImGui::TextDisabled(key && *key ? "API key: from $%s (never saved)" : "API key: none ($%s is not set)", rewrite::kApiKeyVariable);
}

}  // namespace momask::ui
