#include "engine/model/T5Config.h"

#include "engine/model/JsonFields.h"

namespace momask::model {

T5Config T5Config::small(int vocabSize) {
    T5Config config;
    config.vocabSize = vocabSize;
    config.dModel = 128;
    config.dKv = 32;
    config.dFf = 256;
    config.numLayers = 3;
    config.numHeads = 4;
    return config;
}

nlohmann::json T5Config::toJson() const {
    return {{"vocab_size", vocabSize},
            {"d_model", dModel},
            {"d_kv", dKv},
            {"d_ff", dFf},
            {"num_layers", numLayers},
            {"num_heads", numHeads},
            {"relative_attention_num_buckets", relativeAttentionNumBuckets},
            {"relative_attention_max_distance", relativeAttentionMaxDistance},
            {"layer_norm_epsilon", layerNormEpsilon},
            {"dropout_rate", dropoutRate},
            {"feed_forward_proj", feedForwardProj}};
}

T5Config T5Config::fromJson(const nlohmann::json& json, const std::string& where) {
    JsonFields fields(json, where);
    T5Config config;
    config.vocabSize = fields.positive("vocab_size");
    config.dModel = fields.positive("d_model");
    config.dKv = fields.positive("d_kv");
    config.dFf = fields.positive("d_ff");
    config.numLayers = fields.positive("num_layers");
    config.numHeads = fields.positive("num_heads");
    config.relativeAttentionNumBuckets = fields.positive("relative_attention_num_buckets");
    config.relativeAttentionMaxDistance = fields.positive("relative_attention_max_distance");
    config.layerNormEpsilon = fields.get<double>("layer_norm_epsilon");
    if (!(config.layerNormEpsilon > 0)) throw fields.error("layer_norm_epsilon", "must be positive");
    config.dropoutRate = fields.get<double>("dropout_rate");
    if (!(config.dropoutRate >= 0 && config.dropoutRate < 1)) throw fields.error("dropout_rate", "must be in [0, 1)");
    config.feedForwardProj = fields.get<std::string>("feed_forward_proj");
    if (config.feedForwardProj != "gated-gelu")
        throw fields.error("feed_forward_proj", "\"" + config.feedForwardProj +
                                                    "\" is not supported (only T5 v1.1's \"gated-gelu\")");
    if (config.relativeAttentionNumBuckets < 2)
        throw fields.error("relative_attention_num_buckets", "must be at least 2");
    fields.rejectUnknown();
    return config;
}

T5Config T5Config::fromHfConfig(const nlohmann::json& json, const std::string& where) {
    if (!json.is_object()) throw Error(where + ": expected a JSON object");
    nlohmann::json picked = {{"relative_attention_num_buckets", 32},
                             {"relative_attention_max_distance", 128},
                             {"layer_norm_epsilon", 1e-6},
                             {"dropout_rate", 0.1},
                             {"feed_forward_proj", "relu"}};
    const nlohmann::json fields = T5Config().toJson();
    for (const auto& item : fields.items())
        if (json.contains(item.key())) picked[item.key()] = json.at(item.key());
    return fromJson(picked, where);
}

}  // namespace momask::model
