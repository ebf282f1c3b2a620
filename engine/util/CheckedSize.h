#pragma once
// Sizes and counts read from files, combined without wrapping round: a file that claims a byte
// offset near 2^64 or a count of 2^32 must give an error, not a small sum or a huge allocation.
//   checkedAdd / checkedMul: the exact result, or std::nullopt where it does not fit 64 bits.
//   fitsIn(count, bytesEach, available): whether `count` elements of at least `bytesEach` bytes
//       each can lie in `available` bytes (check a count read from a file before reserving it).
#include <cstdint>
#include <optional>

namespace momask {

inline std::optional<uint64_t> checkedAdd(uint64_t a, uint64_t b) {
    uint64_t sum = 0;
    if (__builtin_add_overflow(a, b, &sum)) return std::nullopt;
    return sum;
}

inline std::optional<uint64_t> checkedMul(uint64_t a, uint64_t b) {
    uint64_t product = 0;
    if (__builtin_mul_overflow(a, b, &product)) return std::nullopt;
    return product;
}

// A missing operand (an earlier overflow) stays missing.
inline std::optional<uint64_t> checkedAdd(std::optional<uint64_t> a, std::optional<uint64_t> b) {
    return a && b ? checkedAdd(*a, *b) : std::nullopt;
}

inline std::optional<uint64_t> checkedMul(std::optional<uint64_t> a, std::optional<uint64_t> b) {
    return a && b ? checkedMul(*a, *b) : std::nullopt;
}

inline bool fitsIn(uint64_t count, uint64_t bytesEach, uint64_t available) {
    return bytesEach == 0 || count <= available / bytesEach;
}

}  // namespace momask
