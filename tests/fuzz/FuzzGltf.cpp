// glTF 2.0, binary (.glb, when the input starts with "glTF") or JSON (.gltf) (engine/character/GltfReader.h).
#include <cstring>

#include "FuzzInput.h"
#include "engine/character/GltfReader.h"
#include "engine/util/Error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    try {
        momask::character::readGltf(momask::fuzz::inputFile(data, size, binary ? ".glb" : ".gltf"));
    } catch (const momask::Error&) {
    }
    return 0;
}
