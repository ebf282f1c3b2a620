#pragma once
// One exception type for every error a user can cause (a broken file, a missing field, a bad flag).
// The message always says where (file, line or field) and what was expected.
#include <stdexcept>
#include <string>

namespace momask {

class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// "FILE:LINE: MESSAGE" (LINE omitted when 0) — the one format for located errors.
inline Error errorAt(const std::string& file, int line, const std::string& message) {
    return Error(line > 0 ? file + ":" + std::to_string(line) + ": " + message : file + ": " + message);
}

}  // namespace momask
