#pragma once
// Imports a folder of a user's BVH takes into the plain dataset layout (PlainLayout.h) on our model
// skeleton, ready for `momask finetune --data OUT` and for the annotation panel
// (`momask dataset import SRC --out OUT`):
//   every take below SRC (FilesUnder.h) becomes OUT/X.bvh (same relative path; a linked take keeps
//   the link's path and its side files are the ones beside the link) at `fps`: a take already on our
//   skeleton (the same joint names and parents as our character) is only resampled; any other is
//   retargeted (Retarget.h: joint roles by name, rest pose and proportions; its limits apply);
//   captions: SRC/X.txt when present, else the take's row of `descriptions` (a tab-separated file
//   whose header names the columns "clip" and "description", e.g. CMU's descriptions.tsv), become
//   OUT/X.txt; labels: SRC/X.json is copied when present; a take with neither captions nor labels
//   gets OUT/X.json {"content": defaultContent}, so that the dataset builder segments it and drafts
//   captions from what its motion does (CaptionDrafter.h), for a person to edit.
// A take that cannot be read or retargeted is skipped with the reason (the momask::Error message);
// when no take is left, a momask::Error names SRC and the first reasons. A descriptions file without
// those columns is a momask::Error naming it and its header line.
// OUT must not exist (an empty folder is fine): it is written in a partial folder beside it
// (StagedFolder.h) and renamed at the end, so a failed import leaves neither OUT nor a partial folder.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/character/SkinnedMesh.h"
#include "engine/data/Dataset.h"

namespace momask::timeline {

struct TakeImportOptions {
    std::filesystem::path source, out;
    std::filesystem::path descriptions;   // optional
    std::string defaultContent = "move";  // label of takes without captions or labels
    float fps = 30.0f;
};

struct ImportedTake {
    std::string path;       // relative to `out`, '/' separators
    bool retargeted = false;
    int frames = 0;         // at the options' fps
    int captions = 0;       // written to X.txt (0: X.json labels instead)
};

struct TakeImportReport {
    std::vector<ImportedTake> takes;
    std::vector<data::SkippedFile> skipped;   // paths relative to `source`
};

TakeImportReport importTakes(const TakeImportOptions& options, const character::SkinnedMesh& ourCharacter);

}  // namespace momask::timeline
