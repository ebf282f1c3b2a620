#include "engine/generate/Inbetweening.h"

#include "engine/timeline/InbetweenWindow.h"
#include "engine/util/Error.h"

namespace momask::generate {

std::string inbetweenPrompt(const timeline::Timeline& timeline, int transition) {
    const timeline::Transition& t = timeline.transition(transition);
    if (t.prompt && t.prompt->find_first_not_of(" \t\r\n") != std::string::npos) return *t.prompt;
    const timeline::Clip& next = timeline.clip(transition + 1);
    if (next.settings && !next.settings->prompt.empty()) return next.settings->prompt;
    return "a person smoothly changes from one movement to the next";
}

std::shared_ptr<const motion::Motion> generateInbetween(Generator& generator, const timeline::Timeline& timeline, int transition,
                                                        const GenerationOptions& options, const ProgressCallback& onStep,
                                                        const std::atomic<bool>* cancel) {
    if (timeline.transition(transition).kind != timeline::TransitionKind::Inbetween)
        throw Error("in-between: transition " + std::to_string(transition) + " is not an Inbetween transition");
    const timeline::RenderedTrack track = timeline.render();
    const timeline::Seam& seam = track.seams.at(static_cast<size_t>(transition));
    if (seam.windowFrames <= 0) throw Error("in-between: transition " + std::to_string(transition) + " has an empty window");
    InpaintRequest request;
    request.clip = track.motion;
    request.firstFrame = seam.windowFirst;
    request.lastFrame = seam.windowFirst + seam.windowFrames;
    request.prompt = inbetweenPrompt(timeline, transition);
    request.options = options;
    request.options.samplesPerPrompt = 1;
    // The decoded context differs from the track by the tokenizer's reconstruction error (several cm
    // at the hands): crossfading over a third of the window at each edge keeps that out of the seams.
    request.fadeFrames = seam.windowFrames / 3;
    const GenerationResult result = generator.inpaint(request, onStep, cancel);
    if (result.status == DecodeStatus::Cancelled || result.motions.empty()) return nullptr;
    return timeline::captureInbetween(result.motions.front().motion, seam.windowFirst, seam.windowFrames);
}

int fillInbetweens(Generator& generator, timeline::Timeline& timeline, const GenerationOptions& options, const std::atomic<bool>* cancel) {
    int filled = 0;
    for (int i = 0; i + 1 < timeline.clipCount(); ++i) {
        timeline::Transition t = timeline.transition(i);
        if (t.kind != timeline::TransitionKind::Inbetween || t.generated) continue;
        t.generated = generateInbetween(generator, timeline, i, options, {}, cancel);
        if (!t.generated) break;
        timeline.setTransition(i, t);
        ++filled;
    }
    return filled;
}

}  // namespace momask::generate
