// A prompt-check list (engine/eval/PromptCheck.h: parsePromptChecks).
#include "FuzzInput.h"
#include "engine/eval/PromptCheck.h"
#include "engine/util/Error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        momask::eval::parsePromptChecks(momask::fuzz::inputText(data, size), "fuzz.json");
    } catch (const momask::Error&) {
    }
    return 0;
}
