// A .momask project (engine/timeline/ProjectFile.h: loadProject).
#include "FuzzInput.h"
#include "engine/timeline/ProjectFile.h"
#include "engine/util/Error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        momask::timeline::loadProject(momask::fuzz::inputFile(data, size, ".momask"));
    } catch (const momask::Error&) {
    }
    return 0;
}
