#include "engine/character/SkinnedMesh.h"

#include <cmath>

#include "engine/util/Error.h"

namespace momask::character {
namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

Error fieldError(const std::string& field, size_t index, const std::string& what) {
    return Error("SkinnedMesh." + field + "[" + std::to_string(index) + "]: " + what);
}

void requireSize(const std::string& field, size_t actual, size_t expected, const std::string& of) {
    if (actual != expected)
        throw Error("SkinnedMesh." + field + ": has " + std::to_string(actual) + " entries, expected " +
                    std::to_string(expected) + " (" + of + ")");
}

}  // namespace

int SkinnedMesh::findJoint(const std::string& name) const {
    for (size_t j = 0; j < jointNames.size(); ++j)
        if (jointNames[j] == name) return static_cast<int>(j);
    return -1;
}

void SkinnedMesh::validate() const {
    const size_t J = jointNames.size(), V = positions.size();
    if (J == 0) throw Error("SkinnedMesh.jointNames: no joints");
    if (J > 65535) throw Error("SkinnedMesh.jointNames: " + std::to_string(J) + " joints, at most 65535");
    requireSize("jointParents", jointParents.size(), J, "one per joint");
    requireSize("restLocal", restLocal.size(), J, "one per joint");
    requireSize("inverseBind", inverseBind.size(), J, "one per joint");
    for (size_t j = 0; j < J; ++j) {
        if (jointNames[j].empty()) throw fieldError("jointNames", j, "empty name");
        const int p = jointParents[j];
        if (p < -1 || p >= static_cast<int>(j))
            throw fieldError("jointParents", j, "parent " + std::to_string(p) + " is not -1 or an earlier joint (parents first)");
        if (!finite(restLocal[j])) throw fieldError("restLocal", j, "not finite");
        if (!finite(inverseBind[j])) throw fieldError("inverseBind", j, "not finite");
    }
    if (V == 0) throw Error("SkinnedMesh.positions: no vertices");
    requireSize("normals", normals.size(), V, "one per vertex");
    if (!colors.empty()) requireSize("colors", colors.size(), V, "one per vertex or none");
    requireSize("joints", joints.size(), V, "one per vertex");
    requireSize("weights", weights.size(), V, "one per vertex");
    for (size_t v = 0; v < V; ++v) {
        if (!finite(positions[v])) throw fieldError("positions", v, "not finite");
        const float n = glm::length(normals[v]);
        if (!std::isfinite(n) || std::fabs(n - 1.0f) > 1e-3f) throw fieldError("normals", v, "not unit length");
        if (!colors.empty() && !finite(colors[v])) throw fieldError("colors", v, "not finite");
        float sum = 0.0f;
        for (int k = 0; k < 4; ++k) {
            const float w = weights[v][k];
            if (!std::isfinite(w) || w < 0.0f) throw fieldError("weights", v, "negative or not finite");
            if (w > 0.0f && joints[v][k] >= J)
                throw fieldError("joints", v, "joint index " + std::to_string(joints[v][k]) + " out of range (" +
                                                  std::to_string(J) + " joints)");
            sum += w;
        }
        if (std::fabs(sum - 1.0f) > 1e-3f) throw fieldError("weights", v, "sum " + std::to_string(sum) + ", expected 1");
    }
    if (indices.empty() || indices.size() % 3 != 0)
        throw Error("SkinnedMesh.indices: " + std::to_string(indices.size()) + " entries, expected a positive multiple of 3");
    for (size_t i = 0; i < indices.size(); ++i)
        if (indices[i] >= V)
            throw fieldError("indices", i, "vertex " + std::to_string(indices[i]) + " out of range (" + std::to_string(V) + " vertices)");
}

std::vector<glm::mat4> restWorld(const SkinnedMesh& mesh) {
    std::vector<glm::mat4> world(mesh.restLocal.size());
    for (size_t j = 0; j < world.size(); ++j) {
        const int p = mesh.jointParents.at(j);
        world[j] = p < 0 ? mesh.restLocal[j] : world.at(p) * mesh.restLocal[j];
    }
    return world;
}

std::vector<glm::mat4> skinningMatrices(const SkinnedMesh& mesh, const std::vector<glm::mat4>& jointWorld) {
    if (jointWorld.size() != mesh.inverseBind.size())
        throw Error("skinningMatrices: " + std::to_string(jointWorld.size()) + " joint transforms for " +
                    std::to_string(mesh.inverseBind.size()) + " joints");
    std::vector<glm::mat4> s(jointWorld.size());
    for (size_t j = 0; j < s.size(); ++j) s[j] = jointWorld[j] * mesh.inverseBind[j];
    return s;
}

std::vector<glm::vec3> skinPositions(const SkinnedMesh& mesh, const std::vector<glm::mat4>& jointWorld) {
    const std::vector<glm::mat4> s = skinningMatrices(mesh, jointWorld);
    std::vector<glm::vec3> out(mesh.positions.size());
    for (size_t v = 0; v < out.size(); ++v) {
        const glm::vec4 p(mesh.positions[v], 1.0f);
        glm::vec4 acc(0.0f);
        for (int k = 0; k < 4; ++k)
            if (mesh.weights[v][k] > 0.0f) acc += mesh.weights[v][k] * (s.at(mesh.joints[v][k]) * p);
        out[v] = glm::vec3(acc);
    }
    return out;
}

}  // namespace momask::character
