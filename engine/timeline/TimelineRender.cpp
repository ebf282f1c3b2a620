// Timeline::render(): root alignment, windows, crossfades, generated windows and foot planting.
#include <algorithm>
#include <cmath>
#include <optional>

#include "engine/motion/Resample.h"
#include "engine/timeline/FootPlanter.h"
#include "engine/timeline/RootAlignment.h"
#include "engine/timeline/InbetweenWindow.h"
#include "engine/timeline/Timeline.h"
#include "engine/util/Error.h"

namespace momask::timeline {
namespace {

// A clip's trimmed frames at the timeline fps, and how output frames map back to its source frames.
struct Prepared {
    motion::Motion motion;
    float sourceFirst = 0.0f;   // source frame of prepared frame 0
    float sourceStep = 1.0f;    // source frames per prepared frame
    float sourceAt(int k) const { return sourceFirst + k * sourceStep; }
};

Prepared prepare(const Clip& clip, float fps) {
    Prepared p;
    p.motion = clip.motion->slice(clip.trimFirst, clip.trimmedFrames());
    p.sourceFirst = static_cast<float>(clip.trimFirst);
    if (std::fabs(clip.motion->fps() - fps) > 1e-4f * fps) {
        p.motion = motion::resample(p.motion, fps);
        p.sourceStep = clip.motion->fps() / fps;
    }
    return p;
}

float smoothstep(float x) { return x * x * (3.0f - 2.0f * x); }

// Which clip frames an output frame holds: its own (clip, index) and, in a crossfade, the outgoing one.
struct Origin {
    int clip = -1, index = 0;
    int previousClip = -1, previousIndex = 0;
    bool generated = false;
};

}  // namespace

RenderedTrack Timeline::render(const RenderOptions& options) const {
    RenderedTrack out;
    if (clips_.empty()) return out;
    const motion::Skeleton& skel = skeleton();
    const int J = skel.jointCount(), n = clipCount();

    std::vector<Prepared> prepared;
    prepared.reserve(n);
    for (const Clip& c : clips_) prepared.push_back(prepare(c, fps_));

    // Layout and placement, clip by clip.
    std::vector<motion::Motion> placed;
    placed.reserve(n);
    placed.push_back(prepared[0].motion);
    std::vector<glm::quat> rot;
    std::vector<glm::vec3> root;
    std::vector<Origin> origin;
    auto append = [&](int clip, const motion::Motion& m, int from) {
        for (int k = from; k < m.frameCount(); ++k) {
            for (int j = 0; j < J; ++j) rot.push_back(m.localRotation(k, j));
            root.push_back(m.rootPosition(k));
            origin.push_back({clip, k, -1, 0, false});
        }
    };
    append(0, placed[0], 0);
    out.clipStart.push_back(0);
    int incoming = 0;   // frames of the current clip already used by its incoming window
    for (int i = 0; i + 1 < n; ++i) {
        const Transition& tr = transitions_[i];
        const motion::Motion& a = placed[i];
        const int lenA = a.frameCount(), lenB = prepared[i + 1].motion.frameCount();
        Seam seam;
        seam.transition = i;
        seam.kind = tr.kind;
        const int requested = tr.windowFrames(fps_);
        const int maxW = std::min(lenA - incoming - 1, lenB - 1);
        int W = tr.kind == TransitionKind::Cut ? 0 : std::clamp(requested, 0, std::max(0, maxW));
        if (W < requested) {
            seam.windowClamped = true;
            out.notes.push_back("transition " + std::to_string(i) + ": window shortened from " + std::to_string(requested) +
                                " to " + std::to_string(W) + " frames to fit " + clips_[i].describe(i) + " and " +
                                clips_[i + 1].describe(i + 1));
        }
        const int reference = W > 0 ? lenA - W : lenA - 1;
        placed.push_back(place(prepared[i + 1].motion, alignmentOf(a, reference, prepared[i + 1].motion, 0)));
        motion::Motion& b = placed.back();

        const int total = static_cast<int>(root.size());
        seam.windowFirst = total - W;
        seam.windowFrames = W;
        const bool wantsModel = tr.kind == TransitionKind::Inbetween && W > 0;
        const bool useGenerated = wantsModel && tr.generated && tr.generated->frameCount() == W &&
                                  tr.generated->skeleton().sameAs(skel);
        if (wantsModel && !useGenerated) {
            seam.inbetweenMissing = true;
            out.notes.push_back("transition " + std::to_string(i) + ": " +
                                (tr.generated ? std::string("the generated window does not fit (") +
                                                    std::to_string(tr.generated->frameCount()) + " frames for a window of " +
                                                    std::to_string(W) + ")"
                                              : std::string("no generated in-between yet")) +
                                "; rendered as a blend");
        }
        // The crossfade (also the layout of an Inbetween window, so that clip i+1 lands in the same place
        // with or without its generated frames). Root XZ: blended per-frame steps, integrated.
        glm::vec3 at = W > 0 ? root[seam.windowFirst - 1] : glm::vec3(0.0f);
        const GroundFrame windowFrame = seam.windowFirst > 0 ? GroundFrame::of(root[seam.windowFirst - 1], rot[static_cast<size_t>(seam.windowFirst - 1) * J])
                                                             : GroundFrame{};
        for (int k = 0; k < W; ++k) {
            const int o = seam.windowFirst + k, ia = lenA - W + k;
            Origin& org = origin[o];
            org.previousClip = org.clip;
            org.previousIndex = org.index;
            org.clip = i + 1;
            org.index = k;
            org.generated = useGenerated;
            const float w = smoothstep((k + 1.0f) / (W + 1.0f));
            const glm::vec3 stepA = a.rootPosition(ia) - a.rootPosition(ia - 1);
            const glm::vec3 stepB = k > 0 ? b.rootPosition(k) - b.rootPosition(k - 1)
                                          : (lenB > 1 ? b.rootPosition(1) - b.rootPosition(0) : glm::vec3(0.0f));
            const glm::vec3 step = glm::mix(stepA, stepB, w);
            at = glm::vec3(at.x + step.x, glm::mix(a.rootPosition(ia).y, b.rootPosition(k).y, w), at.z + step.z);
            glm::quat* r = &rot[static_cast<size_t>(o) * J];
            if (useGenerated) {
                for (int j = 0; j < J; ++j) r[j] = tr.generated->localRotation(k, j);
                r[0] = windowFrame.toWorld(r[0]);
                root[o] = windowFrame.toWorld(tr.generated->rootPosition(k));
            } else {
                for (int j = 0; j < J; ++j) r[j] = glm::normalize(glm::slerp(r[j], b.localRotation(k, j), w));
                root[o] = at;
            }
        }
        if (W > 0) {
            // Clip i+1 continues from where the blended root path ended.
            const glm::vec3 shift = at - b.rootPosition(W - 1);
            for (int k = 0; k < lenB; ++k) b.rootPosition(k) += glm::vec3(shift.x, 0.0f, shift.z);
        }
        append(i + 1, b, W);
        out.clipStart.push_back(total);
        out.seams.push_back(seam);
        incoming = W;
    }

    const int T = static_cast<int>(root.size());
    out.motion = motion::Motion(skel, T, fps_);
    for (int t = 0; t < T; ++t) {
        out.motion.rootPosition(t) = root[t];
        for (int j = 0; j < J; ++j) out.motion.localRotation(t, j) = rot[static_cast<size_t>(t) * J + j];
    }
    out.frames.resize(T);
    for (int t = 0; t < T; ++t) {
        const Origin& o = origin[t];
        FrameSource& f = out.frames[t];
        f.clip = o.clip;
        f.sourceFrame = prepared[o.clip].sourceAt(o.index);
        f.generated = o.generated;
        if (o.previousClip >= 0) {
            f.previousClip = o.previousClip;
            f.previousSourceFrame = prepared[o.previousClip].sourceAt(o.previousIndex);
            const int W = out.seams[o.clip - 1].windowFrames;
            f.weight = smoothstep((o.index + 1.0f) / (W + 1.0f));
        }
    }

    // Feet: contact runs that touch a crossfaded window are planted.
    bool anyBlend = false;
    for (const Seam& s : out.seams) anyBlend = anyBlend || (s.windowFrames > 0 && !(T > 0 && out.frames[s.windowFirst].generated));
    if (!options.plantFeet || !anyBlend) return out;
    std::optional<FootPlanter> planter;
    try {
        planter.emplace(skel);
    } catch (const Error& e) {
        out.notes.push_back(std::string("feet are not planted during blends: ") + e.what());
        return out;
    }
    std::vector<FootFlags> clipContacts;
    for (const motion::Motion& m : placed) clipContacts.push_back(planter->contacts(m));
    FootFlags contact;
    for (int side = 0; side < 2; ++side) {
        contact[side].assign(T, false);
        for (int t = 0; t < T; ++t) {
            const Origin& o = origin[t];
            if (o.generated) continue;
            bool c = clipContacts[o.clip][side][o.index];
            if (o.previousClip >= 0) c = c && clipContacts[o.previousClip][side][o.previousIndex];
            contact[side][t] = c;
        }
    }
    for (Seam& s : out.seams) {
        if (s.windowFrames == 0 || out.frames[s.windowFirst].generated) continue;
        FootFlags runs;
        for (int side = 0; side < 2; ++side) {
            runs[side].assign(T, false);
            const std::vector<bool>& c = contact[side];
            for (int t = s.windowFirst; t < s.windowFirst + s.windowFrames; ++t) {
                if (!c[t] || runs[side][t]) continue;
                int a = t, b = t;
                while (a > 0 && c[a - 1]) --a;
                while (b + 1 < T && c[b + 1]) ++b;
                for (int k = a; k <= b; ++k) runs[side][k] = true;
            }
        }
        s.plantedFootFrames = planter->plant(out.motion, runs, options.easeFrames);
    }
    return out;
}

}  // namespace momask::timeline
