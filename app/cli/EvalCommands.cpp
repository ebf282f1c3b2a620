// momask eval prompts CHECKS.json [--model DIR] [--samples N] [--seed S] [--steps K] [--cfg G] [--no-refine] [--no-plant-feet]
//                                 [--report OUT.md] [--json OUT.json] [--bvh DIR]
//   Generates every prompt of a check file (engine/eval/PromptCheck.h) N times and measures whether
//   each motion does what the prompt says; prints the verdicts (every failing criterion with its
//   measured value) and a table per category, and writes a Markdown report and/or the per-sample
//   verdicts and facts as JSON. --no-refine skips the model's root refiner and --no-plant-feet the
//   foot planting (both: the raw transformer + tokenizer output).
// momask eval tokenizer --data DATASET [--model DIR] [--split test|val|train]
//   Reconstruction error of the model's motion tokenizer on a split, per prefix of its scales
//   (engine/train/ReconstructionEvaluation.h).
// momask eval benchmark ...: see EvalBenchmarkCommand.cpp; eval text-usage, eval scales: their own files.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "app/cli/Command.h"
#include "app/cli/DecodeFlags.h"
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
    std::string checks, model, report, json, bvhDir;
    int samples = 3, threads = 0;
    bool noRefine = false, noPlantFeet = false, literal = false, noCondense = false;
    generate::DecodeOptions decoding;
};

std::string expectationText(const eval::CheckVerdict& verdict) {
    std::string text;
    for (const eval::CriterionResult& c : verdict.criteria) text += (text.empty() ? "" : ", ") + c.name + " " + c.expected;
    return text;
}

nlohmann::json factsJson(const data::MotionFacts& f) {
    return {{"path_m", f.pathLengthCm / 100.0},
            {"net_displacement_m", f.netDisplacementCm / 100.0},
            {"direction", data::directionName(f.displacementDirection)},
            {"mean_speed_mps", f.meanSpeedMetersPerSecond()},
            {"locomotes", f.locomotes},
            {"stepping", f.stepping},
            {"running", f.running},
            {"steps", f.stepCount},
            {"contact_steps", f.contactStepCount},
            {"alternating_contact_steps", f.alternatingContactSteps},
            {"cadence_steps_per_min", f.contactCadenceStepsPerMinute},
            {"foot_skate_cm_s", f.footSkateCmPerSecond},
            {"flight_fraction", f.flightFraction},
            {"heading_change_deg", f.headingChangeDegrees},
            {"turn", data::directionName(f.turn)},
            {"left_hand_above_shoulder", f.leftHand.aboveShoulder},
            {"right_hand_above_shoulder", f.rightHand.aboveShoulder},
            {"left_hand_waves", f.leftHand.waves},
            {"right_hand_waves", f.rightHand.waves},
            {"peak_forward_lean_deg", f.peakForwardLeanDegrees}};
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
    int obeyedMotions = 0, fullPrompts = 0, motions = 0, reworded = 0, condensed = 0;
    bool refined = false, planted = false;
    eval::CategoryTallies tallies;
    nlohmann::json jsonChecks = nlohmann::json::array();
    const data::MotionFactsConfig factsConfig;
    for (size_t i = 0; i < checks.size(); ++i) {
        const eval::PromptCheck& check = checks[i];
        generate::GenerationRequest request;
        request.prompts = {check.prompt};
        request.seconds = check.seconds;
        request.options.decoding = a.decoding;
        request.options.samplesPerPrompt = a.samples;
        request.options.refine = !a.noRefine;
        request.options.plantFeet = !a.noPlantFeet;
        request.options.rewordPrompts = !a.literal;
        request.options.condensePrompts = !a.literal && !a.noCondense;
        const generate::GenerationResult result = generator.generate(request);
        refined = refined || result.refined;
        planted = planted || result.feetPlanted;
        nlohmann::json jsonSamples = nlohmann::json::array();

        int obeyed = 0;
        std::string measured, expected, failures;
        for (const generate::GeneratedMotion& g : result.motions) {
            const data::MotionFacts facts = data::analyseMotion(g.motion, factsConfig);
            const eval::CheckVerdict verdict = eval::checkMotion(facts, check.expect, factsConfig);
            nlohmann::json criteria = nlohmann::json::array();
            for (const eval::CriterionResult& c : verdict.criteria)
                criteria.push_back({{"name", c.name}, {"expected", c.expected}, {"measured", c.measured}, {"pass", c.pass}});
            jsonSamples.push_back({{"sample", g.sample + 1}, {"pass", verdict.pass()}, {"criteria", criteria}, {"facts", factsJson(facts)}});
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
        std::printf("%2zu  %d/%d obey  \"%s\" (%s)%s\n", i + 1, obeyed, a.samples, check.prompt.c_str(), expected.c_str(),
                    check.category.empty() ? "" : ("  [" + check.category + "]").c_str());
        const lexicon::Rewording& reading = result.readings.front();
        reworded += !reading.swaps.empty();
        condensed += !reading.dropped.empty();
        const std::string note = lexicon::readingNote(reading);
        if (!note.empty()) std::printf("      %s\n", note.c_str());
        std::fputs(failures.c_str(), stdout);
        std::fflush(stdout);
        obeyedMotions += obeyed;
        motions += a.samples;
        fullPrompts += obeyed == a.samples;
        tallies.add(check.category, a.samples, obeyed);
        md << "| " << i + 1 << " | " << check.prompt << " | " << check.seconds << " | " << expected << " | " << obeyed << "/"
           << a.samples << " | " << measured << " |\n";
        jsonChecks.push_back({{"index", i + 1},
                              {"prompt", check.prompt},
                              {"seconds", check.seconds},
                              {"category", check.category},
                              {"expected", expected},
                              {"obeyed", obeyed},
                              {"read_as", reading.text},
                              {"swaps", lexicon::swapList(reading.swaps)},
                              {"dropped", reading.dropped},
                              {"samples", jsonSamples}});
    }
    char summary[256];
    std::snprintf(summary, sizeof summary,
                  "%d of %d motions obey their prompt (%.0f %%); %d of %zu prompts obeyed by every sample; %d prompts condensed, %d reworded",
                  obeyedMotions, motions, 100.0 * obeyedMotions / motions, fullPrompts, checks.size(), condensed, reworded);
    const std::string categories = tallies.table();
    std::printf("\n%s\n%s\n", categories.c_str(), summary);
    if (!a.report.empty()) {
        std::ostringstream doc;
        doc << "Model `" << modelDir.string() << "`, " << a.samples << " samples per prompt, " << a.decoding.steps
            << " steps, guidance " << a.decoding.guidanceScale << ", seed " << a.decoding.seed
            << (refined ? ", root refiner applied" : ", no root refiner")
            << (planted ? ", feet planted" : ", feet not planted")
            << (a.literal ? ", prompts as written" : loaded->reworder() ? ", prompts reworded into the captions' words" : ", no caption words (prompts as written)")
            << (a.literal || a.noCondense ? "" : ", condensed to what they say about the body")
            << ".\n\n"
            << md.str() << "\n" << categories << "\n" << summary << ".\n";
        writeFileAtomically(a.report, doc.str());
        std::printf("wrote %s\n", a.report.c_str());
    }
    if (!a.json.empty()) {
        nlohmann::json byCategory = nlohmann::json::array();
        for (const eval::CategoryTally& t : tallies.tallies())
            byCategory.push_back({{"category", t.category},
                                  {"prompts", t.prompts},
                                  {"motions", t.motions},
                                  {"obeyed", t.obeyed},
                                  {"prompts_fully_obeyed", t.promptsFullyObeyed}});
        const nlohmann::json doc = {{"checks_file", a.checks},
                                    {"model", modelDir.string()},
                                    {"samples", a.samples},
                                    {"steps", a.decoding.steps},
                                    {"guidance", a.decoding.guidanceScale},
                                    {"seed", a.decoding.seed},
                                    {"refined", refined},
                                    {"feet_planted", planted},
                                    {"reworded", !a.literal && loaded->reworder() != nullptr},
                                    {"condensed", !a.literal && !a.noCondense},
                                    {"motions", motions},
                                    {"obeyed", obeyedMotions},
                                    {"prompts_fully_obeyed", fullPrompts},
                                    {"categories", byCategory},
                                    {"checks", jsonChecks}};
        writeFileAtomically(a.json, doc.dump(1) + "\n");
        std::printf("wrote %s\n", a.json.c_str());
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
    std::printf("\n%-24s %12s %14s %16s %18s\n", "decoded scales", "tokens/s", "MPJPE cm", "body MPJPE cm",
                "stepping (planted)");
    for (const train::ScalePrefixError& e : r.prefixes)
        std::printf("%-24s %12.2f %14.2f %16.2f %10d (%d) / %d\n", ("coarsest " + std::to_string(e.scales)).c_str(),
                    e.tokensPerSecond, e.mpjpeCm, e.bodyMpjpeCm, e.stillStepping, e.steppingPlanted, r.gait.steppingClips);
    const train::GaitKept& g = r.gait;
    std::printf("gait (all scales): of %d stepping clips %d still step, %d with feet planted; median foot skate "
                "%.1f -> %.1f cm/s (%.1f planted), median speed %.2f -> %.2f m/s\n",
                g.steppingClips, g.stillStepping, g.steppingPlanted, g.truthFootSkateCmPerSecond,
                g.reconstructionFootSkateCmPerSecond, g.plantedFootSkateCmPerSecond, g.truthSpeedMetersPerSecond,
                g.reconstructionSpeedMetersPerSecond);
}

}  // namespace

void addEvalCommands(CLI::App& app) {
    CLI::App* group = app.add_subcommand("eval", "Measure a model");
    group->require_subcommand(1);
    static EvalPromptsArgs a;
    CLI::App* cmd = group->add_subcommand("prompts", "Generate the prompts of a check file and measure whether each motion obeys");
    cmd->add_option("checks", a.checks, "JSON array of {prompt, seconds, category, expect} (see engine/eval/PromptCheck.h)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--model", a.model, "model directory (default: the shipped assets/models/default)");
    cmd->add_option("--samples", a.samples, "motions per prompt")->check(CLI::Range(1, 64));
    cmd->add_option("--seed", a.decoding.seed, "random seed");
    addDecodeFlags(*cmd, a.decoding);
    cmd->add_option("--threads", a.threads, "CPU threads (default: torch's)")->check(CLI::PositiveNumber);
    cmd->add_flag("--no-refine", a.noRefine, "skip the model's root refiner (judge the raw model)");
    cmd->add_flag("--no-plant-feet", a.noPlantFeet, "skip foot planting from the model's contact dims (judge the raw model)");
    cmd->add_flag("--literal", a.literal, "prompts as written: nothing left out, not reworded into the words of the model's captions");
    cmd->add_flag("--no-condense", a.noCondense, "keep the clauses and phrases that say nothing about the body");
    cmd->add_option("--report", a.report, "write the verdicts as a Markdown table here");
    cmd->add_option("--json", a.json, "write every sample's verdict and measured facts as JSON here");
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
    addEvalTextUsageCommand(*group);
    addEvalScalesCommand(*group);
}

}  // namespace momask::cli
