#include "engine/generate/RandomModel.h"

#include <string>
#include <vector>

#include "engine/features/FeatureCodec.h"
#include "engine/features/FeatureStats.h"
#include "engine/model/MaskedTransformer.h"
#include "engine/model/ModelDirectory.h"
#include "engine/model/MotionTokenizer.h"
#include "engine/model/RootRefiner.h"
#include "engine/model/TensorIO.h"
#include "engine/model/TextEncoder.h"
#include "engine/model/TextTokenizer.h"
#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"

namespace momask::generate {

namespace {

// Enough text for a sentencepiece model of a few hundred pieces.
std::vector<std::string> builtInCaptions() {
    const std::vector<std::string> subjects = {"a person", "a man", "a woman", "someone", "a dancer", "an old man"};
    const std::vector<std::string> actions = {"walks forward", "runs in a circle", "jumps up and down", "turns to the left",
                                              "kicks with the right leg", "waves the left hand", "crouches and stands up",
                                              "spins around", "bows politely", "steps back cautiously"};
    const std::vector<std::string> endings = {"slowly.", "quickly.", "and then stops.", "while looking around.",
                                              "with both arms raised.", "in a happy mood."};
    std::vector<std::string> captions;
    for (size_t s = 0; s < subjects.size(); ++s)
        for (size_t a = 0; a < actions.size(); ++a)
            captions.push_back(subjects[s] + " " + actions[a] + " " + endings[(s + a) % endings.size()]);
    return captions;
}

}  // namespace

RandomModelParts RandomModelParts::defaults(int joints) {
    RandomModelParts parts;
    parts.tokenizer = model::TokenizerConfig::cpuDefault(joints);
    parts.textEncoder = model::T5Config::small(parts.textVocabulary);
    parts.refiner = model::RootRefinerConfig{};
    return parts;
}

RandomModelParts RandomModelParts::fromJson(const nlohmann::json& json, const std::string& where, int joints) {
    if (!json.is_object()) throw Error(where + ": expected an object with the sections tokenizer, transformer, text_encoder, refiner");
    RandomModelParts parts = defaults(joints);
    for (const auto& [key, value] : json.items()) {
        const std::string at = where + ": " + key;
        if (key == "tokenizer") {
            parts.tokenizer = model::TokenizerConfig::fromJson(value, at);
        } else if (key == "transformer") {
            parts.transformer = model::transformerConfigFromJson(value, at);
        } else if (key == "text_encoder") {
            parts.textEncoder = model::T5Config::fromJson(value, at);
        } else if (key == "refiner") {
            parts.refiner = value.is_null() ? std::nullopt : std::optional(model::RootRefinerConfig::fromJson(value, at));
        } else if (key == "text_vocabulary") {
            if (!value.is_number_integer() || value.get<int64_t>() < 20 || value.get<int64_t>() > 32000)
                throw Error(at + ": expected an integer number of sentencepiece pieces in 20..32000");
            parts.textVocabulary = value.get<int>();
        } else if (key.rfind("//", 0) != 0) {   // "// ...": a comment
            throw Error(at + ": unknown section (expected tokenizer, transformer, text_encoder, refiner, text_vocabulary)");
        }
    }
    return parts;
}

void writeRandomModel(const std::filesystem::path& dir, const motion::Skeleton& skeleton, float fps, RandomModelParts parts,
                      uint64_t seed) {
    const model::ModelDirectory directory(dir);
    std::filesystem::create_directories(dir);
    const features::FeatureLayout layout = features::FeatureCodec(skeleton).layout();
    torch::manual_seed(seed);

    directory.setSkeleton(skeleton, fps);
    directory.setSection("features", {{"layout_version", features::FeatureLayout::kVersion},
                                      {"joints", layout.joints},
                                      {"dim", layout.dim()}});
    features::FeatureStats(layout, std::vector<float>(layout.dim(), 0.0f), std::vector<float>(layout.dim(), 1.0f))
        .save(directory.file(model::ModelPart::Stats));

    parts.tokenizer.featureDim = layout.dim();
    parts.tokenizer.essentialDim = layout.essentialDim();
    model::MotionTokenizer tokenizer(parts.tokenizer);
    {
        // An untrained codebook is all zeros (filled from the first training batch): give every code
        // its own random vector so that different tokens decode to different motions.
        torch::NoGradGuard noGrad;
        tokenizer->quantizer()->codebook().normal_();
    }
    tokenizer->save(directory.file(model::ModelPart::MotionTokenizer));
    directory.setSection("tokenizer", parts.tokenizer.toJson());

    model::TextTokenizer::train(builtInCaptions(), parts.textVocabulary, directory.file(model::ModelPart::TextTokenizer));
    const model::SentencePiece pieces = model::SentencePiece::load(directory.file(model::ModelPart::TextTokenizer));
    model::TextEncoderConfig textConfig = model::TextEncoderConfig::scratch(pieces.vocabSize());
    parts.textEncoder.vocabSize = pieces.vocabSize();
    textConfig.t5 = parts.textEncoder;
    const model::TextEncoder text(textConfig, pieces);
    text->save(dir);
    directory.setSection("text_encoder", textConfig.toJson());

    parts.transformer.layout = parts.tokenizer.layout();
    parts.transformer.codebookSize = parts.tokenizer.codebookSize;
    parts.transformer.textDim = parts.textEncoder.dModel;
    const model::MaskedTransformer transformer(parts.transformer);
    model::saveModule(*transformer, directory.file(model::ModelPart::Transformer),
                      {{"config", model::toJson(parts.transformer).dump()}});
    directory.setSection("transformer", model::toJson(parts.transformer));

    if (parts.refiner) {
        parts.refiner->featureDim = layout.dim();
        const model::RootRefiner refiner(*parts.refiner);
        refiner->save(directory.file(model::ModelPart::Refiner));
        directory.setSection("refiner", parts.refiner->toJson());
    }
    writeFileAtomically(dir / "MODEL.md",
                        "# Random model\n\nRandomly initialised weights (seed " + std::to_string(seed) +
                            ") in the default layout, written by `momask bench generate --random`: for speed "
                            "measurements only; it generates noise.\n");
}

}  // namespace momask::generate
