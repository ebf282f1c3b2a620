#pragma once
// A tiny HTTP server for the prompt-rewriting tests, on 127.0.0.1 at an ephemeral port, on its own
// thread: it accepts connections one after another, reads each request (headers and a
// Content-Length body), records it, writes the canned response verbatim and closes. With an empty
// response it answers nothing and holds the connection until destroyed (a hung endpoint).
#include <atomic>
#include <mutex>
#include <string>
#include <thread>

namespace momask::test {

class LocalHttpServer {
public:
    explicit LocalHttpServer(std::string rawResponse);
    ~LocalHttpServer();   // stops within about 50 ms
    LocalHttpServer(const LocalHttpServer&) = delete;
    LocalHttpServer& operator=(const LocalHttpServer&) = delete;

    std::string baseUrl() const;       // "http://127.0.0.1:PORT/v1"
    std::string lastRequest() const;   // the raw bytes of the last complete request ("" before one)

    // A response framed by Content-Length, or chunked in pieces of `chunkBytes`.
    static std::string reply(int status, const std::string& reason, const std::string& body);
    static std::string chunkedReply(const std::string& body, size_t chunkBytes);
    // A chat-completions reply whose choices[0].message.content is `content`.
    static std::string chatReply(const std::string& content);
    // A port on 127.0.0.1 that nothing listens on (bound, then closed).
    static int closedPort();

private:
    void serve();
    void handle(int fd);

    std::string response_;
    int listener_ = -1;
    int port_ = 0;
    std::atomic<bool> stop_{false};
    mutable std::mutex mutex_;
    std::string lastRequest_;
    std::thread thread_;
};

}  // namespace momask::test
