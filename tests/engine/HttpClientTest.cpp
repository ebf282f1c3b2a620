// The plain HTTP/1.1 client the prompt rewriter talks through, against a local server: framing
// (Content-Length, chunked, to the end), the request it sends, and failures that name the URL; and
// its response parser, HttpResponseReader, on bytes in memory handed over in small pieces.
#include "engine/rewrite/HttpClient.h"

#include <algorithm>

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "LocalHttpServer.h"
#include "TestData.h"
#include "engine/rewrite/HttpResponseReader.h"

using namespace momask;
using rewrite::httpPost;
using test::LocalHttpServer;

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// `bytes` read by an HttpResponseReader whose source hands them over `piece` bytes at a time.
rewrite::HttpResponse readInPieces(const std::string& bytes, size_t piece) {
    size_t at = 0;
    rewrite::HttpResponseReader reader("POST http://test/v1", [&](std::string& buffer) {
        if (at == bytes.size()) return false;
        const size_t n = std::min(piece, bytes.size() - at);
        buffer.append(bytes, at, n);
        at += n;
        return true;
    });
    return reader.read();
}

}  // namespace

TEST(HttpClient, ContentLengthReplyComesBackWhole) {
    LocalHttpServer server(LocalHttpServer::reply(200, "OK", "{\"ok\": true}"));
    const rewrite::HttpResponse r = httpPost(server.baseUrl() + "/x", {}, "{}", 2.0);
    EXPECT_EQ(r.status, 200);
    EXPECT_EQ(r.reason, "OK");
    EXPECT_EQ(r.body, "{\"ok\": true}");
}

TEST(HttpClient, ChunkedReplyIsReassembled) {
    const std::string body(1000, 'a');
    LocalHttpServer server(LocalHttpServer::chunkedReply(body + "tail", 7));
    EXPECT_EQ(httpPost(server.baseUrl(), {}, "", 2.0).body, body + "tail");
}

TEST(HttpClient, ReplyWithoutLengthIsReadToTheEndOfTheConnection) {
    LocalHttpServer server("HTTP/1.0 201 Created\r\nContent-Type: text/plain\r\n\r\nall of it");
    const rewrite::HttpResponse r = httpPost(server.baseUrl(), {}, "", 2.0);
    EXPECT_EQ(r.status, 201);
    EXPECT_EQ(r.body, "all of it");
}

TEST(HttpClient, RequestCarriesTargetHostLengthHeadersAndBody) {
    LocalHttpServer server(LocalHttpServer::reply(200, "OK", ""));
    httpPost(server.baseUrl() + "/chat/completions?x=1", {{"X-Test", "yes"}}, "hello body", 2.0);
    const std::string req = server.lastRequest();
    EXPECT_EQ(req.rfind("POST /v1/chat/completions?x=1 HTTP/1.1\r\n", 0), 0u) << req;
    EXPECT_NE(req.find("\r\nHost: 127.0.0.1:"), std::string::npos) << req;
    EXPECT_NE(req.find("\r\nContent-Length: 10\r\n"), std::string::npos) << req;
    EXPECT_NE(req.find("\r\nX-Test: yes\r\n"), std::string::npos) << req;
    EXPECT_NE(req.find("\r\n\r\nhello body"), std::string::npos) << req;
}

TEST(HttpClient, ErrorStatusIsAResponseNotAnError) {
    LocalHttpServer server(LocalHttpServer::reply(503, "Service Unavailable", "loading model"));
    const rewrite::HttpResponse r = httpPost(server.baseUrl(), {}, "", 2.0);
    EXPECT_EQ(r.status, 503);
    EXPECT_EQ(r.body, "loading model");
}

TEST(HttpClient, SilentServerTimesOutWithTheUrlAndTheTimeout) {
    LocalHttpServer server("");
    const auto start = std::chrono::steady_clock::now();
    const std::string e = test::errorOf([&] { httpPost(server.baseUrl(), {}, "{}", 0.3); });
    EXPECT_LT(secondsSince(start), 1.5);
    EXPECT_NE(e.find("POST " + server.baseUrl()), std::string::npos) << e;
    EXPECT_NE(e.find("timed out after 0.3 s waiting for the response"), std::string::npos) << e;
}

TEST(HttpClient, CancelStopsAWaitWithinAFewTenthsOfASecond) {
    LocalHttpServer server("");
    std::atomic<bool> cancel{false};
    std::thread canceller([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        cancel = true;
    });
    const auto start = std::chrono::steady_clock::now();
    const std::string e = test::errorOf([&] { httpPost(server.baseUrl(), {}, "{}", 30.0, &cancel); });
    canceller.join();
    EXPECT_LT(secondsSince(start), 1.0);
    EXPECT_NE(e.find("cancelled"), std::string::npos) << e;
}

TEST(HttpClient, ConnectionRefusedNamesTheUrl) {
    const std::string url = "http://127.0.0.1:" + std::to_string(LocalHttpServer::closedPort()) + "/v1/chat/completions";
    const std::string e = test::errorOf([&] { httpPost(url, {}, "{}", 2.0); });
    EXPECT_NE(e.find(url), std::string::npos) << e;
    EXPECT_NE(e.find("connection refused"), std::string::npos) << e;
}

TEST(HttpClient, NotHttpIsAnError) {
    LocalHttpServer server("SSH-2.0-OpenSSH\r\n");
    const std::string e = test::errorOf([&] { httpPost(server.baseUrl(), {}, "", 2.0); });
    EXPECT_NE(e.find("not an HTTP reply"), std::string::npos) << e;
}

TEST(HttpClient, HttpsAndMalformedUrlsAreRefusedBeforeConnecting) {
    EXPECT_NE(test::errorOf([] { httpPost("https://api.example.com/v1", {}, "", 1.0); }).find("https is not supported"),
              std::string::npos);
    EXPECT_NE(test::errorOf([] { httpPost("ftp://host/x", {}, "", 1.0); }).find("ftp://host/x: not an http:// URL"),
              std::string::npos);
    EXPECT_NE(test::errorOf([] { httpPost("http:///v1", {}, "", 1.0); }).find("no host"), std::string::npos);
    EXPECT_NE(test::errorOf([] { httpPost("http://localhost:99999/v1", {}, "", 1.0); }).find("bad port '99999'"),
              std::string::npos);
    EXPECT_NE(test::errorOf([] { httpPost("http://localhost/v1", {}, "", 0.0); }).find("timeout"), std::string::npos);
}

TEST(HttpResponseReader, ChunkedBodyArrivingByteByByteIsReassembled) {
    const std::string bytes =
        "HTTP/1.1 200 OK\r\nTransfer-Encoding: chunked\r\nContent-Length: 3\r\n\r\n"
        "5;name=value\r\nhello\r\n7\r\n, world\r\n0\r\nX-Trailer: yes\r\n\r\n";
    for (size_t piece : {1, 2, 5, 1000}) {
        const rewrite::HttpResponse r = readInPieces(bytes, piece);
        EXPECT_EQ(r.status, 200);
        EXPECT_EQ(r.reason, "OK");
        EXPECT_EQ(r.body, "hello, world") << "pieces of " << piece;   // chunked wins over Content-Length
    }
}

TEST(HttpResponseReader, ContentLengthBodyEndsAtTheLength) {
    const rewrite::HttpResponse r = readInPieces("HTTP/1.1 404 Not Found\ncontent-length:  4 \n\nnopeEXTRA", 3);
    EXPECT_EQ(r.status, 404);
    EXPECT_EQ(r.reason, "Not Found");
    EXPECT_EQ(r.body, "nope");
    EXPECT_EQ(readInPieces("HTTP/1.0 200 OK\r\n\r\nto the end", 4).body, "to the end");
}

TEST(HttpResponseReader, InterimContinueIsSkipped) {
    const rewrite::HttpResponse r = readInPieces(
        "HTTP/1.1 100 Continue\r\n\r\nHTTP/1.1 102 Processing\r\nX: y\r\n\r\n"
        "HTTP/1.1 200 OK\r\nContent-Length: 2\r\n\r\n{}",
        7);
    EXPECT_EQ(r.status, 200);
    EXPECT_EQ(r.body, "{}");
}

TEST(HttpResponseReader, TruncatedAndMalformedResponsesSayWhatWasCutShort) {
    const auto error = [](const std::string& bytes) { return test::errorOf([&] { readInPieces(bytes, 3); }); };
    EXPECT_EQ(error("HTTP/1.1 200 OK\r\nContent-Length: 10\r\n\r\nfour"),
              "POST http://test/v1: the connection closed after 4 of 10 body bytes");
    EXPECT_EQ(error("HTTP/1.1 200 OK\r\nTransfer-Encoding: chunked\r\n\r\n10\r\nshort"),
              "POST http://test/v1: the connection closed after 5 of 16 bytes of a chunk");
    EXPECT_EQ(error("HTTP/1.1 200 OK\r\nContent-Le"), "POST http://test/v1: the connection closed in the middle of a line");
    EXPECT_EQ(error("HTTP/1.1 100 Continue\r\n\r\n"), "POST http://test/v1: the connection closed in the middle of a line");
    EXPECT_NE(error("HTTP/1.1 200 OK\r\nTransfer-Encoding: chunked\r\n\r\nzz\r\n").find("bad chunk size line 'zz'"),
              std::string::npos);
    EXPECT_NE(error("HTTP/1.1 200 OK\r\nTransfer-Encoding: chunked\r\n\r\n2\r\nabc\r\n").find("does not end with CRLF"),
              std::string::npos);
    EXPECT_NE(error("HTTP/1.1 200 OK\r\nContent-Length: -1\r\n\r\n").find("bad Content-Length '-1'"), std::string::npos);
    EXPECT_NE(error("HTTP/1.1 200 OK\r\nContent-Length: 99999999\r\n\r\n").find("larger than 16 MiB"), std::string::npos);
    EXPECT_NE(error("").find("in the middle of a line"), std::string::npos);
    EXPECT_NE(error("ICY 200 OK\r\n\r\n").find("not an HTTP reply: 'ICY 200 OK'"), std::string::npos);
}
