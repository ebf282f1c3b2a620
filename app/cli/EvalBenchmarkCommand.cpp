// momask eval benchmark --data DATASET --evaluator DIR [--model NAME=DIR ...] [--tokenizer NAME=DIR ...]
//                       [--repeats R] [--pool P]
//                       [--steps L] [--cfg S] [--seed N] [--mm-texts T] [--mm-generations G]
//                       [--threads T] [--json OUT.json] [--report OUT.md]
//   The paper's text-to-motion table (engine/benchmark/Benchmark.h) on the dataset's test split:
//   real motions, one generated row per --model, the nearest-neighbour retrieval baseline and one
//   tokenizer reconstruction row per distinct motion tokenizer of the --model and --tokenizer
//   directories (a --tokenizer directory needs only a trained motion tokenizer), each with its
//   MPJPE on the whole test clips.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "app/cli/Command.h"
#include "app/cli/DecodeFlags.h"
#include "engine/benchmark/Benchmark.h"
#include "engine/benchmark/GeneratedSource.h"
#include "engine/benchmark/RealSource.h"
#include "engine/benchmark/ReconstructionSource.h"
#include "engine/benchmark/RetrievalSource.h"
#include "engine/data/DatasetCache.h"
#include "engine/model/MotionModel.h"
#include "engine/train/ReconstructionEvaluation.h"
#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"

namespace momask::cli {
namespace {

namespace fs = std::filesystem;

struct BenchmarkArgs {
    std::string data, evaluator, json, report;
    std::vector<std::string> models;       // NAME=DIR
    std::vector<std::string> tokenizers;   // NAME=DIR
    int threads = 2;
    generate::DecodeOptions decoding;
    benchmark::BenchmarkOptions options;
};

struct NamedModel {
    std::string name;
    std::shared_ptr<model::MotionModel> model;
};

// NAME=DIR -> {NAME, DIR}; `option` names the flag in the error.
std::pair<std::string, fs::path> nameAndDirectory(const std::string& spec, const std::string& option) {
    const size_t eq = spec.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
        throw Error(option + ": expected NAME=DIR, got '" + spec + "'");
    return {spec.substr(0, eq), spec.substr(eq + 1)};
}

std::string cell(const std::map<std::string, benchmark::MeanInterval>& metrics, const std::string& key, int digits) {
    const auto it = metrics.find(key);
    if (it == metrics.end()) return "–";
    char text[64];
    std::snprintf(text, sizeof text, "%.*f ± %.*f", digits, it->second.mean, digits, it->second.interval);
    return text;
}

std::string markdown(const benchmark::BenchmarkReport& r, const std::map<std::string, double>& mpjpe) {
    std::ostringstream md;
    md << "| method | R@1 | R@2 | R@3 | FID | matching | MM-dist | diversity | multimodality | R@1 / real | matching / real | MPJPE cm |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    const benchmark::RowResult* real = nullptr;
    for (const benchmark::RowResult& row : r.rows)
        if (row.kind == "real") real = &row;
    for (const benchmark::RowResult& row : r.rows) {
        char ratios[64] = "–";
        if (real)
            std::snprintf(ratios, sizeof ratios, "%.3f | %.3f", row.metrics.at("top1").mean / real->metrics.at("top1").mean,
                          row.metrics.at("matching").mean / real->metrics.at("matching").mean);
        const auto error = mpjpe.find(row.name);
        char mp[32] = "–";
        if (error != mpjpe.end()) std::snprintf(mp, sizeof mp, "%.2f", error->second);
        md << "| " << row.name << " | " << cell(row.metrics, "top1", 3) << " | " << cell(row.metrics, "top2", 3) << " | " << cell(row.metrics, "top3", 3)
           << " | " << cell(row.metrics, "fid", 3) << " | " << cell(row.metrics, "matching", 3) << " | " << cell(row.metrics, "mm_distance", 3) << " | "
           << cell(row.metrics, "diversity", 3) << " | " << cell(row.metrics, "multimodality", 3) << " | " << (real ? ratios : "– | –") << " | "
           << mp << " |\n";
    }
    char minutes[32];
    std::snprintf(minutes, sizeof minutes, "%.1f", r.seconds / 60.0);
    md << "\nSanity: real crops against captions shuffled inside each pool give R@1 "
       << cell(r.sanity, "shuffled_top1", 3) << ", R@3 " << cell(r.sanity, "shuffled_top3", 3)
       << " (chance " << 1.0 / r.pool << " and " << 3.0 / r.pool << "); FID between two independent draws of real crops "
       << cell(r.sanity, "real_vs_real_fid", 3) << ".\n\n"
       << r.options.repeats << (r.options.repeats == 1 ? " repeat" : " repeats") << " of " << r.samplesPerRepeat
       << " samples (" << r.testClips << " usable test clips, pool " << r.pool << "), " << minutes << " min in all.\n";
    return md.str();
}

void run(const BenchmarkArgs& a) {
    torch::set_num_threads(a.threads);
    const fs::path cache = fs::path(a.data) / "dataset.bin";
    if (!fs::is_regular_file(cache)) throw Error(cache.string() + ": missing (give the --out folder of `momask dataset build`)");
    benchmark::EvaluatorSpace space = benchmark::EvaluatorSpace::load(a.evaluator);
    std::vector<NamedModel> models;
    for (const std::string& spec : a.models) {
        const auto [name, dir] = nameAndDirectory(spec, "--model");
        models.push_back({name, std::make_shared<model::MotionModel>(model::MotionModel::load(dir))});
    }
    // One reconstruction row per distinct tokenizer (models that share one, byte for byte, share its row).
    std::vector<std::pair<std::string, model::ModelDirectory>> tokenizers;
    std::vector<std::string> tokenizerBytes;
    const auto addTokenizer = [&](const std::string& name, const model::ModelDirectory& dir) {
        std::string bytes = readFileBytes(dir.file(model::ModelPart::MotionTokenizer));
        for (size_t i = 0; i < tokenizers.size(); ++i)
            if (tokenizerBytes[i] == bytes) {
                std::fprintf(stderr, "%s: the same motion tokenizer as '%s', whose row it shares\n", name.c_str(), tokenizers[i].first.c_str());
                return;
            }
        tokenizers.emplace_back(name + " tokenizer reconstruction", dir);
        tokenizerBytes.push_back(std::move(bytes));
    };
    for (const NamedModel& m : models) addTokenizer(m.name, m.model->directory());
    for (const std::string& spec : a.tokenizers) {
        const auto [name, dir] = nameAndDirectory(spec, "--tokenizer");
        addTokenizer(name, model::ModelDirectory(dir));
    }

    const data::Dataset dataset = data::readDatasetCache(cache);
    const train::FeatureClips test = train::prepareSplit(dataset, data::Split::Test, space.codec(), space.stats(), a.threads);
    const train::FeatureClips trainClips = train::prepareSplit(dataset, data::Split::Train, space.codec(), space.stats(), a.threads);

    std::vector<std::unique_ptr<benchmark::MotionSource>> sources;
    sources.push_back(std::make_unique<benchmark::RealSource>());
    for (const NamedModel& m : models)
        sources.push_back(std::make_unique<benchmark::GeneratedSource>(m.name, m.model, a.decoding, space));
    sources.push_back(std::make_unique<benchmark::RetrievalSource>(space, trainClips));
    std::map<std::string, double> mpjpe;
    for (const auto& [name, dir] : tokenizers) {
        model::MotionTokenizer tokenizer = model::loadMotionTokenizer(dir);
        const features::FeatureStats stats = features::FeatureStats::load(dir.file(model::ModelPart::Stats));
        const features::FeatureCodec codec(dir.skeleton());
        const train::FeatureClips own = train::prepareSplit(dataset, data::Split::Test, codec, stats, a.threads);
        mpjpe[name] = train::evaluateReconstruction(tokenizer, own, stats, codec).prefixes.back().mpjpeCm;
        sources.push_back(std::make_unique<benchmark::ReconstructionSource>(name, tokenizer, stats, space));
    }
    std::vector<benchmark::MotionSource*> rows;
    for (const auto& s : sources) rows.push_back(s.get());

    const benchmark::BenchmarkReport report = benchmark::runBenchmark(space, test, rows, a.options);
    const std::string md = markdown(report, mpjpe);
    std::printf("\n%s", md.c_str());
    if (!a.json.empty()) {
        nlohmann::json j = report.toJson();
        j["decoding"] = {{"steps", a.decoding.steps}, {"guidance", a.decoding.guidanceScale}, {"seed", a.decoding.seed}};
        j["evaluator"] = fs::absolute(a.evaluator).string();
        for (const NamedModel& m : models) j["models"][m.name] = fs::absolute(m.model->directory().path()).string();
        for (const auto& [name, cm] : mpjpe) j["mpjpe_cm"][name] = cm;
        writeFileAtomically(a.json, j.dump(2) + "\n");
        std::printf("wrote %s\n", a.json.c_str());
    }
    if (!a.report.empty()) {
        writeFileAtomically(a.report, md);
        std::printf("wrote %s\n", a.report.c_str());
    }
}

}  // namespace

void addEvalBenchmarkCommand(CLI::App& evalGroup) {
    static BenchmarkArgs a;
    a.decoding.steps = 10;   // the paper's L for SnapMoGen (spec §7.3); guidance 4 as the eval configs
    CLI::App* cmd = evalGroup.add_subcommand("benchmark", "The paper's metrics table on the test split (R-precision, FID, ...)");
    cmd->add_option("--data", a.data, "dataset folder (the --out of `momask dataset build`)")->required()->check(CLI::ExistingDirectory);
    cmd->add_option("--evaluator", a.evaluator, "evaluator model directory (`momask train evaluator`)")->required()->check(CLI::ExistingDirectory);
    cmd->add_option("--model", a.models, "NAME=DIR: a model to generate with (a generated and a tokenizer row each); repeatable");
    cmd->add_option("--tokenizer", a.tokenizers, "NAME=DIR: a model directory with a trained motion tokenizer (a tokenizer row); repeatable");
    cmd->add_option("--repeats", a.options.repeats, "repeats of the whole pass (spec 20)")->check(CLI::Range(1, 100));
    cmd->add_option("--pool", a.options.pool, "R-precision pool (spec 100)")->check(CLI::Range(2, 10000));
    addDecodeFlags(*cmd, a.decoding);
    cmd->add_option("--seed", a.options.seed, "seed of the sample draws");
    cmd->add_option("--mm-texts", a.options.mmTexts, "texts for multimodality (0: skip)")->check(CLI::Range(0, 1000));
    cmd->add_option("--mm-generations", a.options.mmGenerations, "generations per text for multimodality")->check(CLI::Range(2, 100));
    cmd->add_option("--threads", a.threads, "CPU threads")->check(CLI::PositiveNumber);
    cmd->add_option("--json", a.json, "write every number here");
    cmd->add_option("--report", a.report, "write the Markdown table here");
    cmd->callback([] { run(a); });
}

}  // namespace momask::cli
