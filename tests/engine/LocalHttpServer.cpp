#include "LocalHttpServer.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <stdexcept>

#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

namespace momask::test {
namespace {

constexpr int kStopPollMs = 20;

// A socket bound to 127.0.0.1 at an ephemeral port; `port` gets the port.
int boundSocket(int& port) {
    const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0)
        throw std::runtime_error("LocalHttpServer: cannot bind 127.0.0.1");
    port = ntohs(a.sin_port);
    return fd;
}

// The Content-Length of a request's header block, 0 without one.
size_t contentLength(const std::string& head) {
    std::string lower = head;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const size_t at = lower.find("\r\ncontent-length:");
    return at == std::string::npos ? 0 : std::stoul(lower.substr(at + 17));
}

}  // namespace

LocalHttpServer::LocalHttpServer(std::string rawResponse) : response_(std::move(rawResponse)) {
    listener_ = boundSocket(port_);
    if (::listen(listener_, 8) != 0) throw std::runtime_error("LocalHttpServer: cannot listen");
    thread_ = std::thread([this] { serve(); });
}

LocalHttpServer::~LocalHttpServer() {
    stop_ = true;
    thread_.join();
    ::close(listener_);
}

std::string LocalHttpServer::baseUrl() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }

std::string LocalHttpServer::lastRequest() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return lastRequest_;
}

void LocalHttpServer::serve() {
    while (!stop_) {
        pollfd p{listener_, POLLIN, 0};
        if (::poll(&p, 1, kStopPollMs) <= 0) continue;
        const int fd = ::accept4(listener_, nullptr, nullptr, SOCK_CLOEXEC);
        if (fd < 0) continue;
        handle(fd);
        ::close(fd);
    }
}

void LocalHttpServer::handle(int fd) {
    std::string request;
    char buffer[4096];
    for (;;) {   // until the headers and the body are in
        const size_t end = request.find("\r\n\r\n");
        if (end != std::string::npos && request.size() >= end + 4 + contentLength(request.substr(0, end))) break;
        pollfd p{fd, POLLIN, 0};
        if (stop_) return;
        if (::poll(&p, 1, kStopPollMs) <= 0) continue;
        const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
        if (n <= 0) return;
        request.append(buffer, static_cast<size_t>(n));
    }
    {
        std::lock_guard<std::mutex> lock(mutex_);
        lastRequest_ = request;
    }
    if (response_.empty()) {   // hung: hold the connection, say nothing
        while (!stop_) ::poll(nullptr, 0, kStopPollMs);
        return;
    }
    for (size_t sent = 0; sent < response_.size();) {
        const ssize_t n = ::send(fd, response_.data() + sent, response_.size() - sent, MSG_NOSIGNAL);
        if (n <= 0) return;
        sent += static_cast<size_t>(n);
    }
}

std::string LocalHttpServer::reply(int status, const std::string& reason, const std::string& body) {
    return "HTTP/1.1 " + std::to_string(status) + " " + reason + "\r\nContent-Type: application/json\r\nContent-Length: " +
           std::to_string(body.size()) + "\r\n\r\n" + body;
}

std::string LocalHttpServer::chunkedReply(const std::string& body, size_t chunkBytes) {
    char size[32];
    std::string out = "HTTP/1.1 200 OK\r\nContent-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\n";
    for (size_t at = 0; at < body.size(); at += chunkBytes) {
        const std::string piece = body.substr(at, chunkBytes);
        std::snprintf(size, sizeof size, "%zx", piece.size());
        out += std::string(size) + (at == 0 ? ";name=first" : "") + "\r\n" + piece + "\r\n";
    }
    return out + "0\r\n\r\n";
}

std::string LocalHttpServer::chatReply(const std::string& content) {
    nlohmann::json choice = {{"index", 0}, {"finish_reason", "stop"}};
    choice["message"] = {{"role", "assistant"}, {"content", content}};
    nlohmann::json j = {{"id", "chatcmpl-1"}, {"object", "chat.completion"}};
    j["choices"] = nlohmann::json::array({choice});
    return j.dump();
}

int LocalHttpServer::closedPort() {
    int port = 0;
    ::close(boundSocket(port));
    return port;
}

}  // namespace momask::test
