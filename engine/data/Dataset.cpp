#include "engine/data/Dataset.h"

namespace momask::data {

std::vector<size_t> Dataset::indicesOf(Split split) const {
    std::vector<size_t> out;
    for (size_t i = 0; i < clips.size(); ++i)
        if (clips[i].split == split) out.push_back(i);
    return out;
}

}  // namespace momask::data
