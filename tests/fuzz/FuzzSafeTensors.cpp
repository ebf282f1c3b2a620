// A .safetensors file (engine/util/SafeTensors.h: readSafeTensors).
#include "FuzzInput.h"
#include "engine/util/Error.h"
#include "engine/util/SafeTensors.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        momask::readSafeTensors(momask::fuzz::inputFile(data, size, ".safetensors"));
    } catch (const momask::Error&) {
    }
    return 0;
}
