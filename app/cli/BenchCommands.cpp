// momask bench ...: speed measurements whose numbers go into docs/BENCHMARKS.md.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "app/cli/Command.h"
#include "engine/data/DatasetBuilder.h"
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
}

}  // namespace momask::cli
