// momask eval prompts CHECKS.json [--model DIR] [--samples N] [--seed S] [--steps K] [--cfg G]
//                                 [--report OUT.md] [--bvh DIR]
//   Generates every prompt of a check file (engine/eval/PromptCheck.h) N times and measures whether
//   each motion does what the prompt says; prints the verdicts and writes a Markdown report.
// momask eval tokenizer --data DATASET [--model DIR] [--split test|val|train]
//   Reconstruction error of the model's motion tokenizer on a split, per prefix of its scales
//   (engine/train/ReconstructionEvaluation.h).
// momask eval benchmark ...: see EvalBenchmarkCommand.cpp.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>

#include <torch/torch.h>

#include "app/cli/Command.h"
#include "engine/data/DatasetCache.h"
#include "engine/data/MotionFacts.h"
#include "engine/eval/PromptCheck.h"
#include "engine/generate/Generator.h"
#include "engine/model/ModelDirectory.h"
#include "engine/motion/Bvh.h"
#include "engine/train/ReconstructionEvaluation.h"
#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"

namespace momask::cli {
namespace {

namespace fs = std::filesystem;

struct EvalPromptsArgs {
    std::string checks, model, report, bvhDir;
    int samples = 3, threads = 0;
    generate::DecodeOptions decoding;
};

std::string expectationText(const eval::CheckVerdict& verdict) {
    std::string text;
    for (const eval::CriterionResult& c : verdict.criteria) text += (text.empty() ? "" : ", ") + c.name + " " + c.expected;
    return text;
}

void runPrompts(const EvalPromptsArgs& a) {
    const std::vector<eval::PromptCheck> checks = eval::readPromptChecks(a.checks);
    if (a.threads > 0) torch::set_num_threads(a.threads);
    const fs::path modelDir = a.model.empty() ? model::defaultModelDirectory(model::executableDirectory()) : fs::path(a.model);
    auto loaded = std::make_shared<model::MotionModel>(model::MotionModel::load(modelDir));
    generate::Generator generator(loaded);
    if (!a.bvhDir.empty()) fs::create_directories(a.bvhDir);

    std::ostringstream md;
    md << "| # | prompt | s | expected | obeyed | measured (first failing criterion, or sample 1) |\n"
       << "|---|---|---|---|---|---|\n";
    int obeyedMotions = 0, fullPrompts = 0, motions = 0;
    for (size_t i = 0; i < checks.size(); ++i) {
        const eval::PromptCheck& check = checks[i];
        generate::GenerationRequest request;
        request.prompts = {check.prompt};
        request.seconds = check.seconds;
        request.options.decoding = a.decoding;
        request.options.samplesPerPrompt = a.samples;
        const generate::GenerationResult result = generator.generate(request);

        int obeyed = 0;
        std::string measured, expected, failures;
        for (const generate::GeneratedMotion& g : result.motions) {
            const eval::CheckVerdict verdict = eval::checkMotion(data::analyseMotion(g.motion), check.expect);
            expected = expectationText(verdict);
            obeyed += verdict.pass();
            for (const eval::CriterionResult& c : verdict.criteria) {
                if (!c.pass && measured.empty()) measured = "sample " + std::to_string(g.sample + 1) + ": " + c.name + " " + c.measured;
                if (!c.pass)
                    failures += "      sample " + std::to_string(g.sample + 1) + ": " + c.name + " expected " + c.expected +
                                ", measured " + c.measured + "\n";
            }
            if (g.sample == 0 && verdict.pass()) {
                for (const eval::CriterionResult& c : verdict.criteria)
                    measured += (measured.empty() ? "" : "; ") + c.name + " " + c.measured;
            }
            if (!a.bvhDir.empty())
                motion::writeBvh(g.motion, fs::path(a.bvhDir) / ("prompt" + std::to_string(i + 1) + "_" + std::to_string(g.sample + 1) + ".bvh"));
        }
        std::printf("%2zu  %d/%d obey  \"%s\" (%s)\n", i + 1, obeyed, a.samples, check.prompt.c_str(), expected.c_str());
        std::fputs(failures.c_str(), stdout);
        std::fflush(stdout);
        obeyedMotions += obeyed;
        motions += a.samples;
        fullPrompts += obeyed == a.samples;
        md << "| " << i + 1 << " | " << check.prompt << " | " << check.seconds << " | " << expected << " | " << obeyed << "/"
           << a.samples << " | " << measured << " |\n";
    }
    char summary[256];
    std::snprintf(summary, sizeof summary, "%d of %d motions obey their prompt (%.0f %%); %d of %zu prompts obeyed by every sample",
                  obeyedMotions, motions, 100.0 * obeyedMotions / motions, fullPrompts, checks.size());
    std::printf("%s\n", summary);
    if (!a.report.empty()) {
        std::ostringstream doc;
        doc << "Model `" << modelDir.string() << "`, " << a.samples << " samples per prompt, " << a.decoding.steps
            << " steps, guidance " << a.decoding.guidanceScale << ", seed " << a.decoding.seed << ".\n\n"
            << md.str() << "\n" << summary << ".\n";
        writeFileAtomically(a.report, doc.str());
        std::printf("wrote %s\n", a.report.c_str());
    }
}

struct EvalTokenizerArgs {
    std::string data, model, split = "test";
    int threads = 0;
};

void runTokenizer(const EvalTokenizerArgs& a) {
    if (a.threads > 0) torch::set_num_threads(a.threads);
    const fs::path modelDir = a.model.empty() ? model::defaultModelDirectory(model::executableDirectory()) : fs::path(a.model);
    const model::ModelDirectory dir(modelDir);
    const features::FeatureCodec codec(dir.skeleton());
    const features::FeatureStats stats = features::FeatureStats::load(dir.file(model::ModelPart::Stats));
    model::MotionTokenizer tokenizer = model::loadMotionTokenizer(dir);

    const fs::path cache = fs::path(a.data) / "dataset.bin";
    if (!fs::is_regular_file(cache)) throw Error(cache.string() + ": missing (give the --out folder of `momask dataset build`)");
    const data::Split split = a.split == "train" ? data::Split::Train : a.split == "val" ? data::Split::Val : data::Split::Test;
    const train::FeatureClips clips = train::prepareSplit(data::readDatasetCache(cache), split, codec, stats);
    const train::ReconstructionReport r = train::evaluateReconstruction(tokenizer, clips, stats, codec);
    std::printf("%s split: %d clips (%.2f h; %d shorter than one frame unit skipped), scales", a.split.c_str(), r.clips,
                r.seconds / 3600.0, r.skippedClips);
    for (int scale : tokenizer->config().scales) std::printf(" %d", scale);
    std::printf("\n%-24s %12s %14s %16s\n", "decoded scales", "tokens/s", "MPJPE cm", "body MPJPE cm");
    for (const train::ScalePrefixError& e : r.prefixes)
        std::printf("%-24s %12.2f %14.2f %16.2f\n", ("coarsest " + std::to_string(e.scales)).c_str(), e.tokensPerSecond,
                    e.mpjpeCm, e.bodyMpjpeCm);
}

}  // namespace

void addEvalCommands(CLI::App& app) {
    CLI::App* group = app.add_subcommand("eval", "Measure a model");
    group->require_subcommand(1);
    static EvalPromptsArgs a;
    CLI::App* cmd = group->add_subcommand("prompts", "Generate the prompts of a check file and measure whether each motion obeys");
    cmd->add_option("checks", a.checks, "JSON array of {prompt, seconds, expect} (see engine/eval/PromptCheck.h)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--model", a.model, "model directory (default: the shipped assets/models/default)");
    cmd->add_option("--samples", a.samples, "motions per prompt")->check(CLI::Range(1, 64));
    cmd->add_option("--seed", a.decoding.seed, "random seed");
    cmd->add_option("--steps", a.decoding.steps, "decoding steps L")->check(CLI::Range(1, 1000));
    cmd->add_option("--cfg", a.decoding.guidanceScale, "classifier-free guidance scale");
    cmd->add_option("--threads", a.threads, "CPU threads (default: torch's)")->check(CLI::PositiveNumber);
    cmd->add_option("--report", a.report, "write the verdicts as a Markdown table here");
    cmd->add_option("--bvh", a.bvhDir, "also write every motion here as promptI_S.bvh");
    cmd->callback([] { runPrompts(a); });

    static EvalTokenizerArgs t;
    CLI::App* tok = group->add_subcommand("tokenizer", "Reconstruction error of the motion tokenizer on a split, per prefix of its scales");
    tok->add_option("--data", t.data, "dataset folder (the --out of `momask dataset build`)")->required()->check(CLI::ExistingDirectory);
    tok->add_option("--model", t.model, "model directory (default: the shipped assets/models/default)");
    tok->add_option("--split", t.split, "test, val or train")->check(CLI::IsMember({"test", "val", "train"}));
    tok->add_option("--threads", t.threads, "CPU threads (default: torch's)")->check(CLI::PositiveNumber);
    tok->callback([] { runTokenizer(t); });

    addEvalBenchmarkCommand(*group);
}

}  // namespace momask::cli
