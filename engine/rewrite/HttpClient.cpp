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

#include "engine/util/Error.h"

namespace momask::rewrite {
namespace {

using Clock = std::chrono::steady_clock;
constexpr size_t kMaxResponseBytes = 16u << 20;
constexpr int kCancelPollMs = 100;   // how often a wait looks at the cancel flag

struct Url {
    std::string host, port = "80", target = "/";   // target: path and query
};

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

std::string trim(std::string_view s) {
    const size_t b = s.find_first_not_of(" \t");
    if (b == std::string_view::npos) return {};
    return std::string(s.substr(b, s.find_last_not_of(" \t") - b + 1));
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

// One TCP connection with a deadline for everything done on it; reads are buffered.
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

    // The next line without its CRLF (or LF).
    std::string readLine() {
        size_t eol;
        while ((eol = buffer_.find('\n', pos_)) == std::string::npos)
            if (!fill()) throw fail("the connection closed in the middle of a line");
        std::string line = buffer_.substr(pos_, eol - pos_);
        pos_ = eol + 1;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        return line;
    }

    std::string readExactly(size_t n, const char* what) {
        while (buffer_.size() - pos_ < n)
            if (!fill())
                throw fail("the connection closed after " + std::to_string(buffer_.size() - pos_) + " of " + std::to_string(n) + " " + what);
        std::string out = buffer_.substr(pos_, n);
        pos_ += n;
        return out;
    }

    std::string readToEnd() {
        while (fill()) {
        }
        std::string out = buffer_.substr(pos_);
        pos_ = buffer_.size();
        return out;
    }

    Error fail(const std::string& why) const { return Error(what_ + ": " + why); }
    Error tooLarge() const { return fail("the response is larger than " + std::to_string(kMaxResponseBytes >> 20) + " MiB"); }

private:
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

    // Appends what the socket has to the buffer; false at the end of the connection.
    bool fill() {
        if (buffer_.size() > kMaxResponseBytes) throw tooLarge();
        char chunk[16384];
        for (;;) {
            wait(POLLIN, "waiting for the response");
            const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
            if (n > 0) {
                buffer_.append(chunk, static_cast<size_t>(n));
                return true;
            }
            if (n == 0) return false;
            if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) continue;
            if (errno == ECONNRESET) return false;
            throw fail(std::string("reading the response failed (") + std::strerror(errno) + ")");
        }
    }

    std::string what_;
    double timeout_;
    const std::atomic<bool>* cancel_;
    Clock::time_point deadline_;
    int fd_ = -1;
    std::string buffer_;
    size_t pos_ = 0;
};

std::string readChunkedBody(Connection& c) {
    std::string body;
    for (;;) {
        const std::string line = c.readLine();
        const std::string size = trim(line.substr(0, line.find(';')));   // chunk extensions are ignored
        const bool hex = !size.empty() && size.size() <= 8 &&
                         std::all_of(size.begin(), size.end(), [](unsigned char ch) { return std::isxdigit(ch); });
        if (!hex) throw c.fail("bad chunk size line '" + line.substr(0, 40) + "' in a chunked response");
        const size_t n = std::stoul(size, nullptr, 16);
        if (n == 0) break;
        if (body.size() + n > kMaxResponseBytes) throw c.tooLarge();
        body += c.readExactly(n, "bytes of a chunk");
        if (!c.readLine().empty()) throw c.fail("a chunk does not end with CRLF");
    }
    while (!c.readLine().empty()) {   // trailer fields, up to the blank line
    }
    return body;
}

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

    HttpResponse r;
    std::string contentLength;
    bool chunked = false;
    do {   // skips interim 1xx responses
        const std::string status = c.readLine();
        int code = 0;
        if (status.rfind("HTTP/1.", 0) != 0 || status.size() < 12 || std::sscanf(status.c_str() + 9, "%3d", &code) != 1)
            throw c.fail("not an HTTP reply: '" + status.substr(0, 60) + "'");
        r.status = code;
        r.reason = trim(status.substr(12));
        contentLength.clear();
        chunked = false;
        for (std::string line = c.readLine(); !line.empty(); line = c.readLine()) {
            const size_t colon = line.find(':');
            if (colon == std::string::npos) continue;
            const std::string name = lower(trim(line.substr(0, colon))), value = trim(line.substr(colon + 1));
            if (name == "transfer-encoding") chunked = lower(value).find("chunked") != std::string::npos;
            if (name == "content-length") contentLength = value;
        }
    } while (r.status >= 100 && r.status < 200);

    if (chunked) {
        r.body = readChunkedBody(c);
    } else if (!contentLength.empty()) {
        const bool digits = contentLength.size() <= 9 &&
                            std::all_of(contentLength.begin(), contentLength.end(), [](unsigned char ch) { return std::isdigit(ch); });
        if (!digits) throw c.fail("bad Content-Length '" + contentLength + "'");
        const size_t n = std::stoul(contentLength);
        if (n > kMaxResponseBytes) throw c.tooLarge();
        r.body = c.readExactly(n, "body bytes");
    } else {
        r.body = c.readToEnd();
    }
    return r;
}

}  // namespace momask::rewrite
