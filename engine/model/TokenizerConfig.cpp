#include "engine/model/TokenizerConfig.h"

#include <algorithm>

#include "engine/model/JsonFields.h"
#include "engine/util/Error.h"

namespace momask::model {

namespace {

template <typename T>
void readField(const nlohmann::json& json, const std::string& where, const char* field, T& out) {
    const auto it = json.find(field);
    if (it == json.end()) throw fieldError(where, field, "missing");
    try {
        out = it->get<T>();
    } catch (const nlohmann::json::exception& e) {
        throw fieldError(where, field, std::string("wrong type (") + e.what() + ")");
    }
}

void requirePositive(const std::string& where, const char* field, double value) {
    if (!(value > 0)) throw fieldError(where, field, "must be > 0, is " + std::to_string(value));
}

void requireProbability(const std::string& where, const char* field, double value) {
    if (!(value >= 0 && value < 1)) throw fieldError(where, field, "must be in [0, 1), is " + std::to_string(value));
}

}  // namespace

int TokenizerConfig::frameMultiple() const {
    const int coarsest = scales.empty() ? 1 : *std::max_element(scales.begin(), scales.end());
    return downFactor() * coarsest;
}

void TokenizerConfig::validate(const std::string& where) const {
    requirePositive(where, "featureDim", featureDim);
    requirePositive(where, "rootDim", rootDim);
    if (essentialDim < rootDim || essentialDim > featureDim)
        throw fieldError(where, "essentialDim", "must be in [rootDim, featureDim], is " + std::to_string(essentialDim));
    if (rootDim > featureDim) throw fieldError(where, "rootDim", "must be <= featureDim");
    requirePositive(where, "width", width);
    requirePositive(where, "codeDim", codeDim);
    if (downSampling < 0 || downSampling > 6) throw fieldError(where, "downSampling", "must be in [0, 6]");
    if (dilations.empty()) throw fieldError(where, "dilations", "needs at least one ResBlock");
    for (int d : dilations) requirePositive(where, "dilations", d);
    requirePositive(where, "attentionHeads", attentionHeads);
    if (width % attentionHeads != 0)
        throw fieldError(where, "attentionHeads", "must divide width " + std::to_string(width));
    requireProbability(where, "dropout", dropout);
    requireProbability(where, "attentionDropout", attentionDropout);
    if (codebookSize < 2) throw fieldError(where, "codebookSize", "must be >= 2");
    if (scales.empty()) throw fieldError(where, "scales", "needs at least one scale");
    for (int s : scales) requirePositive(where, "scales", s);
    if (scales.back() != 1) throw fieldError(where, "scales", "the last (finest) scale must be 1");
    requirePositive(where, "maxFrames", maxFrames);
    if (maxFrames % frameMultiple() != 0)
        throw fieldError(where, "maxFrames", "must be a multiple of " + std::to_string(frameMultiple()) +
                                                 " (2^downSampling * largest scale)");
    if (!(emaDecay > 0 && emaDecay < 1)) throw fieldError(where, "emaDecay", "must be in (0, 1)");
    requirePositive(where, "deadCodeThreshold", deadCodeThreshold);
    requirePositive(where, "gumbelTemperature", gumbelTemperature);
    if (rootWeight < 0) throw fieldError(where, "rootWeight", "must be >= 0");
    if (essentialWeight < 0) throw fieldError(where, "essentialWeight", "must be >= 0");
    if (commitWeight < 0) throw fieldError(where, "commitWeight", "must be >= 0");
}

nlohmann::json TokenizerConfig::toJson() const {
    return {
        {"featureDim", featureDim},
        {"essentialDim", essentialDim},
        {"rootDim", rootDim},
        {"maxFrames", maxFrames},
        {"width", width},
        {"codeDim", codeDim},
        {"downSampling", downSampling},
        {"dilations", dilations},
        {"attentionHeads", attentionHeads},
        {"dropout", dropout},
        {"attentionDropout", attentionDropout},
        {"codebookSize", codebookSize},
        {"scales", scales},
        {"emaDecay", emaDecay},
        {"deadCodeThreshold", deadCodeThreshold},
        {"gumbelTemperature", gumbelTemperature},
        {"rootWeight", rootWeight},
        {"essentialWeight", essentialWeight},
        {"commitWeight", commitWeight},
    };
}

TokenizerConfig TokenizerConfig::fromJson(const nlohmann::json& json, const std::string& where) {
    if (!json.is_object()) throw errorAt(where, 0, "expected a JSON object for the tokenizer config");
    TokenizerConfig c;
    const nlohmann::json known = c.toJson();
    for (const auto& item : json.items())
        if (!known.contains(item.key())) throw fieldError(where, item.key(), "unknown field");
    readField(json, where, "featureDim", c.featureDim);
    readField(json, where, "essentialDim", c.essentialDim);
    readField(json, where, "rootDim", c.rootDim);
    readField(json, where, "maxFrames", c.maxFrames);
    readField(json, where, "width", c.width);
    readField(json, where, "codeDim", c.codeDim);
    readField(json, where, "downSampling", c.downSampling);
    readField(json, where, "dilations", c.dilations);
    readField(json, where, "attentionHeads", c.attentionHeads);
    readField(json, where, "dropout", c.dropout);
    readField(json, where, "attentionDropout", c.attentionDropout);
    readField(json, where, "codebookSize", c.codebookSize);
    readField(json, where, "scales", c.scales);
    readField(json, where, "emaDecay", c.emaDecay);
    readField(json, where, "deadCodeThreshold", c.deadCodeThreshold);
    readField(json, where, "gumbelTemperature", c.gumbelTemperature);
    readField(json, where, "rootWeight", c.rootWeight);
    readField(json, where, "essentialWeight", c.essentialWeight);
    readField(json, where, "commitWeight", c.commitWeight);
    c.validate(where);
    return c;
}

TokenizerConfig TokenizerConfig::cpuDefault(int joints) {
    TokenizerConfig c;
    c.featureDim = 8 + 12 * joints;
    c.essentialDim = 4 + 6 * joints;
    return c;
}

TokenizerConfig TokenizerConfig::paper() {
    TokenizerConfig c;
    c.featureDim = 296;
    c.essentialDim = 148;
    c.rootDim = 4;
    c.maxFrames = 320;
    c.width = 512;
    c.codeDim = 512;
    c.downSampling = 2;
    c.dilations = {9, 3, 1};
    c.attentionHeads = 4;
    c.dropout = 0.2;
    c.attentionDropout = 0.1;
    c.codebookSize = 2048;
    c.scales = {2, 1};
    c.emaDecay = 0.99;
    c.deadCodeThreshold = 1.0;
    c.gumbelTemperature = 0.5;
    c.rootWeight = 1.5;
    c.essentialWeight = 2.0;
    c.commitWeight = 0.02 * 512.0 / 80.0;
    return c;
}

TokenizerConfig TokenizerConfig::fullScale(const TokenizerConfig& base, int layers) {
    if (layers < 1) throw errorAt("TokenizerConfig::fullScale", 0, "needs at least one layer, got " + std::to_string(layers));
    TokenizerConfig c = base;
    c.scales.assign(static_cast<size_t>(layers), 1);
    return c;
}

}  // namespace momask::model
