#include "engine/character/GltfReader.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <new>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include "engine/util/AtomicFile.h"
#include "engine/util/CheckedSize.h"
#include "engine/util/Error.h"

namespace momask::character {
namespace {

// Thrown inside the reader; readGltf prefixes the file name.
Error bad(const std::string& what) { return Error(what); }

bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) { return true; }

// An accessor's elements as doubles: [count * width], normalised integers mapped to [0, 1] / [-1, 1].
struct AccessorData {
    size_t count = 0;
    int width = 0;
    std::vector<double> values;
    double at(size_t i, int c) const { return values[i * width + c]; }
};

double readComponent(const unsigned char* p, int componentType, bool normalized) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: { int8_t v; std::memcpy(&v, p, 1); return normalized ? std::max(v / 127.0, -1.0) : v; }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: { uint8_t v; std::memcpy(&v, p, 1); return normalized ? v / 255.0 : v; }
    case TINYGLTF_COMPONENT_TYPE_SHORT: { int16_t v; std::memcpy(&v, p, 2); return normalized ? std::max(v / 32767.0, -1.0) : v; }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t v; std::memcpy(&v, p, 2); return normalized ? v / 65535.0 : v; }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t v; std::memcpy(&v, p, 4); return v; }
    case TINYGLTF_COMPONENT_TYPE_FLOAT: { float v; std::memcpy(&v, p, 4); return v; }
    default: return 0.0;
    }
}

int componentSize(int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
    }
}

int typeWidth(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
    }
}

// The bytes of buffer view `index` that hold `count` elements of `elementSize` bytes at `offset`, `stride` apart.
// Every sum and product is checked: an offset near 2^64 must not wrap round into a small, "valid" size.
const unsigned char* viewBytes(const tinygltf::Model& model, int index, size_t offset, size_t count, size_t elementSize,
                               size_t stride, const std::string& what) {
    if (index < 0 || index >= static_cast<int>(model.bufferViews.size())) throw bad(what + ": bufferView " + std::to_string(index) + " does not exist");
    const tinygltf::BufferView& view = model.bufferViews[index];
    if (view.buffer < 0 || view.buffer >= static_cast<int>(model.buffers.size())) throw bad(what + ": buffer " + std::to_string(view.buffer) + " does not exist");
    const std::vector<unsigned char>& data = model.buffers[view.buffer].data;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
        throw bad(what + ": bufferView " + std::to_string(index) + " (byteOffset " + std::to_string(view.byteOffset) + ", byteLength " +
                  std::to_string(view.byteLength) + ") lies outside its buffer (" + std::to_string(data.size()) + " bytes)");
    if (count > 0) {
        const std::optional<uint64_t> need = checkedAdd(checkedAdd(offset, checkedMul(stride, count - 1)), elementSize);
        if (!need || *need > view.byteLength)
            throw bad(what + ": " + std::to_string(count) + " elements of " + std::to_string(elementSize) + " bytes, " + std::to_string(stride) +
                      " apart from byteOffset " + std::to_string(offset) + ", need " + (need ? std::to_string(*need) : "more than 2^64") +
                      " bytes of bufferView " + std::to_string(index) + ", which has " + std::to_string(view.byteLength));
    }
    return data.data() + view.byteOffset + offset;
}

// An accessor without a bufferView is zeros (then its sparse values): no bytes of the file back its
// count, so it is capped instead (2^24 components, 128 MB as doubles; 1,048,576 MAT4).
constexpr size_t kMaxZeroFilledComponents = size_t{1} << 24;

// The bytes of accessor `a`'s elements and the distance between them, checked against its bufferView
// before anything is allocated; {nullptr, 0} for a zero-filled accessor (no bufferView).
std::pair<const unsigned char*, size_t> denseBytes(const tinygltf::Model& model, const tinygltf::Accessor& a, size_t elementSize, int width,
                                                   const std::string& name) {
    if (a.bufferView < 0) {
        if (!fitsIn(a.count, static_cast<uint64_t>(width), kMaxZeroFilledComponents))
            throw bad(name + ": count " + std::to_string(a.count) + " without a bufferView (zeros): at most " +
                      std::to_string(kMaxZeroFilledComponents / width) + " such elements are read");
        return {nullptr, 0};
    }
    if (a.bufferView >= static_cast<int>(model.bufferViews.size()))
        throw bad(name + ": bufferView " + std::to_string(a.bufferView) + " does not exist");
    const tinygltf::BufferView& view = model.bufferViews[a.bufferView];
    const size_t stride = view.byteStride > 0 ? view.byteStride : elementSize;
    if (stride < elementSize) throw bad(name + ": byteStride " + std::to_string(stride) + " is smaller than an element");
    return {viewBytes(model, a.bufferView, a.byteOffset, a.count, elementSize, stride, name), stride};
}

AccessorData readAccessor(const tinygltf::Model& model, int index, const std::string& what) {
    if (index < 0 || index >= static_cast<int>(model.accessors.size()))
        throw bad(what + ": accessor " + std::to_string(index) + " does not exist");
    const tinygltf::Accessor& a = model.accessors[index];
    const std::string name = what + " (accessor " + std::to_string(index) + ")";
    AccessorData out;
    out.count = a.count;
    out.width = typeWidth(a.type);
    const int size = componentSize(a.componentType);
    if (out.width == 0 || size == 0) throw bad(name + ": unsupported type or component type");
    const size_t elementSize = static_cast<size_t>(size) * out.width;
    // Every size is checked against the bytes behind it first: only then is anything allocated.
    const auto [p, stride] = denseBytes(model, a, elementSize, out.width, name);
    const bool sparse = a.sparse.isSparse && a.sparse.count > 0;
    const size_t n = sparse ? static_cast<size_t>(a.sparse.count) : 0;
    const int indexSize = componentSize(a.sparse.indices.componentType);
    const unsigned char *ip = nullptr, *vp = nullptr;
    if (sparse) {
        if (indexSize == 0 || a.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) throw bad(name + ": bad sparse index type");
        ip = viewBytes(model, a.sparse.indices.bufferView, static_cast<size_t>(std::max(a.sparse.indices.byteOffset, 0)), n, indexSize,
                       indexSize, name + " sparse indices");
        vp = viewBytes(model, a.sparse.values.bufferView, static_cast<size_t>(std::max(a.sparse.values.byteOffset, 0)), n, elementSize,
                       elementSize, name + " sparse values");
    }
    out.values.assign(a.count * out.width, 0.0);
    if (p)
        for (size_t i = 0; i < a.count; ++i)
            for (int c = 0; c < out.width; ++c) out.values[i * out.width + c] = readComponent(p + i * stride + c * size, a.componentType, a.normalized);
    for (size_t s = 0; s < n; ++s) {
        const size_t i = static_cast<size_t>(readComponent(ip + s * indexSize, a.sparse.indices.componentType, false));
        if (i >= a.count) throw bad(name + ": sparse index " + std::to_string(i) + " out of range");
        for (int c = 0; c < out.width; ++c) out.values[i * out.width + c] = readComponent(vp + s * elementSize + c * size, a.componentType, a.normalized);
    }
    for (double v : out.values)
        if (!std::isfinite(v)) throw bad(name + ": value not finite");
    return out;
}

AccessorData requireAttribute(const tinygltf::Model& model, const tinygltf::Primitive& primitive, const std::string& attribute,
                              const std::string& where, std::initializer_list<int> widths) {
    const auto it = primitive.attributes.find(attribute);
    if (it == primitive.attributes.end()) throw bad(where + ": missing attribute " + attribute);
    AccessorData data = readAccessor(model, it->second, where + " " + attribute);
    if (std::find(widths.begin(), widths.end(), data.width) == widths.end())
        throw bad(where + " " + attribute + ": unexpected accessor type (" + std::to_string(data.width) + " components)");
    return data;
}

glm::mat4 nodeLocal(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) {
        glm::mat4 m;
        for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = static_cast<float>(node.matrix[i]);
        return m;
    }
    glm::mat4 m(1.0f);
    if (node.translation.size() == 3)
        m = glm::translate(m, glm::vec3(node.translation[0], node.translation[1], node.translation[2]));
    if (node.rotation.size() == 4) {
        const glm::quat q(static_cast<float>(node.rotation[3]), static_cast<float>(node.rotation[0]),
                          static_cast<float>(node.rotation[1]), static_cast<float>(node.rotation[2]));
        const float len = glm::length(q);
        if (len > 1e-6f) m = m * glm::mat4_cast(q / len);
    }
    if (node.scale.size() == 3) m = glm::scale(m, glm::vec3(node.scale[0], node.scale[1], node.scale[2]));
    return m;
}

// Moves the translation column into other units (M' = S M S^-1 for a uniform length scale S).
glm::mat4 scaled(glm::mat4 m, float s) {
    m[3] = glm::vec4(glm::vec3(m[3]) * s, m[3][3]);
    return m;
}

// Each node's parent (-1 for a root); a node listed as the child of two nodes is an error.
std::vector<int> nodeParents(const tinygltf::Model& model) {
    const int nodeCount = static_cast<int>(model.nodes.size());
    std::vector<int> parent(nodeCount, -1);
    for (int n = 0; n < nodeCount; ++n)
        for (int c : model.nodes[n].children) {
            if (c < 0 || c >= nodeCount) throw bad("node " + std::to_string(n) + " has a child " + std::to_string(c) + " that does not exist");
            if (parent[c] >= 0) throw bad("node " + std::to_string(c) + " has two parents");
            parent[c] = n;
        }
    return parent;
}

// The nodes, every parent before its children; a cycle is an error. A loop, not a recursion: a parent
// chain of 25,000 nodes must not take 25,000 stack frames.
std::vector<int> parentsFirst(const std::vector<int>& parent) {
    const int nodeCount = static_cast<int>(parent.size());
    std::vector<int> order;
    order.reserve(nodeCount);
    std::vector<char> state(nodeCount, 0);   // 0 = to do, 1 = on the current path, 2 = in `order`
    std::vector<int> path;                   // from a node up to its first ancestor already in `order`
    for (int start = 0; start < nodeCount; ++start) {
        for (int n = start; n >= 0 && state[n] != 2; n = parent[n]) {
            if (state[n] == 1) throw bad("node " + std::to_string(n) + " is its own ancestor");
            state[n] = 1;
            path.push_back(n);
        }
        for (auto it = path.rbegin(); it != path.rend(); ++it) {
            state[*it] = 2;
            order.push_back(*it);
        }
        path.clear();
    }
    return order;
}

// Depth-first from each root in turn, a joint's children in skin order (new index -> skin index).
std::vector<int> depthFirst(const std::vector<int>& roots, const std::vector<std::vector<int>>& children) {
    std::vector<int> order;
    std::vector<int> stack(roots.rbegin(), roots.rend());
    while (!stack.empty()) {
        const int k = stack.back();
        stack.pop_back();
        order.push_back(k);
        stack.insert(stack.end(), children[k].rbegin(), children[k].rend());
    }
    return order;
}

// Unique names (a renderer and an animation look joints up by name): a name already taken by an
// earlier joint gets the suffix "_N", N from its joint index up, the first that no joint's name,
// in the file or given here, uses ("a_2", "a", "a" -> "a_2", "a", "a_3").
void makeNamesUnique(std::vector<std::string>& names) {
    std::unordered_set<std::string> used(names.begin(), names.end());   // every name in the file, and every one given
    std::unordered_set<std::string> claimed;                               // the names of the joints so far
    std::unordered_map<std::string, size_t> nextSuffix;                    // per repeated name: where to go on trying
    for (size_t j = 0; j < names.size(); ++j) {
        if (claimed.insert(names[j]).second) continue;
        size_t& n = nextSuffix[names[j]];
        n = std::max(n, j);
        std::string candidate;
        do candidate = names[j] + "_" + std::to_string(n++);
        while (!used.insert(candidate).second);
        names[j] = candidate;
        claimed.insert(candidate);
    }
}

// A skinned mesh of at most 2^24 vertices and 2^26 triangle corners. Primitives may share accessors,
// so the file's bytes do not bound their sum: it is added up from the accessors' counts before any
// vertex is read.
constexpr uint64_t kMaxVertices = uint64_t{1} << 24, kMaxCorners = uint64_t{1} << 26;

void checkMeshSize(const tinygltf::Model& model) {
    const auto countOf = [&](int accessor) -> uint64_t {
        return accessor >= 0 && accessor < static_cast<int>(model.accessors.size()) ? model.accessors[accessor].count : 0;
    };
    uint64_t vertices = 0, corners = 0;
    for (const tinygltf::Node& node : model.nodes) {
        if (node.skin != 0 || node.mesh < 0 || node.mesh >= static_cast<int>(model.meshes.size())) continue;
        for (const tinygltf::Primitive& prim : model.meshes[node.mesh].primitives) {
            if (prim.mode != -1 && prim.mode != TINYGLTF_MODE_TRIANGLES) continue;
            const auto position = prim.attributes.find("POSITION");
            const uint64_t count = position == prim.attributes.end() ? 0 : countOf(position->second);
            vertices += std::min(count, kMaxVertices + 1);   // each term bounded: the sums cannot wrap
            corners += std::min(prim.indices >= 0 ? countOf(prim.indices) : count, kMaxCorners + 1);
            if (vertices > kMaxVertices || corners > kMaxCorners)
                throw bad("the triangle primitives of the meshes using skin 0 hold more than " + std::to_string(kMaxVertices) + " vertices or " +
                          std::to_string(kMaxCorners) + " triangle corners, the most that are read");
        }
    }
}

SkinnedMesh convert(const tinygltf::Model& model, const GltfReadOptions& options) {
    if (model.skins.empty()) throw bad("no skin (not a skinned character)");
    const tinygltf::Skin& skin = model.skins[0];
    const int nodeCount = static_cast<int>(model.nodes.size());
    const int J = static_cast<int>(skin.joints.size());
    if (J == 0) throw bad("skin 0 has no joints");
    if (J > 65535) throw bad("skin 0 has " + std::to_string(J) + " joints, at most 65535 are supported");

    // Node parents and world transforms.
    const std::vector<int> parent = nodeParents(model);
    const std::vector<int> nodeOrder = parentsFirst(parent);
    std::vector<glm::mat4> world(nodeCount);
    for (int n : nodeOrder) world[n] = parent[n] < 0 ? nodeLocal(model.nodes[n]) : world[parent[n]] * nodeLocal(model.nodes[n]);

    // Skin joints, parents first: a joint's parent is its nearest ancestor node that is a joint.
    std::vector<int> skinIndexOfNode(nodeCount, -1);
    for (int k = 0; k < J; ++k) {
        const int n = skin.joints[k];
        if (n < 0 || n >= nodeCount) throw bad("skin 0 joint " + std::to_string(k) + " is node " + std::to_string(n) + ", which does not exist");
        if (skinIndexOfNode[n] >= 0) throw bad("skin 0 lists node " + std::to_string(n) + " twice");
        skinIndexOfNode[n] = k;
    }
    std::vector<int> jointAbove(nodeCount, -1);   // per node: the skin index of its nearest joint ancestor
    for (int n : nodeOrder)
        if (const int p = parent[n]; p >= 0) jointAbove[n] = skinIndexOfNode[p] >= 0 ? skinIndexOfNode[p] : jointAbove[p];
    std::vector<int> skinParent(J, -1);
    std::vector<std::vector<int>> skinChildren(J);
    std::vector<int> roots;
    for (int k = 0; k < J; ++k) {
        skinParent[k] = jointAbove[skin.joints[k]];
        if (skinParent[k] < 0) roots.push_back(k);
        else skinChildren[skinParent[k]].push_back(k);
    }
    const std::vector<int> order = depthFirst(roots, skinChildren);   // new index -> skin index
    std::vector<int> newIndex(J, -1);
    for (int j = 0; j < J; ++j) newIndex[order[j]] = j;

    SkinnedMesh mesh;
    std::vector<glm::mat4> fileIbm(J, glm::mat4(1.0f));   // skin order
    if (skin.inverseBindMatrices >= 0) {
        const AccessorData ibm = readAccessor(model, skin.inverseBindMatrices, "skin 0 inverseBindMatrices");
        if (ibm.width != 16 || ibm.count < static_cast<size_t>(J))
            throw bad("skin 0 inverseBindMatrices: expected " + std::to_string(J) + " MAT4, got " + std::to_string(ibm.count) + " of " +
                      std::to_string(ibm.width) + " components");
        for (int k = 0; k < J; ++k)
            for (int i = 0; i < 16; ++i) fileIbm[k][i / 4][i % 4] = static_cast<float>(ibm.at(k, i));
    }
    std::vector<glm::mat4> restWorldFile(J);   // new order, file units
    for (int j = 0; j < J; ++j) {
        const int k = order[j], node = skin.joints[k];
        const tinygltf::Node& n = model.nodes[node];
        mesh.jointNames.push_back(n.name.empty() ? "joint" + std::to_string(k) : n.name);
        mesh.jointParents.push_back(skinParent[k] < 0 ? -1 : newIndex[skinParent[k]]);
        restWorldFile[j] = world[node];
        mesh.restLocal.push_back(skinParent[k] < 0 ? world[node] : glm::inverse(world[skin.joints[skinParent[k]]]) * world[node]);
    }
    makeNamesUnique(mesh.jointNames);

    // Primitives of every mesh node that uses skin 0.
    checkMeshSize(model);
    std::vector<glm::vec3> positions, normals, colors;
    std::vector<bool> hasNormal;
    std::vector<glm::u16vec4> joints;
    std::vector<glm::vec4> weights;
    std::vector<uint32_t> indices;
    bool anyColour = false;
    int meshNodes = 0;
    for (int n = 0; n < nodeCount; ++n) {
        const tinygltf::Node& node = model.nodes[n];
        if (node.skin != 0 || node.mesh < 0) continue;
        if (node.mesh >= static_cast<int>(model.meshes.size())) throw bad("node " + std::to_string(n) + " uses mesh " + std::to_string(node.mesh) + ", which does not exist");
        ++meshNodes;
        const tinygltf::Mesh& m = model.meshes[node.mesh];
        for (size_t p = 0; p < m.primitives.size(); ++p) {
            const tinygltf::Primitive& prim = m.primitives[p];
            if (prim.mode != -1 && prim.mode != TINYGLTF_MODE_TRIANGLES) continue;
            const std::string where = "mesh " + std::to_string(node.mesh) + " primitive " + std::to_string(p);
            const AccessorData pos = requireAttribute(model, prim, "POSITION", where, {3});
            const AccessorData jnt = requireAttribute(model, prim, "JOINTS_0", where, {4});
            const AccessorData wgt = requireAttribute(model, prim, "WEIGHTS_0", where, {4});
            const size_t count = pos.count;
            if (jnt.count != count || wgt.count != count)
                throw bad(where + ": POSITION has " + std::to_string(count) + " vertices, JOINTS_0 " + std::to_string(jnt.count) +
                          ", WEIGHTS_0 " + std::to_string(wgt.count));
            const int jointsType = model.accessors[prim.attributes.at("JOINTS_0")].componentType;
            if (jointsType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && jointsType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
                throw bad(where + " JOINTS_0: must be unsigned byte or unsigned short");
            AccessorData nrm;
            const bool withNormals = prim.attributes.count("NORMAL") > 0;
            if (withNormals) {
                nrm = requireAttribute(model, prim, "NORMAL", where, {3});
                if (nrm.count != count) throw bad(where + " NORMAL: " + std::to_string(nrm.count) + " entries for " + std::to_string(count) + " vertices");
            }
            AccessorData col;
            const bool withColour = prim.attributes.count("COLOR_0") > 0;
            if (withColour) {
                col = requireAttribute(model, prim, "COLOR_0", where, {3, 4});
                if (col.count != count) throw bad(where + " COLOR_0: " + std::to_string(col.count) + " entries for " + std::to_string(count) + " vertices");
            }
            glm::vec3 factor(1.0f);
            const bool withMaterial = prim.material >= 0 && prim.material < static_cast<int>(model.materials.size());
            if (withMaterial) {
                const std::vector<double>& f = model.materials[prim.material].pbrMetallicRoughness.baseColorFactor;
                if (f.size() >= 3) factor = glm::vec3(f[0], f[1], f[2]);
            }
            anyColour = anyColour || withColour || withMaterial;

            const uint32_t base = static_cast<uint32_t>(positions.size());
            for (size_t v = 0; v < count; ++v) {
                positions.emplace_back(pos.at(v, 0), pos.at(v, 1), pos.at(v, 2));
                normals.push_back(withNormals ? glm::vec3(nrm.at(v, 0), nrm.at(v, 1), nrm.at(v, 2)) : glm::vec3(0.0f));
                hasNormal.push_back(withNormals && glm::length(normals.back()) > 1e-6f);
                colors.push_back(withColour ? glm::vec3(col.at(v, 0), col.at(v, 1), col.at(v, 2)) * factor : factor);
                glm::vec4 w(0.0f);
                glm::u16vec4 ji(0);
                double sum = 0.0;
                for (int c = 0; c < 4; ++c) {
                    const double wc = wgt.at(v, c);
                    if (wc < 0.0) throw bad(where + " WEIGHTS_0: negative weight at vertex " + std::to_string(v));
                    if (wc == 0.0) continue;
                    const double k = jnt.at(v, c);
                    if (k >= J) throw bad(where + " JOINTS_0: vertex " + std::to_string(v) + " uses joint " + std::to_string(static_cast<long>(k)) +
                                          " but skin 0 has " + std::to_string(J));
                    ji[c] = static_cast<uint16_t>(newIndex[static_cast<int>(k)]);
                    w[c] = static_cast<float>(wc);
                    sum += wc;
                }
                if (sum <= 0.0) {
                    const double k = jnt.at(v, 0);
                    ji = glm::u16vec4(k < J ? newIndex[static_cast<int>(k)] : 0);
                    w = glm::vec4(1, 0, 0, 0);
                } else {
                    w = glm::vec4(glm::dvec4(w) / sum);
                }
                joints.push_back(ji);
                weights.push_back(w);
            }
            if (prim.indices >= 0) {
                const AccessorData idx = readAccessor(model, prim.indices, where + " indices");
                if (idx.width != 1) throw bad(where + " indices: must be SCALAR");
                for (size_t i = 0; i + 2 < idx.count; i += 3)
                    for (int c = 0; c < 3; ++c) {
                        const double v = idx.values[i + c];
                        if (v < 0 || v >= static_cast<double>(count))
                            throw bad(where + " indices: vertex " + std::to_string(static_cast<long>(v)) + " out of range (" + std::to_string(count) + " vertices)");
                        indices.push_back(base + static_cast<uint32_t>(v));
                    }
            } else {
                for (size_t i = 0; i + 2 < count; i += 3)
                    for (int c = 0; c < 3; ++c) indices.push_back(base + static_cast<uint32_t>(i + c));
            }
        }
    }
    if (meshNodes == 0) throw bad("no node uses skin 0 with a mesh");
    if (positions.empty() || indices.empty()) throw bad("the skinned mesh has no triangles");

    // Bind transform of the most-weighted joint: vertices into rest-pose world space.
    std::vector<double> total(J, 0.0);
    for (size_t v = 0; v < weights.size(); ++v)
        for (int c = 0; c < 4; ++c) total[joints[v][c]] += weights[v][c];
    const int heaviest = static_cast<int>(std::max_element(total.begin(), total.end()) - total.begin());
    const glm::mat4 B = restWorldFile[heaviest] * fileIbm[order[heaviest]];
    if (std::fabs(glm::determinant(glm::mat3(B))) < 1e-12f) throw bad("the bind transform of joint '" + mesh.jointNames[heaviest] + "' is singular");
    const glm::mat4 Binv = glm::inverse(B);
    const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(B)));
    const float s = options.centimetresPerUnit;
    for (int j = 0; j < J; ++j) {
        glm::mat4 ib = fileIbm[order[j]] * Binv;
        ib[0][3] = ib[1][3] = ib[2][3] = 0.0f;
        ib[3][3] = 1.0f;
        mesh.inverseBind.push_back(scaled(ib, s));
        mesh.restLocal[j] = scaled(mesh.restLocal[j], s);
    }
    for (size_t v = 0; v < positions.size(); ++v) {
        positions[v] = glm::vec3(B * glm::vec4(positions[v], 1.0f)) * s;
        if (hasNormal[v]) normals[v] = glm::normalize(normalMatrix * normals[v]);
    }
    if (glm::determinant(glm::mat3(B)) < 0.0f)
        for (size_t i = 0; i + 2 < indices.size(); i += 3) std::swap(indices[i + 1], indices[i + 2]);
    // Normals where the file had none: area-weighted face normals.
    std::vector<glm::vec3> computed(positions.size(), glm::vec3(0.0f));
    for (size_t i = 0; i + 2 < indices.size(); i += 3) {
        const glm::vec3 a = positions[indices[i]], b = positions[indices[i + 1]], c = positions[indices[i + 2]];
        const glm::vec3 n = glm::cross(b - a, c - a);
        for (int q = 0; q < 3; ++q) computed[indices[i + q]] += n;
    }
    for (size_t v = 0; v < positions.size(); ++v)
        if (!hasNormal[v]) normals[v] = glm::length(computed[v]) > 0.0f ? glm::normalize(computed[v]) : glm::vec3(0, 1, 0);

    mesh.positions = std::move(positions);
    mesh.normals = std::move(normals);
    if (anyColour) {
        for (glm::vec3& c : colors) c = glm::clamp(c, glm::vec3(0.0f), glm::vec3(1.0f));
        mesh.colors = std::move(colors);
    }
    mesh.joints = std::move(joints);
    mesh.weights = std::move(weights);
    mesh.indices = std::move(indices);
    mesh.validate();
    return mesh;
}

// The model in `bytes` (.glb or .gltf text; external buffers relative to `base`).
tinygltf::Model parseModel(const std::string& bytes, const std::string& base) {
    if (bytes.size() > 0xFFFFFFF0u) throw bad("file too large for glTF");
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&skipImage, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    const bool binary = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
    bool ok = false;
    try {
        ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                                  static_cast<unsigned int>(bytes.size()), base)
                    : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()), base);
    } catch (const std::bad_alloc&) {
        throw;
    } catch (const std::exception& e) {
        throw bad(std::string("not a valid glTF file: ") + e.what());
    }
    if (!ok) {
        while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
        throw bad("not a valid glTF " + std::string(binary ? "binary" : "file") + (err.empty() ? "" : ": " + err));
    }
    return model;
}

}  // namespace

SkinnedMesh readGltf(const std::filesystem::path& file, const GltfReadOptions& options) {
    const std::string name = file.string();
    if (!(options.centimetresPerUnit > 0.0f) || !std::isfinite(options.centimetresPerUnit))
        throw errorAt(name, 0, "centimetresPerUnit must be positive");
    // Nothing but momask::Error leaves, and every message starts with the file name.
    try {
        const std::string bytes = readFileBytes(file);   // its errors name the file
        try {
            return convert(parseModel(bytes, file.parent_path().string()), options);
        } catch (const Error& e) {
            throw errorAt(name, 0, e.what());
        }
    } catch (const Error&) {
        throw;
    } catch (const std::bad_alloc& e) {
        throw errorAt(name, 0, std::string("not enough memory to read it (") + e.what() + ")");
    } catch (const std::exception& e) {
        throw errorAt(name, 0, std::string("malformed glTF: ") + e.what());
    }
}

}  // namespace momask::character
