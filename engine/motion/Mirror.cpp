#include "engine/motion/Mirror.h"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <unordered_map>

#include "engine/motion/ForwardKinematics.h"
#include "engine/motion/Rotation.h"
#include "engine/util/Error.h"

namespace momask::motion {
namespace {

// ---- partners by name ----

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

bool isSideLetter(char c) { return c == 'l' || c == 'L' || c == 'r' || c == 'R'; }
char otherSideLetter(char c) {
    switch (c) {
        case 'l': return 'r';
        case 'r': return 'l';
        case 'L': return 'R';
        default: return 'L';
    }
}
bool isSeparator(char c) { return c == '_' || c == '.' || c == '-' || c == ' ' || c == ':'; }

// "Left" -> "Right" keeping the case style of the word found (left / Left / LEFT).
std::string withCaseOf(const std::string& word, const std::string& replacement) {
    std::string out = replacement;
    const bool allUpper = std::isupper(static_cast<unsigned char>(word[0])) && std::isupper(static_cast<unsigned char>(word[1]));
    for (size_t i = 0; i < out.size(); ++i)
        if (allUpper || (i == 0 && std::isupper(static_cast<unsigned char>(word[0]))))
            out[i] = static_cast<char>(std::toupper(static_cast<unsigned char>(out[i])));
    return out;
}

// Possible partner names, most specific first.
std::vector<std::string> partnerCandidates(const std::string& name) {
    std::vector<std::string> out;
    const std::string low = lower(name);
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"left", "right"}, {"right", "left"}}) {
        const size_t at = low.find(from);
        if (at != std::string::npos)
            out.push_back(name.substr(0, at) + withCaseOf(name.substr(at, from.size()), to) + name.substr(at + from.size()));
    }
    const size_t n = name.size();
    if (n >= 3 && isSideLetter(name[0]) && isSeparator(name[1])) out.push_back(otherSideLetter(name[0]) + name.substr(1));
    if (n >= 3 && isSideLetter(name[n - 1]) && isSeparator(name[n - 2])) out.push_back(name.substr(0, n - 1) + otherSideLetter(name[n - 1]));
    if (n >= 2 && isSideLetter(name[0])) out.push_back(otherSideLetter(name[0]) + name.substr(1));
    if (n >= 2 && isSideLetter(name[n - 1])) out.push_back(name.substr(0, n - 1) + otherSideLetter(name[n - 1]));
    return out;
}

std::string describe(const glm::vec3& v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%.4g, %.4g, %.4g)", v.x, v.y, v.z);
    return buf;
}

// ---- frame conventions ----

// M G M for M = diag(-1, 1, 1): the reflection of a rotation across the YZ plane.
glm::quat reflected(const glm::quat& q) { return glm::quat(q.w, q.x, -q.y, -q.z); }
glm::vec3 reflected(const glm::vec3& v) { return glm::vec3(-v.x, v.y, v.z); }

// The candidate frame corrections C: identity and 180 degrees about local X, Y, Z.
const std::array<glm::quat, 4> kCorrections = {glm::quat(1, 0, 0, 0), glm::quat(0, 1, 0, 0), glm::quat(0, 0, 1, 0),
                                               glm::quat(0, 0, 0, 1)};

float tolerance(const glm::vec3& a, const glm::vec3& b) { return 0.01f * std::max(glm::length(a), glm::length(b)) + 0.05f; }

float rotationDistance(const glm::quat& a, const glm::quat& b) { return 1.0f - std::abs(glm::dot(a, b)); }

class Mirrorer {
public:
    explicit Mirrorer(const Motion& motion)
        : motion_(motion), skeleton_(motion.skeleton()), partner_(mirrorPartners(skeleton_)) {
        const int J = skeleton_.jointCount();
        children_.resize(J);
        for (int j = 1; j < J; ++j) children_[skeleton_.parent(j)].push_back(j);
        chooseCorrections();
    }

    Motion run() const {
        Motion out(skeleton_, motion_.frameCount(), motion_.fps());
        const int J = skeleton_.jointCount();
        std::vector<glm::quat> global(J);
        std::vector<glm::vec3> position(J);
        for (int t = 0; t < motion_.frameCount(); ++t) {
            const GlobalPose in = forwardKinematics(motion_, t);
            position[0] = reflected(in.positions[partner_[0]]);
            out.rootPosition(t) = position[0];
            for (int j = 0; j < J; ++j) {
                if (j > 0) position[j] = position[skeleton_.parent(j)] + global[skeleton_.parent(j)] * skeleton_.joint(j).offset;
                global[j] = aligned(j, reflected(in.orientations[partner_[j]]) * correction_[j], position[j], in.positions);
                const int p = skeleton_.parent(j);
                out.localRotation(t, j) = glm::normalize(p < 0 ? global[j] : glm::inverse(global[p]) * global[j]);
            }
        }
        return out;
    }

private:
    // Turns a mirrored orientation by the small rotation that puts its children exactly on the mirrored
    // positions of their partners (absorbing tiny asymmetries of the offsets): the longest child bone is
    // aligned exactly, then the twist about it from the child most perpendicular to it.
    glm::quat aligned(int j, const glm::quat& g, const glm::vec3& at, const std::vector<glm::vec3>& source) const {
        int primary = -1, secondary = -1;
        float longest = 1e-4f;
        for (int k : children_[j]) {
            const float l = glm::length(skeleton_.joint(k).offset);
            if (l > longest) longest = l, primary = k;
        }
        if (primary < 0) return g;
        auto target = [&](int k) { return reflected(source[partner_[k]]) - at; };
        const glm::vec3 v1 = target(primary);
        if (glm::length(v1) < 1e-6f) return g;
        const glm::quat turn = quatBetween(g * skeleton_.joint(primary).offset, v1);
        const glm::vec3 axis = glm::normalize(v1);
        float best = 0.05f;   // sine of the angle to the primary bone; below this the twist is ill-defined
        for (int k : children_[j]) {
            const glm::vec3 u = turn * (g * skeleton_.joint(k).offset);
            const float l = glm::length(u);
            if (k == primary || l < 1e-4f) continue;
            const float s = glm::length(glm::cross(u / l, axis));
            if (s > best) best = s, secondary = k;
        }
        if (secondary < 0) return glm::normalize(turn * g);
        const glm::vec3 u = turn * (g * skeleton_.joint(secondary).offset), v = target(secondary);
        const glm::vec3 a = u - glm::dot(u, axis) * axis, b = v - glm::dot(v, axis) * axis;
        const float angle = std::atan2(glm::dot(axis, glm::cross(a, b)), glm::dot(a, b));
        return glm::normalize(glm::angleAxis(angle, axis) * turn * g);
    }

    // Which corrections map every child offset (and End Site) of joint j onto its partner's mirrored one.
    std::vector<glm::quat> fittingCorrections(int j) const {
        std::vector<glm::quat> fits;
        const int p = partner_[j];
        std::string worst;
        float worstExcess = std::numeric_limits<float>::max();
        for (const glm::quat& c : kCorrections) {
            float excess = 0.0f;
            std::string detail;
            auto check = [&](const glm::vec3& mine, const glm::vec3& theirs, const std::string& what) {
                const float e = glm::length(c * mine - reflected(theirs)) - tolerance(mine, theirs);
                if (e > excess) excess = e, detail = what + " " + describe(mine) + " vs " + describe(theirs);
            };
            for (int k : children_[j])
                check(skeleton_.joint(k).offset, skeleton_.joint(partner_[k]).offset,
                      "offsets of '" + skeleton_.joint(k).name + "' and '" + skeleton_.joint(partner_[k]).name + "'");
            const Joint &a = skeleton_.joint(j), &b = skeleton_.joint(p);
            if (a.endSite && b.endSite) check(*a.endSite, *b.endSite, "End Sites of '" + a.name + "' and '" + b.name + "'");
            if (excess <= 0.0f) fits.push_back(c);
            else if (excess < worstExcess) worstExcess = excess, worst = detail;
        }
        if (fits.empty())
            throw Error("mirror: the skeleton is not left/right symmetric under joint '" + skeleton_.joint(j).name +
                        "': the " + worst + " are not mirror images in any frame convention");
        return fits;
    }

    void chooseCorrections() {
        const int J = skeleton_.jointCount();
        correction_.assign(J, glm::quat(1, 0, 0, 0));
        for (int j = 0; j < J; ++j) {
            const int p = partner_[j];
            const std::vector<glm::quat> fits = fittingCorrections(j);
            if (p < j) {
                correction_[j] = correction_[p];
                continue;
            }
            const int parent = skeleton_.parent(j);
            const glm::quat parentCorrection = parent < 0 ? glm::quat(1, 0, 0, 0) : correction_[parent];
            // Prefer the parent's convention, then the listed order, unless the motion says otherwise.
            std::vector<glm::quat> order;
            for (const glm::quat& c : fits)
                if (rotationDistance(c, parentCorrection) < 1e-6f) order.push_back(c);
            for (const glm::quat& c : fits)
                if (rotationDistance(c, parentCorrection) >= 1e-6f) order.push_back(c);
            float bestCost = std::numeric_limits<float>::max();
            for (const glm::quat& c : order) {
                const float cost = mismatch(j, c, parentCorrection);
                if (cost < bestCost - 1e-6f * (1.0f + bestCost)) bestCost = cost, correction_[j] = c;
            }
        }
    }

    // How far the mirrored local rotations of j and its partner would be from their own local
    // rotations, summed over the frames, with correction c on j and parentCorrection on its parent.
    float mismatch(int j, const glm::quat& c, const glm::quat& parentCorrection) const {
        const int p = partner_[j];
        const glm::quat pcInverse = glm::inverse(parentCorrection);
        float cost = 0.0f;
        for (int t = 0; t < motion_.frameCount(); ++t) {
            cost += rotationDistance(pcInverse * reflected(motion_.localRotation(t, p)) * c, motion_.localRotation(t, j));
            if (p != j) cost += rotationDistance(pcInverse * reflected(motion_.localRotation(t, j)) * c, motion_.localRotation(t, p));
        }
        return cost;
    }

    const Motion& motion_;
    const Skeleton& skeleton_;
    std::vector<int> partner_;
    std::vector<std::vector<int>> children_;
    std::vector<glm::quat> correction_;   // [J] C_j
};

}  // namespace

std::vector<int> mirrorPartners(const Skeleton& skeleton) {
    const int J = skeleton.jointCount();
    std::unordered_map<std::string, int> byName;
    for (int j = 0; j < J; ++j) byName.emplace(lower(skeleton.joint(j).name), j);
    std::vector<int> partner(J);
    for (int j = 0; j < J; ++j) {
        partner[j] = j;
        for (const std::string& candidate : partnerCandidates(skeleton.joint(j).name)) {
            const auto it = byName.find(lower(candidate));
            if (it != byName.end() && it->second != j) {
                partner[j] = it->second;
                break;
            }
        }
    }
    for (int j = 0; j < J; ++j) {
        const Joint& a = skeleton.joint(j);
        const Joint& b = skeleton.joint(partner[j]);
        if (partner[partner[j]] != j)
            throw Error("mirror: joint '" + a.name + "' pairs with '" + b.name + "', but '" + b.name + "' pairs with '" +
                        skeleton.joint(partner[partner[j]]).name + "'");
        const int pa = a.parent, pb = b.parent;
        if ((pa < 0) != (pb < 0) || (pa >= 0 && partner[pa] != pb))
            throw Error("mirror: the skeleton is not left/right symmetric: '" + a.name + "' and its partner '" + b.name +
                        "' hang from '" + (pa < 0 ? std::string("(world)") : skeleton.joint(pa).name) + "' and '" +
                        (pb < 0 ? std::string("(world)") : skeleton.joint(pb).name) + "', which are not partners");
    }
    return partner;
}

Motion mirror(const Motion& motion) { return Mirrorer(motion).run(); }

}  // namespace momask::motion
