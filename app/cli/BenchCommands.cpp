// momask bench ...: speed measurements whose numbers go into docs/BENCHMARKS.md.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "app/cli/Command.h"
#include "engine/data/Clip.h"
#include "engine/data/DatasetBuilder.h"
#include "engine/features/FeatureCodec.h"
#include "engine/generate/DecodingLevers.h"
#include "engine/generate/GenerationFlops.h"
#include "engine/generate/Generator.h"
#include "engine/generate/RandomModel.h"
#include "engine/model/JsonFields.h"
#include "engine/model/TextTokenizer.h"
#include "engine/motion/Bvh.h"
#include "engine/util/BlasCheck.h"
#include "engine/util/Error.h"

namespace momask::cli {
namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Cold build (every BVH parsed, captions drafted, cache written) against loads from that cache.
void benchDataset(const std::string& root, const std::string& out, int loads) {
    data::DatasetBuildOptions options;
    options.root = root;
    options.cacheDir = out;
    const data::DatasetBuilder builder(options);
    auto start = std::chrono::steady_clock::now();
    const data::LoadedDataset built = builder.build();
    const double cold = secondsSince(start);
    double best = 1e30, total = 0.0;
    for (int i = 0; i < loads; ++i) {
        start = std::chrono::steady_clock::now();
        const data::LoadedDataset cached = builder.load();
        const double t = secondsSince(start);
        if (cached.origin != data::DatasetOrigin::Cache) throw Error("bench dataset: the cache was not used: " + cached.note);
        best = std::min(best, t);
        total += t;
    }
    const auto bytes = std::filesystem::file_size(builder.cacheFile());
    std::printf("dataset %s: %d takes -> %d clips, %.2f h\n", root.c_str(), built.summary.takes, built.summary.clips,
                built.summary.hours);
    std::printf("%-28s %10s\n", "", "seconds");
    std::printf("%-28s %10.2f\n", "cold build (parse + draft)", cold);
    std::printf("%-28s %10.3f  (best of %d, mean %.3f)\n", "load from cache", best, loads, total / loads);
    std::printf("%-28s %10.1fx\n", "speed-up", cold / best);
    std::printf("cache size %.1f MB\n", static_cast<double>(bytes) / 1e6);
}

// Parse of each BVH from memory (the file read once, outside the timing), then the feature codec's
// encode + decode of the parsed motion on its own skeleton; best of `repeats` runs, in ms.
void benchBvh(const std::vector<std::string>& files, int repeats) {
    std::printf("%-40s %7s %7s %6s %10s %16s\n", "file", "frames", "joints", "MB", "parse ms", "encode+decode ms");
    for (const std::string& file : files) {
        std::ifstream in(file, std::ios::binary);
        if (!in) throw Error(file + ": cannot open");
        std::ostringstream bytes;
        bytes << in.rdbuf();
        const std::string text = bytes.str();
        double parseBest = 1e30, codecBest = 1e30;
        motion::Motion parsed = motion::parseBvh(text, file);
        const features::FeatureCodec codec(parsed.skeleton());
        for (int i = 0; i < repeats; ++i) {
            auto start = std::chrono::steady_clock::now();
            parsed = motion::parseBvh(text, file);
            parseBest = std::min(parseBest, secondsSince(start) * 1e3);
            start = std::chrono::steady_clock::now();
            features::FeatureAnchor anchor;
            const motion::Motion back = codec.decode(codec.encode(parsed, &anchor), parsed.fps(), &anchor);
            codecBest = std::min(codecBest, secondsSince(start) * 1e3);
            if (back.frameCount() != parsed.frameCount()) throw Error(file + ": the codec round trip lost frames");
        }
        std::printf("%-40s %7d %7d %6.2f %10.2f %16.2f\n", std::filesystem::path(file).filename().c_str(),
                    parsed.frameCount(), parsed.jointCount(), text.size() / 1e6, parseBest, codecBest);
    }
}

struct GenerateBenchArgs {
    std::string model, skeleton, config;
    bool random = false, levers = false;
    int threads = 2, steps = 16, batch = 8, repeats = 3, textTokens = 0;
    double guidance = 4.0, seconds = 10.0;
};

// Deletes a scratch model directory when the bench ends.
class ScratchDirectory {
public:
    ScratchDirectory()
        : path_(std::filesystem::temp_directory_path() / ("momask-bench-random-" + std::to_string(getpid()))) {
        std::filesystem::remove_all(path_);
    }
    ~ScratchDirectory() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    ScratchDirectory(const ScratchDirectory&) = delete;
    ScratchDirectory& operator=(const ScratchDirectory&) = delete;
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

// Float matmul rate of this machine in FLOP/s: the best of five 2048 x 2048 products after a warm-up.
double matmulRate() {
    constexpr int64_t n = 2048;
    const torch::Tensor a = torch::randn({n, n}), b = torch::randn({n, n});
    torch::mm(a, b);
    double best = 1e30;
    for (int i = 0; i < 5; ++i) {
        const auto start = std::chrono::steady_clock::now();
        torch::mm(a, b);
        best = std::min(best, secondsSince(start));
    }
    return 2.0 * n * n * n / best;
}

const std::vector<std::string> kBenchPrompts = {
    "a person walks forward, turns around and walks back.",
    "someone waves with the right hand and then bows.",
    "a man runs in a circle and stops.",
    "a woman jumps twice and raises both arms.",
    "a person crouches down slowly and stands up again.",
    "someone kicks with the left leg, then spins around.",
    "a person steps back cautiously while looking around.",
    "a dancer sways from side to side with the arms open.",
};

// Prompt i of a run: kBenchPrompts[i], or with `tokens` > 0 the words of kBenchPrompts from the
// i-th one on, as many as make at least `tokens` caption tokens (a long caption of a given length).
std::string benchPrompt(const model::TextTokenizer& tokenizer, size_t i, int tokens) {
    if (tokens <= 0) return kBenchPrompts[i % kBenchPrompts.size()];
    std::string prompt;
    for (size_t p = i;; ++p) {
        std::istringstream words(kBenchPrompts[p % kBenchPrompts.size()]);
        for (std::string word; words >> word;) {
            prompt += (prompt.empty() ? "" : " ") + word;
            if (tokenizer.encode({prompt}).ids.size(1) >= tokens) return prompt;
        }
    }
}

struct Measured {
    generate::GenerationTimings timings;   // the fastest of the repeats
    generate::GenerationFlops flops;
    int motions = 1;
};

Measured measure(generate::Generator& generator, model::MotionModel& loaded, const GenerateBenchArgs& a, int prompts) {
    generate::GenerationRequest request;
    for (int i = 0; i < prompts; ++i)
        request.prompts.push_back(benchPrompt(loaded.textEncoder()->tokenizer(), static_cast<size_t>(i), a.textTokens));
    request.seconds = a.seconds;
    request.options.decoding.steps = a.steps;
    request.options.decoding.guidanceScale = a.guidance;
    Measured m;
    m.motions = prompts;
    double best = 1e30;
    for (int r = 0; r < a.repeats; ++r) {
        const generate::GenerationResult result = generator.generate(request);
        if (result.timings.totalMs() < best) {
            best = result.timings.totalMs();
            m.timings = result.timings;
        }
    }
    generate::GenerationShape shape;
    shape.prompts = prompts;
    shape.motions = prompts;
    shape.textTokens = static_cast<int>(loaded.textEncoder()->tokenizer().encode(request.prompts).ids.size(1));
    shape.frames = generator.framesFor(a.seconds);
    shape.steps = a.steps;
    shape.guided = a.guidance != 1.0;
    m.flops = generate::generationFlops(loaded.textEncoder()->config().t5, loaded.transformer()->config(),
                                        loaded.tokenizer()->config(),
                                        loaded.hasRefiner() ? &loaded.refiner()->config() : nullptr, shape);
    return m;
}

void printRow(const char* name, double ms1, double flops1, double msB, double flopsB, int batch, double rate) {
    std::printf("%-18s %10.1f %9.2f %9.1f %12.1f %10.2f %10.1f\n", name, ms1, flops1 / 1e9, flops1 / rate * 1e3, msB / batch,
                flopsB / batch / 1e9, flopsB / batch / rate * 1e3);
}

// Each saving of the decoding loop undone on its own (DecodingLevers.h), for one clip.
void printLevers(model::MotionModel& loaded, const GenerateBenchArgs& a, int latentLength) {
    if (a.guidance == 1.0) throw Error("--levers: needs guidance != 1 (the levers are about the guided loop)");
    const std::string prompt = benchPrompt(loaded.textEncoder()->tokenizer(), 0, a.textTokens);
    model::TextFeatures text;
    {
        torch::NoGradGuard noGrad;
        text = loaded.textEncoder()->encode({prompt});
    }
    generate::DecodingLeverShape shape;
    shape.latentLength = latentLength;
    shape.steps = a.steps;
    shape.guidanceScale = a.guidance;
    shape.repeats = a.repeats;
    const generate::DecodingLeverTimes t = generate::timeDecodingLevers(loaded.transformer(), text.features, text.padding, shape);
    std::printf("\nlevers: one clip, %d guided steps of logits + top-k (sampling left out), %lld text tokens, best of %d\n",
                a.steps, static_cast<long long>(text.features.size(1)), a.repeats);
    std::printf("%-46s %10s %9s\n", "variant", "ms", "x ours");
    const auto row = [&](const char* name, double ms) { std::printf("%-46s %10.1f %9.2f\n", name, ms, ms / t.ours); };
    row("ours", t.ours);
    row("text keys/values at every step", t.textEveryStep);
    row("every slot of the layout (no length cut)", t.paddedSlots);
    row("conditional and unconditional in two forwards", t.separateBranches);
    row("top-k by a full sort", t.fullSort);
    row("text padded to 120 tokens", t.paddedText);
    row("NoGradGuard instead of InferenceMode", t.gradMode);
    row("all of these undone", t.allUndone);
}

// Latency of one clip and per clip in a batch, by stage, beside the compute floor FLOPs / matmul rate.
void benchGenerate(const GenerateBenchArgs& a) {
    warnIfReferenceBlas();
    torch::set_num_threads(a.threads);
    std::unique_ptr<ScratchDirectory> scratch;
    std::filesystem::path dir = a.model;
    if (a.random || !a.config.empty()) {
        const std::filesystem::path fromModel = a.skeleton.empty() ? model::defaultModelDirectory(model::executableDirectory())
                                                                   : std::filesystem::path();
        const motion::Skeleton skeleton =
            a.skeleton.empty() ? model::ModelDirectory(fromModel).skeleton() : motion::readBvh(a.skeleton).skeleton();
        scratch = std::make_unique<ScratchDirectory>();
        dir = scratch->path();
        const generate::RandomModelParts parts =
            a.config.empty() ? generate::RandomModelParts::defaults(skeleton.jointCount())
                             : generate::RandomModelParts::fromJson(model::readJsonFile(a.config), a.config, skeleton.jointCount());
        generate::writeRandomModel(dir, skeleton, data::kDatasetFps, parts);
    } else if (dir.empty()) {
        dir = model::defaultModelDirectory(model::executableDirectory());
    }
    auto loaded = std::make_shared<model::MotionModel>(model::MotionModel::load(dir));
    generate::Generator generator(loaded);
    const double rate = matmulRate();

    generate::GenerationRequest warmUp;
    warmUp.prompts = {kBenchPrompts.front()};
    warmUp.seconds = a.seconds;
    warmUp.options.decoding.steps = 1;
    generator.generate(warmUp);
    const Measured one = measure(generator, *loaded, a, 1);
    const Measured batch = measure(generator, *loaded, a, a.batch);

    const int frames = generator.framesFor(a.seconds);
    std::printf("model %s%s: %.1f M transformer, %.1f M tokenizer, %.1f M text encoder parameters%s\n", dir.c_str(),
                !a.config.empty() ? (" (random weights, sizes of " + a.config + ")").c_str()
                : a.random        ? " (random weights, default sizes)"
                                  : "",
                static_cast<double>(model::parameterCount(*loaded->transformer())) / 1e6,
                static_cast<double>(model::parameterCount(*loaded->tokenizer())) / 1e6,
                static_cast<double>(model::parameterCount(*loaded->textEncoder())) / 1e6,
                loaded->hasRefiner() ? ", with refiner" : "");
    std::printf("%d frames (%.2f s), %d steps, guidance %g, %d threads, CPU; best of %d runs\n", frames,
                frames / loaded->fps(), a.steps, a.guidance, a.threads, a.repeats);
    std::printf("matmul 2048^2: %.1f GFLOP/s\n\n", rate / 1e9);
    std::printf("%-18s %-30s %s\n", "", "one clip", ("per clip in a batch of " + std::to_string(a.batch)).c_str());
    std::printf("%-18s %10s %9s %9s %12s %10s %10s\n", "stage", "ms", "GFLOP", "floor ms", "ms/clip", "GFLOP/clip", "floor ms");
    const generate::GenerationTimings& t1 = one.timings;
    const generate::GenerationTimings& tb = batch.timings;
    printRow("text encoding", t1.textEncodingMs, one.flops.textEncoding, tb.textEncodingMs, batch.flops.textEncoding, a.batch, rate);
    printRow("transformer steps", t1.transformerMs, one.flops.transformer, tb.transformerMs, batch.flops.transformer, a.batch, rate);
    printRow("decoding", t1.decodingMs, one.flops.decoding, tb.decodingMs, batch.flops.decoding, a.batch, rate);
    if (loaded->hasRefiner())
        printRow("refinement", t1.refinementMs, one.flops.refinement, tb.refinementMs, batch.flops.refinement, a.batch, rate);
    printRow("total", t1.totalMs(), one.flops.total(), tb.totalMs(), batch.flops.total(), a.batch, rate);
    const double floor1 = one.flops.total() / rate * 1e3, floorB = batch.flops.total() / a.batch / rate * 1e3;
    std::printf("%-18s %10.1fx %31.1fx\n", "latency / floor", t1.totalMs() / floor1, tb.totalMs() / a.batch / floorB);
    if (a.levers) printLevers(*loaded, a, frames / loaded->tokenizer()->config().downFactor());
}

}  // namespace

void addBenchCommands(CLI::App& app) {
    CLI::App* bench = app.add_subcommand("bench", "Speed benchmarks (numbers for docs/BENCHMARKS.md)");
    bench->require_subcommand(1);

    static std::string root, out;
    static int loads = 5;
    CLI::App* dataset = bench->add_subcommand("dataset", "Cold dataset build against loading it from the cache");
    dataset->add_option("--root", root, "folder of takes")->required()->check(CLI::ExistingDirectory);
    dataset->add_option("--out", out, "cache folder (overwritten)")->required();
    dataset->add_option("--loads", loads, "cache loads to time")->check(CLI::Range(1, 100));
    dataset->callback([] { benchDataset(root, out, loads); });

    static std::vector<std::string> bvhFiles;
    static int bvhRepeats = 5;
    CLI::App* bvh = bench->add_subcommand("bvh", "BVH parse and feature encode + decode time of each file");
    bvh->add_option("files", bvhFiles, "BVH files")->required()->check(CLI::ExistingFile);
    bvh->add_option("--repeats", bvhRepeats, "timed runs of each file (the fastest is shown)")->check(CLI::Range(1, 1000));
    bvh->callback([] { benchBvh(bvhFiles, bvhRepeats); });

    static GenerateBenchArgs g;
    CLI::App* gen = bench->add_subcommand(
        "generate", "Latency of one clip and per clip in a batch, by stage, beside this machine's compute floor");
    auto* modelOption = gen->add_option("--model", g.model, "model directory (default: the shipped default model)");
    gen->add_flag("--random", g.random, "a randomly initialised model of the default sizes (no training needed)")
        ->excludes(modelOption);
    gen->add_option("--skeleton", g.skeleton, "--random: the character, from a BVH (default: the default model's)")
        ->check(CLI::ExistingFile);
    gen->add_option("--config", g.config, "a randomly initialised model of these sizes (JSON: tokenizer, transformer, text_encoder, refiner)")
        ->check(CLI::ExistingFile)
        ->excludes(modelOption);
    gen->add_option("--text-tokens", g.textTokens, "captions of at least this many tokens (default: the short built-in prompts)")
        ->check(CLI::Range(1, 400));
    gen->add_option("--seconds", g.seconds, "clip duration")->check(CLI::PositiveNumber);
    gen->add_option("--steps", g.steps, "decoding steps")->check(CLI::Range(1, 1000));
    gen->add_option("--cfg", g.guidance, "guidance scale");
    gen->add_option("--batch", g.batch, "clips in the batch run")->check(CLI::Range(1, 64));
    gen->add_option("--threads", g.threads, "CPU threads")->check(CLI::PositiveNumber);
    gen->add_option("--repeats", g.repeats, "timed runs of each case (the fastest is shown)")->check(CLI::Range(1, 100));
    gen->add_flag("--levers", g.levers, "also time one clip's decoding steps with each saving undone on its own (DecodingLevers.h)");
    gen->callback([] { benchGenerate(g); });
}

}  // namespace momask::cli
