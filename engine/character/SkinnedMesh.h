#pragma once
// A skinned triangle mesh and its joint hierarchy: what the renderer draws and what glTF files carry.
// Units: centimetres, Y up; for our characters the body faces +Z and its left is +X.
// Linear-blend skinning: a vertex's posed position is sum_k weights[v][k] * S[joints[v][k]] * positions[v],
// S[j] = jointWorld[j] * inverseBind[j], where jointWorld[j] is the joint's posed world transform
// (restLocal composed parents-first gives the rest pose, and the rest pose reproduces `positions`
// when it is the bind pose).
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/type_precision.hpp>

namespace momask::character {

struct SkinnedMesh {
    std::vector<std::string> jointNames;      // [J]
    std::vector<int> jointParents;            // [J], parents first (parent < own index), -1 for a root
    std::vector<glm::mat4> restLocal;         // [J] joint's local rest transform (relative to parent; root: world), cm
    std::vector<glm::mat4> inverseBind;       // [J] inverse of the joint's world transform at bind time, cm
    std::vector<glm::vec3> positions;         // [V] bind-pose vertex positions, world cm, Y up
    std::vector<glm::vec3> normals;           // [V] unit
    std::vector<glm::vec3> colors;            // [V] linear RGB in [0,1] (body-part shading), may be empty
    std::vector<glm::u16vec4> joints;         // [V] up to 4 joint indices into jointNames
    std::vector<glm::vec4> weights;           // [V] matching weights, >= 0, sum 1
    std::vector<uint32_t> indices;            // [3 * triangles], counter-clockwise = front

    int jointCount() const { return static_cast<int>(jointNames.size()); }
    int vertexCount() const { return static_cast<int>(positions.size()); }
    int triangleCount() const { return static_cast<int>(indices.size() / 3); }
    // -1 if absent.
    int findJoint(const std::string& name) const;

    // Throws momask::Error naming the field: sizes, parents-first order, finite values, unit normals,
    // joint and vertex index ranges, weights >= 0 summing to 1 within 1e-3.
    void validate() const;
};

// [J] world transforms of the rest pose: restLocal composed parents-first (cm).
std::vector<glm::mat4> restWorld(const SkinnedMesh& mesh);
// [J] skinning matrices S[j] = jointWorld[j] * inverseBind[j]; jointWorld must have J entries.
std::vector<glm::mat4> skinningMatrices(const SkinnedMesh& mesh, const std::vector<glm::mat4>& jointWorld);
// [V] positions skinned with the given joint world transforms (linear-blend skinning, cm).
std::vector<glm::vec3> skinPositions(const SkinnedMesh& mesh, const std::vector<glm::mat4>& jointWorld);

}  // namespace momask::character
