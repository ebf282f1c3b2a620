#pragma once
// Every hyper-parameter of the motion tokenizer (spec §2: multi-scale residual VQ-VAE, "HRVQVAE"),
// generalised to any feature dimension and any list of scales. Serialised into the model
// directory's config.json.
//
// Lengths: frames m at the feature rate; latent steps n = m / 2^downSampling (x4 for the default 2).
// A padded batch of T frames has T / 2^downSampling latent steps, which must be divisible by every
// scale: pad batches to a multiple of frameMultiple() frames.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/model/TokenLayout.h"

namespace momask::model {

struct TokenizerConfig {
    // --- features (normalised rows [T, featureDim]) ---
    int featureDim = 260;     // D = 8 + 12 J (21 joints)
    int essentialDim = 130;   // dims [0, essentialDim) = root block + rotations (4 + 6 J)
    int rootDim = 4;          // dims [0, rootDim) = root angular velocity, XZ velocity, height
    int maxFrames = 320;      // longest clip; sets the token layout (maxFrames / 2^downSampling latent slots)

    // --- encoder / decoder (spec §2.1-2.3) ---
    int width = 256;                       // channels of every conv
    int codeDim = 128;                     // latent / code vector size
    int downSampling = 2;                  // number of stride-2 stages (x4 in time)
    std::vector<int> dilations = {9, 3, 1};  // one ResBlock per entry, in this order
    int attentionHeads = 4;
    double dropout = 0.2;                  // ResBlock dropout
    double attentionDropout = 0.1;         // attention-weight dropout

    // --- quantizer (spec §2.4) ---
    int codebookSize = 512;                // K, one codebook shared by all scales
    std::vector<int> scales = {4, 2, 1};   // down-sampling factors of the latent, coarse first, last 1
    double emaDecay = 0.99;                // mu of the codebook EMA
    double deadCodeThreshold = 1.0;        // a code whose EMA count drops below this is replaced
    double gumbelTemperature = 0.5;        // stochastic nearest-code choice while training

    // --- loss weights (spec §2.5) ---
    double rootWeight = 1.5;        // extra SmoothL1 on dims [0, rootDim)
    double essentialWeight = 2.0;   // extra SmoothL1 on dims [0, essentialDim)
    double commitWeight = 0.02;     // commitment loss (a true mean; see MultiScaleQuantizer.h)

    int downFactor() const { return 1 << downSampling; }
    // Padded batch lengths (frames) must be a multiple of this: downFactor() * max(scales).
    int frameMultiple() const;
    TokenLayout layout() const { return {scales, maxFrames / downFactor()}; }

    // Throws momask::Error "WHERE: field 'NAME': WHY" for an inconsistent value.
    void validate(const std::string& where = "tokenizer config") const;

    // Every field; fromJson requires every field, rejects unknown ones and validates, with errors
    // "WHERE: field 'NAME': ...".
    nlohmann::json toJson() const;
    static TokenizerConfig fromJson(const nlohmann::json& json, const std::string& where);

    // The CPU default for a skeleton of `joints` joints: the values above (5.9 M parameters for 21
    // joints; 3 scales = 140 token slots for 320 frames). Sized for ~20-25 min of training on 2
    // cores (see MotionTokenizerBenchTest.cpp for the step-time benchmark); width 192 (3.4 M) is
    // about 1.5x faster per step.
    static TokenizerConfig cpuDefault(int joints = 21);
    // The released SnapMoGen model (296-dim features, 24 joints, 23.7 M parameters): width and code
    // dim 512, K 2048, scales {2, 1}. commitWeight is 0.128 here: the reference code's commitment
    // term is divided by N_valid * 80 instead of N_valid * 512 (6.4x a true mean), so its 0.02 equals
    // 0.128 on our true mean.
    static TokenizerConfig paper();
    // Ablation: `base` with `layers` full-resolution quantisation layers, scales {1, 1, ...}
    // (MoMask-style residual VQ, here with the one shared codebook). Costs layers * n tokens.
    static TokenizerConfig fullScale(const TokenizerConfig& base, int layers);
};

}  // namespace momask::model
