#pragma once
// Every hyper-parameter of the masked transformer (spec §3), stored in the model directory's
// config.json under "transformer". Defaults are a small CPU model; the paper/released SnapMoGen values
// are given in the comments (MoMask++ cross-attention model: 18.26 M parameters without T5).
//
// Small default (d 256, 4 layers, 4 heads, FF 1024, E 256, K 512, text 256): about 4.6 M parameters.
#include <nlohmann/json.hpp>

#include <string>

#include "engine/model/CorruptionConfig.h"
#include "engine/model/TokenLayout.h"

namespace momask::model {

// How the text condition enters the backbone (spec §3.2.4).
enum class FuseMode {
    CrossAttention,  // "cross_attention": post-norm decoder layers SA -> CA(text) -> FF (released model)
    InContext,       // "in_context": one encoder over [text; motion], motion outputs kept
};

// Where the position encoding puts each motion slot.
enum class SlotPositions {
    SlotIndex,    // "slot_index": its index in the concatenated sequence; scales are told apart only by
                  // that index (the reference code and the released model)
    TimeAligned,  // "time_aligned": the latent time it stands for (TokenLayout::slotTime) plus a learned
                  // embedding of its scale, so a coarse token and the finer tokens under it share a time
};

struct TransformerConfig {
    int codebookSize = 512;          // K codes (paper 2048); MASK = K, PAD = K + 1
    TokenLayout layout{{2, 1}, 80};  // scales and finest latent slots (paper {2, 1}, 80: 120 slots)
    int textDim = 256;               // Dt, width of the text features (paper 768, T5-v1.1-base)
    int tokenEmbeddingDim = 256;     // E, token embedding width (paper 512)
    double tokenInitStd = 0.02;      // init std of the token embedding (reference 0.02, as every weight;
                                     // PyTorch's Embedding default is 1). At 0.02 a token enters the
                                     // backbone at ~1 % of the sinusoidal PE's size (0.02 x 0.02 x sqrt(E)
                                     // against 0.7), so the slots are told apart by position and text
                                     // long before by their codes.
    int modelDim = 256;              // d, backbone width (paper 384)
    int layers = 4;                  // N backbone layers (paper 8)
    int heads = 4;                   // attention heads, d % heads == 0 (released cfg 8; paper text 6)
    int feedForwardDim = 1024;       // FF hidden width (paper 1024)
    double dropout = 0.1;            // PE, attention, residual and FF dropout (paper 0.2)
    int maxPositions = 500;          // rows of the sinusoidal PE table (paper 500); >= S and >= text length
    FuseMode fuseMode = FuseMode::CrossAttention;  // paper's released model: cross_attention
    SlotPositions slotPositions = SlotPositions::SlotIndex;  // reference: slot_index
    CorruptionConfig corruption;                   // training corruption probabilities (spec §3.4)

    int maskId() const { return codebookSize; }
    int padId() const { return codebookSize + 1; }
    int vocabularySize() const { return codebookSize + 2; }

    // Throws momask::Error naming the first invalid field, prefixed by `where` (e.g. a file path).
    void validate(const std::string& where = "transformer config") const;
};

const char* fuseModeName(FuseMode mode);
const char* slotPositionsName(SlotPositions positions);

// JSON object with one key per field (snake_case; "corruption" nested, "scales" + "max_latent" for the
// layout, "fuse_mode" as "cross_attention" | "in_context", "slot_positions" as "slot_index" | "time_aligned").
nlohmann::json toJson(const TransformerConfig& config);
// Every field is required but "slot_positions" (slot_index when absent: model directories written before
// it was added) and "token_init_std" (0.02 when absent), and unknown fields are rejected: momask::Error "WHERE: field 'NAME': WHY".
// The result is validated.
TransformerConfig transformerConfigFromJson(const nlohmann::json& json,
                                            const std::string& where = "transformer config");

}  // namespace momask::model
