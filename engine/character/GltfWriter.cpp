#include "engine/character/GltfWriter.h"

#include <cmath>
#include <cstring>
#include <limits>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"

namespace momask::character {
namespace {

using nlohmann::json;

constexpr int kFloat = 5126, kUnsignedShort = 5123, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

// The binary chunk and the JSON arrays that index into it.
class GlbBuilder {
public:
    // A buffer view of `bytes` bytes, 4-byte aligned; target 0 = none.
    int view(const void* data, size_t bytes, int target) {
        while (bin_.size() % 4 != 0) bin_.push_back('\0');
        json v = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", bytes}};
        if (target != 0) v["target"] = target;
        bin_.append(static_cast<const char*>(data), bytes);
        views_.push_back(std::move(v));
        return static_cast<int>(views_.size()) - 1;
    }
    int accessor(int view, int componentType, size_t count, const char* type, json extra = json::object()) {
        json a = {{"bufferView", view}, {"componentType", componentType}, {"count", count}, {"type", type}};
        a.update(extra);
        accessors_.push_back(std::move(a));
        return static_cast<int>(accessors_.size()) - 1;
    }
    // Floats, `width` per element, with their min/max when asked.
    int floats(const std::vector<float>& values, int width, const char* type, int target, bool bounds) {
        const size_t count = values.size() / width;
        json extra = json::object();
        if (bounds) {
            std::vector<float> lo(width, std::numeric_limits<float>::max()), hi(width, std::numeric_limits<float>::lowest());
            for (size_t i = 0; i < values.size(); ++i) {
                lo[i % width] = std::min(lo[i % width], values[i]);
                hi[i % width] = std::max(hi[i % width], values[i]);
            }
            extra = {{"min", lo}, {"max", hi}};
        }
        return accessor(view(values.data(), values.size() * sizeof(float), target), kFloat, count, type, extra);
    }

    json& accessors() { return accessors_; }
    json& views() { return views_; }
    std::string& bin() { return bin_; }

private:
    std::string bin_;
    json views_ = json::array(), accessors_ = json::array();
};

struct Trs {
    glm::vec3 translation{0.0f}, scale{1.0f};
    glm::quat rotation{1, 0, 0, 0};
};

Trs decompose(const glm::mat4& m) {
    Trs t;
    t.translation = glm::vec3(m[3]);
    glm::mat3 r(m);
    for (int c = 0; c < 3; ++c) {
        t.scale[c] = glm::length(r[c]);
        if (t.scale[c] > 0.0f) r[c] /= t.scale[c];
    }
    if (glm::determinant(r) < 0.0f) {
        t.scale.x = -t.scale.x;
        r[0] = -r[0];
    }
    t.rotation = glm::normalize(glm::quat_cast(r));
    return t;
}

json quatJson(glm::quat q) {
    q = glm::normalize(q);
    return {q.x, q.y, q.z, q.w};
}

void appendVec3(std::vector<float>& out, const glm::vec3& v) { out.insert(out.end(), {v.x, v.y, v.z}); }

}  // namespace

void writeGlb(const SkinnedMesh& mesh, const std::filesystem::path& out, const std::optional<motion::Motion>& animation,
              const GlbOptions& options) {
    const std::string file = out.string();
    try {
        mesh.validate();
    } catch (const Error& e) {
        throw errorAt(file, 0, e.what());
    }
    if (!(options.metresPerUnit > 0.0f) || !std::isfinite(options.metresPerUnit))
        throw errorAt(file, 0, "metresPerUnit must be positive, got " + std::to_string(options.metresPerUnit));
    const float s = options.metresPerUnit;
    const int J = mesh.jointCount();
    const size_t V = mesh.positions.size();

    GlbBuilder glb;
    json nodes = json::array(), sceneNodes = json::array();
    for (int j = 0; j < J; ++j) {
        const Trs trs = decompose(mesh.restLocal[j]);
        json node = {{"name", mesh.jointNames[j]}, {"translation", {trs.translation.x * s, trs.translation.y * s, trs.translation.z * s}},
                     {"rotation", quatJson(trs.rotation)}};
        if (glm::length(trs.scale - glm::vec3(1.0f)) > 1e-6f) node["scale"] = {trs.scale.x, trs.scale.y, trs.scale.z};
        nodes.push_back(std::move(node));
        if (mesh.jointParents[j] < 0) sceneNodes.push_back(j);
    }
    for (int j = 0; j < J; ++j)
        if (mesh.jointParents[j] >= 0) {
            json& parent = nodes[mesh.jointParents[j]];
            if (!parent.contains("children")) parent["children"] = json::array();
            parent["children"].push_back(j);
        }
    const int meshNode = J;
    nodes.push_back({{"name", "Character"}, {"mesh", 0}, {"skin", 0}});
    sceneNodes.push_back(meshNode);

    // Vertex attributes.
    std::vector<float> positions, normals, colors, weights;
    std::vector<uint16_t> jointIndices;
    positions.reserve(3 * V);
    for (size_t v = 0; v < V; ++v) {
        appendVec3(positions, mesh.positions[v] * s);
        appendVec3(normals, glm::normalize(mesh.normals[v]));
        if (!mesh.colors.empty()) appendVec3(colors, glm::clamp(mesh.colors[v], glm::vec3(0.0f), glm::vec3(1.0f)));
        // Weights renormalised in double; a slot with weight 0 names joint 0.
        double sum = 0.0;
        for (int q = 0; q < 4; ++q) sum += mesh.weights[v][q];
        glm::vec4 w(0.0f);
        int largest = 0;
        for (int q = 0; q < 4; ++q) {
            w[q] = static_cast<float>(mesh.weights[v][q] / sum);
            if (w[q] > w[largest]) largest = q;
        }
        w[largest] = 0.0f;
        w[largest] = 1.0f - (w[0] + w[1] + w[2] + w[3]);
        for (int q = 0; q < 4; ++q) {
            weights.push_back(w[q]);
            jointIndices.push_back(w[q] > 0.0f ? mesh.joints[v][q] : 0);
        }
    }
    json attributes;
    attributes["POSITION"] = glb.floats(positions, 3, "VEC3", kArrayBuffer, true);
    attributes["NORMAL"] = glb.floats(normals, 3, "VEC3", kArrayBuffer, false);
    if (!colors.empty()) attributes["COLOR_0"] = glb.floats(colors, 3, "VEC3", kArrayBuffer, false);
    attributes["JOINTS_0"] = glb.accessor(glb.view(jointIndices.data(), jointIndices.size() * sizeof(uint16_t), kArrayBuffer),
                                          kUnsignedShort, V, "VEC4");
    attributes["WEIGHTS_0"] = glb.floats(weights, 4, "VEC4", kArrayBuffer, false);
    const int indices = glb.accessor(glb.view(mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t), kElementArrayBuffer),
                                     kUnsignedInt, mesh.indices.size(), "SCALAR");

    std::vector<float> ibm;
    for (int j = 0; j < J; ++j) {
        glm::mat4 m = mesh.inverseBind[j];
        m[3] = glm::vec4(glm::vec3(m[3]) * s, 1.0f);
        m[0][3] = m[1][3] = m[2][3] = 0.0f;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) ibm.push_back(m[c][r]);   // column-major, as glTF
    }
    json skin = {{"inverseBindMatrices", glb.floats(ibm, 16, "MAT4", 0, false)}, {"joints", json::array()}};
    for (int j = 0; j < J; ++j) skin["joints"].push_back(j);
    if (sceneNodes.size() == 2) skin["skeleton"] = sceneNodes[0];

    json doc = {
        {"asset", {{"version", "2.0"}, {"generator", "MoMask Studio"}}},
        {"scene", 0},
        {"scenes", {{{"name", "Scene"}, {"nodes", sceneNodes}}}},
        {"nodes", nodes},
        {"meshes", {{{"name", "Character"},
                     {"primitives", {{{"attributes", attributes}, {"indices", indices}, {"material", 0}, {"mode", 4}}}}}}},
        {"materials", {{{"name", "Mannequin"},
                        {"pbrMetallicRoughness", {{"baseColorFactor", {1.0, 1.0, 1.0, 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.75}}}}}},
        {"skins", {skin}},
    };

    if (animation) {
        const motion::Motion& m = *animation;
        const motion::Skeleton& skel = m.skeleton();
        if (m.frameCount() <= 0) throw errorAt(file, 0, "the animation has no frames");
        if (!(m.fps() > 0.0f)) throw errorAt(file, 0, "the animation's frame rate must be positive");
        std::vector<int> source(J);
        for (int j = 0; j < J; ++j) {
            source[j] = skel.find(mesh.jointNames[j]);
            if (source[j] < 0) throw errorAt(file, 0, "the animation has no joint '" + mesh.jointNames[j] + "' (mesh joint " + std::to_string(j) + ")");
        }
        for (int a = 0; a < skel.jointCount(); ++a)
            if (mesh.findJoint(skel.joint(a).name) < 0)
                throw errorAt(file, 0, "the mesh has no joint '" + skel.joint(a).name + "' (animation joint " + std::to_string(a) + ")");
        const int T = m.frameCount();
        std::vector<float> times(T);
        for (int t = 0; t < T; ++t) times[t] = static_cast<float>(t / static_cast<double>(m.fps()));
        const int input = glb.floats(times, 1, "SCALAR", 0, true);
        json samplers = json::array(), channels = json::array();
        auto channel = [&](int node, const char* path, int output) {
            samplers.push_back({{"input", input}, {"output", output}, {"interpolation", "LINEAR"}});
            channels.push_back({{"sampler", samplers.size() - 1}, {"target", {{"node", node}, {"path", path}}}});
        };
        for (int j = 0; j < J; ++j) {
            std::vector<float> rotations;
            rotations.reserve(4 * T);
            glm::quat previous(1, 0, 0, 0);
            for (int t = 0; t < T; ++t) {
                glm::quat q = glm::normalize(m.localRotation(t, source[j]));
                if (t > 0 && glm::dot(q, previous) < 0.0f) q = -q;   // shortest path between keys
                previous = q;
                rotations.insert(rotations.end(), {q.x, q.y, q.z, q.w});
            }
            channel(j, "rotation", glb.floats(rotations, 4, "VEC4", 0, false));
        }
        const int root = mesh.findJoint(skel.joint(0).name);
        std::vector<float> track;
        for (int t = 0; t < T; ++t) {
            glm::vec3 p = m.rootPosition(t);
            if (!options.rootMotion) p.x = m.rootPosition(0).x, p.z = m.rootPosition(0).z;
            appendVec3(track, p * s);
        }
        channel(root, "translation", glb.floats(track, 3, "VEC3", 0, false));
        doc["animations"] = {{{"name", options.animationName}, {"samplers", samplers}, {"channels", channels}}};
    }

    std::string& bin = glb.bin();
    while (bin.size() % 4 != 0) bin.push_back('\0');
    doc["accessors"] = glb.accessors();
    doc["bufferViews"] = glb.views();
    doc["buffers"] = {{{"byteLength", bin.size()}}};

    std::string text = doc.dump();
    while (text.size() % 4 != 0) text.push_back(' ');
    auto u32 = [](uint32_t value) {
        std::string b(4, '\0');
        std::memcpy(b.data(), &value, 4);   // GLB is little-endian, like every platform we build for
        return b;
    };
    const uint32_t total = static_cast<uint32_t>(12 + 8 + text.size() + 8 + bin.size());
    const std::string header = u32(0x46546C67u) + u32(2) + u32(total);
    const std::string jsonHeader = u32(static_cast<uint32_t>(text.size())) + u32(0x4E4F534Au);
    const std::string binHeader = u32(static_cast<uint32_t>(bin.size())) + u32(0x004E4942u);
    writeFileAtomically(out, {header, jsonHeader, text, binHeader, bin});
}

}  // namespace momask::character
