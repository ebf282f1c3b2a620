#include "engine/model/SentencePiece.h"

#include <dlfcn.h>

#include <cstdlib>

#include "engine/model/spm/SentencePieceApi.h"
#include "engine/util/Error.h"

namespace momask::model {
namespace {

constexpr const char* kModuleName = "momask_spm.so";
constexpr size_t kErrorCapacity = 1024;

// The module's entry points (never unloaded: sentencepiece keeps static state).
struct Module {
    std::filesystem::path path;
    decltype(&momask_spm_load) load = nullptr;
    decltype(&momask_spm_free) free = nullptr;
    decltype(&momask_spm_encode) encode = nullptr;
    decltype(&momask_spm_decode) decode = nullptr;
    decltype(&momask_spm_vocab_size) vocabSize = nullptr;
    decltype(&momask_spm_piece_to_id) pieceToId = nullptr;
    decltype(&momask_spm_id_to_piece) idToPiece = nullptr;
    decltype(&momask_spm_pad_id) padId = nullptr;
    decltype(&momask_spm_eos_id) eosId = nullptr;
    decltype(&momask_spm_unk_id) unkId = nullptr;
    decltype(&momask_spm_bos_id) bosId = nullptr;
    decltype(&momask_spm_train) train = nullptr;
};

template <typename Function>
void bind(void* handle, const char* name, const std::filesystem::path& path, Function& out) {
    void* address = dlsym(handle, name);
    if (!address) throw errorAt(path.string(), 0, std::string("not a momask_spm module (no symbol ") + name + ")");
    out = reinterpret_cast<Function>(address);
}

std::vector<std::filesystem::path> moduleCandidates() {
    const char* override = std::getenv("MOMASK_SPM_MODULE");
    if (override && *override) return {std::filesystem::path(override)};
    const std::filesystem::path exeDir = std::filesystem::read_symlink("/proc/self/exe").parent_path();
    return {exeDir / kModuleName, (exeDir / ".." / "lib" / kModuleName).lexically_normal()};
}

Module openModule() {
    std::string tried;
    for (const std::filesystem::path& candidate : moduleCandidates()) {
        if (!std::filesystem::exists(candidate)) {
            tried += "\n  " + candidate.string() + " (absent)";
            continue;
        }
        void* handle = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_DEEPBIND);
        if (!handle) {
            tried += "\n  " + candidate.string() + " (" + dlerror() + ")";
            continue;
        }
        Module m;
        m.path = candidate;
        decltype(&momask_spm_api_version) version = nullptr;
        bind(handle, "momask_spm_api_version", candidate, version);
        if (version() != MOMASK_SPM_API_VERSION)
            throw errorAt(candidate.string(), 0, "momask_spm module API version " + std::to_string(version()) +
                                                     ", this program needs " + std::to_string(MOMASK_SPM_API_VERSION));
        bind(handle, "momask_spm_load", candidate, m.load);
        bind(handle, "momask_spm_free", candidate, m.free);
        bind(handle, "momask_spm_encode", candidate, m.encode);
        bind(handle, "momask_spm_decode", candidate, m.decode);
        bind(handle, "momask_spm_vocab_size", candidate, m.vocabSize);
        bind(handle, "momask_spm_piece_to_id", candidate, m.pieceToId);
        bind(handle, "momask_spm_id_to_piece", candidate, m.idToPiece);
        bind(handle, "momask_spm_pad_id", candidate, m.padId);
        bind(handle, "momask_spm_eos_id", candidate, m.eosId);
        bind(handle, "momask_spm_unk_id", candidate, m.unkId);
        bind(handle, "momask_spm_bos_id", candidate, m.bosId);
        bind(handle, "momask_spm_train", candidate, m.train);
        return m;
    }
    throw Error(std::string("cannot load the sentencepiece module ") + kModuleName + "; tried:" + tried +
                "\n(set MOMASK_SPM_MODULE to the module's path)");
}

// Loaded once; a failed attempt is retried on the next call.
const Module& module() {
    static const Module loaded = openModule();
    return loaded;
}

// Calls `call(buffer, capacity)` (which returns the full length or < 0 on failure) until the
// buffer is big enough; returns the filled buffer, or throws with `what` and the module's message.
// A guess of 0 asks for the length first (two calls).
template <typename Item, typename Call>
std::vector<Item> fillBuffer(size_t guess, const std::filesystem::path& modelFile, const std::string& what, Call call) {
    std::vector<Item> buffer(guess);
    char error[kErrorCapacity] = "";
    for (;;) {
        const int64_t length = call(buffer.data(), buffer.size(), error);
        if (length < 0) throw errorAt(modelFile.string(), 0, *error ? what + ": " + error : what);
        const bool fitted = static_cast<size_t>(length) <= buffer.size();
        buffer.resize(static_cast<size_t>(length));
        if (fitted) return buffer;
    }
}

}  // namespace

std::filesystem::path SentencePiece::modulePath() { return module().path; }

SentencePiece SentencePiece::load(const std::filesystem::path& modelFile) {
    const Module& m = module();
    if (!std::filesystem::is_regular_file(modelFile))
        throw errorAt(modelFile.string(), 0, "sentencepiece model file not found");
    char error[kErrorCapacity] = "";
    MomaskSpm* handle = m.load(modelFile.c_str(), error, sizeof error);
    if (!handle) throw errorAt(modelFile.string(), 0, std::string("not a sentencepiece model (") + error + ")");
    return SentencePiece(std::shared_ptr<MomaskSpm>(handle, m.free), modelFile);
}

void SentencePiece::train(const std::vector<std::string>& sentences, int vocabSize,
                          const std::filesystem::path& modelFile) {
    const Module& m = module();
    if (sentences.empty()) throw errorAt(modelFile.string(), 0, "cannot train a sentencepiece model on no sentences");
    std::vector<const char*> texts;
    std::vector<size_t> lengths;
    for (const std::string& sentence : sentences) {
        texts.push_back(sentence.data());
        lengths.push_back(sentence.size());
    }
    char error[kErrorCapacity] = "";
    if (m.train(texts.data(), lengths.data(), texts.size(), vocabSize, modelFile.c_str(), error, sizeof error) != 0)
        throw errorAt(modelFile.string(), 0, std::string("sentencepiece training failed: ") + error);
}

std::vector<int32_t> SentencePiece::encode(const std::string& text) const {
    return fillBuffer<int32_t>(text.size() + 2, modelFile_, "cannot encode \"" + text + "\"",
                               [&](int32_t* ids, size_t capacity, char* error) {
                                   return module().encode(handle_.get(), text.data(), text.size(), ids, capacity,
                                                          error, kErrorCapacity);
                               });
}

std::string SentencePiece::decode(const std::vector<int32_t>& ids) const {
    const std::vector<char> text =
        fillBuffer<char>(0, modelFile_, "cannot decode", [&](char* out, size_t capacity, char* error) {
            return module().decode(handle_.get(), ids.data(), ids.size(), out, capacity, error, kErrorCapacity);
        });
    return std::string(text.begin(), text.end());
}

int32_t SentencePiece::vocabSize() const { return module().vocabSize(handle_.get()); }

int32_t SentencePiece::pieceToId(const std::string& piece) const {
    return module().pieceToId(handle_.get(), piece.data(), piece.size());
}

std::string SentencePiece::idToPiece(int32_t id) const {
    const std::vector<char> piece =
        fillBuffer<char>(0, modelFile_, "no piece with id " + std::to_string(id),
                         [&](char* out, size_t capacity, char*) { return module().idToPiece(handle_.get(), id, out, capacity); });
    return std::string(piece.begin(), piece.end());
}

int32_t SentencePiece::padId() const { return module().padId(handle_.get()); }
int32_t SentencePiece::eosId() const { return module().eosId(handle_.get()); }
int32_t SentencePiece::unkId() const { return module().unkId(handle_.get()); }
int32_t SentencePiece::bosId() const { return module().bosId(handle_.get()); }

}  // namespace momask::model
