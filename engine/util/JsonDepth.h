#pragma once
// JSON from outside (a file, a server's answer) parsed only up to a nesting depth. nlohmann's parser
// is iterative, but dump() and copying a value recurse once per level, so a document of 100 000
// '[' parses fine and then overflows the stack when an error message quotes it. Readers of untrusted
// JSON parse with this and refuse a deeper document with a momask::Error of their own.
//
//   bool tooDeep = false;
//   const nlohmann::json j = parseJsonWithin(text, kMaxJsonDepth, tooDeep);
//   if (tooDeep) throw Error(where + ": nested deeper than 64 levels");
//   if (j.is_discarded()) throw Error(where + ": not JSON");
//
// Never throws for any text: a syntax error gives a discarded value (with allowExceptions, it throws
// nlohmann's parse_error instead, whose message says where). Values deeper than maxDepth are dropped
// while parsing (so they cost no memory) and set tooDeep; the rest of the result is then not to be
// used.
#include <string_view>

#include <nlohmann/json.hpp>

namespace momask {

inline constexpr int kMaxJsonDepth = 64;   // far more than any file or reply of ours has

inline nlohmann::json parseJsonWithin(std::string_view text, int maxDepth, bool& tooDeep, bool allowExceptions = false) {
    tooDeep = false;
    return nlohmann::json::parse(
        text,
        [&](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
            if (depth <= maxDepth) return true;
            tooDeep = true;
            return false;
        },
        allowExceptions);
}

}  // namespace momask
