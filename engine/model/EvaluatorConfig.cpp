#include "engine/model/EvaluatorConfig.h"

#include "engine/model/JsonFields.h"
#include "engine/util/Error.h"

namespace momask::model {

void EvaluatorConfig::validate(const std::string& where) const {
    const auto positive = [&](int value, const char* field) {
        if (value <= 0) throw fieldError(where, field, "must be positive, got " + std::to_string(value));
    };
    positive(motionDim, "motion_dim");
    positive(patchFrames, "patch_frames");
    positive(maxFrames, "max_frames");
    positive(textVocab, "text_vocab");
    positive(maxTextTokens, "max_text_tokens");
    positive(dim, "dim");
    positive(layers, "layers");
    positive(heads, "heads");
    positive(feedForward, "feed_forward");
    if (dim % heads != 0) throw fieldError(where, "heads", "must divide dim " + std::to_string(dim));
    if (!(dropout >= 0 && dropout < 1)) throw fieldError(where, "dropout", "must be in [0, 1)");
    if (!(klWeight >= 0)) throw fieldError(where, "kl_weight", "must be >= 0");
    if (!(alignWeight >= 0)) throw fieldError(where, "align_weight", "must be >= 0");
    if (!(contrastiveWeight >= 0)) throw fieldError(where, "contrastive_weight", "must be >= 0");
    if (!(temperature > 0)) throw fieldError(where, "temperature", "must be > 0");
}

nlohmann::json EvaluatorConfig::toJson() const {
    return {{"motion_dim", motionDim},       {"patch_frames", patchFrames},
            {"max_frames", maxFrames},       {"text_vocab", textVocab},
            {"max_text_tokens", maxTextTokens}, {"dim", dim},
            {"layers", layers},              {"heads", heads},
            {"feed_forward", feedForward},   {"dropout", dropout},
            {"kl_weight", klWeight},         {"align_weight", alignWeight},
            {"contrastive_weight", contrastiveWeight}, {"temperature", temperature}};
}

EvaluatorConfig EvaluatorConfig::fromJson(const nlohmann::json& json, const std::string& where) {
    JsonFields f(json, where);
    EvaluatorConfig c;
    c.motionDim = f.get<int>("motion_dim");
    c.patchFrames = f.get<int>("patch_frames");
    c.maxFrames = f.get<int>("max_frames");
    c.textVocab = f.get<int>("text_vocab");
    c.maxTextTokens = f.get<int>("max_text_tokens");
    c.dim = f.get<int>("dim");
    c.layers = f.get<int>("layers");
    c.heads = f.get<int>("heads");
    c.feedForward = f.get<int>("feed_forward");
    c.dropout = f.get<double>("dropout");
    c.klWeight = f.get<double>("kl_weight");
    c.alignWeight = f.get<double>("align_weight");
    c.contrastiveWeight = f.get<double>("contrastive_weight");
    c.temperature = f.get<double>("temperature");
    f.rejectUnknown();
    c.validate(where);
    return c;
}

}  // namespace momask::model
