#pragma once
// The MoMask++ masked transformer (spec §3.2): predicts the codes of masked slots of the concatenated
// multi-scale token sequence, conditioned on text features.
//
// Shapes: B batch, S = config.layout.totalSlots() slots (coarse scale first), L text tokens,
// Dt = config.textDim, d = config.modelDim, K = config.codebookSize.
//   tokens        [B, S] int64 in [0, K + 1]: codes < K, MASK = K, PAD = K + 1 (PAD = not a real slot)
//   textFeatures  [B, L, Dt] float32 (frozen text-encoder output)
//   textPadding   [B, L] bool, true = padded text token; every sample needs at least one real token
//   logits        [B, S, K] float32 (rows of PAD slots carry no meaning)
//
// Network: Embedding(K + 2, E) -> Linear(E -> d) -> + slot PE -> dropout, where the slot PE is the
// sinusoidal PE of the slot index (slot_positions "slot_index", the reference) or of the slot's latent
// time plus a learned scale embedding ("time_aligned", TokenLayout::slotTime);
// text: Linear(Dt -> d) -> + the sinusoidal PE of the token index -> dropout; N post-norm layers
// (cross_attention: SA over slots with PAD keys ignored, CA on the text; in_context: one encoder
// over [text; slots], slot outputs kept); head Linear(d -> d) -> GELU -> LN(eps 1e-12) -> Linear(d -> K).
// Init: Linear/Embedding weights N(0, 0.02) (token_emb: N(0, token_init_std)), biases 0, LN (1, 0), attention in_proj Xavier-uniform.
//
// Inference: encodeText()/encodeGuidedText() prepare the text once per generation (projection, PE
// and, for cross_attention, every layer's text keys/values: the TextContext cache); logits() and
// guidedLogits() then only run the slot path at each decoding step. Work that cannot change a result
// is skipped: text columns that are padding in every sample, and the trailing PAD slots of each scale
// block beyond the longest sample (the kept slots keep their absolute positions). For clips shorter
// than the maximum length this shrinks the sequence, e.g. 4 s of 10.7 s: 45 of 120 slots.
//
// Submodule names: token_emb, token_proj, cond_emb, layers.{i}.{self_attn, multihead_attn, linear1,
// linear2, norm1, norm2, norm3}, head_dense, head_norm, head_out; buffer position_encoding [P, d];
// time_aligned only: scale_emb [scales, d], buffers slot_time_encoding [S, d] and slot_scale [S] int64.
// (Released PyTorch names: token_emb, input_process.poseEmbedding, cond_emb, seqTransEncoder.layers.{i},
// output_process.{dense, LayerNorm, poseFinal}, position_enc.pe.)
#include <torch/torch.h>

#include <cstdint>
#include <vector>

#include "engine/model/TransformerConfig.h"
#include "engine/model/TransformerLayers.h"

namespace momask::model {

// The text condition of one batch, computed once and reused by every decoding step.
struct TextContext {
    torch::Tensor embedded;                 // [B, L', d]: Linear(text) + PE (L' <= L: trailing all-pad columns dropped)
    torch::Tensor padding;                  // [B, L'] bool, true = pad
    torch::Tensor keyBias;                  // [B, 1, 1, L'] additive attention bias of `padding`
    std::vector<KeyValue> layerKeysValues;  // cross_attention: each layer's text keys/values [B, H, L', dh]

    int64_t batch() const { return embedded.size(0); }
    // Samples [start, start + count).
    TextContext slice(int64_t start, int64_t count) const;
};

struct TrainingLoss {
    torch::Tensor loss;       // 0-dim: cross-entropy summed over the rows' part of the mask set M, divided
                              // by their share of |M| (the mean over M when the rows are the whole batch)
    double accuracy = 0.0;    // top-1 accuracy over the rows' part of M
    int64_t maskedSlots = 0;  // |M| within the rows
};

// Rows [first, first + count) of a training batch: the part one rank of a data-parallel run trains on.
struct BatchRows {
    int64_t first = 0;
    int64_t count = -1;  // -1: every row of the batch
};

class MaskedTransformerImpl : public torch::nn::Module {
public:
    explicit MaskedTransformerImpl(TransformerConfig config);

    const TransformerConfig& config() const { return config_; }

    // Text path of a batch (throws momask::Error for shapes/dtypes that do not match the config).
    TextContext encodeText(const torch::Tensor& textFeatures, const torch::Tensor& textPadding);
    // Text path of a guided batch of 2B: samples [0, B) unconditional (features zeroed, same padding),
    // samples [B, 2B) conditional.
    TextContext encodeGuidedText(const torch::Tensor& textFeatures, const torch::Tensor& textPadding);

    // tokens [B, S] with a context of batch B -> logits [B, S, K].
    torch::Tensor logits(const torch::Tensor& tokens, const TextContext& text);
    // Classifier-free guidance: tokens [B, S] with an encodeGuidedText() context of batch 2B ->
    // u + scale (c - u) [B, S, K], both branches in one batch of 2B (only c when scale == 1).
    torch::Tensor guidedLogits(const torch::Tensor& tokens, const TextContext& guidedText, double scale);
    // logits(tokens, encodeText(textFeatures, textPadding)).
    torch::Tensor forward(const torch::Tensor& tokens, const torch::Tensor& textFeatures,
                          const torch::Tensor& textPadding);

    // One training batch (spec §3.4): tokens [B, S] int64 (codes on the valid slots, anything
    // elsewhere: replaced by PAD), latentLengths [B] int64 (n = frames / 4). Corruption, condition
    // dropout and slot choice draw from `generator`; dropout layers use the global generator.
    // `rows` picks the rows that run (textFeatures [R, L, Dt] and textPadding [R, L] are theirs): the
    // corruption is drawn for the whole batch and the loss divided by the rows' share R / B of the
    // batch's |M|, so the mean of the losses (and gradients) of the ranks' rows is the whole batch's.
    TrainingLoss trainingLoss(const torch::Tensor& tokens, const torch::Tensor& latentLengths,
                              const torch::Tensor& textFeatures, const torch::Tensor& textPadding,
                              torch::Generator& generator, BatchRows rows = {});

private:
    void checkTokens(const torch::Tensor& tokens) const;
    // Slots that some sample of the batch occupies: per scale block, up to its last non-PAD slot
    // ([S'] int64, ascending); undefined when that is every slot.
    torch::Tensor occupiedSlots(const torch::Tensor& tokens) const;
    // tokens [B, S'] at slot positions `slots` [S'] (undefined: all S slots) -> [B, S', d].
    torch::Tensor hidden(const torch::Tensor& tokens, const torch::Tensor& slots, const TextContext& text);
    // The position encoding of slots `slots` [S'] (undefined: the first `count`) -> [S', d].
    torch::Tensor slotEncoding(const torch::Tensor& slots, int64_t count);
    torch::Tensor head(const torch::Tensor& hidden);  // [..., d] -> [..., K]
    void initWeights();

    TransformerConfig config_;
    torch::nn::Embedding token_emb{nullptr};
    torch::nn::Linear token_proj{nullptr};
    torch::nn::Linear cond_emb{nullptr};
    torch::nn::ModuleList layers{nullptr};
    std::vector<DecoderLayer> decoderLayers_;  // cross_attention
    std::vector<EncoderLayer> encoderLayers_;  // in_context
    torch::nn::Linear head_dense{nullptr};
    torch::nn::LayerNorm head_norm{nullptr};
    torch::nn::Linear head_out{nullptr};
    torch::Tensor position_encoding;
    torch::nn::Embedding scale_emb{nullptr};  // time_aligned
    torch::Tensor slot_time_encoding;         // time_aligned
    torch::Tensor slot_scale;                 // time_aligned
};
TORCH_MODULE(MaskedTransformer);

// Parameters (not buffers) of a module, e.g. for reports and MODEL.md.
int64_t parameterCount(const torch::nn::Module& module);

}  // namespace momask::model
