// momask generate "PROMPT" --seconds S [--seed N] [--steps K] [--cfg G] [--batch B] [--model DIR]
//                 [--device cpu|cuda] [--threads T] [--temperature X] [--choice-temperature C] [--top-k-ratio R] [--no-refine] [--no-plant-feet] -o OUT.bvh
// Prints each decoding step's per-scale progress; --batch B writes OUT_0.bvh .. OUT_{B-1}.bvh.
// Ctrl-C stops after the current step and writes nothing.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include <torch/torch.h>

#include "app/cli/Command.h"
#include "app/cli/DecodeFlags.h"
#include "engine/generate/Generator.h"
#include "engine/motion/Bvh.h"
#include "engine/util/BlasCheck.h"
#include "engine/util/Error.h"

namespace momask::cli {
namespace {

namespace fs = std::filesystem;

std::atomic<bool> interrupted{false};

extern "C" void onGenerateInterrupt(int) {
    interrupted = true;
    std::signal(SIGINT, SIG_DFL);
}

struct GenerateArgs {
    std::string prompt, out, model, device = "cpu";
    double seconds = 0.0;
    int batch = 1, threads = 0;
    bool noRefine = false, noPlantFeet = false, literal = false, noCondense = false;
    generate::DecodeOptions decoding;
};

// OUT.bvh for one motion; OUT_i.bvh for each of a batch.
fs::path outputPath(const fs::path& out, int index, int count) {
    if (count == 1) return out;
    return out.parent_path() / (out.stem().string() + "_" + std::to_string(index) + out.extension().string());
}

void printStep(const generate::GenerationProgress& p) {
    std::printf("step %d/%d", p.step + 1, p.steps);
    const size_t scales = p.prompts.empty() ? 0 : p.prompts.front().scaleFraction.size();
    for (size_t s = 0; s < scales; ++s) {
        double sum = 0.0;   // mean over the batch
        for (const generate::PromptProgress& prompt : p.prompts) sum += prompt.scaleFraction[s];
        std::printf("  scale%zu %3.0f%%", s, 100.0 * sum / static_cast<double>(p.prompts.size()));
    }
    std::printf("\n");
    std::fflush(stdout);
}

void run(const GenerateArgs& a) {
    warnIfReferenceBlas();
    if (a.threads > 0) torch::set_num_threads(a.threads);
    const fs::path modelDir = a.model.empty() ? model::defaultModelDirectory(model::executableDirectory()) : fs::path(a.model);
    auto loaded = std::make_shared<model::MotionModel>(
        model::MotionModel::load(modelDir, model::inferenceDeviceFromName(a.device, "--device")));
    generate::Generator generator(loaded);

    generate::GenerationRequest request;
    request.prompts = {a.prompt};
    request.seconds = a.seconds;
    request.options.decoding = a.decoding;
    request.options.samplesPerPrompt = a.batch;
    request.options.refine = !a.noRefine;
    request.options.plantFeet = !a.noPlantFeet;
    request.options.rewordPrompts = !a.literal;
    request.options.condensePrompts = !a.literal && !a.noCondense;
    const int frames = generator.framesFor(a.seconds);
    std::printf("%s: %d frames (%.2f s at %g fps), %d step%s, guidance %g, seed %llu%s\n", modelDir.c_str(), frames,
                frames / loaded->fps(), static_cast<double>(loaded->fps()), a.decoding.steps, a.decoding.steps == 1 ? "" : "s",
                a.decoding.guidanceScale, static_cast<unsigned long long>(a.decoding.seed),
                a.batch > 1 ? (", batch " + std::to_string(a.batch)).c_str() : "");

    interrupted = false;
    std::signal(SIGINT, onGenerateInterrupt);
    const generate::GenerationResult result = generator.generate(
        request, [](std::shared_ptr<const generate::GenerationProgress> p) { printStep(*p); }, &interrupted);
    std::signal(SIGINT, SIG_DFL);
    if (result.status == generate::DecodeStatus::Cancelled)
        throw Error("cancelled after step " + std::to_string(result.stepsCompleted) + "/" + std::to_string(a.decoding.steps) +
                    "; nothing written");

    const std::string note = lexicon::readingNote(result.readings.front());
    if (!note.empty()) std::printf("%s\n", note.c_str());
    for (const generate::GeneratedMotion& g : result.motions) {
        const fs::path path = outputPath(a.out, g.sample, a.batch);
        motion::writeBvh(g.motion, path);
        std::printf("wrote %s\n", path.c_str());
    }
    const generate::GenerationTimings& t = result.timings;
    const std::string refiner = result.refined ? "root refiner" : loaded->hasRefiner() ? "root refiner off" : "no root refiner";
    std::printf("time: text %.0f ms, transformer %.0f ms, decoding %.0f ms, %s and %s %.0f ms, total %.0f ms\n",
                t.textEncodingMs, t.transformerMs, t.decodingMs, refiner.c_str(),
                result.feetPlanted ? "foot planting" : "no foot planting", t.refinementMs, t.totalMs());
}

}  // namespace

void addGenerateCommands(CLI::App& app) {
    static GenerateArgs a;
    CLI::App* cmd = app.add_subcommand("generate", "Text to motion: generate BVH clips with a model directory");
    cmd->add_option("prompt", a.prompt, "what the character does, in words")->required();
    cmd->add_option("--seconds", a.seconds, "duration (rounded to the model's frame unit, at most its maximum)")
        ->required()
        ->check(CLI::PositiveNumber);
    cmd->add_option("-o,--out", a.out, "output BVH (with --batch B: OUT_0.bvh .. OUT_{B-1}.bvh)")->required();
    cmd->add_option("--model", a.model, "model directory (default: the shipped assets/models/default)");
    cmd->add_option("--device", a.device, "cpu or cuda")->check(CLI::IsMember({"cpu", "cuda"}));
    cmd->add_option("--seed", a.decoding.seed, "random seed (same seed, same motion)");
    addDecodeFlags(*cmd, a.decoding);
    cmd->add_option("--batch", a.batch, "motions to generate at once from the prompt")->check(CLI::Range(1, 256));
    cmd->add_option("--threads", a.threads, "CPU threads (default: torch's)")->check(CLI::PositiveNumber);
    cmd->add_flag("--no-refine", a.noRefine, "skip the root refiner");
    cmd->add_flag("--no-plant-feet", a.noPlantFeet, "skip foot planting (feet held where the model's contact dims say they are down)");
    cmd->add_flag("--literal", a.literal, "give the text encoder the prompt as written (nothing left out, no rewording into the words of the model's captions)");
    cmd->add_flag("--no-condense", a.noCondense, "keep the clauses and phrases that say nothing about the body (the setting, the clothes)");
    cmd->callback([] { run(a); });
}

}  // namespace momask::cli
