// The momask_spm module: SentencePieceApi.h over sentencepiece. Built as a MODULE library and
// opened with dlopen (RTLD_LOCAL | RTLD_DEEPBIND) so that sentencepiece's protobuf stays inside.
#include "SentencePieceApi.h"

#include <algorithm>
#include <cstring>
#include <exception>
#include <string>
#include <unordered_map>
#include <vector>

#include <sentencepiece_processor.h>
#include <sentencepiece_trainer.h>

#include "engine/util/AtomicFile.h"

struct MomaskSpm {
    sentencepiece::SentencePieceProcessor processor;
};

namespace {

void setError(char* error, size_t capacity, const std::string& message) {
    if (!error || capacity == 0) return;
    const size_t n = std::min(capacity - 1, message.size());
    std::memcpy(error, message.data(), n);
    error[n] = '\0';
}

template <typename Item>
int64_t fill(const Item* items, size_t count, Item* out, size_t capacity) {
    if (out) std::copy(items, items + std::min(count, capacity), out);
    return static_cast<int64_t>(count);
}

// The training sentences, handed to sentencepiece one by one.
class SentenceList : public sentencepiece::SentenceIterator {
public:
    SentenceList(const char* const* sentences, const size_t* lengths, size_t count)
        : sentences_(sentences), lengths_(lengths), count_(count) {
        load();
    }
    bool done() const override { return index_ >= count_; }
    void Next() override {
        ++index_;
        load();
    }
    const std::string& value() const override { return current_; }
    sentencepiece::util::Status status() const override { return sentencepiece::util::Status(); }

private:
    void load() {
        if (!done()) current_.assign(sentences_[index_], lengths_[index_]);
    }
    const char* const* sentences_;
    const size_t* lengths_;
    size_t count_;
    size_t index_ = 0;
    std::string current_;
};

}  // namespace

extern "C" {

int32_t momask_spm_api_version(void) { return MOMASK_SPM_API_VERSION; }

MomaskSpm* momask_spm_load(const char* model_path, char* error, size_t error_capacity) {
    try {
        auto* spm = new MomaskSpm();
        const auto status = spm->processor.Load(model_path);
        if (!status.ok()) {
            setError(error, error_capacity, status.ToString());
            delete spm;
            return nullptr;
        }
        return spm;
    } catch (const std::exception& e) {
        setError(error, error_capacity, e.what());
    } catch (...) {
        setError(error, error_capacity, "unknown failure");
    }
    return nullptr;
}

void momask_spm_free(MomaskSpm* spm) { delete spm; }

int64_t momask_spm_encode(const MomaskSpm* spm, const char* text, size_t text_length, int32_t* ids,
                          size_t capacity, char* error, size_t error_capacity) {
    try {
        std::vector<int> pieces;
        const auto status = spm->processor.Encode(std::string(text, text_length), &pieces);
        if (!status.ok()) {
            setError(error, error_capacity, status.ToString());
            return -1;
        }
        const std::vector<int32_t> result(pieces.begin(), pieces.end());
        return fill(result.data(), result.size(), ids, capacity);
    } catch (const std::exception& e) {
        setError(error, error_capacity, e.what());
    } catch (...) {
        setError(error, error_capacity, "unknown failure");
    }
    return -1;
}

int64_t momask_spm_decode(const MomaskSpm* spm, const int32_t* ids, size_t count, char* text, size_t capacity,
                          char* error, size_t error_capacity) {
    try {
        const std::vector<int> pieces(ids, ids + count);
        std::string result;
        const auto status = spm->processor.Decode(pieces, &result);
        if (!status.ok()) {
            setError(error, error_capacity, status.ToString());
            return -1;
        }
        return fill(result.data(), result.size(), text, capacity);
    } catch (const std::exception& e) {
        setError(error, error_capacity, e.what());
    } catch (...) {
        setError(error, error_capacity, "unknown failure");
    }
    return -1;
}

int32_t momask_spm_vocab_size(const MomaskSpm* spm) { return spm->processor.GetPieceSize(); }

int32_t momask_spm_piece_to_id(const MomaskSpm* spm, const char* piece, size_t piece_length) {
    return spm->processor.PieceToId(std::string(piece, piece_length));
}

int64_t momask_spm_id_to_piece(const MomaskSpm* spm, int32_t id, char* piece, size_t capacity) {
    if (id < 0 || id >= spm->processor.GetPieceSize()) return -1;
    const std::string& result = spm->processor.IdToPiece(id);
    return fill(result.data(), result.size(), piece, capacity);
}

int32_t momask_spm_pad_id(const MomaskSpm* spm) { return spm->processor.pad_id(); }
int32_t momask_spm_eos_id(const MomaskSpm* spm) { return spm->processor.eos_id(); }
int32_t momask_spm_unk_id(const MomaskSpm* spm) { return spm->processor.unk_id(); }
int32_t momask_spm_bos_id(const MomaskSpm* spm) { return spm->processor.bos_id(); }

int32_t momask_spm_train(const char* const* sentences, const size_t* lengths, size_t count, int32_t vocab_size,
                         const char* model_path, char* error, size_t error_capacity) {
    try {
        const std::unordered_map<std::string, std::string> options = {
            {"model_type", "unigram"},
            {"vocab_size", std::to_string(vocab_size)},
            {"hard_vocab_limit", "false"},
            {"character_coverage", "1.0"},
            {"pad_id", "0"},
            {"eos_id", "1"},
            {"unk_id", "2"},
            {"bos_id", "-1"},
            {"num_threads", "2"},
            {"minloglevel", "2"},
        };
        SentenceList list(sentences, lengths, count);
        std::string model;
        const auto status = sentencepiece::SentencePieceTrainer::Train(options, &list, &model);
        if (!status.ok()) {
            setError(error, error_capacity, status.ToString());
            return -1;
        }
        momask::writeFileAtomically(model_path, model);
        return 0;
    } catch (const std::exception& e) {
        setError(error, error_capacity, e.what());
    } catch (...) {
        setError(error, error_capacity, "unknown failure");
    }
    return -1;
}

}  // extern "C"
