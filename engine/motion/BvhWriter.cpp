// BVH writing (see Bvh.h): Blender-style layout, joints in depth-first order.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <system_error>

#include "engine/motion/Bvh.h"
#include "engine/motion/Rotation.h"
#include "engine/util/Error.h"

namespace momask::motion {
namespace {

void appendFixed(std::string& out, float v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 6);
    out.append(buf, r.ptr);
}

void appendVec3(std::string& out, const glm::vec3& v) {
    for (int k = 0; k < 3; ++k) {
        out += ' ';
        appendFixed(out, v[k]);
    }
}

// Of the two Euler triples of a rotation, (a, b, c) and (a + 180, 180 - b, c + 180), each shifted by
// whole turns, the one closest to `previous` (degrees).
glm::vec3 closestEquivalent(const glm::vec3& angles, const glm::vec3& previous) {
    auto unwrapped = [&](glm::vec3 v) {
        for (int k = 0; k < 3; ++k) v[k] -= 360.0f * std::round((v[k] - previous[k]) / 360.0f);
        return v;
    };
    const glm::vec3 first = unwrapped(angles);
    const glm::vec3 second = unwrapped({angles[0] + 180.0f, 180.0f - angles[1], angles[2] + 180.0f});
    auto distance = [&](const glm::vec3& v) { return std::abs(v[0] - previous[0]) + std::abs(v[1] - previous[1]) + std::abs(v[2] - previous[2]); };
    return distance(second) < distance(first) ? second : first;
}

class BvhFormatter {
public:
    explicit BvhFormatter(const Motion& motion) : motion_(motion), skeleton_(motion.skeleton()) {
        children_.resize(skeleton_.jointCount());
        for (int j = 1; j < skeleton_.jointCount(); ++j) children_[skeleton_.parent(j)].push_back(j);
    }

    std::string format() {
        if (skeleton_.jointCount() == 0) throw Error("BVH writer: the motion has no joints");
        out_ = "HIERARCHY\n";
        writeJoint(0, 0);
        out_ += "MOTION\nFrames: " + std::to_string(motion_.frameCount()) + "\nFrame Time: ";
        char buf[64];
        const auto r = std::to_chars(buf, buf + sizeof buf, 1.0 / motion_.fps(), std::chars_format::general, 9);
        out_.append(buf, r.ptr);
        out_ += '\n';
        writeRows();
        return std::move(out_);
    }

private:
    void indent(int depth) { out_.append(static_cast<size_t>(depth), '\t'); }

    void writeJoint(int j, int depth) {
        const Joint& joint = skeleton_.joint(j);
        order_.push_back(j);
        indent(depth);
        out_ += (j == 0 ? "ROOT " : "JOINT ") + joint.name + "\n";
        indent(depth);
        out_ += "{\n";
        indent(depth + 1);
        out_ += "OFFSET";
        appendVec3(out_, joint.offset);
        out_ += '\n';
        indent(depth + 1);
        out_ += j == 0 ? "CHANNELS 6 Xposition Yposition Zposition" : "CHANNELS 3";
        for (char axis : joint.rotationOrder) (out_ += ' ') += std::string(1, axis) + "rotation";
        out_ += '\n';
        for (int c : children_[j]) writeJoint(c, depth + 1);
        if (joint.endSite) {
            indent(depth + 1);
            out_ += "End Site\n";
            indent(depth + 1);
            out_ += "{\n";
            indent(depth + 2);
            out_ += "OFFSET";
            appendVec3(out_, *joint.endSite);
            out_ += '\n';
            indent(depth + 1);
            out_ += "}\n";
        }
        indent(depth);
        out_ += "}\n";
    }

    // Euler angles per frame, each chosen among the equivalent triples to stay close to the previous frame's.
    void writeRows() {
        std::vector<glm::vec3> previous(skeleton_.jointCount());
        out_.reserve(out_.size() + static_cast<size_t>(motion_.frameCount()) * (order_.size() * 3 + 3) * 12);
        for (int t = 0; t < motion_.frameCount(); ++t) {
            bool first = true;
            auto put = [&](float v) {
                if (!first) out_ += ' ';
                first = false;
                appendFixed(out_, v);
            };
            const glm::vec3& root = motion_.rootPosition(t);
            for (int k = 0; k < 3; ++k) put(root[k]);
            for (int j : order_) {
                glm::vec3 angles = eulerDegreesFromQuat(skeleton_.joint(j).rotationOrder, motion_.localRotation(t, j));
                if (t > 0) angles = closestEquivalent(angles, previous[j]);
                previous[j] = angles;
                for (int k = 0; k < 3; ++k) put(angles[k]);
            }
            out_ += '\n';
        }
    }

    const Motion& motion_;
    const Skeleton& skeleton_;
    std::vector<std::vector<int>> children_;
    std::vector<int> order_;   // joints in the order their channels appear in a row
    std::string out_;
};

}  // namespace

std::string formatBvh(const Motion& motion) { return BvhFormatter(motion).format(); }

void writeBvh(const Motion& motion, const std::filesystem::path& path) {
    const std::string text = formatBvh(motion);
    const std::filesystem::path tmp = path.string() + ".tmp";
    {
        std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(tmp.string().c_str(), "wb"), &std::fclose);
        if (!file) throw errorAt(tmp.string(), 0, "cannot open the file for writing");
        const bool written = std::fwrite(text.data(), 1, text.size(), file.get()) == text.size();
        const bool closed = std::fclose(file.release()) == 0;
        if (!written || !closed) {
            std::error_code ignored;
            std::filesystem::remove(tmp, ignored);
            throw errorAt(tmp.string(), 0, "could not write the whole file (disk full?)");
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw errorAt(path.string(), 0, "cannot replace the file: " + ec.message());
    }
}

}  // namespace momask::motion
