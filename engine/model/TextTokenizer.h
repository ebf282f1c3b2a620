#pragma once
// Captions -> padded id batches for the T5-style text encoder, as HF's T5 tokenizer does it with
// truncation=True, max_length (spec §3.3: 120): sentencepiece pieces, cut to max_length - 1,
// then EOS; padded with PAD to the batch's longest sequence or to max_length.
#include <filesystem>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "engine/model/SentencePiece.h"

namespace momask::model {

enum class TextPadding {
    Longest,     // pad to the longest sequence of the batch (same features, less work)
    MaxLength,   // pad every batch to max_length (the reference's `padding="max_length"`)
};
const char* textPaddingName(TextPadding padding);   // "longest", "max_length"
// Throws momask::Error naming `where` for any other name.
TextPadding textPaddingFromName(const std::string& name, const std::string& where);

struct TextTokens {
    torch::Tensor ids;             // [B, L] int64 piece ids, PAD after each sequence's EOS
    torch::Tensor attentionMask;   // [B, L] bool, true = real token (EOS included)
};

class TextTokenizer {
public:
    static constexpr int kDefaultMaxLength = 120;

    // The model must define PAD and EOS ids (T5's: PAD 0, EOS 1); maxLength >= 1.
    // Throws momask::Error naming the model file otherwise.
    explicit TextTokenizer(SentencePiece model, int maxLength = kDefaultMaxLength,
                           TextPadding padding = TextPadding::Longest);
    static TextTokenizer load(const std::filesystem::path& modelFile, int maxLength = kDefaultMaxLength,
                              TextPadding padding = TextPadding::Longest);

    // Trains a tokenizer on a dataset's captions (whitespace runs, newlines included, become one
    // space; empty captions are skipped) with at most `vocabSize` pieces and writes the
    // sentencepiece model to `modelFile`. Throws momask::Error when no caption is left.
    static void train(const std::vector<std::string>& captions, int vocabSize, const std::filesystem::path& modelFile);

    // One text: at most maxLength ids, the last one EOS.
    std::vector<int32_t> encodeOne(const std::string& text) const;
    // A batch (B >= 1); L = the longest sequence or maxLength (see TextPadding).
    TextTokens encode(const std::vector<std::string>& texts) const;
    // Ids -> text; PAD and EOS decode to nothing.
    std::string decode(const std::vector<int32_t>& ids) const;

    const SentencePiece& sentencePiece() const { return model_; }
    int maxLength() const { return maxLength_; }
    TextPadding padding() const { return padding_; }

private:
    SentencePiece model_;
    int maxLength_;
    TextPadding padding_;
};

}  // namespace momask::model
