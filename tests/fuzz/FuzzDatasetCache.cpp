// A dataset cache, dataset.bin (engine/data/DatasetCache.h: readDatasetCache). Its checksum stops
// most mutations early; the hand-made caches of DatasetCacheTest cover the counts behind it.
#include "FuzzInput.h"
#include "engine/data/DatasetCache.h"
#include "engine/util/Error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        momask::data::readDatasetCache(momask::fuzz::inputFile(data, size, ".bin"));
    } catch (const momask::Error&) {
    }
    return 0;
}
