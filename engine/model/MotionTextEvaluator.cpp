#include "engine/model/MotionTextEvaluator.h"

#include "engine/model/ConvBlocks.h"
#include "engine/model/ModelDirectory.h"
#include "engine/model/TensorIO.h"
#include "engine/util/SafeTensors.h"
#include "engine/util/Error.h"

namespace momask::model {

namespace {


void initialise(torch::nn::Module& module) {
    for (auto& child : module.modules(/*include_self=*/false)) {
        if (auto* linear = child->as<torch::nn::Linear>()) {
            torch::nn::init::xavier_uniform_(linear->weight);
            if (linear->bias.defined()) torch::nn::init::zeros_(linear->bias);
        }
    }
}

torch::Tensor sample(const LatentDistribution& d, torch::Generator& generator) {
    return d.mean + torch::exp(0.5 * d.logVariance) * torch::randn(d.mean.sizes(), generator, d.mean.options());
}

// Symmetric InfoNCE over cosine similarities; same[i][j] = captions i and j are the same text.
torch::Tensor infoNce(const torch::Tensor& text, const torch::Tensor& motion, const torch::Tensor& same, double temperature) {
    const torch::Tensor logits = torch::mm(torch::nn::functional::normalize(text, torch::nn::functional::NormalizeFuncOptions().dim(1)),
                                           torch::nn::functional::normalize(motion, torch::nn::functional::NormalizeFuncOptions().dim(1)).t()) /
                                 temperature;
    const int64_t batch = logits.size(0);
    const torch::Tensor diagonal = torch::eye(batch, torch::kBool);
    const torch::Tensor masked = logits.masked_fill(same & ~diagonal, -1e9);
    const torch::Tensor targets = torch::arange(batch);
    return 0.5 * (torch::nn::functional::cross_entropy(masked, targets) +
                  torch::nn::functional::cross_entropy(masked.t(), targets));
}

}  // namespace

torch::Tensor gaussianKl(const torch::Tensor& meanA, const torch::Tensor& logVarA, const torch::Tensor& meanB,
                         const torch::Tensor& logVarB) {
    return 0.5 * (logVarB - logVarA + (torch::exp(logVarA) + (meanA - meanB).pow(2)) / torch::exp(logVarB) - 1.0).mean();
}

MotionTextEvaluatorImpl::MotionTextEvaluatorImpl(const EvaluatorConfig& config, TextTokenizer tokenizer)
    : config_(config), tokenizer_(std::move(tokenizer)) {
    config_.validate("evaluator config");
    const int pieces = tokenizer_.sentencePiece().vocabSize();
    if (pieces > config_.textVocab)
        throw Error("evaluator config: field 'text_vocab': " + std::to_string(config_.textVocab) +
                    " is smaller than the caption tokenizer's " + std::to_string(pieces) + " pieces");
    const int64_t d = config_.dim, patchDim = static_cast<int64_t>(config_.patchFrames) * config_.motionDim;
    motion_embedding = register_module("motion_embedding", torch::nn::Linear(patchDim, d));
    text_embedding = register_module("text_embedding", torch::nn::Embedding(config_.textVocab, d));
    motion_encoder = register_module(
        "motion_encoder", LatentEncoder(d, config_.layers, config_.heads, config_.feedForward, config_.dropout, config_.maxPatches()));
    text_encoder = register_module(
        "text_encoder", LatentEncoder(d, config_.layers, config_.heads, config_.feedForward, config_.dropout, config_.maxTextTokens));
    decoder_memory = register_module("decoder_memory", torch::nn::Linear(d, d));
    decoder_layers = register_module("decoder_layers", torch::nn::ModuleList());
    for (int i = 0; i < config_.layers; ++i) {
        decoderLayers_.emplace_back(d, config_.heads, config_.feedForward, config_.dropout);
        decoder_layers->push_back(decoderLayers_.back());
    }
    decoder_output = register_module("decoder_output", torch::nn::Linear(d, patchDim));
    position_encoding = register_buffer("position_encoding", sinusoidalTable(config_.maxPatches(), d));
    initialise(*this);
}

torch::Tensor MotionTextEvaluatorImpl::patchPadding(const torch::Tensor& lengths, int64_t patches) const {
    const torch::Tensor valid = torch::div(lengths + (config_.patchFrames - 1), config_.patchFrames, "floor");
    return paddingMask(valid, patches);
}

LatentDistribution MotionTextEvaluatorImpl::encodeMotion(const torch::Tensor& features, const torch::Tensor& lengths) {
    const int64_t batch = features.size(0), frames = features.size(1), p = config_.patchFrames;
    if (features.dim() != 3 || features.size(2) < config_.motionDim)
        throw Error("evaluator: motion features must be [B, T, >= " + std::to_string(config_.motionDim) + "], got " +
                    shapeString(features.sizes()));
    if (frames > config_.maxFrames)
        throw Error("evaluator: " + std::to_string(frames) + " frames exceed its max_frames " + std::to_string(config_.maxFrames));
    const int64_t patches = (frames + p - 1) / p;
    torch::Tensor x = features.narrow(2, 0, config_.motionDim) * validFrameMask(lengths, frames, features.scalar_type());
    x = torch::constant_pad_nd(x, {0, 0, 0, patches * p - frames}).reshape({batch, patches, p * config_.motionDim});
    return motion_encoder->forward(motion_embedding(x), patchPadding(lengths, patches));
}

LatentDistribution MotionTextEvaluatorImpl::encodeText(const std::vector<std::string>& captions) {
    const TextTokens tokens = tokenizer_.encode(captions);
    const torch::Tensor ids = tokens.ids.to(position_encoding.device());
    return text_encoder->forward(text_embedding(ids), ~tokens.attentionMask.to(position_encoding.device()));
}

torch::Tensor MotionTextEvaluatorImpl::decode(const torch::Tensor& latent, const torch::Tensor& lengths, int64_t frames) {
    const int64_t batch = latent.size(0), p = config_.patchFrames, patches = (frames + p - 1) / p;
    torch::Tensor x = position_encoding.narrow(0, 0, patches).unsqueeze(0).expand({batch, patches, config_.dim});
    const torch::Tensor selfBias = keyPaddingBias(patchPadding(lengths, patches));
    const torch::Tensor memoryBias = torch::zeros({batch, 1, 1, 1}, latent.options());
    const torch::Tensor memoryTokens = decoder_memory(latent).unsqueeze(1);
    for (DecoderLayer& layer : decoderLayers_)
        x = layer->forward(x, selfBias, layer->multihead_attn->projectKeyValues(memoryTokens), memoryBias);
    const torch::Tensor rows = decoder_output(x).reshape({batch, patches * p, config_.motionDim}).narrow(1, 0, frames);
    return rows * validFrameMask(lengths, frames, rows.scalar_type());
}

EvaluatorLoss MotionTextEvaluatorImpl::trainingLoss(const torch::Tensor& features, const torch::Tensor& lengths,
                                                    const std::vector<std::string>& captions, torch::Generator& generator) {
    const LatentDistribution m = encodeMotion(features, lengths);
    const LatentDistribution t = encodeText(captions);
    const torch::Tensor zm = sample(m, generator), zt = sample(t, generator);
    const int64_t frames = features.size(1);
    const torch::Tensor target = features.narrow(2, 0, config_.motionDim);
    const torch::Tensor valid = validFrameMask(lengths, frames, features.scalar_type());
    const double elements = valid.sum().item<double>() * config_.motionDim;
    const auto recon = [&](const torch::Tensor& z) {
        return (torch::smooth_l1_loss(decode(z, lengths, frames), target, at::Reduction::None) * valid).sum() / elements;
    };
    const torch::Tensor reconstruction = recon(zm) + recon(zt);
    const torch::Tensor zeros = torch::zeros_like(m.mean);
    const torch::Tensor kl = gaussianKl(t.mean, t.logVariance, zeros, zeros) + gaussianKl(m.mean, m.logVariance, zeros, zeros) +
                             gaussianKl(t.mean, t.logVariance, m.mean, m.logVariance) +
                             gaussianKl(m.mean, m.logVariance, t.mean, t.logVariance);
    const torch::Tensor alignment = torch::smooth_l1_loss(zt, zm);
    const int64_t batch = static_cast<int64_t>(captions.size());
    torch::Tensor same = torch::zeros({batch, batch}, torch::kBool);
    auto sameAccess = same.accessor<bool, 2>();
    for (int64_t i = 0; i < batch; ++i)
        for (int64_t j = 0; j < batch; ++j) sameAccess[i][j] = captions[i] == captions[j];
    const torch::Tensor contrastive = infoNce(zt, zm, same.to(zt.device()), config_.temperature);
    EvaluatorLoss loss;
    loss.loss = reconstruction + config_.klWeight * kl + config_.alignWeight * alignment + config_.contrastiveWeight * contrastive;
    loss.reconstruction = reconstruction.item<double>();
    loss.kl = kl.item<double>();
    loss.alignment = alignment.item<double>();
    loss.contrastive = contrastive.item<double>();
    return loss;
}

void MotionTextEvaluatorImpl::save(const std::filesystem::path& modelDir) const {
    std::filesystem::create_directories(modelDir);
    saveModule(*this, ModelDirectory(modelDir).file(ModelPart::Evaluator), {{"config", config_.toJson().dump()}});
}

std::shared_ptr<MotionTextEvaluatorImpl> MotionTextEvaluatorImpl::load(const std::filesystem::path& modelDir) {
    const ModelDirectory dir(modelDir);
    dir.require(ModelPart::Evaluator);
    dir.require(ModelPart::TextTokenizer);
    const std::filesystem::path weights = dir.file(ModelPart::Evaluator);
    const SafeTensorsFile file = readSafeTensors(weights);
    const auto it = file.metadata.find("config");
    if (it == file.metadata.end()) throw Error(weights.string() + ": no 'config' in the metadata");
    nlohmann::json json;
    try {
        json = nlohmann::json::parse(it->second);
    } catch (const nlohmann::json::exception& e) {
        throw Error(weights.string() + ": metadata 'config' is not JSON (" + e.what() + ")");
    }
    const EvaluatorConfig config = EvaluatorConfig::fromJson(json, weights.string() + ": config");
    auto evaluator = std::make_shared<MotionTextEvaluatorImpl>(
        config, TextTokenizer::load(dir.file(ModelPart::TextTokenizer), config.maxTextTokens));
    loadModule(*evaluator, file, weights.string());
    evaluator->eval();
    return evaluator;
}

}  // namespace momask::model
