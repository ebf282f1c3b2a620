#pragma once
// Hashes and a random generator whose results are the same on every platform, compiler and run
// (unlike std::hash and the std:: distributions), so that splits, cuts and cache fingerprints
// computed today are computed identically tomorrow.
//   fnv1a64:      64-bit FNV-1a over bytes (offset basis 0xcbf29ce484222325, prime 0x100000001b3).
//   mix64:        the splitmix64 finaliser: spreads every input bit over the whole word.
//   unitInterval: the top 53 bits of a 64-bit value as a double in [0, 1).
//   SplitMix64:   Vigna's splitmix64 generator; uniform() draws from [0, 1).
//   checksum64:   a fast integrity check over large buffers (four multiply-xor lanes over 8-byte
//                 words, then FNV-1a over the tail); for detecting corrupt files, not a cryptographic hash.
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace momask::data {

constexpr uint64_t kFnvOffsetBasis = 0xcbf29ce484222325ull;

constexpr uint64_t fnv1a64(const void* data, size_t size, uint64_t hash = kFnvOffsetBasis) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) {
        hash ^= bytes[i];
        hash *= 0x100000001b3ull;
    }
    return hash;
}

inline uint64_t fnv1a64(std::string_view text, uint64_t hash = kFnvOffsetBasis) {
    return fnv1a64(text.data(), text.size(), hash);
}

constexpr uint64_t mix64(uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

constexpr double unitInterval(uint64_t value) { return static_cast<double>(value >> 11) * 0x1.0p-53; }

inline uint64_t checksum64(const void* data, size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    const auto word = [bytes](size_t at) {
        uint64_t w = 0;
        for (int b = 0; b < 8; ++b) w |= static_cast<uint64_t>(bytes[at + b]) << (8 * b);
        return w;
    };
    // Four independent lanes, so that the multiplications overlap.
    uint64_t lane[4] = {kFnvOffsetBasis ^ size, 0x9e3779b97f4a7c15ull, 0xbf58476d1ce4e5b9ull, 0x94d049bb133111ebull};
    size_t i = 0;
    for (; i + 32 <= size; i += 32)
        for (int k = 0; k < 4; ++k) {
            lane[k] = (lane[k] ^ word(i + 8 * k)) * 0x9e3779b97f4a7c15ull;
            lane[k] ^= lane[k] >> 29;
        }
    uint64_t hash = mix64(lane[0]) ^ mix64(lane[1] + 1) ^ mix64(lane[2] + 2) ^ mix64(lane[3] + 3);
    return mix64(fnv1a64(bytes + i, size - i, hash));
}

class SplitMix64 {
public:
    explicit SplitMix64(uint64_t seed) : state_(seed) {}
    uint64_t next() { return mix64(state_ += 0x9e3779b97f4a7c15ull); }
    double uniform() { return unitInterval(next()); }

private:
    uint64_t state_;
};

}  // namespace momask::data
