#include "engine/rewrite/PromptRewriter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <utility>

#include <nlohmann/json.hpp>

#include "engine/rewrite/HttpClient.h"
#include "engine/util/Error.h"
#include "engine/util/JsonDepth.h"

namespace momask::rewrite {
namespace {

using nlohmann::json;

constexpr double kTemperature = 0.7;   // the instructions ask for creativity; a new press gives a new rewrite
constexpr size_t kExcerptChars = 200;

// SnapMoGen Table 7, with the duration range of our model and a strict JSON answer.
std::string systemPrompt(const DurationLimits& limits) {
    char range[64];
    std::snprintf(range, sizeof range, "from %.0f to %.1f seconds", limits.minSeconds, limits.maxSeconds);
    return std::string(
               "Your task is to rewrite text prompts of user inputs for a text-to-motion generation model inference. "
               "This model generates 3D human motion data from text; you need to understand the intent of the user input "
               "and describe how the human body should move in detail, and give the proper duration of the motion clip, ") +
           range +
           ".\n\nInstructions:\n"
           "1. Make sure the rewritten prompt describes the human motion without major information loss.\n"
           "2. Be related to human body movements; the tool is not able to generate anything else.\n"
           "3. The rewritten prompt should be around 60 words, no more than 100.\n"
           "4. Use a clear, descriptive, and precise tone.\n"
           "5. Be creative and make the motion interesting and expressive.\n"
           "6. Feel free to add physical movement details.\n"
           "7. Answer with only a JSON object {\"description\": \"<the rewritten prompt>\", \"seconds\": <duration as a number>} "
           "and nothing else.\n\n"
           "Examples:\n"
           "Input: Shooting a basketball.\n"
           "Answer: {\"description\": \"The person stands neutrally, then leans forward, spreading their legs wide. They simulate "
           "basketball dribbling with hand gestures, moving their hips side to side. The left hand performs dribbling actions. "
           "They pause, turn left, put the right leg forward, and squat slightly before simulating a basketball shot with a small "
           "jump.\", \"seconds\": 8}\n"
           "Input: Zombie walk.\n"
           "Answer: {\"description\": \"The person shuffles forward with a stiff, dragging motion, one foot scraping the ground as it "
           "moves. The arms hang loosely by the sides, occasionally jerking forward as the person staggers with uneven steps.\", "
           "\"seconds\": 6}";
}

// One line of at most kExcerptChars, whitespace runs collapsed: for error messages.
std::string excerpt(const std::string& text) {
    std::string out;
    for (char c : text) {
        const bool space = c == ' ' || c == '\n' || c == '\r' || c == '\t';
        if (space && (out.empty() || out.back() == ' ')) continue;
        out += space ? ' ' : c;
        if (out.size() >= kExcerptChars) return out + "...";
    }
    if (!out.empty() && out.back() == ' ') out.pop_back();
    return out;
}

std::string trim(const std::string& s) {
    const size_t b = s.find_first_not_of(" \t\r\n");
    return b == std::string::npos ? std::string() : s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

}  // namespace

PromptRewriter::PromptRewriter(RewriteSettings settings, DurationLimits limits)
    : settings_(std::move(settings)), limits_(limits) {}

std::string PromptRewriter::endpoint() const {
    std::string base = settings_.baseUrl;
    while (!base.empty() && base.back() == '/') base.pop_back();
    return base + "/chat/completions";
}

std::string PromptRewriter::requestBody(const std::string& prompt) const {
    json body = {{"messages", json::array({{{"role", "system"}, {"content", systemPrompt(limits_)}},
                                           {{"role", "user"}, {"content", prompt}}})},
                 {"temperature", kTemperature}};
    if (!settings_.model.empty()) body["model"] = settings_.model;
    return body.dump();
}

PromptRewrite PromptRewriter::parseContent(const std::string& content) const {
    const std::string where = endpoint() + ": the model's answer ";
    // Lenient framing: skip a reasoning model's <think> section; the object is from the first '{'
    // to the last '}' (so ```json fences and prose around it fall away).
    const size_t think = content.rfind("</think>");
    const std::string text = think == std::string::npos ? content : content.substr(think + 8);
    const size_t open = text.find('{'), close = text.rfind('}');
    json answer;
    bool tooDeep = false;
    if (open != std::string::npos && close != std::string::npos && close > open)
        answer = parseJsonWithin(std::string_view(text).substr(open, close - open + 1), kMaxJsonDepth, tooDeep);
    if (tooDeep) throw Error(where + "is nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    if (!answer.is_object())
        throw Error(where + "is not a JSON object {\"description\": \"...\", \"seconds\": N}: '" + excerpt(content) + "'");

    PromptRewrite r;
    if (!answer.contains("description")) throw Error(where + "has no \"description\": '" + excerpt(content) + "'");
    if (!answer["description"].is_string()) throw Error(where + "has a \"description\" that is not a string: " + excerpt(answer["description"].dump()));
    r.description = trim(answer["description"].get<std::string>());
    if (r.description.empty()) throw Error(where + "has an empty \"description\"");

    if (!answer.contains("seconds")) throw Error(where + "has no \"seconds\": '" + excerpt(content) + "'");
    const json& seconds = answer["seconds"];
    double s = NAN;
    if (seconds.is_number()) {
        s = seconds.get<double>();
    } else if (seconds.is_string()) {   // "6" or "6 seconds"
        const std::string t = seconds.get<std::string>();
        char* end = nullptr;
        const double v = std::strtod(t.c_str(), &end);
        if (end != t.c_str()) s = v;
    }
    if (!std::isfinite(s) || s <= 0.0)
        throw Error(where + "has \"seconds\": " + excerpt(seconds.dump()) + ", not a positive number of seconds");
    r.proposedSeconds = s;
    r.seconds = std::clamp(s, limits_.minSeconds, limits_.maxSeconds);
    return r;
}

PromptRewrite PromptRewriter::rewrite(const std::string& prompt, const std::atomic<bool>* cancel) const {
    if (trim(prompt).empty()) throw Error("prompt rewriting: the prompt is empty");
    std::vector<HttpHeader> headers = {{"Content-Type", "application/json"}, {"Accept", "application/json"}};
    if (const char* key = std::getenv(kApiKeyVariable); key && *key) headers.emplace_back("Authorization", std::string("Bearer ") + key);
    return parseReply(httpPost(endpoint(), headers, requestBody(prompt), settings_.timeoutSeconds, cancel));
}

PromptRewrite PromptRewriter::parseReply(const HttpResponse& response) const {
    const std::string url = endpoint();
    if (response.status < 200 || response.status > 299)
        throw Error(url + ": HTTP " + std::to_string(response.status) + (response.reason.empty() ? "" : " " + response.reason) +
                    (response.body.empty() ? std::string() : ": " + excerpt(response.body)));

    bool tooDeep = false;
    const json reply = parseJsonWithin(response.body, kMaxJsonDepth, tooDeep);
    if (tooDeep) throw Error(url + ": the reply is nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    if (reply.is_discarded()) throw Error(url + ": the reply is not JSON: '" + excerpt(response.body) + "'");
    if (reply.is_object() && reply.contains("error")) throw Error(url + ": the endpoint answered an error: " + excerpt(reply["error"].dump()));
    const bool hasChoice = reply.is_object() && reply.contains("choices") && reply["choices"].is_array() && !reply["choices"].empty();
    if (!hasChoice) throw Error(url + ": the reply has no choices[0]: '" + excerpt(response.body) + "'");
    const json& choice = reply["choices"][0];
    const bool hasContent = choice.is_object() && choice.contains("message") && choice["message"].is_object() &&
                            choice["message"].contains("content") && choice["message"]["content"].is_string();
    if (!hasContent) throw Error(url + ": the reply has no string at choices[0].message.content: '" + excerpt(response.body) + "'");
    return parseContent(choice["message"]["content"].get<std::string>());
}

}  // namespace momask::rewrite
