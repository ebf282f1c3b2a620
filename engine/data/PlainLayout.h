#pragma once
// Side files of the plain layout: `X.bvh` with, beside it,
//   X.txt   captions written by people, one per non-empty line (trimmed; CRLF or LF; UTF-8 kept as is)
//   X.json  optional labels {"content": "walk", "style": "tired"} (strings; "style" may be absent)
//   X.flagged  optional: the take is bad (flagged in the annotation panel) and is not used
// Errors are momask::Error naming the file and the field.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/data/CaptionDrafter.h"

namespace momask::data {

std::vector<std::string> readCaptionFile(const std::filesystem::path& file);
ClipLabels readPlainLabels(const std::filesystem::path& file);
// Same, from text; `file` names the source in errors.
ClipLabels parsePlainLabels(const std::string& text, const std::filesystem::path& file);

}  // namespace momask::data
