#pragma once
// The median of a list of numbers: the upper middle element for an even count, 0 for none.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace momask {

template <typename T>
T median(std::vector<T> values) {
    if (values.empty()) return T(0);
    const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    return *middle;
}

}  // namespace momask
