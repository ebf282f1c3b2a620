// momask dataset build --root DIR --out DIR | momask dataset captions CLIP --data DIR
// momask dataset import SRC --out DIR [--descriptions TSV] [--content LABEL]
#include <chrono>
#include <cstdio>
#include <string>

#include "app/cli/Command.h"
#include "app/cli/ProgressBar.h"
#include "engine/data/DatasetBuilder.h"
#include "engine/character/GltfReader.h"
#include "engine/data/DatasetCache.h"
#include "engine/timeline/TakeImport.h"
#include "engine/util/AssetPaths.h"
#include "engine/util/Error.h"

namespace momask::cli {
namespace {

struct BuildArgs {
    std::string root, out;
    bool noMirror = false, noSegment = false, rebuild = false;
    int captions = 4;
    uint64_t seed = 1;
};

void printSummary(const data::DatasetSummary& s) {
    std::printf("takes            %d (%d segmented into several clips)\n", s.takes, s.segmentedTakes);
    std::printf("clips            %d (%d originals + %d mirrored)\n", s.clips, s.originals, s.mirrored);
    std::printf("contents         %d, split scenarios %d\n", s.contents, s.scenarios);
    std::printf("hours            %.2f (%.2f of originals)\n", s.hours, s.originalHours);
    std::printf("captions/clip    %.2f (%.0f%% written by people)\n", s.captionsPerClip, s.humanCaptionShare * 100.0);
    std::printf("words/caption    %.1f\n", s.wordsPerCaption);
    for (int i = 0; i < data::kSplitCount; ++i)
        std::printf("split %-5s      %d clips, %.2f h\n", data::splitName(static_cast<data::Split>(i)), s.splits[i].clips,
                    s.splits[i].hours);
    std::printf("skipped files    %zu\n", s.skipped.size());
    for (const data::SkippedFile& f : s.skipped) std::printf("  %s: %s\n", f.path.c_str(), f.reason.c_str());
}

void build(const BuildArgs& a) {
    data::DatasetBuildOptions options;
    options.root = a.root;
    options.cacheDir = a.out;
    options.mirror = !a.noMirror;
    options.segment = !a.noSegment;
    options.draftedCaptions = a.captions;
    options.seed = a.seed;
    const data::DatasetBuilder builder(options);
    ProgressBar bar("reading takes");
    const auto start = std::chrono::steady_clock::now();
    const data::LoadedDataset loaded = a.rebuild ? builder.build([&](int d, int t) { bar.update(d, t); })
                                                 : builder.load([&](int d, int t) { bar.update(d, t); });
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (loaded.origin == data::DatasetOrigin::Built) bar.finish();
    std::printf("%s %s in %.2f s%s%s\n", loaded.origin == data::DatasetOrigin::Built ? "built" : "loaded from cache",
                builder.cacheFile().c_str(), seconds, loaded.note.empty() ? "" : ": ", loaded.note.c_str());
    printSummary(loaded.summary);
}

void printCaptions(const std::string& clipId, const std::string& dataDir) {
    const std::filesystem::path file = std::filesystem::path(dataDir) / "dataset.bin";
    if (!std::filesystem::exists(file))
        throw Error(file.string() + ": no dataset here (run `momask dataset build --root DIR --out " + dataDir + "` first)");
    const data::Dataset dataset = data::readDatasetCache(file);
    for (const data::Clip& clip : dataset.clips) {
        if (clip.id != clipId) continue;
        std::printf("%s  (%s, %s, %.2f s%s%s)\n", clip.id.c_str(), clip.source.c_str(), data::splitName(clip.split),
                    clip.motion.durationSeconds(), clip.labels ? ", " : "",
                    clip.labels ? (clip.labels->content + " / " + clip.labels->style).c_str() : "");
        for (const data::Caption& c : clip.captions) std::printf("  [%s] %s\n", c.human ? "human" : "drafted", c.text.c_str());
        return;
    }
    throw Error(file.string() + ": no clip with id '" + clipId + "' (ids are the take's path below the dataset root without .bvh, e.g. dataset-2/data/dataset-2_walk_elderly_001, plus #FIRST#END for a segment and #mirror for a mirrored copy)");
}

void importTakes(const timeline::TakeImportOptions& options) {
    const timeline::TakeImportReport report =
        timeline::importTakes(options, character::readGltf(findAsset("characters/default.glb")));
    for (const timeline::ImportedTake& t : report.takes)
        std::printf("%-40s %s, %d frames at %.3g fps, %s\n", t.path.c_str(), t.retargeted ? "retargeted" : "our skeleton", t.frames,
                    options.fps, t.captions > 0 ? (std::to_string(t.captions) + " caption(s)").c_str() : "captions to be drafted");
    for (const data::SkippedFile& f : report.skipped) std::printf("skipped %s: %s\n", f.path.c_str(), f.reason.c_str());
    std::printf("imported %zu of %zu takes into %s\n", report.takes.size(), report.takes.size() + report.skipped.size(),
                options.out.c_str());
}

}  // namespace

void addDatasetCommands(CLI::App& app) {
    CLI::App* dataset = app.add_subcommand("dataset", "Build and inspect training datasets");
    dataset->require_subcommand(1);

    static BuildArgs args;
    CLI::App* buildCmd = dataset->add_subcommand("build", "Read a folder of BVH takes with captions or labels into a cached dataset");
    buildCmd->add_option("--root", args.root, "folder of takes (plain BVH + .txt captions, or Bandai Namco data/ + cfg/)")
        ->required()
        ->check(CLI::ExistingDirectory);
    buildCmd->add_option("--out", args.out, "folder for dataset.bin and dataset.json")->required();
    buildCmd->add_flag("--no-mirror", args.noMirror, "do not add left/right mirrored copies");
    buildCmd->add_flag("--no-segment", args.noSegment, "do not cut long takes into 4-12 s clips");
    buildCmd->add_flag("--rebuild", args.rebuild, "ignore a current cache and parse everything again");
    buildCmd->add_option("--captions", args.captions, "captions drafted per clip without human captions")->check(CLI::Range(1, 16));
    buildCmd->add_option("--seed", args.seed, "seed of segmentation and caption wording");
    buildCmd->callback([] { build(args); });

    static std::string clipId, dataDir;
    CLI::App* captions = dataset->add_subcommand("captions", "Print the captions of one clip");
    captions->add_option("CLIP", clipId, "clip id")->required();
    captions->add_option("--data", dataDir, "dataset folder (the --out of dataset build)")->required();
    captions->callback([] { printCaptions(clipId, dataDir); });

    static timeline::TakeImportOptions import;
    static std::string importSource, importOut, importDescriptions;
    CLI::App* importCmd = dataset->add_subcommand(
        "import", "Bring your BVH takes (any humanoid skeleton) onto the model skeleton at 30 fps, as a plain-layout folder to fine-tune on");
    importCmd->add_option("SRC", importSource, "folder of BVH takes (with optional X.txt captions, X.json labels)")
        ->required()
        ->check(CLI::ExistingDirectory);
    importCmd->add_option("--out", importOut, "the plain-layout folder to write (X.bvh + X.txt or X.json); a new one: it appears when the import is done")->required();
    importCmd->add_option("--descriptions", importDescriptions, "tab-separated captions with 'clip' and 'description' columns")
        ->check(CLI::ExistingFile);
    importCmd->add_option("--content", import.defaultContent, "label of takes without captions (their captions get drafted)");
    importCmd->callback([] {
        import.source = importSource;
        import.out = importOut;
        import.descriptions = importDescriptions;
        importTakes(import);
    });
}

}  // namespace momask::cli
