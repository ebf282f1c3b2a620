#include "engine/model/TextTokenizer.h"

#include <algorithm>
#include <sstream>

#include "engine/util/Error.h"

namespace momask::model {

const char* textPaddingName(TextPadding padding) {
    return padding == TextPadding::Longest ? "longest" : "max_length";
}

TextPadding textPaddingFromName(const std::string& name, const std::string& where) {
    if (name == "longest") return TextPadding::Longest;
    if (name == "max_length") return TextPadding::MaxLength;
    throw Error(where + ": padding \"" + name + "\" is not \"longest\" or \"max_length\"");
}

TextTokenizer::TextTokenizer(SentencePiece model, int maxLength, TextPadding padding)
    : model_(std::move(model)), maxLength_(maxLength), padding_(padding) {
    const std::string file = model_.modelFile().string();
    if (model_.padId() < 0) throw errorAt(file, 0, "the tokenizer model defines no PAD id");
    if (model_.eosId() < 0) throw errorAt(file, 0, "the tokenizer model defines no EOS id");
    if (maxLength_ < 1) throw errorAt(file, 0, "max_length must be at least 1, got " + std::to_string(maxLength_));
}

TextTokenizer TextTokenizer::load(const std::filesystem::path& modelFile, int maxLength, TextPadding padding) {
    return TextTokenizer(SentencePiece::load(modelFile), maxLength, padding);
}

void TextTokenizer::train(const std::vector<std::string>& captions, int vocabSize,
                          const std::filesystem::path& modelFile) {
    std::vector<std::string> sentences;
    for (const std::string& caption : captions) {
        std::istringstream words(caption);
        std::string word, sentence;
        while (words >> word) sentence += (sentence.empty() ? "" : " ") + word;
        if (!sentence.empty()) sentences.push_back(std::move(sentence));
    }
    if (sentences.empty()) throw errorAt(modelFile.string(), 0, "no non-empty caption to train the tokenizer on");
    SentencePiece::train(sentences, vocabSize, modelFile);
}

std::vector<int32_t> TextTokenizer::encodeOne(const std::string& text) const {
    std::vector<int32_t> ids = model_.encode(text);
    if (ids.size() > static_cast<size_t>(maxLength_ - 1)) ids.resize(static_cast<size_t>(maxLength_ - 1));
    ids.push_back(model_.eosId());
    return ids;
}

TextTokens TextTokenizer::encode(const std::vector<std::string>& texts) const {
    if (texts.empty()) throw Error("TextTokenizer::encode: empty batch");
    std::vector<std::vector<int32_t>> sequences;
    size_t longest = 0;
    for (const std::string& text : texts) {
        sequences.push_back(encodeOne(text));
        longest = std::max(longest, sequences.back().size());
    }
    const int64_t length = padding_ == TextPadding::MaxLength ? maxLength_ : static_cast<int64_t>(longest);
    const int64_t batch = static_cast<int64_t>(texts.size());
    TextTokens tokens{torch::full({batch, length}, model_.padId(), torch::kInt64),
                      torch::zeros({batch, length}, torch::kBool)};
    auto ids = tokens.ids.accessor<int64_t, 2>();
    auto mask = tokens.attentionMask.accessor<bool, 2>();
    for (int64_t b = 0; b < batch; ++b) {
        const std::vector<int32_t>& sequence = sequences[static_cast<size_t>(b)];
        for (size_t i = 0; i < sequence.size(); ++i) {
            ids[b][static_cast<int64_t>(i)] = sequence[i];
            mask[b][static_cast<int64_t>(i)] = true;
        }
    }
    return tokens;
}

std::string TextTokenizer::decode(const std::vector<int32_t>& ids) const { return model_.decode(ids); }

}  // namespace momask::model
