#include "app/cli/DecodeFlags.h"

namespace momask::cli {

void addDecodeFlags(CLI::App& cmd, generate::DecodeOptions& decoding) {
    cmd.add_option("--steps", decoding.steps, "decoding steps L")->check(CLI::Range(1, 1000));
    cmd.add_option("--cfg", decoding.guidanceScale, "classifier-free guidance scale (1 = conditional only)");
    cmd.add_option("--temperature", decoding.temperature, "sampling temperature (> 0)")->check(CLI::PositiveNumber);
    cmd.add_option("--choice-temperature", decoding.choiceTemperature,
                   "Gumbel noise on which slots are fixed first (MaskGIT; 0 = the most confident)")
        ->check(CLI::NonNegativeNumber);
    cmd.add_option("--top-k-ratio", decoding.topKRatio, "drop this fraction of the least likely codes, in [0, 1)")
        ->check(CLI::Range(0.0, 0.999));
    cmd.add_flag("--coarse-to-fine", decoding.coarseToFine,
                 "decode the scales one after another, coarse first, each with --steps steps");
    cmd.add_flag("--time-order", decoding.timeOrder,
                 "fix the slots earliest first (left to right) instead of the most confident first");
    cmd.add_option("--scales", decoding.scales,
                   "decode only the coarsest N token scales and make the motion from them (0 = every scale)")
        ->check(CLI::NonNegativeNumber);
}

}  // namespace momask::cli
