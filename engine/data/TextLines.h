#pragma once
// Line handling for the small text side files of a dataset (captions, cfg label lists).
#include <string>
#include <vector>

namespace momask::data {

// Lines without their "\n" or "\r\n"; a last line without newline counts, a final newline adds none.
std::vector<std::string> splitLines(const std::string& text);
// Without leading and trailing spaces, tabs, CR and LF.
std::string trim(const std::string& text);

}  // namespace momask::data
