#include "engine/rewrite/HttpClient.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string_view>

#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "engine/rewrite/HttpResponseReader.h"
#include "engine/util/Error.h"

namespace momask::rewrite {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kCancelPollMs = 100;   // how often a wait looks at the cancel flag

struct Url {
    std::string host, port = "80", target = "/";   // target: path and query
};

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

Url parseUrl(const std::string& url) {
    const std::string l = lower(url);
    if (l.rfind("https://", 0) == 0)
        throw Error(url + ": https is not supported; use a plain http:// endpoint (a local server, or an http proxy in front of a remote one)");
    if (l.rfind("http://", 0) != 0) throw Error(url + ": not an http:// URL");
    const std::string rest = url.substr(7);
    const size_t slash = rest.find('/');
    const std::string authority = rest.substr(0, slash);
    Url u;
    if (slash != std::string::npos) u.target = rest.substr(slash);
    size_t portAt = std::string::npos;
    if (!authority.empty() && authority.front() == '[') {   // [IPv6]:port
        const size_t close = authority.find(']');
        if (close == std::string::npos) throw Error(url + ": unclosed '[' in the host");
        u.host = authority.substr(1, close - 1);
        if (close + 1 < authority.size()) {
            if (authority[close + 1] != ':') throw Error(url + ": expected ':' after ']'");
            portAt = close + 1;
        }
    } else {
        portAt = authority.find(':');
        u.host = authority.substr(0, portAt);
    }
    if (u.host.empty()) throw Error(url + ": no host");
    if (portAt != std::string::npos) {
        u.port = authority.substr(portAt + 1);
        const bool digits = !u.port.empty() && u.port.size() <= 5 &&
                            std::all_of(u.port.begin(), u.port.end(), [](unsigned char c) { return std::isdigit(c); });
        if (!digits || std::stoi(u.port) < 1 || std::stoi(u.port) > 65535) throw Error(url + ": bad port '" + u.port + "'");
    }
    return u;
}

std::string secondsText(double s) {
    char text[32];
    std::snprintf(text, sizeof text, "%g s", s);
    return text;
}

// One TCP connection with a deadline for everything done on it; HttpResponseReader buffers and parses
// what receive() brings.
class Connection {
public:
    Connection(const std::string& what, double timeoutSeconds, const std::atomic<bool>* cancel)
        : what_(what), timeout_(timeoutSeconds), cancel_(cancel),
          deadline_(Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeoutSeconds))) {}
    ~Connection() {
        if (fd_ >= 0) ::close(fd_);
    }
    Connection(const Connection&) = delete;
    Connection& operator=(const Connection&) = delete;

    void connect(const Url& url) {
        addrinfo hints{};
        hints.ai_family = AF_UNSPEC;
        hints.ai_socktype = SOCK_STREAM;
        addrinfo* list = nullptr;
        if (const int rc = ::getaddrinfo(url.host.c_str(), url.port.c_str(), &hints, &list); rc != 0)
            throw fail("unknown host '" + url.host + "' (" + ::gai_strerror(rc) + ")");
        const std::unique_ptr<addrinfo, decltype(&::freeaddrinfo)> found(list, &::freeaddrinfo);
        int lastErrno = 0;
        for (const addrinfo* a = found.get(); a && fd_ < 0; a = a->ai_next) {
            const int fd = ::socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, a->ai_protocol);
            if (fd < 0) {
                lastErrno = errno;
                continue;
            }
            fd_ = fd;
            int err = ::connect(fd, a->ai_addr, a->ai_addrlen) == 0 ? 0 : errno;
            if (err == EINPROGRESS) {
                wait(POLLOUT, "connecting to " + url.host + ":" + url.port);
                socklen_t len = sizeof err;
                ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len);
            }
            if (err != 0) {
                lastErrno = err;
                ::close(fd);
                fd_ = -1;
            }
        }
        if (fd_ >= 0) return;
        if (lastErrno == ECONNREFUSED) throw fail("connection refused by " + url.host + ":" + url.port + " (is the server running?)");
        throw fail("cannot connect to " + url.host + ":" + url.port + " (" + std::strerror(lastErrno) + ")");
    }

    void send(std::string_view data) {
        while (!data.empty()) {
            wait(POLLOUT, "sending the request");
            const ssize_t n = ::send(fd_, data.data(), data.size(), MSG_NOSIGNAL);
            if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) continue;
            if (n < 0) throw fail(std::string("sending the request failed (") + std::strerror(errno) + ")");
            data.remove_prefix(static_cast<size_t>(n));
        }
    }

    // The byte source of HttpResponseReader: appends what the socket has to `buffer`; false at the
    // end of the connection.
    bool receive(std::string& buffer) {
        char chunk[16384];
        for (;;) {
            wait(POLLIN, "waiting for the response");
            const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
            if (n > 0) {
                buffer.append(chunk, static_cast<size_t>(n));
                return true;
            }
            if (n == 0) return false;
            if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) continue;
            if (errno == ECONNRESET) return false;
            throw fail(std::string("reading the response failed (") + std::strerror(errno) + ")");
        }
    }

private:
    Error fail(const std::string& why) const { return Error(what_ + ": " + why); }

    // Polls in short slices (to see `cancel`) until `events` is ready or the deadline passes.
    void wait(short events, const std::string& doing) {
        for (;;) {
            if (cancel_ && cancel_->load()) throw fail("cancelled");
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline_ - Clock::now()).count();
            if (left <= 0) throw fail("timed out after " + secondsText(timeout_) + " " + doing);
            pollfd p{fd_, events, 0};
            const int rc = ::poll(&p, 1, static_cast<int>(std::min<long long>(left, kCancelPollMs)));
            if (rc > 0) return;   // ready, or an error/hang-up that the next call reports
            if (rc < 0 && errno != EINTR) throw fail(std::string("poll failed (") + std::strerror(errno) + ")");
        }
    }

    std::string what_;
    double timeout_;
    const std::atomic<bool>* cancel_;
    Clock::time_point deadline_;
    int fd_ = -1;
};

}  // namespace

HttpResponse httpPost(const std::string& url, const std::vector<HttpHeader>& headers, const std::string& body,
                      double timeoutSeconds, const std::atomic<bool>* cancel) {
    if (!(timeoutSeconds > 0.0) || !std::isfinite(timeoutSeconds))
        throw Error(url + ": the timeout must be a positive number of seconds, got " + std::to_string(timeoutSeconds));
    const Url u = parseUrl(url);
    Connection c("POST " + url, timeoutSeconds, cancel);
    c.connect(u);

    const bool ipv6 = u.host.find(':') != std::string::npos;
    std::string request = "POST " + u.target + " HTTP/1.1\r\nHost: " + (ipv6 ? "[" + u.host + "]" : u.host) +
                          (u.port == "80" ? "" : ":" + u.port) + "\r\nConnection: close\r\nContent-Length: " +
                          std::to_string(body.size()) + "\r\n";
    for (const auto& [name, value] : headers) request += name + ": " + value + "\r\n";
    request += "\r\n";
    c.send(request);
    c.send(body);

    HttpResponseReader reader("POST " + url, [&c](std::string& buffer) { return c.receive(buffer); });
    return reader.read();
}

}  // namespace momask::rewrite
