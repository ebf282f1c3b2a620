#include "engine/model/T5HfCheckpoint.h"

#include "engine/model/JsonFields.h"
#include "engine/model/TensorIO.h"
#include "engine/util/Error.h"

namespace momask::model {
namespace {

std::filesystem::path requireFile(const std::filesystem::path& dir, const char* name) {
    const std::filesystem::path path = dir / name;
    if (!std::filesystem::is_regular_file(path))
        throw errorAt(path.string(), 0,
                      "missing (a Hugging Face T5 directory holds config.json, model.safetensors and spiece.model)");
    return path;
}

}  // namespace

T5HfCheckpoint loadT5HfCheckpoint(const std::filesystem::path& dir) {
    const std::filesystem::path configPath = requireFile(dir, "config.json");
    const std::filesystem::path weightsPath = requireFile(dir, "model.safetensors");
    const std::filesystem::path tokenizerPath = requireFile(dir, "spiece.model");

    const T5Config config = T5Config::fromHfConfig(readJsonFile(configPath), configPath.string());
    SentencePiece tokenizer = SentencePiece::load(tokenizerPath);
    if (tokenizer.vocabSize() > config.vocabSize)
        throw errorAt(tokenizerPath.string(), 0,
                      std::to_string(tokenizer.vocabSize()) + " pieces do not fit vocab_size " +
                          std::to_string(config.vocabSize) + " of " + configPath.string());

    SafeTensorsFile weights = readSafeTensors(weightsPath);
    const std::string embedding = "encoder.embed_tokens.weight";
    if (!weights.tensors.count(embedding)) {
        const auto shared = weights.tensors.find("shared.weight");
        if (shared == weights.tensors.end())
            throw errorAt(weightsPath.string(), 0, "missing tensor 'shared.weight' (or '" + embedding + "')");
        weights.tensors.emplace(embedding, std::move(shared->second));
        weights.tensors.erase(shared);
    }
    T5Encoder encoder(config);
    loadModule(*encoder, weights, weightsPath.string(), {"encoder.", /*allowUnusedTensors=*/true});
    encoder->eval();
    return {config, encoder, std::move(tokenizer)};
}

}  // namespace momask::model
