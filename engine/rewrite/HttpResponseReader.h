#pragma once
// Reads one HTTP/1.1 response from a stream of bytes, whatever delivers them: HttpClient's socket,
// or a test's (or fuzzer's) bytes in memory. It skips interim 1xx responses, reads the headers, and
// takes the body framed by chunked transfer encoding, by Content-Length, or by the end of the
// stream, in that order of precedence. No socket code here, so every byte of the parsing can be
// exercised without a network.
//
//   HttpResponseReader reader("POST " + url, [&](std::string& buffer) {
//       return appendWhatArrived(buffer);   // false at the end of the stream
//   });
//   HttpResponse r = reader.read();
//
// The source appends at least one byte to `buffer` and returns true, or returns false at the end of
// the stream (it may throw its own momask::Error: a timeout, a cancel). Every failure is a
// momask::Error "WHAT: why": not an HTTP reply, a bad chunk size or Content-Length, the stream
// ending in the middle of a line, a chunk or a body (saying how many bytes came of how many), or a
// response over kMaxHttpResponseBytes (16 MiB).
#include <cstddef>
#include <functional>
#include <string>

#include "engine/rewrite/HttpClient.h"
#include "engine/util/Error.h"

namespace momask::rewrite {

inline constexpr size_t kMaxHttpResponseBytes = size_t{16} << 20;

class HttpResponseReader {
public:
    using Source = std::function<bool(std::string& buffer)>;

    // `what` starts every error message (e.g. "POST http://127.0.0.1:8080/v1/chat/completions").
    HttpResponseReader(std::string what, Source source);

    // The status, reason and de-chunked body of the next response (after any 1xx ones).
    HttpResponse read();

private:
    std::string readLine();   // the next line without its CRLF (or LF)
    std::string readExactly(size_t n, const char* what);
    std::string readToEnd();
    std::string readChunkedBody();
    bool fill();   // appends what the source has; false at the end of the stream
    Error fail(const std::string& why) const;
    Error tooLarge() const;

    std::string what_;
    Source source_;
    std::string buffer_;
    size_t pos_ = 0;
};

}  // namespace momask::rewrite
