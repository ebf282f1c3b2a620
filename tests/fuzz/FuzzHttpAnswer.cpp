// The prompt rewriter's answer: the endpoint's raw HTTP response bytes through HttpResponseReader
// (engine/rewrite/HttpResponseReader.h: status line, 1xx skipping, headers, chunked /
// Content-Length / to-the-end bodies), handed over in small uneven pieces as a socket would, then
// PromptRewriter::parseReply (status, JSON reply, choices[0].message.content, parseContent).
#include <algorithm>
#include <iterator>
#include <string>

#include "FuzzInput.h"
#include "engine/rewrite/HttpResponseReader.h"
#include "engine/rewrite/PromptRewriter.h"
#include "engine/util/Error.h"

namespace {

// The piece sizes the source cycles through: single bytes, odd sizes, a line's worth, a recv's worth.
constexpr size_t kPieces[] = {1, 7, 2, 64, 3, 1, 500, 13, 4096, 5};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string bytes = momask::fuzz::inputText(data, size);
    size_t at = 0, next = 0;
    const auto source = [&](std::string& buffer) {
        if (at == bytes.size()) return false;
        const size_t n = std::min(kPieces[next++ % std::size(kPieces)], bytes.size() - at);
        buffer.append(bytes, at, n);
        at += n;
        return true;
    };
    try {
        const momask::rewrite::HttpResponse response =
            momask::rewrite::HttpResponseReader("POST http://127.0.0.1:8080/v1/chat/completions", source).read();
        momask::rewrite::PromptRewriter(momask::rewrite::RewriteSettings{}).parseReply(response);
    } catch (const momask::Error&) {
    }
    return 0;
}
