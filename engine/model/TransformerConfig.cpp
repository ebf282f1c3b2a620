#include "engine/model/TransformerConfig.h"

#include <initializer_list>
#include <utility>

#include "engine/model/JsonFields.h"
#include "engine/util/Error.h"

namespace momask::model {

namespace {

void requireProbability(double value, const std::string& where, const std::string& field) {
    if (!(value >= 0.0 && value <= 1.0)) {
        throw Error(where + ": field '" + field + "': must be in [0, 1], got " + std::to_string(value));
    }
}

void requirePositive(int value, const std::string& where, const std::string& field) {
    if (value <= 0) throw Error(where + ": field '" + field + "': must be positive, got " + std::to_string(value));
}

// The enum named `value` among `names`, or an error on field `key` listing them.
template <typename Enum>
Enum oneOf(const JsonFields& reader, const std::string& key, const std::string& value,
           std::initializer_list<std::pair<const char*, Enum>> names) {
    std::string expected;
    for (const auto& [name, e] : names) {
        if (value == name) return e;
        expected += (expected.empty() ? "\"" : " or \"") + std::string(name) + "\"";
    }
    throw reader.error(key, "expected " + expected + ", got \"" + value + "\"");
}

}  // namespace

const char* fuseModeName(FuseMode mode) { return mode == FuseMode::CrossAttention ? "cross_attention" : "in_context"; }

const char* slotPositionsName(SlotPositions positions) {
    return positions == SlotPositions::SlotIndex ? "slot_index" : "time_aligned";
}

void TransformerConfig::validate(const std::string& where) const {
    requirePositive(codebookSize, where, "codebook_size");
    requirePositive(textDim, where, "text_dim");
    requirePositive(tokenEmbeddingDim, where, "token_embedding_dim");
    if (!(tokenInitStd > 0.0)) {
        throw Error(where + ": field 'token_init_std': must be > 0, got " + std::to_string(tokenInitStd));
    }
    requirePositive(modelDim, where, "model_dim");
    requirePositive(layers, where, "layers");
    requirePositive(heads, where, "heads");
    requirePositive(feedForwardDim, where, "feed_forward_dim");
    requirePositive(layout.maxLatent, where, "max_latent");
    if (modelDim % 2 != 0)
        throw Error(where + ": field 'model_dim': must be even (sinusoidal PE), got " + std::to_string(modelDim));
    if (modelDim % heads != 0) {
        throw Error(where + ": field 'heads': " + std::to_string(heads) + " does not divide model_dim " +
                    std::to_string(modelDim));
    }
    if (layout.scales.empty() || layout.scales.back() != 1) {
        throw Error(where + ": field 'scales': must be non-empty, coarse first, ending with 1");
    }
    for (int s : layout.scales) {
        if (s <= 0 || layout.maxLatent % s != 0) {
            throw Error(where + ": field 'scales': " + std::to_string(s) + " does not divide max_latent " +
                        std::to_string(layout.maxLatent));
        }
    }
    if (maxPositions < layout.totalSlots()) {
        throw Error(where + ": field 'max_positions': " + std::to_string(maxPositions) + " < total slots " +
                    std::to_string(layout.totalSlots()));
    }
    if (!(dropout >= 0.0 && dropout < 1.0)) {
        throw Error(where + ": field 'dropout': must be in [0, 1), got " + std::to_string(dropout));
    }
    const std::string corruptionWhere = where + ".corruption";
    requireProbability(corruption.randomCodeProb, corruptionWhere, "random_code_prob");
    requireProbability(corruption.maskProb, corruptionWhere, "mask_prob");
    requireProbability(corruption.perturbProb, corruptionWhere, "perturb_prob");
    requireProbability(corruption.conditionDropProb, corruptionWhere, "condition_drop_prob");
    requireProbability(corruption.scaleMaskProb, corruptionWhere, "scale_mask_prob");
    requireProbability(corruption.spanMaskProb, corruptionWhere, "span_mask_prob");
}

nlohmann::json toJson(const TransformerConfig& config) {
    return {
        {"codebook_size", config.codebookSize},
        {"scales", config.layout.scales},
        {"max_latent", config.layout.maxLatent},
        {"text_dim", config.textDim},
        {"token_embedding_dim", config.tokenEmbeddingDim},
        {"token_init_std", config.tokenInitStd},
        {"model_dim", config.modelDim},
        {"layers", config.layers},
        {"heads", config.heads},
        {"feed_forward_dim", config.feedForwardDim},
        {"dropout", config.dropout},
        {"max_positions", config.maxPositions},
        {"fuse_mode", fuseModeName(config.fuseMode)},
        {"slot_positions", slotPositionsName(config.slotPositions)},
        {"corruption",
         {{"random_code_prob", config.corruption.randomCodeProb},
          {"mask_prob", config.corruption.maskProb},
          {"perturb_prob", config.corruption.perturbProb},
          {"condition_drop_prob", config.corruption.conditionDropProb},
          {"scale_mask_prob", config.corruption.scaleMaskProb},
          {"span_mask_prob", config.corruption.spanMaskProb}}},
    };
}

TransformerConfig transformerConfigFromJson(const nlohmann::json& json, const std::string& where) {
    JsonFields reader(json, where);
    TransformerConfig config;
    config.codebookSize = reader.get<int>("codebook_size");
    config.layout.scales = reader.get<std::vector<int>>("scales");
    config.layout.maxLatent = reader.get<int>("max_latent");
    config.textDim = reader.get<int>("text_dim");
    config.tokenEmbeddingDim = reader.get<int>("token_embedding_dim");
    config.tokenInitStd = reader.getOr<double>("token_init_std", 0.02);   // absent before 2026-12-22
    config.modelDim = reader.get<int>("model_dim");
    config.layers = reader.get<int>("layers");
    config.heads = reader.get<int>("heads");
    config.feedForwardDim = reader.get<int>("feed_forward_dim");
    config.dropout = reader.get<double>("dropout");
    config.maxPositions = reader.get<int>("max_positions");
    config.fuseMode = oneOf<FuseMode>(reader, "fuse_mode", reader.get<std::string>("fuse_mode"),
                                      {{"cross_attention", FuseMode::CrossAttention}, {"in_context", FuseMode::InContext}});
    config.slotPositions =
        oneOf<SlotPositions>(reader, "slot_positions", reader.getOr<std::string>("slot_positions", "slot_index"),
                             {{"slot_index", SlotPositions::SlotIndex}, {"time_aligned", SlotPositions::TimeAligned}});
    const auto corruptionJson = reader.get<nlohmann::json>("corruption");
    JsonFields corruption(corruptionJson, where + ".corruption");
    config.corruption.randomCodeProb = corruption.get<double>("random_code_prob");
    config.corruption.maskProb = corruption.get<double>("mask_prob");
    config.corruption.perturbProb = corruption.get<double>("perturb_prob");
    config.corruption.conditionDropProb = corruption.get<double>("condition_drop_prob");
    config.corruption.scaleMaskProb = corruption.getOr<double>("scale_mask_prob", 0.0);   // absent before 2026-12-22
    config.corruption.spanMaskProb = corruption.getOr<double>("span_mask_prob", 0.0);     // absent before 2026-12-22
    corruption.rejectUnknown();
    reader.rejectUnknown();
    config.validate(where);
    return config;
}

}  // namespace momask::model
