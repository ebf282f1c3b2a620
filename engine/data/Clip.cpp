#include "engine/data/Clip.h"

namespace momask::data {

const char* splitName(Split split) {
    switch (split) {
        case Split::Train: return "train";
        case Split::Val: return "val";
        case Split::Test: return "test";
    }
    return "train";
}

}  // namespace momask::data
