#include "engine/data/BandaiLabels.h"

#include <nlohmann/json.hpp>

#include "engine/data/TextLines.h"
#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"

namespace momask::data {

namespace {

// Labels of one cfg file without the prefix; sets or checks `dataset` (the prefix).
std::vector<std::string> readLabelFile(const std::filesystem::path& file, std::string& dataset) {
    std::vector<std::string> lines = splitLines(readFileBytes(file));
    while (!lines.empty() && trim(lines.back()).empty()) lines.pop_back();
    if (lines.empty()) throw errorAt(file.string(), 0, "no labels (expected lines \"dataset-N_<label>\")");
    std::vector<std::string> labels;
    for (size_t i = 0; i < lines.size(); ++i) {
        const std::string line = trim(lines[i]);
        const int lineNumber = static_cast<int>(i) + 1;
        const size_t underscore = line.find('_');
        if (line.empty()) throw errorAt(file.string(), lineNumber, "empty line (it would shift every later label index)");
        if (underscore == std::string::npos || underscore == 0 || underscore + 1 == line.size())
            throw errorAt(file.string(), lineNumber, "expected \"dataset-N_<label>\", got \"" + line + "\"");
        const std::string prefix = line.substr(0, underscore);
        if (dataset.empty()) dataset = prefix;
        if (prefix != dataset)
            throw errorAt(file.string(), lineNumber, "prefix \"" + prefix + "\" differs from \"" + dataset + "\"");
        labels.push_back(line.substr(underscore + 1));
    }
    return labels;
}

// The label at `field` of `json`, checked against `labels` and against `expected` (from the name).
const std::string& lookUp(const nlohmann::json& json, const char* field, const std::vector<std::string>& labels,
                          const std::filesystem::path& labelFile, const std::string& expected,
                          const std::filesystem::path& jsonFile) {
    const std::string where = "field \"" + std::string(field) + "\": ";
    const auto value = json.find(field);
    if (value == json.end()) throw errorAt(jsonFile.string(), 0, where + "missing");
    if (!value->is_number_integer())
        throw errorAt(jsonFile.string(), 0, where + "expected an integer index, got " + value->dump());
    const long long index = value->get<long long>();
    if (index < 0 || index >= static_cast<long long>(labels.size()))
        throw errorAt(jsonFile.string(), 0,
                      where + "index " + std::to_string(index) + " is outside 0.." +
                          std::to_string(labels.size() - 1) + " (" + labelFile.filename().string() + " has " +
                          std::to_string(labels.size()) + " labels)");
    const std::string& label = labels[static_cast<size_t>(index)];
    if (!expected.empty() && label != expected)
        throw errorAt(jsonFile.string(), 0,
                      where + "index " + std::to_string(index) + " is \"" + label + "\" (" +
                          labelFile.filename().string() + " line " + std::to_string(index + 1) +
                          ") but the file name says \"" + expected + "\"");
    return label;
}

}  // namespace

BandaiLabels BandaiLabels::load(const std::filesystem::path& cfgDir) {
    BandaiLabels out;
    out.contentFile_ = cfgDir / "content_label.txt";
    out.styleFile_ = cfgDir / "style_label.txt";
    out.contents_ = readLabelFile(out.contentFile_, out.dataset_);
    out.styles_ = readLabelFile(out.styleFile_, out.dataset_);
    return out;
}

ClipLabels BandaiLabels::read(const std::filesystem::path& jsonFile) const {
    return parse(readFileBytes(jsonFile), jsonFile);
}

ClipLabels BandaiLabels::parse(const std::string& text, const std::filesystem::path& jsonFile) const {
    nlohmann::json json;
    try {
        json = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        throw errorAt(jsonFile.string(), 0, std::string("not valid JSON: ") + e.what());
    }
    if (!json.is_object()) throw errorAt(jsonFile.string(), 0, "expected an object {\"content\": i, \"style\": j}");

    // "dataset-N_<content>_<style>_<take>": labels contain no '_', so the parts are unambiguous.
    std::string nameContent, nameStyle;
    const std::string stem = jsonFile.stem().string();
    const std::string prefix = dataset_ + "_";
    if (stem.compare(0, prefix.size(), prefix) == 0) {
        const std::string rest = stem.substr(prefix.size());
        const size_t a = rest.find('_');
        const size_t b = a == std::string::npos ? a : rest.find('_', a + 1);
        if (b != std::string::npos) {
            nameContent = rest.substr(0, a);
            nameStyle = rest.substr(a + 1, b - a - 1);
        }
    }
    ClipLabels labels;
    labels.content = lookUp(json, "content", contents_, contentFile_, nameContent, jsonFile);
    labels.style = lookUp(json, "style", styles_, styleFile_, nameStyle, jsonFile);
    return labels;
}

}  // namespace momask::data
