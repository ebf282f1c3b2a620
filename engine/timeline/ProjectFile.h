#pragma once
// .momask project files: JSON, every clip's motion embedded, written atomically.
//
// Layout (format version 1):
//   {"format": "momask-project", "version": 1, "fps": 30,
//    "skeleton": [...] | null (empty timeline),            MotionJson.h; the one skeleton of all clips
//    "next_clip_number": 4,
//    "clips": [{"id": "clip-1", "name": "walk", "source": "a person walks",
//               "settings": {"prompt", "seconds", "seed", "steps", "guidance"} (optional),
//               "trim": [first, last),                       frames of the clip's own motion
//               "motion": {"fps", "frames"}}, ...],          MotionJson.h
//    "transitions": [{"kind": "cut"|"blend"|"inbetween", "window_seconds": 0.5,
//                     "prompt": "..." (optional), "generated": {"fps", "frames"} (optional)}, ...],   clips - 1
//    "character": {"file", "centimetres_per_unit", "joint_map": {"charJoint": "skeletonJoint"}} | null,
//    "view": {...}}                                          the app's, stored as given
// Reading validates every field (types, ranges, counts, the skeleton rule, trims) and reports
// momask::Error "FILE: FIELD: what was expected", e.g.
//   "project.momask: clips[2].motion.frames[10]: expected 87 numbers (root xyz + 21 quaternions wxyz), got 80".
// A newer format version is refused with a message saying so.
//
// Writing: saveProject() builds the whole text first, then writeFileAtomically (FILE.tmp, fsync, rename
// over FILE): a failure at any point, or the process being killed, leaves the previous file as it was.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/timeline/Project.h"

namespace momask::timeline {

inline constexpr int kProjectFormatVersion = 1;

nlohmann::json projectToJson(const Project& project);
// `where` starts every error message (the file name).
Project projectFromJson(const nlohmann::json& json, const std::string& where);

void saveProject(const Project& project, const std::filesystem::path& file);
Project loadProject(const std::filesystem::path& file);

}  // namespace momask::timeline
