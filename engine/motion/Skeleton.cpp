#include "engine/motion/Skeleton.h"

#include <unordered_set>

#include "engine/util/Error.h"

namespace momask::motion {

Skeleton::Skeleton(std::vector<Joint> joints) : joints_(std::move(joints)) {
    std::unordered_set<std::string> names;
    for (int i = 0; i < jointCount(); ++i) {
        const Joint& j = joints_[i];
        if (i == 0 && j.parent != -1) throw Error("skeleton: the first joint '" + j.name + "' must be the root");
        if (i > 0 && (j.parent < 0 || j.parent >= i))
            throw Error("skeleton: joint '" + j.name + "' must come after its parent");
        if (!names.insert(j.name).second) throw Error("skeleton: joint name '" + j.name + "' appears twice");
    }
}

std::vector<int> Skeleton::children(int index) const {
    std::vector<int> out;
    for (int i = 0; i < jointCount(); ++i)
        if (joints_[i].parent == index) out.push_back(i);
    return out;
}

int Skeleton::find(const std::string& name) const {
    for (int i = 0; i < jointCount(); ++i)
        if (joints_[i].name == name) return i;
    return -1;
}

int Skeleton::require(const std::string& name) const {
    const int i = find(name);
    if (i < 0) throw Error("skeleton has no joint named '" + name + "'");
    return i;
}

bool Skeleton::sameAs(const Skeleton& other, float tolerance) const {
    if (jointCount() != other.jointCount()) return false;
    for (int i = 0; i < jointCount(); ++i) {
        const Joint &a = joints_[i], &b = other.joints_[i];
        if (a.name != b.name || a.parent != b.parent) return false;
        if (glm::length(a.offset - b.offset) > tolerance) return false;
    }
    return true;
}

}  // namespace momask::motion
