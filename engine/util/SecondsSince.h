#pragma once
// Wall-clock seconds since a steady_clock time point: the stopwatch of the training and benchmark loops.
#include <chrono>

namespace momask {

inline double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace momask
