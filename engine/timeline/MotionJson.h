#pragma once
// Skeletons and motions as JSON (the .momask project file's building blocks; torch-free, so the
// model library's skeletonToJson is not used here, though the skeleton layout is the same).
//
//   skeleton: [{"name": "Hips", "parent": -1, "offset": [x, y, z], "rotation_order": "ZXY",
//               "end_site": [x, y, z] (optional)}, ...]                       offsets in cm (skeleton units)
//   motion:   {"fps": 30, "frames": [[rx, ry, rz, w0, x0, y0, z0, w1, ...], ...]}
//             one array per frame: the root position (cm) then one local rotation per joint as a
//             quaternion w, x, y, z (3 + 4 J numbers). Numbers are written as the shortest decimal that
//             reads back to the same float, so a save/load round trip is exact.
// Reading validates everything; momask::Error messages start with `where` and name the field:
// "project.momask: clips[2].motion.frames[10]: expected 87 numbers (root xyz + 21 quaternions wxyz), got 80".
#include <string>

#include <nlohmann/json.hpp>

#include "engine/motion/Motion.h"

namespace momask::timeline {

nlohmann::json skeletonToJson(const motion::Skeleton& skeleton);
motion::Skeleton skeletonFromJson(const nlohmann::json& json, const std::string& where);

nlohmann::json motionToJson(const motion::Motion& motion);
// Quaternions are normalised on reading; a zero or non-finite one is an error.
motion::Motion motionFromJson(const nlohmann::json& json, const motion::Skeleton& skeleton, const std::string& where);

// An integer field in lo..hi, checked as the JSON number (a signed or unsigned 64-bit integer) before
// it is narrowed, so that 4294967296 is an error naming the field rather than 0; a number written with
// a fraction or an exponent (3.0, 1e3) is not an integer.
long long integerAt(const nlohmann::json& json, const std::string& where, long long lo, long long hi);

// The float as the double whose shortest decimal form reads back to the same float (compact JSON).
double compactNumber(float value);

}  // namespace momask::timeline
