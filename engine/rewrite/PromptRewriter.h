#pragma once
// Optional LLM prompt rewriting (SnapMoGen, App. C, Table 7): a casual prompt ("guy waves") becomes
// an expressive description of how the body moves, in the narration style of the captions the model
// was trained on (about 60 words), plus a proposed duration. Any OpenAI-compatible chat-completions
// endpoint does it: llama.cpp's llama-server, vLLM, Ollama's /v1, or a hosted API behind an http
// proxy (HttpClient speaks plain http:// only).
//
//   POST {baseUrl}/chat/completions  {"model", "messages": [system, user], "temperature"}
//   reply {"choices": [{"message": {"content": "{\"description\": \"...\", \"seconds\": 6}"}}]}
//
// The content is asked to be a strict JSON object {"description": "...", "seconds": N}; it is read
// leniently (inside ```json fences, after a <think> section, with prose around the object).
// The API key comes only from the environment (kApiKeyVariable), read at each request and sent as
// "Authorization: Bearer KEY"; it is never part of RewriteSettings, so it is never saved.
#include <atomic>
#include <string>

#include "engine/rewrite/HttpClient.h"

namespace momask::rewrite {

inline constexpr const char* kApiKeyVariable = "MOMASK_LLM_API_KEY";

// Where and how to ask; the app stores these in its settings file, the CLI takes them as flags.
struct RewriteSettings {
    bool enabled = false;                               // off by default: the app shows no Rewrite button
    std::string baseUrl = "http://127.0.0.1:8080/v1";   // llama-server's default address
    std::string model;                                  // the "model" field; empty: not sent (llama-server serves one)
    double timeoutSeconds = 30.0;                       // the whole request, connect to last byte
};

// The durations a proposal is clamped into, in seconds. The default maximum is the shipped model's
// longest clip (maxFrames 320 at 30 fps); the app passes the loaded model's.
struct DurationLimits {
    double minSeconds = 1.0;
    double maxSeconds = 320.0 / 30.0;
};

struct PromptRewrite {
    std::string description;      // the rewritten prompt, trimmed, non-empty
    double seconds = 0.0;         // the proposed duration clamped into the limits
    double proposedSeconds = 0.0; // what the model answered (differs from `seconds` when clamped)
};

class PromptRewriter {
public:
    explicit PromptRewriter(RewriteSettings settings, DurationLimits limits = {});

    // Blocking (call it on a worker thread): asks the endpoint and reads its answer. momask::Error
    // naming the URL and what failed: the transport (HttpClient), a non-2xx status (with an excerpt
    // of the body), a reply without choices[0].message.content, or content without a usable
    // "description" / "seconds". `cancel` as for httpPost.
    PromptRewrite rewrite(const std::string& prompt, const std::atomic<bool>* cancel = nullptr) const;

    std::string endpoint() const;                               // {baseUrl}/chat/completions
    std::string requestBody(const std::string& prompt) const;   // the JSON sent (no key in it)
    // The endpoint's HTTP answer to a rewrite, the part of rewrite() after the request: a 2xx status,
    // a JSON reply without "error", choices[0].message.content a string, read by parseContent.
    // momask::Error naming the URL and what was wrong (never another exception, whatever the bytes;
    // a reply or content nested deeper than kMaxJsonDepth levels is refused, see JsonDepth.h).
    PromptRewrite parseReply(const HttpResponse& response) const;
    // The answer's content (the model's text) to a rewrite; momask::Error naming the field.
    PromptRewrite parseContent(const std::string& content) const;

private:
    RewriteSettings settings_;
    DurationLimits limits_;
};

}  // namespace momask::rewrite
