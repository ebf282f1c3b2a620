// LLM prompt rewriting (SnapMoGen App. C) against a local OpenAI-compatible server: the request it
// sends (model, prompt, the API key only from the environment), the answers it accepts (fenced,
// chunked, with prose), the ones it refuses with the field named, and the background job.
#include "engine/rewrite/PromptRewriter.h"

#include <chrono>
#include <cstdlib>
#include <optional>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "LocalHttpServer.h"
#include "TestData.h"
#include "engine/rewrite/RewriteJob.h"

using namespace momask;
using rewrite::PromptRewriter;
using rewrite::RewriteSettings;
using test::LocalHttpServer;

namespace {

const std::string kGood = R"({"description": "The person raises the right hand to shoulder height and waves it side to side three times, smiling.", "seconds": 4})";

RewriteSettings settingsFor(const LocalHttpServer& server, double timeout = 2.0) {
    RewriteSettings s;
    s.enabled = true;
    s.baseUrl = server.baseUrl();
    s.model = "tiny-llm";
    s.timeoutSeconds = timeout;
    return s;
}

// Sets (or, with nullopt, unsets) the API key variable for one scope, then puts back what was there.
class ApiKeyScope {
public:
    explicit ApiKeyScope(const std::optional<std::string>& key) {
        if (const char* old = std::getenv(rewrite::kApiKeyVariable)) saved_ = old;
        if (key) ::setenv(rewrite::kApiKeyVariable, key->c_str(), 1);
        else ::unsetenv(rewrite::kApiKeyVariable);
    }
    ~ApiKeyScope() {
        if (saved_) ::setenv(rewrite::kApiKeyVariable, saved_->c_str(), 1);
        else ::unsetenv(rewrite::kApiKeyVariable);
    }

private:
    std::optional<std::string> saved_;
};

std::string rewriteError(const LocalHttpServer& server) {
    return test::errorOf([&] { PromptRewriter(settingsFor(server)).rewrite("guy waves"); });
}

}  // namespace

TEST(PromptRewriter, GoodAnswerGivesDescriptionAndSeconds) {
    LocalHttpServer server(LocalHttpServer::reply(200, "OK", LocalHttpServer::chatReply(kGood)));
    const rewrite::PromptRewrite r = PromptRewriter(settingsFor(server)).rewrite("guy waves");
    EXPECT_EQ(r.description.rfind("The person raises the right hand", 0), 0u) << r.description;
    EXPECT_DOUBLE_EQ(r.seconds, 4.0);
    EXPECT_DOUBLE_EQ(r.proposedSeconds, 4.0);
}

TEST(PromptRewriter, FencedAnswerInAChunkedReply) {
    const std::string content = "Sure! Here is the rewrite:\n```json\n" + kGood + "\n```\n";
    LocalHttpServer server(LocalHttpServer::chunkedReply(LocalHttpServer::chatReply(content), 16));
    const rewrite::PromptRewrite r = PromptRewriter(settingsFor(server)).rewrite("guy waves");
    EXPECT_NE(r.description.find("waves it side to side"), std::string::npos);
    EXPECT_DOUBLE_EQ(r.seconds, 4.0);
}

TEST(PromptRewriter, RequestCarriesModelPromptAndTheKeyOnlyWhenSet) {
    LocalHttpServer server(LocalHttpServer::reply(200, "OK", LocalHttpServer::chatReply(kGood)));
    {
        ApiKeyScope key(std::string("sk-test-123"));
        PromptRewriter(settingsFor(server)).rewrite("guy waves");
        const std::string req = server.lastRequest();
        EXPECT_EQ(req.rfind("POST /v1/chat/completions HTTP/1.1\r\n", 0), 0u) << req;
        EXPECT_NE(req.find("\r\nAuthorization: Bearer sk-test-123\r\n"), std::string::npos) << req;
        const nlohmann::json body = nlohmann::json::parse(req.substr(req.find("\r\n\r\n") + 4));
        EXPECT_EQ(body["model"], "tiny-llm");
        ASSERT_EQ(body["messages"].size(), 2u);
        EXPECT_EQ(body["messages"][0]["role"], "system");
        EXPECT_NE(body["messages"][0]["content"].get<std::string>().find("\"seconds\""), std::string::npos);
        EXPECT_EQ(body["messages"][1]["role"], "user");
        EXPECT_EQ(body["messages"][1]["content"], "guy waves");
        EXPECT_TRUE(body["temperature"].is_number());
    }
    {
        ApiKeyScope noKey(std::nullopt);
        PromptRewriter(settingsFor(server)).rewrite("guy waves");
        EXPECT_EQ(server.lastRequest().find("Authorization"), std::string::npos) << server.lastRequest();
    }
    RewriteSettings unnamed = settingsFor(server);
    unnamed.model.clear();
    EXPECT_EQ(nlohmann::json::parse(PromptRewriter(unnamed).requestBody("x")).count("model"), 0u);
}

TEST(PromptRewriter, Http500IsReportedWithStatusAndBody) {
    LocalHttpServer server(LocalHttpServer::reply(500, "Internal Server Error", "{\"error\": \"model not loaded\"}"));
    const std::string e = rewriteError(server);
    EXPECT_NE(e.find(server.baseUrl() + "/chat/completions: HTTP 500 Internal Server Error"), std::string::npos) << e;
    EXPECT_NE(e.find("model not loaded"), std::string::npos) << e;
}

TEST(PromptRewriter, MalformedRepliesNameWhatIsWrong) {
    const std::pair<std::string, std::string> cases[] = {
        {"<html>busy</html>", "the reply is not JSON"},
        {R"({"choices": []})", "no choices[0]"},
        {R"({"choices": [{"message": {"role": "assistant"}}]})", "choices[0].message.content"},
        {R"({"error": {"message": "unknown model"}})", "unknown model"},
        {LocalHttpServer::chatReply("I cannot help with that."), "not a JSON object"},
        {LocalHttpServer::chatReply(R"({"seconds": 4})"), "no \"description\""},
        {LocalHttpServer::chatReply(R"({"description": 7, "seconds": 4})"), "\"description\" that is not a string"},
        {LocalHttpServer::chatReply(R"({"description": "  ", "seconds": 4})"), "empty \"description\""},
        {LocalHttpServer::chatReply(R"({"description": "waves"})"), "no \"seconds\""},
        {LocalHttpServer::chatReply(R"({"description": "waves", "seconds": -2})"), "\"seconds\": -2, not a positive"},
        {LocalHttpServer::chatReply(R"({"description": "waves", "seconds": "soon"})"), "\"seconds\": \"soon\""},
    };
    for (const auto& [body, expected] : cases) {
        LocalHttpServer server(LocalHttpServer::reply(200, "OK", body));
        const std::string e = rewriteError(server);
        EXPECT_NE(e.find(server.baseUrl() + "/chat/completions: "), std::string::npos) << e;
        EXPECT_NE(e.find(expected), std::string::npos) << body << " -> " << e;
    }
}

TEST(PromptRewriter, ParseReplyReadsAResponseWithoutANetwork) {
    const PromptRewriter rewriter{RewriteSettings{}};
    rewrite::HttpResponse ok;
    ok.status = 200;
    ok.body = LocalHttpServer::chatReply(kGood);
    EXPECT_DOUBLE_EQ(rewriter.parseReply(ok).seconds, 4.0);
    rewrite::HttpResponse busy{503, "Service Unavailable", "loading"};
    EXPECT_EQ(test::errorOf([&] { rewriter.parseReply(busy); }),
              "http://127.0.0.1:8080/v1/chat/completions: HTTP 503 Service Unavailable: loading");
}

// Found by the answer fuzzer (tests/fuzz/FuzzHttpAnswer.cpp): an "error" or a content field nested
// 100 000 levels deep parsed fine, then overflowed the stack when the error message quoted it.
TEST(PromptRewriter, DeeplyNestedRepliesAreRefusedWithoutOverflowingTheStack) {
    const PromptRewriter rewriter{RewriteSettings{}};
    const std::string deep = std::string(100000, '[') + std::string(100000, ']');
    rewrite::HttpResponse error{200, "OK", "{\"error\": " + deep + "}"};
    EXPECT_EQ(test::errorOf([&] { rewriter.parseReply(error); }),
              "http://127.0.0.1:8080/v1/chat/completions: the reply is nested deeper than 64 levels");
    const std::string content = "{\"description\": " + deep + ", \"seconds\": 4}";
    EXPECT_NE(test::errorOf([&] { rewriter.parseContent(content); }).find("the model's answer is nested deeper than 64 levels"),
              std::string::npos);
    rewrite::HttpResponse wrapped{200, "OK", LocalHttpServer::chatReply(content)};
    EXPECT_NE(test::errorOf([&] { rewriter.parseReply(wrapped); }).find("nested deeper than 64 levels"), std::string::npos);
    // Shallower nesting is quoted as before.
    rewrite::HttpResponse shallow{200, "OK", "{\"error\": [[[\"overloaded\"]]]}"};
    EXPECT_NE(test::errorOf([&] { rewriter.parseReply(shallow); }).find("answered an error: [[[\"overloaded\"]]]"), std::string::npos);
}

TEST(PromptRewriter, SecondsAreClampedIntoTheModelsRange) {
    const PromptRewriter rewriter(RewriteSettings{}, rewrite::DurationLimits{1.0, 320.0 / 30.0});
    const rewrite::PromptRewrite longer = rewriter.parseContent(R"({"description": "jogs", "seconds": 30})");
    EXPECT_DOUBLE_EQ(longer.seconds, 320.0 / 30.0);
    EXPECT_DOUBLE_EQ(longer.proposedSeconds, 30.0);
    EXPECT_DOUBLE_EQ(rewriter.parseContent(R"({"description": "jumps", "seconds": 0.2})").seconds, 1.0);
    EXPECT_DOUBLE_EQ(rewriter.parseContent(R"({"description": "waves", "seconds": "6 seconds"})").seconds, 6.0);
    const PromptRewriter shortModel(RewriteSettings{}, rewrite::DurationLimits{1.0, 5.0});
    EXPECT_DOUBLE_EQ(shortModel.parseContent(R"({"description": "walks", "seconds": 8})").seconds, 5.0);
}

TEST(PromptRewriter, ReasoningAndProseAroundTheObjectAreSkipped) {
    const PromptRewriter rewriter{RewriteSettings{}};
    const rewrite::PromptRewrite r =
        rewriter.parseContent("<think>maybe {\"description\": \"no\"}</think>\nAnswer: " + kGood + "\nHope this helps.");
    EXPECT_EQ(r.description.rfind("The person raises", 0), 0u);
    EXPECT_EQ(PromptRewriter(RewriteSettings{}).endpoint(), "http://127.0.0.1:8080/v1/chat/completions");
    RewriteSettings slash;
    slash.baseUrl = "http://host:1234/v1/";
    EXPECT_EQ(PromptRewriter(slash).endpoint(), "http://host:1234/v1/chat/completions");
}

TEST(PromptRewriter, UnreachableEndpointsSayWhatFailed) {
    LocalHttpServer hung("");
    const auto start = std::chrono::steady_clock::now();
    const std::string timeout = test::errorOf([&] { PromptRewriter(settingsFor(hung, 0.3)).rewrite("guy waves"); });
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.5);
    EXPECT_NE(timeout.find(hung.baseUrl() + "/chat/completions"), std::string::npos) << timeout;
    EXPECT_NE(timeout.find("timed out after 0.3 s"), std::string::npos) << timeout;

    RewriteSettings refused;
    refused.baseUrl = "http://127.0.0.1:" + std::to_string(LocalHttpServer::closedPort()) + "/v1";
    const std::string e = test::errorOf([&] { PromptRewriter(refused).rewrite("guy waves"); });
    EXPECT_NE(e.find(refused.baseUrl + "/chat/completions"), std::string::npos) << e;
    EXPECT_NE(e.find("connection refused"), std::string::npos) << e;

    EXPECT_NE(test::errorOf([] { PromptRewriter(RewriteSettings{}).rewrite("  "); }).find("prompt is empty"), std::string::npos);
}

TEST(RewriteJob, RunsInTheBackgroundAndHandsTheResultOverOnce) {
    LocalHttpServer server(LocalHttpServer::reply(200, "OK", LocalHttpServer::chatReply(kGood)));
    rewrite::RewriteJob job;
    EXPECT_EQ(job.state(), rewrite::RewriteState::Idle);
    ASSERT_TRUE(job.start(PromptRewriter(settingsFor(server)), "guy waves"));
    job.wait();
    ASSERT_EQ(job.state(), rewrite::RewriteState::Finished) << job.error();
    const std::optional<rewrite::PromptRewrite> r = job.takeResult();
    ASSERT_TRUE(r.has_value());
    EXPECT_DOUBLE_EQ(r->seconds, 4.0);
    EXPECT_FALSE(job.takeResult().has_value());

    LocalHttpServer failing(LocalHttpServer::reply(404, "Not Found", "no such route"));
    ASSERT_TRUE(job.start(PromptRewriter(settingsFor(failing)), "guy waves"));
    job.wait();
    EXPECT_EQ(job.state(), rewrite::RewriteState::Failed);
    EXPECT_NE(job.error().find("HTTP 404"), std::string::npos) << job.error();
}

TEST(RewriteJob, CancelEndsAHungRequestAndRefusesASecondStartMeanwhile) {
    LocalHttpServer hung("");
    rewrite::RewriteJob job;
    const auto start = std::chrono::steady_clock::now();
    ASSERT_TRUE(job.start(PromptRewriter(settingsFor(hung, 30.0)), "guy waves"));
    EXPECT_FALSE(job.start(PromptRewriter(settingsFor(hung, 30.0)), "again"));
    job.cancel();
    job.wait();
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
    EXPECT_EQ(job.state(), rewrite::RewriteState::Cancelled);
    EXPECT_FALSE(job.takeResult().has_value());
}
