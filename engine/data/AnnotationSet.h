#pragma once
// The takes of a plain-layout folder (PlainLayout.h; e.g. what `momask dataset import` wrote) as the
// annotation panel edits them (paper Fig. 7): per take its captions, drafted proposals and a flag.
//   captions  X.txt: written by a person or accepted drafts; each a trimmed non-empty line when saved
//   drafts    proposals from the motion (CaptionDrafter.h, with X.json's labels, else content
//             "move"), not saved until accepted
//   flagged   X.flagged beside the take: the dataset builder skips it (DatasetScan.h)
// save() writes one take's X.txt (removed when no caption is left) and X.flagged (removed when
// unflagged) atomically; the BVH and X.json are never written. Captions with line breaks are
// joined into one line (X.txt holds one caption per line).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/data/CaptionDrafter.h"
#include "engine/motion/Motion.h"

namespace momask::data {

struct AnnotatedTake {
    std::string relative;                 // X.bvh below the folder, '/' separators
    std::vector<std::string> captions;
    std::vector<std::string> drafts;
    std::optional<ClipLabels> labels;     // X.json
    bool flagged = false;
    bool modified = false;                // captions or flag differ from the files
};

class AnnotationSet {
public:
    // Every take below `root` (FilesUnder.h), with its side files. momask::Error naming the file for a
    // folder that cannot be listed or a caption or label file that cannot be read.
    static AnnotationSet open(const std::filesystem::path& root);

    const std::filesystem::path& root() const { return root_; }
    const std::vector<AnnotatedTake>& takes() const { return takes_; }
    int size() const { return static_cast<int>(takes_.size()); }
    int modifiedCount() const;

    // Reads take i's BVH (momask::Error naming the file and line when it is broken).
    motion::Motion motion(int take) const;

    // Editing take i (each marks it modified).
    void setCaption(int take, int caption, const std::string& text);
    void addCaption(int take, const std::string& text);
    void removeCaption(int take, int caption);
    void setFlagged(int take, bool flagged);
    // Replaces the drafts of take i with `count` drafted from its motion (momask::Error when the
    // motion lacks the joints the drafter measures).
    void draft(int take, int count, uint64_t seed);
    // Moves draft d of take i to its captions.
    void acceptDraft(int take, int draft);

    // Writes take i's files (see above) and clears its modified mark.
    void save(int take);

private:
    AnnotatedTake& at(int take);

    std::filesystem::path root_;
    std::vector<AnnotatedTake> takes_;
};

}  // namespace momask::data
