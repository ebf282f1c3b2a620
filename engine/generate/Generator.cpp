#include "engine/generate/Generator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <utility>
#include <string>

#include "engine/generate/InpaintComposer.h"
#include "engine/lexicon/PromptCondenser.h"
#include "engine/timeline/FootPlanter.h"
#include "engine/util/Error.h"

namespace momask::generate {

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

bool cancelled(const std::atomic<bool>* cancel) { return cancel != nullptr && cancel->load(); }

// Waits for queued device work so that a stage's time is its own.
void finishDeviceWork(const torch::Device& device) {
    if (device.is_cuda()) torch::cuda::synchronize();
}

// [N, T, D] float on any device -> N feature row sets on the CPU.
std::vector<features::FeatureRows> rowsOf(const torch::Tensor& features, const features::FeatureLayout& layout) {
    const torch::Tensor cpu = features.to(torch::kCPU, torch::kFloat32).contiguous();
    const int64_t frames = cpu.size(1);
    std::vector<features::FeatureRows> rows;
    for (int64_t b = 0; b < cpu.size(0); ++b) {
        features::FeatureRows r;
        r.layout = layout;
        r.frames = static_cast<int>(frames);
        const float* data = cpu[b].data_ptr<float>();
        r.values.assign(data, data + frames * layout.dim());
        rows.push_back(std::move(r));
    }
    return rows;
}

// N row sets of equal length -> [N, T, D] float on `device`.
torch::Tensor tensorOf(const std::vector<features::FeatureRows>& rows, const torch::Device& device) {
    std::vector<torch::Tensor> items;
    for (const features::FeatureRows& r : rows)
        items.push_back(torch::from_blob(const_cast<float*>(r.values.data()), {r.frames, r.layout.dim()}, torch::kFloat32));
    return torch::stack(items).to(device);
}

// Latent steps to decode for latent length n: the smallest multiple of every scale >= n.
int decodedLatentSteps(const model::TokenLayout& layout, int latentLength) {
    int unit = 1;
    for (int s : layout.scales) unit = std::lcm(unit, s);
    return std::min(layout.maxLatent, (latentLength + unit - 1) / unit * unit);
}

void validatePrompt(const std::string& prompt, const std::string& what) {
    if (prompt.find_first_not_of(" \t\r\n") == std::string::npos) throw Error(what + " is empty");
}

}  // namespace

Generator::Generator(std::shared_ptr<model::MotionModel> model) : model_(std::move(model)) {
    if (!model_) throw Error("Generator: no model");
}

int Generator::framesFor(double seconds) const {
    if (!std::isfinite(seconds) || seconds <= 0.0)
        throw Error("duration: must be a positive number of seconds, got " + std::to_string(seconds));
    const int unit = model_->frameUnit();
    const double units = std::round(seconds * static_cast<double>(model_->fps()) / unit);
    return static_cast<int>(std::clamp(units * unit, static_cast<double>(unit), static_cast<double>(model_->maxFrames())));
}

DecodeRequest Generator::textRequest(const std::vector<std::string>& prompts, int samples, int latentLength,
                                     const GenerationOptions& options, GenerationResult& result) {
    model::MotionModel& m = *model_;
    const auto start = Clock::now();
    std::vector<std::string> read;
    const lexicon::WordNet* wordNet = options.condensePrompts ? lexicon::WordNet::instance() : nullptr;
    for (const std::string& prompt : prompts) {
        const lexicon::Condensing condensed = wordNet ? lexicon::PromptCondenser(*wordNet).condense(prompt) : lexicon::Condensing{prompt, {}};
        lexicon::Rewording reading = options.rewordPrompts && m.reworder() ? m.reworder()->reword(condensed.text)
                                                                           : lexicon::Rewording{condensed.text, {}, {}};
        reading.dropped = condensed.dropped;
        read.push_back(reading.text);
        result.readings.push_back(std::move(reading));
    }
    const model::TextFeatures text = m.textEncoder()->encode(read);
    const auto count = static_cast<int64_t>(prompts.size());
    const torch::Tensor rowPrompt = torch::arange(count, torch::kInt64).repeat_interleave(samples).to(m.device());
    DecodeRequest r;
    r.textFeatures = text.features.index_select(0, rowPrompt);
    r.textPadding = text.padding.index_select(0, rowPrompt);
    r.latentLengths = torch::full({count * samples}, latentLength, torch::kInt64);
    finishDeviceWork(m.device());
    result.timings.textEncodingMs = millisecondsSince(start);
    return r;
}

std::vector<motion::Motion> Generator::motionsFromTokens(const torch::Tensor& tokens, int latentLength, int frames,
                                                         const GenerationOptions& options, GenerationResult& result,
                                                         const std::atomic<bool>* cancel) {
    model::MotionModel& m = *model_;
    const torch::Device device = m.device();
    const features::FeatureLayout layout = m.codec().layout();
    const int64_t batch = tokens.size(0);
    auto start = Clock::now();
    const model::TokenLayout tokenLayout = m.transformer()->config().layout;
    const int64_t codebook = m.transformer()->config().codebookSize;
    const torch::Tensor codes = tokens.masked_fill(tokens >= codebook, -1);
    std::vector<torch::Tensor> perScale = model::splitTokens(codes, tokenLayout, decodedLatentSteps(tokenLayout, latentLength));
    for (torch::Tensor& t : perScale) t = t.to(device);
    const torch::Tensor frameLengths = torch::full({batch}, frames, torch::kInt64).to(device);
    const torch::Tensor normalised = m.tokenizer()->decode(perScale, frameLengths).narrow(1, 0, frames);
    std::vector<features::FeatureRows> rows = rowsOf(normalised, layout);
    std::vector<motion::Motion> motions;
    std::vector<timeline::FootFlags> contacts;
    for (features::FeatureRows& r : rows) {
        m.stats().denormalise(r);
        motions.push_back(m.codec().decode(r, m.fps()));
        contacts.push_back(timeline::FootPlanter::contacts(r));
    }
    result.timings.decodingMs = millisecondsSince(start);
    const bool refine = options.refine && m.hasRefiner();
    if (!refine && !options.plantFeet) return motions;
    if (cancelled(cancel)) return {};

    start = Clock::now();
    if (refine) {
        refineRoots(motions);
        result.refined = true;
    }
    if (options.plantFeet) {
        const timeline::FootPlanter planter(m.codec().skeleton());
        for (size_t i = 0; i < motions.size(); ++i) planter.plant(motions[i], contacts[i]);
        result.feetPlanted = true;
    }
    result.timings.refinementMs = millisecondsSince(start);
    return motions;
}

void Generator::refineRoots(std::vector<motion::Motion>& motions) {
    model::MotionModel& m = *model_;
    const features::FeatureLayout layout = m.codec().layout();
    std::vector<features::FeatureRows> extracted;
    for (const motion::Motion& motion : motions) {
        extracted.push_back(m.codec().encode(motion));
        m.stats().normalise(extracted.back());
    }
    std::vector<features::FeatureRows> refined = rowsOf(m.refiner()->refine(tensorOf(extracted, m.device())), layout);
    for (size_t i = 0; i < refined.size(); ++i) {
        m.stats().denormalise(refined[i]);
        motions[i] = m.codec().decode(refined[i], m.fps());
    }
}

std::vector<motion::Motion> Generator::decodeMotions(const DecodeRequest& request, const GenerationOptions& options, int latentLength,
                                                     int frames, GenerationResult& result, const ProgressCallback& onStep,
                                                     const std::atomic<bool>* cancel) {
    const auto start = Clock::now();
    MaskedDecoder decoder(model_->transformer(), options.decoding);
    const DecodeResult decoded = decoder.decode(request, onStep, cancel);
    result.timings.transformerMs = millisecondsSince(start);
    result.status = decoded.status;
    result.stepsCompleted = decoded.stepsCompleted;
    std::vector<motion::Motion> motions;
    if (decoded.status == DecodeStatus::Completed && !cancelled(cancel))
        motions = motionsFromTokens(decoded.tokens, latentLength, frames, options, result, cancel);
    if (motions.empty()) result.status = DecodeStatus::Cancelled;
    return motions;
}

GenerationResult Generator::generate(const GenerationRequest& request, const ProgressCallback& onStep,
                                     const std::atomic<bool>* cancel) {
    request.options.validate();
    if (request.prompts.empty()) throw Error("generate: no prompt");
    for (size_t p = 0; p < request.prompts.size(); ++p) validatePrompt(request.prompts[p], "generate: prompt " + std::to_string(p + 1));

    model::MotionModel& m = *model_;
    const int samples = request.options.samplesPerPrompt;
    GenerationResult result;
    result.frames = framesFor(request.seconds);
    const int latentLength = result.frames / m.tokenizer()->config().downFactor();
    torch::InferenceMode inference;

    const DecodeRequest decodeRequest = textRequest(request.prompts, samples, latentLength, request.options, result);
    std::vector<motion::Motion> motions =
        decodeMotions(decodeRequest, request.options, latentLength, result.frames, result, onStep, cancel);
    for (size_t i = 0; i < motions.size(); ++i)
        result.motions.push_back({static_cast<int>(i) / samples, static_cast<int>(i) % samples, std::move(motions[i])});
    return result;
}

GenerationResult Generator::inpaint(const InpaintRequest& request, const ProgressCallback& onStep, const std::atomic<bool>* cancel) {
    request.options.validate();
    validatePrompt(request.prompt, "inpaint: the prompt");
    model::MotionModel& m = *model_;
    const motion::Motion& clip = request.clip;
    if (clip.jointCount() != m.skeleton().jointCount())
        throw Error("inpaint: the clip has " + std::to_string(clip.jointCount()) + " joints, the model's skeleton " +
                    std::to_string(m.skeleton().jointCount()));
    for (int j = 0; j < clip.jointCount(); ++j)
        if (clip.skeleton().joint(j).name != m.skeleton().joint(j).name)
            throw Error("inpaint: joint " + std::to_string(j) + " of the clip is '" + clip.skeleton().joint(j).name + "', the model's is '" +
                        m.skeleton().joint(j).name + "'");
    if (std::abs(clip.fps() - m.fps()) > 1e-3f)
        throw Error("inpaint: the clip runs at " + std::to_string(clip.fps()) + " fps, the model at " + std::to_string(m.fps()) +
                    " fps (resample it first)");
    const InpaintSegment segment =
        chooseInpaintSegment(clip.frameCount(), request.firstFrame, request.lastFrame, m.maxFrames(), m.frameUnit());

    const int samples = request.options.samplesPerPrompt;
    GenerationResult result;
    result.frames = clip.frameCount();
    const int downFactor = m.tokenizer()->config().downFactor();
    const int latentLength = segment.frames / downFactor;
    const model::TokenLayout layout = m.transformer()->config().layout;
    torch::InferenceMode inference;

    // The clip's tokens: the segment re-encoded (canonical placement), normalised, tokenised.
    const auto start = Clock::now();
    features::FeatureRows rows = m.codec().encode(clip.slice(segment.start, segment.frames));
    m.stats().normalise(rows);
    m.tokenizer()->eval();
    const torch::Tensor frameLengths = torch::full({1}, segment.frames, torch::kInt64).to(m.device());
    const torch::Tensor flat = model::flattenTokens(m.tokenizer()->encode(tensorOf({rows}, m.device()), frameLengths), layout).cpu();
    const std::vector<bool> keep = keptSlots(layout, latentLength, downFactor, segment.windowFirst, segment.windowLast, request.keepScales);
    torch::Tensor keepMask = torch::zeros({1, layout.totalSlots()}, torch::kBool);
    for (size_t s = 0; s < keep.size(); ++s) keepMask[0][static_cast<int64_t>(s)] = static_cast<bool>(keep[s]);
    const double encodingMs = millisecondsSince(start);

    DecodeRequest decodeRequest = textRequest({request.prompt}, samples, latentLength, request.options, result);
    result.timings.textEncodingMs += encodingMs;
    decodeRequest.keepMask = keepMask.repeat({samples, 1});
    decodeRequest.keepTokens = flat.masked_fill(~keepMask, 0).repeat({samples, 1});
    std::vector<motion::Motion> segments =
        decodeMotions(decodeRequest, request.options, latentLength, segment.frames, result, onStep, cancel);
    for (size_t i = 0; i < segments.size(); ++i)
        result.motions.push_back({0, static_cast<int>(i), composeInpainted(clip, segments[i], segment, request.fadeFrames)});
    return result;
}

}  // namespace momask::generate
