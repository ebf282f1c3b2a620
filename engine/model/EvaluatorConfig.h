#pragma once
// Hyper-parameters of the TMR-style motion-text evaluator (spec §5.1), sized for 2 CPU cores.
// Differences from the reference (evaluator.yaml), each a field here:
//   motion tokens are patches of `patchFrames` consecutive frames (the reference: one per frame),
//   which cuts the attention and feed-forward work 4x at 30 fps;
//   the text side is our own sentencepiece vocabulary embedded from scratch (no pretrained T5);
//   width 192, 4 layers (the reference: 256, 6).
// Serialised into config.json section "evaluator" and the weights' metadata.
#include <string>

#include <nlohmann/json.hpp>

namespace momask::model {

struct EvaluatorConfig {
    int motionDim = 130;       // normalised feature dims [0, motionDim) the motion encoder reads:
                               // the essential subset, root block + rotations (4 + 6 J; 130 for 21 joints)
    int patchFrames = 4;       // frames per motion token
    int maxFrames = 320;       // longest motion (frames); rows of the position table cover it
    int textVocab = 1000;      // sentencepiece pieces of the evaluator's own caption tokenizer
    int maxTextTokens = 64;    // tokens per caption, EOS included
    int dim = 192;             // width of every layer and of the latent (h0, mu, logvar)
    int layers = 4;            // encoder layers per encoder, decoder layers
    int heads = 4;
    int feedForward = 512;
    double dropout = 0.1;

    // Loss (spec §5.2): recon + kl * (4 KL terms) + align * SL1(z_t, z_m) + contrastive * InfoNCE.
    double klWeight = 1e-5;
    double alignWeight = 1e-5;
    double contrastiveWeight = 0.1;
    double temperature = 0.1;  // InfoNCE logits = cosine similarity / temperature

    int maxPatches() const { return (maxFrames + patchFrames - 1) / patchFrames; }

    // Throws momask::Error "WHERE: field 'KEY': WHY" for an inconsistent value.
    void validate(const std::string& where) const;
    nlohmann::json toJson() const;
    // Strict: every field required, unknown ones rejected.
    static EvaluatorConfig fromJson(const nlohmann::json& json, const std::string& where);
};

}  // namespace momask::model
