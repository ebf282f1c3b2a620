#include "engine/generate/Generator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <string>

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

GenerationResult Generator::generate(const GenerationRequest& request, const ProgressCallback& onStep,
                                     const std::atomic<bool>* cancel) {
    request.options.validate();
    if (request.prompts.empty()) throw Error("generate: no prompt");
    for (size_t p = 0; p < request.prompts.size(); ++p)
        if (request.prompts[p].find_first_not_of(" \t\r\n") == std::string::npos)
            throw Error("generate: prompt " + std::to_string(p + 1) + " is empty");

    model::MotionModel& m = *model_;
    const torch::Device device = m.device();
    const features::FeatureLayout layout = m.codec().layout();
    const int samples = request.options.samplesPerPrompt;
    const auto prompts = static_cast<int64_t>(request.prompts.size());
    const int64_t batch = prompts * samples;

    GenerationResult result;
    result.frames = framesFor(request.seconds);
    const int latentLength = result.frames / m.tokenizer()->config().downFactor();
    torch::InferenceMode inference;

    // Text: each distinct prompt once, repeated for its samples.
    auto start = Clock::now();
    const model::TextFeatures text = m.textEncoder()->encode(request.prompts);
    const torch::Tensor rowPrompt = torch::arange(prompts, torch::kInt64).repeat_interleave(samples).to(device);
    DecodeRequest decodeRequest;
    decodeRequest.textFeatures = text.features.index_select(0, rowPrompt);
    decodeRequest.textPadding = text.padding.index_select(0, rowPrompt);
    decodeRequest.latentLengths = torch::full({batch}, latentLength, torch::kInt64);
    finishDeviceWork(device);
    result.timings.textEncodingMs = millisecondsSince(start);

    start = Clock::now();
    MaskedDecoder decoder(m.transformer(), request.options.decoding);
    const DecodeResult decoded = decoder.decode(decodeRequest, onStep, cancel);
    result.timings.transformerMs = millisecondsSince(start);
    result.status = decoded.status;
    result.stepsCompleted = decoded.stepsCompleted;
    if (decoded.status == DecodeStatus::Cancelled || cancelled(cancel)) {
        result.status = DecodeStatus::Cancelled;
        return result;
    }

    start = Clock::now();
    const model::TokenLayout tokenLayout = m.transformer()->config().layout;
    const int64_t codebook = m.transformer()->config().codebookSize;
    const torch::Tensor codes = decoded.tokens.masked_fill(decoded.tokens >= codebook, -1);
    std::vector<torch::Tensor> perScale = model::splitTokens(codes, tokenLayout, decodedLatentSteps(tokenLayout, latentLength));
    for (torch::Tensor& t : perScale) t = t.to(device);
    const torch::Tensor frameLengths = torch::full({batch}, result.frames, torch::kInt64).to(device);
    const torch::Tensor normalised = m.tokenizer()->decode(perScale, frameLengths).narrow(1, 0, result.frames);
    std::vector<features::FeatureRows> rows = rowsOf(normalised, layout);
    std::vector<motion::Motion> motions;
    for (features::FeatureRows& r : rows) {
        m.stats().denormalise(r);
        motions.push_back(m.codec().decode(r, m.fps()));
    }
    result.timings.decodingMs = millisecondsSince(start);

    if (request.options.refine && m.hasRefiner()) {
        if (cancelled(cancel)) {
            result.status = DecodeStatus::Cancelled;
            return result;
        }
        start = Clock::now();
        std::vector<features::FeatureRows> extracted;
        for (const motion::Motion& motion : motions) {
            extracted.push_back(m.codec().encode(motion));
            m.stats().normalise(extracted.back());
        }
        std::vector<features::FeatureRows> refined = rowsOf(m.refiner()->refine(tensorOf(extracted, device)), layout);
        for (size_t i = 0; i < refined.size(); ++i) {
            m.stats().denormalise(refined[i]);
            motions[i] = m.codec().decode(refined[i], m.fps());
        }
        result.refined = true;
        result.timings.refinementMs = millisecondsSince(start);
    }

    for (int64_t i = 0; i < batch; ++i)
        result.motions.push_back({static_cast<int>(i / samples), static_cast<int>(i % samples), std::move(motions[i])});
    return result;
}

}  // namespace momask::generate
