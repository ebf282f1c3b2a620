#pragma once
// A minimal blocking HTTP/1.1 client over POSIX sockets, enough for an OpenAI-compatible endpoint on
// the local network: plain http:// only (no TLS: an https:// URL is refused with a message saying
// so), one request per connection ("Connection: close"), responses framed by Content-Length, chunked
// transfer encoding, or the end of the connection (the parsing is HttpResponseReader's, which works
// on any byte source). Call it from a worker thread, never the UI's.
//
//   HttpResponse r = httpPost("http://127.0.0.1:8080/v1/chat/completions",
//                             {{"Content-Type", "application/json"}}, body, 30.0);
//
// Every failure is a momask::Error naming the URL and what failed: a malformed or https URL, an
// unknown host, connection refused, no answer within the timeout, a reply that is not HTTP.
// A non-2xx status is not an error here: the caller reads status and body.
#include <atomic>
#include <string>
#include <utility>
#include <vector>

namespace momask::rewrite {

using HttpHeader = std::pair<std::string, std::string>;   // name, value

struct HttpResponse {
    int status = 0;       // e.g. 200, 404, 500
    std::string reason;   // the status line's text after the code ("OK", "Internal Server Error")
    std::string body;     // de-chunked
};

// POST `body` to `url`. timeoutSeconds (> 0) bounds the whole exchange (connect, send, and reading
// the full response); the host name lookup is the system resolver's and not covered by it.
// `cancel`, when given and set from another thread, aborts within about 0.1 s ("cancelled").
// Responses over 16 MiB are refused.
HttpResponse httpPost(const std::string& url, const std::vector<HttpHeader>& headers, const std::string& body,
                      double timeoutSeconds, const std::atomic<bool>* cancel = nullptr);

}  // namespace momask::rewrite
