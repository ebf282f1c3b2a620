#include "engine/character/BodyRoles.h"

#include <algorithm>
#include <cctype>
#include <map>

namespace momask::character {
namespace {

using R = BodyRole;
constexpr int idx(BodyRole r) { return static_cast<int>(r); }

enum class Side { None, Left, Right };

// Lower-case words of a joint name: split at separators, lower->upper and letter<->digit changes;
// anything up to a ':' (a namespace such as "mixamorig:") is dropped.
std::vector<std::string> words(std::string name) {
    if (const size_t colon = name.rfind(':'); colon != std::string::npos) name = name.substr(colon + 1);
    std::vector<std::string> out;
    std::string cur;
    auto flush = [&] {
        if (!cur.empty()) out.push_back(cur);
        cur.clear();
    };
    for (size_t i = 0; i < name.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(name[i]);
        if (!std::isalnum(c)) {
            flush();
            continue;
        }
        if (!cur.empty()) {
            const unsigned char p = static_cast<unsigned char>(name[i - 1]);
            const bool caseChange = std::islower(p) && std::isupper(c);
            const bool digitChange = (std::isdigit(p) != 0) != (std::isdigit(c) != 0);
            if (caseChange || digitChange) flush();
        }
        cur.push_back(static_cast<char>(std::tolower(c)));
    }
    flush();
    return out;
}

struct NamePart {
    Side side = Side::None;
    std::string part;   // the words without side markers, digits or filler, joined
};

NamePart parseName(const std::string& name) {
    static const char* filler[] = {"b", "j", "bip", "bip01", "joint", "def", "bone", "c", "skeleton", "jnt", "mch"};
    NamePart p;
    for (const std::string& w : words(name)) {
        if (w == "l" || w == "left") p.side = Side::Left;
        else if (w == "r" || w == "right") p.side = Side::Right;
        else if (std::isdigit(static_cast<unsigned char>(w[0]))) continue;
        else if (std::find(std::begin(filler), std::end(filler), w) == std::end(filler)) p.part += w;
    }
    return p;
}

// Body part (without side) of a name part, or "" when unknown.
std::string canonicalPart(const NamePart& n) {
    static const std::map<std::string, std::string> synonyms = {
        {"hips", "hips"}, {"pelvis", "hips"}, {"spine", "spine"}, {"abdomen", "spine"}, {"chest", "chest"},
        {"upperchest", "chest"}, {"neck", "neck"}, {"head", "head"}, {"shoulder", "shoulder"}, {"clavicle", "shoulder"},
        {"collar", "shoulder"}, {"upperarm", "upperarm"}, {"arm", "upperarm"}, {"uparm", "upperarm"},
        {"lowerarm", "lowerarm"}, {"forearm", "lowerarm"}, {"elbow", "lowerarm"}, {"hand", "hand"}, {"wrist", "hand"},
        {"upperleg", "upperleg"}, {"upleg", "upperleg"}, {"thigh", "upperleg"}, {"lowerleg", "lowerleg"},
        {"leg", "lowerleg"}, {"knee", "lowerleg"}, {"calf", "lowerleg"}, {"shin", "lowerleg"}, {"foot", "foot"},
        {"ankle", "foot"}, {"toes", "toes"}, {"toe", "toes"}, {"toebase", "toes"}, {"ball", "toes"}};
    if (n.part == "hip") return n.side == Side::None ? "hips" : "upperleg";   // CMU: LeftHip is the thigh
    const auto it = synonyms.find(n.part);
    return it == synonyms.end() ? "" : it->second;
}

BodyRoleMap emptyRoles() {
    BodyRoleMap m;
    m.fill(-1);
    return m;
}

bool hasKeyRoles(const BodyRoleMap& m) {
    for (R r : {R::Hips, R::UpperLegL, R::UpperLegR, R::UpperArmL, R::UpperArmR, R::Head})
        if (m[idx(r)] < 0) return false;
    return true;
}

// Roles from names; a role named twice (e.g. two "leg" joints on one side) is left out, except
// the spine: the first "spine" joint is the spine and, without a "chest", the last one the chest.
BodyRoleMap rolesFromNames(const std::vector<std::string>& names) {
    static const std::map<std::string, std::array<R, 3>> roleOf = {   // part -> role for none, left, right
        {"hips", {R::Hips, R::Hips, R::Hips}}, {"spine", {R::Spine, R::Spine, R::Spine}},
        {"chest", {R::Chest, R::Chest, R::Chest}}, {"neck", {R::Neck, R::Neck, R::Neck}}, {"head", {R::Head, R::Head, R::Head}},
        {"shoulder", {R::Hips, R::ShoulderL, R::ShoulderR}}, {"upperarm", {R::Hips, R::UpperArmL, R::UpperArmR}},
        {"lowerarm", {R::Hips, R::LowerArmL, R::LowerArmR}}, {"hand", {R::Hips, R::HandL, R::HandR}},
        {"upperleg", {R::Hips, R::UpperLegL, R::UpperLegR}}, {"lowerleg", {R::Hips, R::LowerLegL, R::LowerLegR}},
        {"foot", {R::Hips, R::FootL, R::FootR}}, {"toes", {R::Hips, R::ToesL, R::ToesR}}};
    BodyRoleMap m = emptyRoles();
    std::array<int, kBodyRoleCount> count{};
    std::vector<int> spines;
    for (int j = 0; j < static_cast<int>(names.size()); ++j) {
        const NamePart n = parseName(names[j]);
        const std::string part = canonicalPart(n);
        if (part.empty()) continue;
        const bool sided = part != "hips" && part != "spine" && part != "chest" && part != "neck" && part != "head";
        if (sided && n.side == Side::None) continue;
        if (part == "spine") {
            spines.push_back(j);
            continue;
        }
        const R role = roleOf.at(part)[n.side == Side::Left ? 1 : n.side == Side::Right ? 2 : 0];
        if (count[idx(role)]++ == 0) m[idx(role)] = j;
    }
    for (int r = 0; r < kBodyRoleCount; ++r)
        if (count[r] > 1) m[r] = -1;
    if (!spines.empty()) m[idx(R::Spine)] = spines.front();
    if (m[idx(R::Chest)] < 0 && spines.size() > 1) m[idx(R::Chest)] = spines.back();
    return m;
}

class Structure {
public:
    Structure(const std::vector<int>& parents, const std::vector<glm::vec3>& positions) : p_(positions) {
        const int n = static_cast<int>(parents.size());
        children_.resize(n);
        for (int j = 0; j < n; ++j)
            if (parents[j] >= 0) children_[parents[j]].push_back(j);
        size_.assign(n, 1);
        lo_ = hi_ = positions;
        for (int j = n - 1; j >= 0; --j) {   // parents first, so children are visited before parents here
            if (parents[j] < 0) continue;
            size_[parents[j]] += size_[j];
            lo_[parents[j]] = glm::min(lo_[parents[j]], lo_[j]);
            hi_[parents[j]] = glm::max(hi_[parents[j]], hi_[j]);
        }
    }

    BodyRoleMap roles() const {
        BodyRoleMap m = emptyRoles();
        const int hips = firstBranch(0, 3);
        if (hips < 0) return m;
        m[idx(R::Hips)] = hips;
        std::vector<int> kids = children_[hips];
        if (kids.size() < 3) return m;
        std::sort(kids.begin(), kids.end(), [&](int a, int b) { return lo_[a].y < lo_[b].y; });   // legs reach lowest
        int legL = kids[0], legR = kids[1];
        if (centreX(legL) < centreX(legR)) std::swap(legL, legR);
        const int spine = *std::max_element(kids.begin() + 2, kids.end(), [&](int a, int b) { return hi_[a].y < hi_[b].y; });
        assignChain(m, chain(legL, 5, true), {R::UpperLegL, R::LowerLegL, R::FootL, R::ToesL});
        assignChain(m, chain(legR, 5, true), {R::UpperLegR, R::LowerLegR, R::FootR, R::ToesR});

        const int chest = firstBranch(spine, 3);
        if (chest < 0) return m;
        m[idx(R::Chest)] = chest;
        if (spine != chest) m[idx(R::Spine)] = spine;
        std::vector<int> top = children_[chest];
        const int neck = *std::max_element(top.begin(), top.end(), [&](int a, int b) { return hi_[a].y < hi_[b].y; });
        top.erase(std::find(top.begin(), top.end(), neck));
        std::sort(top.begin(), top.end(), [&](int a, int b) { return centreX(a) > centreX(b); });
        const std::vector<int> neckChain = chain(neck, 2);
        m[idx(R::Head)] = neckChain.back();
        if (neckChain.size() > 1) m[idx(R::Neck)] = neckChain.front();
        for (int side = 0; side < 2; ++side) {
            const int arm = side == 0 ? top.front() : top.back();
            std::vector<int> c = chain(arm, 4);
            const std::vector<R> four = side == 0 ? std::vector<R>{R::ShoulderL, R::UpperArmL, R::LowerArmL, R::HandL}
                                                  : std::vector<R>{R::ShoulderR, R::UpperArmR, R::LowerArmR, R::HandR};
            assignChain(m, c, c.size() >= 4 ? four : std::vector<R>(four.begin() + 1, four.end()));
        }
        return m;
    }

private:
    float centreX(int j) const { return 0.5f * (lo_[j].x + hi_[j].x); }

    // The first joint at or below `from` (following the largest subtree) with >= n children.
    int firstBranch(int from, size_t n) const {
        for (int j = from; j >= 0;) {
            if (children_[j].size() >= n) return j;
            if (children_[j].empty()) return -1;
            j = largestChild(j);
        }
        return -1;
    }
    int largestChild(int j) const {
        return *std::max_element(children_[j].begin(), children_[j].end(), [&](int a, int b) { return size_[a] < size_[b]; });
    }
    // Up to n joints from `from` down the largest subtrees; with skipShortFirst, a short first bone
    // (a CMU-style hip joint, less than a third of the next bone) is skipped when the chain is long enough.
    std::vector<int> chain(int from, size_t n, bool skipShortFirst = false) const {
        std::vector<int> c;
        for (int j = from; c.size() < n;) {
            c.push_back(j);
            if (children_[j].empty()) break;
            j = largestChild(j);
        }
        if (skipShortFirst && c.size() >= 4) {
            const float first = glm::length(p_[c[1]] - p_[c[0]]), second = glm::length(p_[c[2]] - p_[c[1]]);
            if (first < second / 3.0f) c.erase(c.begin());
        }
        if (c.size() > 4) c.resize(4);
        return c;
    }
    static void assignChain(BodyRoleMap& m, const std::vector<int>& chainJoints, const std::vector<R>& roles) {
        for (size_t i = 0; i < chainJoints.size() && i < roles.size(); ++i) m[idx(roles[i])] = chainJoints[i];
    }

    const std::vector<glm::vec3>& p_;
    std::vector<std::vector<int>> children_;
    std::vector<int> size_;
    std::vector<glm::vec3> lo_, hi_;   // subtree bounds
};

}  // namespace

const char* bodyRoleName(BodyRole role) {
    static const char* names[kBodyRoleCount] = {"hips", "spine", "chest", "neck", "head",
                                                "left shoulder", "left upper arm", "left forearm", "left hand",
                                                "right shoulder", "right upper arm", "right forearm", "right hand",
                                                "left thigh", "left shin", "left foot", "left toes",
                                                "right thigh", "right shin", "right foot", "right toes"};
    return names[idx(role)];
}

BodyRoleGuess guessBodyRoles(const std::vector<std::string>& names, const std::vector<int>& parents,
                             const std::vector<glm::vec3>& restPositions) {
    BodyRoleGuess g;
    g.roles = rolesFromNames(names);
    g.fromNames = hasKeyRoles(g.roles);
    if (!g.fromNames && !parents.empty()) g.roles = Structure(parents, restPositions).roles();
    return g;
}

std::vector<int> mapJointsByRole(const BodyRoleMap& target, int targetJoints, const BodyRoleMap& source) {
    std::vector<int> sourceOf(static_cast<size_t>(targetJoints), -1);
    for (int r = 0; r < kBodyRoleCount; ++r)
        if (target[r] >= 0 && target[r] < targetJoints && source[r] >= 0) sourceOf[target[r]] = source[r];
    return sourceOf;
}

}  // namespace momask::character
