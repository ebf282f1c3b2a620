#pragma once
// Generated motion captions and a sentencepiece model trained on them, for the text tests.
#include <filesystem>
#include <string>
#include <vector>

namespace momask::test {

// About 600 distinct captions built from small word lists ("a person walks forward slowly.").
std::vector<std::string> generatedCaptions();
// Trains a tokenizer (TextTokenizer::train) on generatedCaptions() into DIR/NAME and returns its path.
std::filesystem::path trainTestTokenizer(const std::filesystem::path& dir, int vocabSize = 120,
                                         const std::string& name = "tokenizer.model");

}  // namespace momask::test
