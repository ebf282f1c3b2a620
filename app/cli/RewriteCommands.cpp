// momask rewrite "PROMPT" [--base-url URL] [--model NAME] [--timeout S] [--max-seconds S]
// Asks an OpenAI-compatible chat-completions endpoint to rewrite a casual prompt into a detailed
// motion description with a proposed duration (SnapMoGen App. C); prints both. The API key, if the
// endpoint needs one, comes from $MOMASK_LLM_API_KEY.
#include <cstdio>
#include <string>

#include "app/cli/Command.h"
#include "engine/rewrite/PromptRewriter.h"

namespace momask::cli {
namespace {

struct RewriteArgs {
    std::string prompt;
    rewrite::RewriteSettings settings;
    rewrite::DurationLimits limits;
};

void run(const RewriteArgs& a) {
    const rewrite::PromptRewrite r = rewrite::PromptRewriter(a.settings, a.limits).rewrite(a.prompt);
    std::printf("description: %s\n", r.description.c_str());
    if (r.seconds != r.proposedSeconds)
        std::printf("seconds: %.2f (the model proposed %g; clamped to %g..%.2f)\n", r.seconds, r.proposedSeconds, a.limits.minSeconds,
                    a.limits.maxSeconds);
    else
        std::printf("seconds: %.2f\n", r.seconds);
}

}  // namespace

void addRewriteCommands(CLI::App& app) {
    static RewriteArgs a;
    CLI::App* cmd = app.add_subcommand(
        "rewrite", "Rewrite a casual prompt into a detailed motion description and a duration with a language model "
                   "(any OpenAI-compatible endpoint over http://; API key from $" + std::string(rewrite::kApiKeyVariable) + ")");
    cmd->add_option("prompt", a.prompt, "the casual prompt, e.g. \"guy waves\"")->required();
    cmd->add_option("--base-url", a.settings.baseUrl, "endpoint base; POST BASE/chat/completions")->capture_default_str();
    cmd->add_option("--model", a.settings.model, "the request's model name (default: none sent, the server's own)");
    cmd->add_option("--timeout", a.settings.timeoutSeconds, "seconds for the whole request")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--max-seconds", a.limits.maxSeconds, "longest duration to propose (default: the shipped model's 320 frames at 30 fps)")
        ->check(CLI::Range(1.0, 600.0));
    cmd->callback([] { run(a); });
}

}  // namespace momask::cli
