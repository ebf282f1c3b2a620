// BVH text (engine/motion/Bvh.h: parseBvh).
#include "FuzzInput.h"
#include "engine/motion/Bvh.h"
#include "engine/util/Error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        momask::motion::parseBvh(momask::fuzz::inputText(data, size), "fuzz.bvh");
    } catch (const momask::Error&) {
    }
    return 0;
}
