#include "engine/data/PlainLayout.h"

#include <nlohmann/json.hpp>

#include "engine/data/TextLines.h"
#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"

namespace momask::data {

std::vector<std::string> readCaptionFile(const std::filesystem::path& file) {
    std::vector<std::string> captions;
    for (const std::string& line : splitLines(readFileBytes(file))) {
        std::string caption = trim(line);
        if (!caption.empty()) captions.push_back(std::move(caption));
    }
    return captions;
}

ClipLabels readPlainLabels(const std::filesystem::path& file) { return parsePlainLabels(readFileBytes(file), file); }

ClipLabels parsePlainLabels(const std::string& text, const std::filesystem::path& file) {
    nlohmann::json json;
    try {
        json = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        throw errorAt(file.string(), 0, std::string("not valid JSON: ") + e.what());
    }
    if (!json.is_object()) throw errorAt(file.string(), 0, "expected an object {\"content\": \"...\", \"style\": \"...\"}");
    ClipLabels labels;
    for (const auto& [field, target, required] :
         {std::tuple{"content", &labels.content, true}, std::tuple{"style", &labels.style, false}}) {
        const auto value = json.find(field);
        if (value == json.end()) {
            if (required) throw errorAt(file.string(), 0, std::string("field \"") + field + "\": missing");
            continue;
        }
        if (!value->is_string() || trim(value->get<std::string>()).empty())
            throw errorAt(file.string(), 0,
                          std::string("field \"") + field + "\": expected a non-empty label string, got " + value->dump());
        *target = trim(value->get<std::string>());
    }
    return labels;
}

}  // namespace momask::data
