#include "engine/rewrite/HttpResponseReader.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <string_view>
#include <utility>

namespace momask::rewrite {
namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

std::string trim(std::string_view s) {
    const size_t b = s.find_first_not_of(" \t");
    if (b == std::string_view::npos) return {};
    return std::string(s.substr(b, s.find_last_not_of(" \t") - b + 1));
}

}  // namespace

HttpResponseReader::HttpResponseReader(std::string what, Source source) : what_(std::move(what)), source_(std::move(source)) {}

Error HttpResponseReader::fail(const std::string& why) const { return Error(what_ + ": " + why); }

Error HttpResponseReader::tooLarge() const {
    return fail("the response is larger than " + std::to_string(kMaxHttpResponseBytes >> 20) + " MiB");
}

bool HttpResponseReader::fill() {
    if (buffer_.size() > kMaxHttpResponseBytes) throw tooLarge();
    return source_(buffer_);
}

std::string HttpResponseReader::readLine() {
    size_t from = pos_, eol;
    while ((eol = buffer_.find('\n', from)) == std::string::npos) {
        from = buffer_.size();   // only what arrives next can hold the line end
        if (!fill()) throw fail("the connection closed in the middle of a line");
    }
    std::string line = buffer_.substr(pos_, eol - pos_);
    pos_ = eol + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return line;
}

std::string HttpResponseReader::readExactly(size_t n, const char* what) {
    while (buffer_.size() - pos_ < n)
        if (!fill())
            throw fail("the connection closed after " + std::to_string(buffer_.size() - pos_) + " of " + std::to_string(n) + " " + what);
    std::string out = buffer_.substr(pos_, n);
    pos_ += n;
    return out;
}

std::string HttpResponseReader::readToEnd() {
    while (fill()) {
    }
    std::string out = buffer_.substr(pos_);
    pos_ = buffer_.size();
    return out;
}

std::string HttpResponseReader::readChunkedBody() {
    std::string body;
    for (;;) {
        const std::string line = readLine();
        const std::string size = trim(std::string_view(line).substr(0, line.find(';')));   // chunk extensions are ignored
        const bool hex = !size.empty() && size.size() <= 8 &&
                         std::all_of(size.begin(), size.end(), [](unsigned char ch) { return std::isxdigit(ch); });
        if (!hex) throw fail("bad chunk size line '" + line.substr(0, 40) + "' in a chunked response");
        const size_t n = std::stoul(size, nullptr, 16);
        if (n == 0) break;
        if (body.size() + n > kMaxHttpResponseBytes) throw tooLarge();
        body += readExactly(n, "bytes of a chunk");
        if (!readLine().empty()) throw fail("a chunk does not end with CRLF");
    }
    while (!readLine().empty()) {   // trailer fields, up to the blank line
    }
    return body;
}

HttpResponse HttpResponseReader::read() {
    HttpResponse r;
    std::string contentLength;
    bool chunked = false;
    do {   // skips interim 1xx responses
        const std::string status = readLine();
        int code = 0;
        if (status.rfind("HTTP/1.", 0) != 0 || status.size() < 12 || std::sscanf(status.c_str() + 9, "%3d", &code) != 1)
            throw fail("not an HTTP reply: '" + status.substr(0, 60) + "'");
        r.status = code;
        r.reason = trim(std::string_view(status).substr(12));
        contentLength.clear();
        chunked = false;
        for (std::string line = readLine(); !line.empty(); line = readLine()) {
            const size_t colon = line.find(':');
            if (colon == std::string::npos) continue;
            const std::string name = lower(trim(std::string_view(line).substr(0, colon)));
            const std::string value = trim(std::string_view(line).substr(colon + 1));
            if (name == "transfer-encoding") chunked = lower(value).find("chunked") != std::string::npos;
            if (name == "content-length") contentLength = value;
        }
    } while (r.status >= 100 && r.status < 200);

    if (chunked) {
        r.body = readChunkedBody();
    } else if (!contentLength.empty()) {
        const bool digits = contentLength.size() <= 9 &&
                            std::all_of(contentLength.begin(), contentLength.end(), [](unsigned char ch) { return std::isdigit(ch); });
        if (!digits) throw fail("bad Content-Length '" + contentLength + "'");
        const size_t n = std::stoul(contentLength);
        if (n > kMaxHttpResponseBytes) throw tooLarge();
        r.body = readExactly(n, "body bytes");
    } else {
        r.body = readToEnd();
    }
    return r;
}

}  // namespace momask::rewrite
