#include "engine/data/AnnotationSet.h"

#include <algorithm>

#include "engine/data/FilesUnder.h"
#include "engine/data/PlainLayout.h"
#include "engine/data/TextLines.h"
#include "engine/motion/Bvh.h"
#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"

namespace momask::data {

namespace fs = std::filesystem;

namespace {

fs::path sideFile(const fs::path& root, const std::string& relative, const char* extension) {
    return (root / relative).replace_extension(extension);
}

std::string oneLine(const std::string& text) {
    std::string line = text;
    std::replace(line.begin(), line.end(), '\n', ' ');
    std::replace(line.begin(), line.end(), '\r', ' ');
    return trim(line);
}

}  // namespace

AnnotationSet AnnotationSet::open(const fs::path& root) {
    if (!fs::is_directory(root)) throw Error(root.string() + ": not a folder of takes");
    AnnotationSet set;
    set.root_ = root;
    for (const fs::path& relative : bvhTakesUnder(root)) {
        AnnotatedTake take;
        take.relative = relative.generic_string();
        if (const fs::path txt = sideFile(root, take.relative, ".txt"); fs::exists(txt)) take.captions = readCaptionFile(txt);
        if (const fs::path json = sideFile(root, take.relative, ".json"); fs::exists(json)) take.labels = readPlainLabels(json);
        take.flagged = fs::exists(sideFile(root, take.relative, ".flagged"));
        set.takes_.push_back(std::move(take));
    }
    return set;
}

int AnnotationSet::modifiedCount() const {
    return static_cast<int>(std::count_if(takes_.begin(), takes_.end(), [](const AnnotatedTake& t) { return t.modified; }));
}

AnnotatedTake& AnnotationSet::at(int take) {
    if (take < 0 || take >= size()) throw Error("annotation: no take " + std::to_string(take));
    return takes_[static_cast<size_t>(take)];
}

motion::Motion AnnotationSet::motion(int take) const {
    return motion::readBvh(root_ / takes_.at(static_cast<size_t>(take)).relative);
}

void AnnotationSet::setCaption(int take, int caption, const std::string& text) {
    AnnotatedTake& t = at(take);
    t.captions.at(static_cast<size_t>(caption)) = text;
    t.modified = true;
}

void AnnotationSet::addCaption(int take, const std::string& text) {
    AnnotatedTake& t = at(take);
    t.captions.push_back(text);
    t.modified = true;
}

void AnnotationSet::removeCaption(int take, int caption) {
    AnnotatedTake& t = at(take);
    t.captions.erase(t.captions.begin() + caption);
    t.modified = true;
}

void AnnotationSet::setFlagged(int take, bool flagged) {
    AnnotatedTake& t = at(take);
    if (t.flagged == flagged) return;
    t.flagged = flagged;
    t.modified = true;
}

void AnnotationSet::draft(int take, int count, uint64_t seed) {
    AnnotatedTake& t = at(take);
    t.drafts = draftCaptions(motion(take), t.labels.value_or(ClipLabels{"move", ""}), count, seed);
}

void AnnotationSet::acceptDraft(int take, int draft) {
    AnnotatedTake& t = at(take);
    t.captions.push_back(t.drafts.at(static_cast<size_t>(draft)));
    t.drafts.erase(t.drafts.begin() + draft);
    t.modified = true;
}

void AnnotationSet::save(int take) {
    AnnotatedTake& t = at(take);
    std::vector<std::string> kept;
    for (const std::string& caption : t.captions)
        if (std::string line = oneLine(caption); !line.empty()) kept.push_back(std::move(line));
    const fs::path txt = sideFile(root_, t.relative, ".txt"), flag = sideFile(root_, t.relative, ".flagged");
    if (kept.empty()) {
        fs::remove(txt);
    } else {
        std::string text;
        for (const std::string& line : kept) text += line + "\n";
        writeFileAtomically(txt, text);
    }
    if (t.flagged) writeFileAtomically(flag, "flagged as bad in the annotation panel\n");
    else fs::remove(flag);
    t.captions = std::move(kept);
    t.modified = false;
}

}  // namespace momask::data
