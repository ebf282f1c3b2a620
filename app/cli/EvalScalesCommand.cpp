// momask eval scales --data DATASET [--model DIR] [--split val|test|train] [--clips N] [--samples S] [--threads T]
//   What the transformer gets wrong in walking and running, scale by scale. For up to N clips of the
//   split whose own motion steps (MotionFacts::stepping), the model regenerates the whole clip from
//   its shortest caption (as written: not reworded, not condensed) while keeping the clip's own tokens
//   of the coarsest k scales (InpaintRequest::keepScales), for k = 0 (plain generation at the clip's
//   length) up to every scale (the tokenizer's reconstruction, feet planted as generation does). Per k:
//   how many motions step, and the medians of their speed, landings and foot skate beside the truth's.
//   If plain generation fails where the kept coarse scale steps, the transformer cannot plan the gait;
//   if it fails even with the coarse scales given, it cannot fill in the legs' detail.
//   Beside it, teacher-forced: the clip's own tokens with every token of scale i and the finer ones
//   masked (the coarser ones given, as decoding with them kept starts), one conditional forward:
//   the top-1 accuracy of scale i's tokens, against always guessing that scale's most frequent code
//   in these clips.
//   --show-tokens N: for the first N clips, the clip's own coarsest-scale codes and those one plain
//   decode (MaskedDecoder, the same options) makes from the caption, as two rows of numbers.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/cli/Command.h"
#include "app/cli/DecodeFlags.h"
#include "engine/data/MotionFacts.h"
#include "engine/data/Split.h"
#include "engine/generate/Generator.h"
#include "engine/generate/MaskedDecoder.h"
#include "engine/model/ModelDirectory.h"
#include "engine/model/MotionTokenizer.h"
#include "engine/model/SlotMask.h"
#include "engine/train/FeatureClips.h"
#include "engine/train/TrainingStage.h"
#include "engine/util/Median.h"

namespace momask::cli {
namespace {

namespace fs = std::filesystem;

struct EvalScalesArgs {
    std::string data, model, split = "val";
    int clips = 40, samples = 2, threads = 2, showTokens = 0;
    generate::DecodeOptions decoding;
};

// The facts of every motion made with one number of kept scales.
struct KeptScalesSamples {
    int motions = 0, stepping = 0;
    std::vector<double> speed, landings, skate;

    void add(const data::MotionFacts& f) {
        ++motions;
        stepping += f.stepping ? 1 : 0;
        speed.push_back(f.meanSpeedMetersPerSecond());
        landings.push_back(f.contactStepCount);
        skate.push_back(f.footSkateCmPerSecond);
    }
    void print(const std::string& name) const {
        std::printf("%-34s %4d / %-4d %10.2f %10.1f %12.1f\n", name.c_str(), stepping, motions, median(speed), median(landings),
                    median(skate));
    }
};

// The tokenizer's tokens of normalised rows [frames, D]: [1, S] int64 on the CPU, in the model's layout.
torch::Tensor ownTokens(model::MotionModel& m, const torch::Tensor& rows) {
    const torch::Tensor lengths = torch::full({1}, rows.size(0), torch::TensorOptions(torch::kInt64).device(m.device()));
    return model::flattenTokens(m.tokenizer()->encode(rows.unsqueeze(0).to(m.device()), lengths),
                                m.transformer()->config().layout)
        .cpu();
}

// Teacher-forced per-scale accuracy, summed over clips (counts per scale).
struct ScaleAccuracy {
    std::vector<int64_t> correct, total;
    std::vector<torch::Tensor> codeCounts;   // per scale [K]

    ScaleAccuracy(int scales, int64_t codebook)
        : correct(static_cast<size_t>(scales)), total(static_cast<size_t>(scales)) {
        for (int i = 0; i < scales; ++i) codeCounts.push_back(torch::zeros({codebook}, torch::kInt64));
    }

    // rows [frames, D] normalised, frames a multiple of the frame unit.
    void add(model::MotionModel& m, const torch::Tensor& rows, const std::string& caption) {
        torch::InferenceMode inference;
        model::MaskedTransformer& transformer = m.transformer();
        const model::TokenLayout& layout = transformer->config().layout;
        const torch::Tensor lengths = torch::full({1}, rows.size(0), torch::kInt64);
        const torch::Tensor tokens = ownTokens(m, rows);
        const torch::Tensor valid = model::validSlotMask(layout, torch::div(lengths, m.tokenizer()->config().downFactor(), "floor"));
        const torch::Tensor scale = model::slotScaleIndex(layout).unsqueeze(0);
        const torch::Tensor given = tokens.masked_fill(valid.logical_not(), transformer->config().padId());
        const model::TextFeatures text = m.textEncoder()->encode({caption});
        const model::TextContext context = transformer->encodeText(text.features.to(m.device()), text.padding.to(m.device()));
        for (int i = 0; i < layout.scaleCount(); ++i) {
            const torch::Tensor target = valid.logical_and(scale == i);
            const torch::Tensor input = given.masked_fill(valid.logical_and(scale >= i), transformer->config().maskId());
            const torch::Tensor guess = transformer->logits(input.to(m.device()), context).argmax(-1).cpu();
            correct[static_cast<size_t>(i)] += guess.eq(tokens).logical_and(target).sum().item<int64_t>();
            total[static_cast<size_t>(i)] += target.sum().item<int64_t>();
            codeCounts[static_cast<size_t>(i)].index_add_(0, tokens.masked_select(target),
                                                          torch::ones({target.sum().item<int64_t>()}, torch::kInt64));
        }
    }
    void print(const std::vector<int>& scales) const {
        std::printf("teacher-forced, scale i and the finer ones masked: top-1 accuracy of scale i (most frequent code)\n");
        for (size_t i = 0; i < scales.size(); ++i) {
            const double n = static_cast<double>(std::max<int64_t>(total[i], 1));
            std::printf("  scale %d: %5.1f %% of %lld tokens (%4.1f %%)\n", scales[i], 100.0 * correct[i] / n,
                        static_cast<long long>(total[i]), 100.0 * codeCounts[i].max().item<int64_t>() / n);
        }
    }
};

std::string codesOf(const torch::Tensor& tokens, const model::TokenLayout& layout, int64_t count) {
    std::string out;
    for (int64_t j = 0; j < count; ++j) out += " " + std::to_string(tokens[0][layout.firstSlot(0) + j].item<int64_t>());
    return out;
}

// The clip's own coarsest-scale codes beside a plain decode's from `caption` (--show-tokens).
void showCoarseTokens(model::MotionModel& m, const torch::Tensor& rows, const std::string& caption,
                      const generate::DecodeOptions& decoding) {
    torch::InferenceMode inference;
    const model::TokenLayout& layout = m.transformer()->config().layout;
    const torch::Tensor lengths = torch::full({1}, rows.size(0), torch::kInt64);
    const torch::Tensor own = ownTokens(m, rows);
    const model::TextFeatures text = m.textEncoder()->encode({caption});
    generate::DecodeRequest request{text.features, text.padding,
                                    torch::div(lengths, m.tokenizer()->config().downFactor(), "floor"), {}, {}};
    const torch::Tensor made = generate::MaskedDecoder(m.transformer(), decoding).decode(request).tokens;
    const int64_t count = layout.validTokens(0, static_cast<int>(request.latentLengths[0].item<int64_t>()));
    std::printf("\"%s\"\n  own: %s\n  made:%s\n", caption.c_str(), codesOf(own, layout, count).c_str(),
                codesOf(made, layout, count).c_str());
}

const std::string& shortestCaption(const train::FeatureClip& clip) {
    return *std::min_element(clip.captions.begin(), clip.captions.end(),
                             [](const std::string& a, const std::string& b) { return a.size() < b.size(); });
}

void run(const EvalScalesArgs& a) {
    torch::set_num_threads(a.threads);
    const fs::path modelDir = a.model.empty() ? model::defaultModelDirectory(model::executableDirectory()) : fs::path(a.model);
    auto motionModel = std::make_shared<model::MotionModel>(model::MotionModel::load(modelDir));
    generate::Generator generator(motionModel);
    const int scaleCount = motionModel->transformer()->config().layout.scaleCount();

    const data::Dataset dataset = train::loadStageDataset(a.data, fs::path(a.data) / "cache", stdout);
    const data::Split split = a.split == "train" ? data::Split::Train : a.split == "test" ? data::Split::Test : data::Split::Val;
    const train::FeatureClips clips = train::prepareSplit(dataset, split, motionModel->codec(), motionModel->stats(), a.threads);

    KeptScalesSamples truth;
    ScaleAccuracy accuracy(scaleCount, motionModel->transformer()->config().codebookSize);
    std::vector<KeptScalesSamples> kept(static_cast<size_t>(scaleCount + 1));
    const int unit = motionModel->frameUnit();
    for (const train::FeatureClip& clip : clips.clips) {
        if (truth.motions == a.clips) break;
        const int64_t frames = std::min<int64_t>(clip.rows.size(0), motionModel->maxFrames()) / unit * unit;
        if (frames < 2 * unit) continue;
        generate::InpaintRequest request;
        request.clip = train::decodeNormalisedRows(clip.rows.narrow(0, 0, frames), motionModel->stats(), motionModel->codec());
        const data::MotionFacts own = data::analyseMotion(request.clip);
        if (!own.stepping) continue;
        truth.add(own);
        request.firstFrame = 0;
        request.lastFrame = static_cast<int>(frames);
        request.prompt = shortestCaption(clip);
        accuracy.add(*motionModel, clip.rows.narrow(0, 0, frames), request.prompt);
        if (truth.motions <= a.showTokens)
            showCoarseTokens(*motionModel, clip.rows.narrow(0, 0, frames), request.prompt, a.decoding);
        request.options.decoding = a.decoding;
        request.options.samplesPerPrompt = a.samples;
        request.options.rewordPrompts = false;
        request.options.condensePrompts = false;
        for (int k = 0; k <= scaleCount; ++k) {
            request.keepScales = k;
            for (const generate::GeneratedMotion& m : generator.inpaint(request).motions)
                kept[static_cast<size_t>(k)].add(data::analyseMotion(m.motion));
        }
    }
    std::printf("%s split, %s: %d stepping clips, %d samples each, guidance %.3g\n", a.split.c_str(), modelDir.c_str(),
                truth.motions, a.samples, a.decoding.guidanceScale);
    std::printf("%-34s %11s %10s %10s %12s\n", "motion", "stepping", "speed m/s", "landings", "skate cm/s");
    truth.print("the clips themselves");
    const std::vector<int>& scales = motionModel->transformer()->config().layout.scales;
    for (int k = 0; k <= scaleCount; ++k) {
        std::string name = k == 0 ? "generated (no scale kept)" : "kept scale";
        for (int i = 0; i < k; ++i) name += (i == 0 ? (k > 1 ? "s " : " ") : ", ") + std::to_string(scales[static_cast<size_t>(i)]);
        if (k == scaleCount) name += " (reconstruction)";
        kept[static_cast<size_t>(k)].print(name);
    }
    accuracy.print(scales);
}

}  // namespace

void addEvalScalesCommand(CLI::App& evalGroup) {
    static EvalScalesArgs a;
    CLI::App* cmd = evalGroup.add_subcommand(
        "scales", "Which scale loses the steps: stepping clips regenerated with their coarsest 0, 1, ... scales kept");
    cmd->add_option("--data", a.data, "dataset folder (the --out of `momask dataset build`)")->required()->check(CLI::ExistingDirectory);
    cmd->add_option("--model", a.model, "model directory (default: the shipped model)");
    cmd->add_option("--split", a.split, "val, test or train")->check(CLI::IsMember({"val", "test", "train"}));
    cmd->add_option("--clips", a.clips, "stepping clips to regenerate")->check(CLI::Range(1, 10000));
    cmd->add_option("--samples", a.samples, "motions per clip and number of kept scales")->check(CLI::Range(1, 64));
    cmd->add_option("--seed", a.decoding.seed, "random seed");
    cmd->add_option("--show-tokens", a.showTokens, "print the coarsest scale's codes, own and generated, of the first N clips")
        ->check(CLI::Range(0, 10000));
    addDecodeFlags(*cmd, a.decoding);
    cmd->add_option("--threads", a.threads, "CPU threads")->check(CLI::PositiveNumber);
    cmd->callback([] { run(a); });
}

}  // namespace momask::cli
