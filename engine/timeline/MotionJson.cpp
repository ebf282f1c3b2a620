#include "engine/timeline/MotionJson.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "engine/util/Error.h"

namespace momask::timeline {
namespace {

using nlohmann::json;

float numberAt(const json& v, const std::string& where) {
    if (!v.is_number()) throw Error(where + ": expected a number, got " + std::string(v.type_name()));
    const double d = v.get<double>();
    if (!std::isfinite(d)) throw Error(where + ": the number is not finite");
    if (std::abs(d) > std::numeric_limits<float>::max()) {
        char text[32];
        std::snprintf(text, sizeof text, "%g", d);
        throw Error(where + ": " + text + " is beyond the range of a 32-bit float");
    }
    return static_cast<float>(d);
}

glm::vec3 vec3At(const json& v, const std::string& where) {
    if (!v.is_array() || v.size() != 3) throw Error(where + ": expected an array of 3 numbers");
    return {numberAt(v[0], where + "[0]"), numberAt(v[1], where + "[1]"), numberAt(v[2], where + "[2]")};
}

// Each frame an array of 3 + 4 J numbers (root xyz, then a quaternion wxyz per joint).
void checkFrames(const json& frames, int J, const std::string& where) {
    const size_t width = 3 + 4 * static_cast<size_t>(J);
    for (size_t t = 0; t < frames.size(); ++t) {
        const std::string at = where + "[" + std::to_string(t) + "]";
        const json& f = frames[t];
        if (!f.is_array() || f.size() != width)
            throw Error(at + ": expected " + std::to_string(width) + " numbers (root xyz + " + std::to_string(J) +
                        " quaternions wxyz), got " + (f.is_array() ? std::to_string(f.size()) : std::string(f.type_name())));
        for (size_t k = 0; k < width; ++k)
            if (!f[k].is_number()) throw Error(at + "[" + std::to_string(k) + "]: expected a number, got " + std::string(f[k].type_name()));
    }
}

json vec3Json(const glm::vec3& v) { return json::array({compactNumber(v.x), compactNumber(v.y), compactNumber(v.z)}); }

}  // namespace

long long integerAt(const json& v, const std::string& where, long long lo, long long hi) {
    if (!v.is_number_integer()) throw Error(where + ": expected an integer, got " + std::string(v.type_name()));
    bool inRange = false;
    if (v.is_number_unsigned()) {
        const std::uint64_t u = v.get<std::uint64_t>();
        inRange = hi >= 0 && u <= static_cast<std::uint64_t>(hi) && (lo <= 0 || u >= static_cast<std::uint64_t>(lo));
    } else {
        const std::int64_t i = v.get<std::int64_t>();
        inRange = lo <= i && i <= hi;
    }
    if (!inRange) throw Error(where + ": expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + v.dump());
    return v.get<long long>();
}

double compactNumber(float value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    *result.ptr = '\0';
    return std::strtod(buffer, nullptr);
}

json skeletonToJson(const motion::Skeleton& skeleton) {
    json joints = json::array();
    for (const motion::Joint& j : skeleton.joints()) {
        json o = {{"name", j.name}, {"parent", j.parent}, {"offset", vec3Json(j.offset)}, {"rotation_order", j.rotationOrder}};
        if (j.endSite) o["end_site"] = vec3Json(*j.endSite);
        joints.push_back(std::move(o));
    }
    return joints;
}

motion::Skeleton skeletonFromJson(const json& v, const std::string& where) {
    if (!v.is_array() || v.empty()) throw Error(where + ": expected a non-empty array of joints");
    std::vector<motion::Joint> joints;
    for (size_t i = 0; i < v.size(); ++i) {
        const std::string at = where + "[" + std::to_string(i) + "]";
        const json& o = v[i];
        if (!o.is_object()) throw Error(at + ": expected a joint object");
        motion::Joint j;
        if (!o.contains("name") || !o["name"].is_string() || o["name"].get<std::string>().empty())
            throw Error(at + ".name: expected a non-empty string");
        j.name = o["name"].get<std::string>();
        if (!o.contains("parent")) throw Error(at + ".parent: expected an integer");
        j.parent = static_cast<int>(integerAt(o["parent"], at + ".parent", -1, std::numeric_limits<int>::max()));
        if (!o.contains("offset")) throw Error(at + ".offset: missing");
        j.offset = vec3At(o["offset"], at + ".offset");
        if (o.contains("rotation_order")) {
            if (!o["rotation_order"].is_string()) throw Error(at + ".rotation_order: expected a string such as \"ZXY\"");
            j.rotationOrder = o["rotation_order"].get<std::string>();
            std::string sorted = j.rotationOrder;
            std::sort(sorted.begin(), sorted.end());
            if (sorted != "XYZ") throw Error(at + ".rotation_order: expected a permutation of XYZ, got '" + j.rotationOrder + "'");
        }
        if (o.contains("end_site")) j.endSite = vec3At(o["end_site"], at + ".end_site");
        joints.push_back(std::move(j));
    }
    try {
        return motion::Skeleton(std::move(joints));
    } catch (const Error& e) {
        throw Error(where + ": " + e.what());
    }
}

json motionToJson(const motion::Motion& m) {
    json frames = json::array();
    const int J = m.jointCount();
    for (int t = 0; t < m.frameCount(); ++t) {
        json f = json::array();
        const glm::vec3& r = m.rootPosition(t);
        f.push_back(compactNumber(r.x));
        f.push_back(compactNumber(r.y));
        f.push_back(compactNumber(r.z));
        for (int j = 0; j < J; ++j) {
            const glm::quat& q = m.localRotation(t, j);
            f.push_back(compactNumber(q.w));
            f.push_back(compactNumber(q.x));
            f.push_back(compactNumber(q.y));
            f.push_back(compactNumber(q.z));
        }
        frames.push_back(std::move(f));
    }
    return {{"fps", compactNumber(m.fps())}, {"frames", std::move(frames)}};
}

motion::Motion motionFromJson(const json& v, const motion::Skeleton& skeleton, const std::string& where) {
    if (!v.is_object()) throw Error(where + ": expected an object with \"fps\" and \"frames\"");
    if (!v.contains("fps")) throw Error(where + ".fps: missing");
    const float fps = numberAt(v["fps"], where + ".fps");
    if (!(fps > 0.0f) || fps > 1000.0f) throw Error(where + ".fps: expected 0 < fps <= 1000, got " + std::to_string(fps));
    if (!v.contains("frames") || !v["frames"].is_array()) throw Error(where + ".frames: expected an array of frames");
    const json& frames = v["frames"];
    const int J = skeleton.jointCount();
    if (frames.size() > static_cast<size_t>(std::numeric_limits<int>::max()))
        throw Error(where + ".frames: " + std::to_string(frames.size()) + " frames, more than a motion holds");
    // Every frame is checked before the motion is allocated: its size comes from the numbers present, never from a claim.
    checkFrames(frames, J, where + ".frames");
    motion::Motion m(skeleton, static_cast<int>(frames.size()), fps);
    for (size_t t = 0; t < frames.size(); ++t) {
        const std::string at = where + ".frames[" + std::to_string(t) + "]";
        const json& f = frames[t];
        const int ti = static_cast<int>(t);
        m.rootPosition(ti) = {numberAt(f[0], at + "[0]"), numberAt(f[1], at + "[1]"), numberAt(f[2], at + "[2]")};
        for (int j = 0; j < J; ++j) {
            const size_t k = 3 + 4 * static_cast<size_t>(j);
            glm::quat q(numberAt(f[k], at), numberAt(f[k + 1], at), numberAt(f[k + 2], at), numberAt(f[k + 3], at));
            // Scaled by the largest component first, so that a huge quaternion's squared length cannot overflow.
            const float largest = std::max({std::fabs(q.w), std::fabs(q.x), std::fabs(q.y), std::fabs(q.z)});
            if (largest > 1.0f) q = q / largest;
            const float len = glm::length(q);
            if (!(len > 1e-6f)) throw Error(at + ": quaternion " + std::to_string(j) + " (joint '" + skeleton.joint(j).name + "') has zero length");
            m.localRotation(ti, j) = std::fabs(len - 1.0f) < 1e-6f ? q : q / len;
        }
    }
    return m;
}

}  // namespace momask::timeline
