#pragma once
// A joint hierarchy: names, parents, rest offsets. Joints are stored parents-first
// (parent index < own index; the root is joint 0 with parent -1). Lengths are in the
// source file's units (centimetres for the Bandai Namco data and for our models).
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace momask::motion {

struct Joint {
    std::string name;
    int parent = -1;                      // index into Skeleton::joints, -1 for the root
    glm::vec3 offset{0.0f};               // translation from the parent in the parent's frame
    std::optional<glm::vec3> endSite;     // BVH "End Site" offset, if the file had one
    std::string rotationOrder = "ZXY";    // Euler order used when this joint is written to BVH
};

class Skeleton {
public:
    Skeleton() = default;
    explicit Skeleton(std::vector<Joint> joints);   // validates parents-first order and unique names

    int jointCount() const { return static_cast<int>(joints_.size()); }
    const Joint& joint(int index) const { return joints_.at(index); }
    const std::vector<Joint>& joints() const { return joints_; }
    int parent(int index) const { return joints_[index].parent; }
    std::vector<int> children(int index) const;
    // -1 if absent.
    int find(const std::string& name) const;
    // Like find, but throws momask::Error naming the missing joint.
    int require(const std::string& name) const;

    void setOffset(int index, const glm::vec3& offset) { joints_.at(index).offset = offset; }
    void setRotationOrder(int index, const std::string& order) { joints_.at(index).rotationOrder = order; }

    // Same names, parents and offsets (within `tolerance`, units of the offsets).
    bool sameAs(const Skeleton& other, float tolerance = 1e-4f) const;

private:
    std::vector<Joint> joints_;
};

}  // namespace momask::motion
