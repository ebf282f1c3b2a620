#pragma once
// A sentencepiece model (.model file), torch-free. Backed by the momask_spm module
// (engine/model/spm), opened on first use with dlopen(RTLD_NOW | RTLD_LOCAL | RTLD_DEEPBIND) so
// that sentencepiece's private protobuf never meets libtorch's (BUILD-NOTES trap 2). Executables
// using this class must be linked with -Wl,-z,nocopyreloc (momask_model adds it).
//
// The module is looked up as $MOMASK_SPM_MODULE (a path; when set it must load), else
// momask_spm.so next to the executable, else in <executable dir>/../lib (the build tree and the
// installed layout). Copies share one loaded model; all methods are const and thread-safe.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

struct MomaskSpm;

namespace momask::model {

class SentencePiece {
public:
    // Throws momask::Error naming the file when it is missing or not a sentencepiece model, and
    // naming the searched paths when the module cannot be loaded.
    static SentencePiece load(const std::filesystem::path& modelFile);
    // Trains a unigram model on `sentences` (one caption each) with at most `vocabSize` pieces
    // (a small corpus may give fewer) and writes it to `modelFile`. Reserved ids follow T5:
    // PAD 0, EOS 1, UNK 2, no BOS. Throws momask::Error (e.g. vocabSize too small for the
    // corpus's characters, or the file cannot be written).
    static void train(const std::vector<std::string>& sentences, int vocabSize, const std::filesystem::path& modelFile);

    // Text -> piece ids, without EOS.
    std::vector<int32_t> encode(const std::string& text) const;
    // Piece ids -> text; PAD/EOS decode to nothing. Throws momask::Error for an id out of range.
    std::string decode(const std::vector<int32_t>& ids) const;

    int32_t vocabSize() const;
    int32_t pieceToId(const std::string& piece) const;   // unkId() for an unknown piece
    std::string idToPiece(int32_t id) const;             // throws momask::Error for an id out of range
    int32_t padId() const;                               // -1 where the model defines none
    int32_t eosId() const;
    int32_t unkId() const;
    int32_t bosId() const;
    const std::filesystem::path& modelFile() const { return modelFile_; }

    // The module file in use (loads it if needed); for diagnostics.
    static std::filesystem::path modulePath();

private:
    SentencePiece(std::shared_ptr<const MomaskSpm> handle, std::filesystem::path modelFile)
        : handle_(std::move(handle)), modelFile_(std::move(modelFile)) {}
    std::shared_ptr<const MomaskSpm> handle_;
    std::filesystem::path modelFile_;
};

}  // namespace momask::model
