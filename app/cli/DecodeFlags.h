#pragma once
// The masked-decoding flags every generating command takes (--steps, --cfg, --temperature,
// --choice-temperature, --top-k-ratio), bound to one DecodeOptions. The seed stays with each
// command: `generate` seeds one motion, `eval benchmark` its sample draws.
#include <CLI/CLI.hpp>

#include "engine/generate/DecodeOptions.h"

namespace momask::cli {

void addDecodeFlags(CLI::App& cmd, generate::DecodeOptions& decoding);

}  // namespace momask::cli
