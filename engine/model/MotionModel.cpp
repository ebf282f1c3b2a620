#include "engine/model/MotionModel.h"

#include "engine/model/TensorIO.h"
#include "engine/util/AssetPaths.h"
#include "engine/util/Error.h"

namespace momask::model {

namespace fs = std::filesystem;

namespace {

std::string layoutString(const TokenLayout& layout) {
    std::string s = "scales [";
    for (size_t i = 0; i < layout.scales.size(); ++i) s += (i ? ", " : "") + std::to_string(layout.scales[i]);
    return s + "] over " + std::to_string(layout.maxLatent) + " latent slots";
}

void requireEqual(const ModelDirectory& dir, const std::string& what, int64_t a, int64_t b, const std::string& against) {
    if (a != b)
        throw Error(dir.configFile().string() + ": " + what + " is " + std::to_string(a) + ", but " + against + " is " +
                    std::to_string(b) + " (parts of different models?)");
}

void checkFeaturesSection(const ModelDirectory& dir, const features::FeatureLayout& layout) {
    const nlohmann::json f = dir.section("features");
    const std::string where = dir.configFile().string() + ": features";
    if (!f.is_object() || !f.contains("layout_version") || !f.contains("dim"))
        throw Error(where + ": expected {\"layout_version\", \"joints\", \"dim\"}");
    if (f["layout_version"] != features::FeatureLayout::kVersion)
        throw Error(where + ": field 'layout_version' is " + f["layout_version"].dump() + ", this build reads " +
                    std::to_string(features::FeatureLayout::kVersion) + " (retrain the model)");
    if (f["dim"] != layout.dim())
        throw Error(where + ": field 'dim' is " + f["dim"].dump() + ", the model skeleton gives " + std::to_string(layout.dim()));
}

}  // namespace

InferenceDevice inferenceDeviceFromName(const std::string& name, const std::string& where) {
    if (name == "cpu") return InferenceDevice::Cpu;
    if (name == "cuda") return InferenceDevice::Cuda;
    throw Error(where + ": '" + name + "' is not a device (cpu or cuda)");
}

MotionModel::MotionModel(ModelDirectory directory, float fps, features::FeatureCodec codec)
    : directory_(std::move(directory)), fps_(fps), codec_(std::move(codec)) {}

MotionModel MotionModel::load(const fs::path& path, InferenceDevice device) {
    if (!fs::is_directory(path))
        throw Error("model directory " + path.string() + " does not exist (give --model DIR, a directory made by `momask train`)");
    const ModelDirectory dir(path);
    if (!fs::is_regular_file(dir.configFile()))
        throw Error("model directory " + path.string() + " has no config.json: run `momask train tokenizer --model " +
                    path.string() + "`");
    if (device == InferenceDevice::Cuda && !torch::cuda::is_available())
        throw Error("--device cuda: no CUDA device is available to this build; use --device cpu");
    for (ModelPart part : {ModelPart::Stats, ModelPart::TextTokenizer, ModelPart::MotionTokenizer, ModelPart::Transformer,
                           ModelPart::TextEncoder})
        dir.require(part);

    MotionModel m(dir, dir.fps(), features::FeatureCodec(dir.skeleton()));
    const features::FeatureLayout layout = m.codec_.layout();
    checkFeaturesSection(dir, layout);
    const std::string config = dir.configFile().string();

    m.stats_ = features::FeatureStats::load(dir.file(ModelPart::Stats));
    requireEqual(dir, "the statistics' feature dim", m.stats_.layout().dim(), layout.dim(), "the skeleton's");

    m.tokenizer_ = loadMotionTokenizer(dir);
    requireEqual(dir, "tokenizer.featureDim", m.tokenizer_->config().featureDim, layout.dim(), "the skeleton's feature dim");

    const TransformerConfig transformerConfig = transformerConfigFromJson(dir.section("transformer"), config + ": transformer");
    const TokenizerConfig& tokenizerConfig = m.tokenizer_->config();
    requireEqual(dir, "transformer.codebook_size", transformerConfig.codebookSize, tokenizerConfig.codebookSize,
                 "tokenizer.codebookSize");
    const TokenLayout tokenLayout = tokenizerConfig.layout();
    if (transformerConfig.layout.scales != tokenLayout.scales || transformerConfig.layout.maxLatent != tokenLayout.maxLatent)
        throw Error(config + ": the transformer's token layout (" + layoutString(transformerConfig.layout) +
                    ") differs from the tokenizer's (" + layoutString(tokenLayout) + ")");
    m.transformer_ = MaskedTransformer(transformerConfig);
    loadModule(*m.transformer_, dir.file(ModelPart::Transformer));

    m.textEncoder_ = TextEncoder(TextEncoderImpl::load(dir.path()));
    requireEqual(dir, "transformer.text_dim", transformerConfig.textDim, m.textEncoder_->featureDim(),
                 "the text encoder's d_model");

    if (dir.has(ModelPart::Refiner)) {
        m.refiner_ = RootRefiner(RootRefinerConfig::fromJson(dir.section("refiner"), config + ": refiner"));
        m.refiner_->load(dir.file(ModelPart::Refiner));
        requireEqual(dir, "refiner.feature_dim", m.refiner_->config().featureDim, layout.dim(), "the skeleton's feature dim");
    }
    if (dir.has(ModelPart::CaptionWords) && lexicon::WordNet::instance())
        m.reworder_ = std::make_shared<const lexicon::PromptReworder>(
            lexicon::CaptionVocabulary::load(dir.file(ModelPart::CaptionWords)), *lexicon::WordNet::instance());

    m.device_ = device == InferenceDevice::Cuda ? torch::Device(torch::kCUDA) : torch::Device(torch::kCPU);
    std::vector<torch::nn::Module*> modules = {m.textEncoder_.get(), m.tokenizer_.get(), m.transformer_.get()};
    if (m.hasRefiner()) modules.push_back(m.refiner_.get());
    for (torch::nn::Module* module : modules) {
        module->to(m.device_);
        module->eval();
    }
    return m;
}

fs::path defaultModelDirectory(const fs::path& executableDir, const BuildTree& tree) {
    std::string tried;
    for (const fs::path& candidate : assetCandidates(executableDir, "models/default", tree)) {
        if (fs::is_directory(candidate)) return candidate;
        tried += (tried.empty() ? "" : " or ") + candidate.string();
    }
    throw Error("no default model: no folder " + tried + "; give --model DIR (a model directory made by `momask train`)");
}

fs::path executableDirectory() { return momask::executableDirectory(); }

}  // namespace momask::model
