#include "engine/data/ClipMirror.h"

#include "engine/data/CaptionText.h"
#include "engine/motion/Mirror.h"

namespace momask::data {

std::string mirrorLabel(const std::string& label) {
    // mirrorCaption keeps hyphenated words whole, so mirror the parts one by one.
    std::string out;
    size_t begin = 0;
    while (true) {
        const size_t end = label.find('-', begin);
        out += mirrorCaption(label.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
        if (end == std::string::npos) return out;
        out += '-';
        begin = end + 1;
    }
}

Clip mirrorClip(const Clip& clip) {
    Clip out;
    out.id = clip.id + "#mirror";
    out.source = clip.source;
    out.dataset = clip.dataset;
    out.scenario = clip.scenario;
    out.motion = motion::mirror(clip.motion);
    out.captions.reserve(clip.captions.size());
    for (const Caption& caption : clip.captions) out.captions.push_back({mirrorCaption(caption.text), caption.human});
    if (clip.labels) out.labels = ClipLabels{mirrorLabel(clip.labels->content), mirrorLabel(clip.labels->style)};
    out.firstFrame = clip.firstFrame;
    out.endFrame = clip.endFrame;
    out.mirrored = true;
    out.split = clip.split;
    return out;
}

}  // namespace momask::data
