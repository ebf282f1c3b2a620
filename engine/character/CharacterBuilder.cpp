#include "engine/character/CharacterBuilder.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <string>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "engine/util/Error.h"

namespace momask::character {
namespace {

enum class Role { Pelvis, Spine, Chest, Neck, Head, Clavicle, UpperArm, ForeArm, Hand, Finger, Thigh, Shin, Foot, Toes, Other };
enum class Side { Centre, Left, Right };

const glm::vec3 kUp(0, 1, 0), kForward(0, 0, 1), kLeft(1, 0, 0);

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}
bool has(const std::string& s, const char* part) { return s.find(part) != std::string::npos; }
bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// "Hand_L", "LeftHip", "LHipJoint", "l_hand", "arm.L": the side a joint name says, if any.
Side sideFromName(const std::string& name) {
    const std::string n = lower(name);
    auto marks = [&](char c) {
        const std::string s(1, c);
        return endsWith(n, "_" + s) || endsWith(n, "." + s) || n.rfind(s + "_", 0) == 0 || has(n, ("_" + s + "_").c_str()) ||
               (name.size() > 1 && std::toupper(static_cast<unsigned char>(name[0])) == std::toupper(static_cast<unsigned char>(c)) &&
                std::isupper(static_cast<unsigned char>(name[0])) && std::isupper(static_cast<unsigned char>(name[1])));
    };
    if (has(n, "left") || marks('l')) return Side::Left;
    if (has(n, "right") || marks('r')) return Side::Right;
    return Side::Centre;
}

Role roleOf(const motion::Skeleton& skeleton, int j, const std::vector<Role>& roles) {
    if (skeleton.parent(j) < 0) return Role::Pelvis;
    const std::string n = lower(skeleton.joint(j).name);
    const Role parent = roles[skeleton.parent(j)];
    if (parent == Role::Hand || parent == Role::Finger) return Role::Finger;
    if (has(n, "head")) return Role::Head;
    if (has(n, "neck")) return Role::Neck;
    if (has(n, "toe")) return Role::Toes;
    if (has(n, "foot") || has(n, "ankle")) return Role::Foot;
    if (has(n, "hand") || has(n, "wrist") || has(n, "palm")) return Role::Hand;
    if (has(n, "finger") || has(n, "thumb") || has(n, "index") || has(n, "pinky")) return Role::Finger;
    if (has(n, "forearm") || has(n, "lowerarm") || has(n, "elbow")) return Role::ForeArm;
    if (has(n, "clavicle") || has(n, "collar")) return Role::Clavicle;
    if (has(n, "shoulder")) {
        for (int c : skeleton.children(j))
            if (has(lower(skeleton.joint(c).name), "arm")) return Role::Clavicle;
        return Role::UpperArm;
    }
    if (has(n, "arm")) return parent == Role::UpperArm ? Role::ForeArm : Role::UpperArm;
    if (has(n, "lowerleg") || has(n, "knee") || has(n, "shin") || has(n, "calf")) return Role::Shin;
    if (has(n, "upperleg") || has(n, "upleg") || has(n, "thigh")) return Role::Thigh;
    if (has(n, "hipjoint") || has(n, "pelvis")) return Role::Pelvis;
    if (has(n, "hip")) return Role::Thigh;
    if (has(n, "leg")) return parent == Role::Thigh ? Role::Shin : Role::Thigh;
    if (has(n, "chest") || has(n, "thorax")) return Role::Chest;
    if (has(n, "spine") || has(n, "back") || has(n, "torso") || has(n, "abdomen") || has(n, "waist")) return Role::Spine;
    return Role::Other;
}

struct Segment {
    glm::vec3 a, b;
};

float distanceToSegment(const glm::vec3& p, const Segment& s) {
    const glm::vec3 d = s.b - s.a;
    const float len2 = glm::dot(d, d);
    const float t = len2 > 1e-12f ? glm::clamp(glm::dot(p - s.a, d) / len2, 0.0f, 1.0f) : 0.0f;
    return glm::length(p - (s.a + t * d));
}

glm::vec3 normalizedOr(const glm::vec3& v, const glm::vec3& fallback) {
    const float len = glm::length(v);
    return len > 1e-6f ? v / len : fallback;
}

// One closed body part: a capsule from a (radius ra) to b (radius rb) with an elliptic cross-section
// (e1 scaled by s1, e2 by s2) and caps stretched by s3 along the axis; a == b gives an ellipsoid.
struct Part {
    glm::vec3 a{0.0f}, b{0.0f};
    float ra = 1.0f, rb = 1.0f;
    glm::vec3 axisFallback = kUp;   // axis when a == b
    glm::vec3 e1Reference = kLeft;  // e1 = this, made perpendicular to the axis
    float s1 = 1.0f, s2 = 1.0f, s3 = 1.0f;
    glm::vec3 colour{1.0f};
    int owner = 0;
    int longitudes = 24, ringsPerCap = 8;
};

class MeshBuilder {
public:
    explicit MeshBuilder(SkinnedMesh& mesh) : mesh_(mesh) {}

    void add(const Part& part) {
        const glm::vec3 e3 = normalizedOr(part.b - part.a, part.axisFallback);
        glm::vec3 e1 = part.e1Reference - glm::dot(part.e1Reference, e3) * e3;
        if (glm::length(e1) < 1e-3f) e1 = std::fabs(e3.y) < 0.9f ? glm::cross(kUp, e3) : glm::cross(kForward, e3);
        e1 = glm::normalize(e1);
        const glm::vec3 e2 = glm::cross(e3, e1);
        const uint32_t first = static_cast<uint32_t>(mesh_.positions.size());
        const int M = part.longitudes, N = part.ringsPerCap;
        auto vertex = [&](float x, float y, float z, bool top) {
            const glm::vec3& centre = top ? part.b : part.a;
            const float r = top ? part.rb : part.ra;
            mesh_.positions.push_back(centre + r * (part.s1 * x * e1 + part.s2 * y * e2 + part.s3 * z * e3));
            mesh_.normals.push_back(glm::normalize(x / part.s1 * e1 + y / part.s2 * e2 + z / part.s3 * e3));
            mesh_.colors.push_back(part.colour);
            owners_.push_back(part.owner);
        };
        // Rings from the top pole down: N per cap, the two equator rings (one per cap) included.
        vertex(0, 0, 1, true);
        const float pi = glm::pi<float>();
        for (int i = 1; i <= 2 * N; ++i) {
            const bool top = i <= N;
            const float theta = (top ? i : i - 1) * (0.5f * pi / N);
            for (int k = 0; k < M; ++k) {
                const float phi = 2.0f * pi * k / M;
                vertex(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta), top);
            }
        }
        vertex(0, 0, -1, false);
        const uint32_t rings = static_cast<uint32_t>(2 * N), m = static_cast<uint32_t>(M);
        const uint32_t topPole = first, bottomPole = first + 1 + rings * m;
        auto ring = [&](uint32_t i, uint32_t k) { return first + 1 + i * m + k % m; };
        auto triangle = [&](uint32_t p, uint32_t q, uint32_t r) { mesh_.indices.insert(mesh_.indices.end(), {p, q, r}); };
        for (uint32_t k = 0; k < m; ++k) triangle(topPole, ring(0, k), ring(0, k + 1));
        for (uint32_t i = 0; i + 1 < rings; ++i)
            for (uint32_t k = 0; k < m; ++k) {
                triangle(ring(i, k), ring(i + 1, k), ring(i + 1, k + 1));
                triangle(ring(i, k), ring(i + 1, k + 1), ring(i, k + 1));
            }
        for (uint32_t k = 0; k < m; ++k) triangle(ring(rings - 1, k), bottomPole, ring(rings - 1, k + 1));
    }

    const std::vector<int>& owners() const { return owners_; }

private:
    SkinnedMesh& mesh_;
    std::vector<int> owners_;   // [V] the joint whose part made the vertex
};

// Linear RGB.
const glm::vec3 kBody(0.58f, 0.63f, 0.72f), kBodyLeft(0.70f, 0.62f, 0.56f);
const glm::vec3 kJoint(0.30f, 0.33f, 0.40f), kJointLeft(0.40f, 0.31f, 0.27f);
const glm::vec3 kExtremity(0.40f, 0.44f, 0.52f), kExtremityLeft(0.52f, 0.42f, 0.36f);
const glm::vec3 kHead(0.66f, 0.70f, 0.78f);

}  // namespace

SkinnedMesh buildCharacter(const motion::Skeleton& skeleton, const std::vector<glm::quat>& bindPose) {
    const int J = skeleton.jointCount();
    if (J == 0) throw Error("buildCharacter: the skeleton has no joints");
    if (!bindPose.empty() && static_cast<int>(bindPose.size()) != J)
        throw Error("buildCharacter: bind pose has " + std::to_string(bindPose.size()) + " rotations for " +
                    std::to_string(J) + " joints");

    SkinnedMesh mesh;
    std::vector<glm::vec3> P(J);        // bind-pose world positions
    std::vector<glm::quat> G(J);        // bind-pose world orientations
    std::vector<glm::mat4> world(J);
    for (int j = 0; j < J; ++j) {
        const motion::Joint& joint = skeleton.joint(j);
        const glm::quat r = bindPose.empty() ? glm::quat(1, 0, 0, 0) : glm::normalize(bindPose[j]);
        mesh.jointNames.push_back(joint.name);
        mesh.jointParents.push_back(joint.parent);
        mesh.restLocal.push_back(glm::translate(glm::mat4(1.0f), joint.offset) * glm::mat4_cast(r));
        world[j] = joint.parent < 0 ? mesh.restLocal[j] : world[joint.parent] * mesh.restLocal[j];
        G[j] = joint.parent < 0 ? r : G[joint.parent] * r;
        P[j] = glm::vec3(world[j][3]);
        glm::mat4 inv = glm::inverse(world[j]);
        inv[0][3] = inv[1][3] = inv[2][3] = 0.0f;
        inv[3][3] = 1.0f;
        mesh.inverseBind.push_back(inv);
    }

    // Body scale: sizes below are for an extent of about 145 cm (joints, head joint to ankles).
    glm::vec3 lo(P[0]), hi(P[0]);
    for (int j = 0; j < J; ++j) {
        lo = glm::min(lo, P[j]);
        hi = glm::max(hi, P[j]);
        if (const auto& e = skeleton.joint(j).endSite) {
            lo = glm::min(lo, P[j] + G[j] * *e);
            hi = glm::max(hi, P[j] + G[j] * *e);
        }
    }
    const glm::vec3 extent = hi - lo;
    const float maxExtent = std::max({extent.x, extent.y, extent.z});
    const float k = maxExtent > 1e-3f ? maxExtent / 145.0f : 1.0f;

    std::vector<Role> roles(J);
    std::vector<Side> sides(J);
    std::vector<std::vector<int>> children(J);
    for (int j = 0; j < J; ++j) {
        roles[j] = roleOf(skeleton, j, roles);
        const int p = skeleton.parent(j);
        sides[j] = sideFromName(skeleton.joint(j).name);
        if (sides[j] == Side::Centre && p >= 0) sides[j] = sides[p];
        if (p >= 0) children[p].push_back(j);
    }

    // Bones per joint: to each child, to a non-zero end site, or a made-up one on a bare leaf.
    std::vector<std::vector<Segment>> bones(J);
    auto boneDirection = [&](int j) {
        const int p = skeleton.parent(j);
        return p >= 0 ? normalizedOr(P[j] - P[p], kUp) : kUp;
    };
    for (int j = 0; j < J; ++j) {
        for (int c : children[j]) bones[j].push_back({P[j], P[c]});
        const auto& end = skeleton.joint(j).endSite;
        if (end && glm::length(*end) > 1e-3f * k) bones[j].push_back({P[j], P[j] + G[j] * *end});
        if (!bones[j].empty()) continue;
        const int p = skeleton.parent(j);
        const float parentLength = p >= 0 ? glm::length(P[j] - P[p]) : 10.0f * k;
        glm::vec3 dir = boneDirection(j);
        float length = std::max(0.5f * parentLength, 2.0f * k);
        if (roles[j] == Role::Head) length = 18.0f * k;
        if (roles[j] == Role::Hand) length = std::max(0.75f * parentLength, 8.0f * k);
        if (roles[j] == Role::Toes) {
            dir = normalizedOr(dir - glm::dot(dir, kUp) * kUp, kForward);
            length = 5.0f * k;
        }
        bones[j].push_back({P[j], P[j] + dir * length});
    }

    auto colourOf = [&](int j, const glm::vec3& centre, const glm::vec3& left) { return sides[j] == Side::Left ? left : centre; };
    MeshBuilder builder(mesh);
    auto ball = [&](int j, float radius) {
        Part s;
        s.a = s.b = P[j];
        s.ra = s.rb = radius;
        s.colour = colourOf(j, kJoint, kJointLeft);
        s.owner = j;
        s.longitudes = 18;
        s.ringsPerCap = 6;
        builder.add(s);
    };
    // Torso half-width: the upper arms hang beside it, sunk in by `armOverlap` of their radius at most
    // (the Bandai skeleton's shoulders are narrow: upper arms 10 cm from the spine).
    const float upperArmRadius = 4.6f * k;
    auto torsoWidth = [&](const Part& torso, float s1, float armOverlap) {
        const glm::vec3 axis = normalizedOr(torso.b - torso.a, kUp);
        float clearance = 1e30f;
        for (int u = 0; u < J; ++u)
            if (roles[u] == Role::UpperArm) {
                const glm::vec3 d = P[u] - torso.a;
                clearance = std::min(clearance, glm::length(d - glm::dot(d, axis) * axis));
            }
        const float r = std::max(torso.ra, torso.rb);
        return glm::clamp((clearance + (armOverlap - 1.0f) * upperArmRadius) / r, 0.5f * s1, s1);
    };
    for (int j = 0; j < J; ++j) {
        const Role role = roles[j];
        Part part;
        part.owner = j;
        part.colour = colourOf(j, kBody, kBodyLeft);
        // The bone this joint's part follows: towards the child highest up for the torso, else the first bone.
        Segment bone = bones[j].front();
        if (role == Role::Pelvis || role == Role::Spine || role == Role::Chest)
            for (const Segment& s : bones[j])
                if (s.b.y > bone.b.y) bone = s;
        const glm::vec3 dir = normalizedOr(bone.b - bone.a, kUp);
        part.a = bone.a;
        part.b = bone.b;
        switch (role) {
        case Role::Pelvis: {
            if (skeleton.parent(j) >= 0) {   // a side hip joint (CMU "LHipJoint"): a small blob
                part.ra = part.rb = 6.0f * k;
                break;
            }
            glm::vec3 legs(0.0f);
            int n = 0;
            for (int c : children[j])
                if (P[c].y < P[j].y) legs += P[c], ++n;
            const glm::vec3 low = n > 0 ? legs / static_cast<float>(n) : P[j];
            part.a = low;
            part.b = P[j] + 4.0f * k * dir;
            part.ra = part.rb = 10.0f * k;
            part.s1 = 1.15f;
            part.s2 = 0.85f;
            part.colour = kBody;
            break;
        }
        case Role::Spine:
            part.ra = 10.5f * k, part.rb = 11.0f * k, part.s2 = 0.8f;
            part.s1 = torsoWidth(part, 1.35f, 0.6f);
            break;
        case Role::Chest:
            part.ra = 11.5f * k, part.rb = 10.0f * k, part.s2 = 0.85f, part.s3 = 0.8f;
            part.b = bone.a + 0.6f * (bone.b - bone.a);
            part.s1 = torsoWidth(part, 1.45f, 1.0f);
            break;
        case Role::Neck: part.ra = 5.2f * k, part.rb = 4.8f * k; break;
        case Role::Head: {
            const glm::vec3 up = normalizedOr(bone.b - bone.a, boneDirection(j));
            part.a = P[j] + 7.0f * k * up + 1.2f * k * kForward;
            part.b = P[j] + 10.5f * k * up + 1.2f * k * kForward;
            part.ra = part.rb = 9.0f * k;
            part.s1 = 0.88f;   // e1 = left: a little narrower than deep
            part.colour = kHead;
            break;
        }
        case Role::Clavicle: part.ra = 5.5f * k, part.rb = 5.0f * k; break;
        case Role::UpperArm: part.ra = upperArmRadius, part.rb = 3.9f * k; break;
        case Role::ForeArm: part.ra = 4.0f * k, part.rb = 3.0f * k; break;
        case Role::Hand:
        case Role::Finger: {
            part.colour = colourOf(j, kExtremity, kExtremityLeft);
            part.e1Reference = normalizedOr(glm::cross(dir, kForward), glm::cross(dir, kUp));
            if (role == Role::Finger) {
                part.ra = 1.1f * k, part.rb = 0.9f * k;
                break;
            }
            const int p = skeleton.parent(j);
            const float length = std::max(glm::length(bone.b - bone.a), p >= 0 ? 0.7f * glm::length(P[j] - P[p]) : 0.0f);
            part.a = P[j] + 2.5f * k * dir;
            part.b = P[j] + std::max(length - 3.0f * k, 3.0f * k) * dir;
            part.ra = 3.6f * k, part.rb = 3.3f * k;
            part.s1 = 0.45f;
            break;
        }
        case Role::Thigh: part.ra = 7.8f * k, part.rb = 5.6f * k; break;
        case Role::Shin: part.ra = 5.4f * k, part.rb = 4.0f * k; break;
        case Role::Foot: {
            const glm::vec3 flat = normalizedOr(dir - glm::dot(dir, kUp) * kUp, kForward);
            part.a = P[j] - 3.5f * k * kUp - 2.5f * k * flat;
            part.ra = 4.0f * k, part.rb = 4.2f * k;
            part.e1Reference = kUp;
            part.s1 = 0.62f;
            part.s2 = 1.05f;
            part.colour = colourOf(j, kExtremity, kExtremityLeft);
            break;
        }
        case Role::Toes:
            part.ra = 3.8f * k, part.rb = 3.2f * k;
            part.e1Reference = kUp;
            part.s1 = 0.6f;
            part.s2 = 1.1f;
            part.colour = colourOf(j, kExtremity, kExtremityLeft);
            break;
        case Role::Other: {
            const float r = glm::clamp(0.15f * glm::length(bone.b - bone.a), 1.5f * k, 6.0f * k);
            part.ra = part.rb = r;
            break;
        }
        }
        builder.add(part);
        // Ball joints where limbs bend.
        switch (role) {
        case Role::UpperArm: ball(j, 5.0f * k); break;
        case Role::ForeArm: ball(j, 4.3f * k); break;
        case Role::Hand: ball(j, 3.3f * k); break;
        case Role::Thigh: ball(j, 8.0f * k); break;
        case Role::Shin: ball(j, 5.9f * k); break;
        case Role::Foot: ball(j, 4.4f * k); break;
        default: break;
        }
    }

    // Skin weights: inverse distance (power 4) to the bones of the owner, its parent and its children.
    const std::vector<int>& owners = builder.owners();
    const size_t V = mesh.positions.size();
    mesh.joints.resize(V);
    mesh.weights.resize(V);
    const float eps = 0.2f * k;
    for (size_t v = 0; v < V; ++v) {
        const int o = owners[v];
        std::vector<int> candidates = children[o];
        candidates.push_back(o);
        if (skeleton.parent(o) >= 0) candidates.push_back(skeleton.parent(o));
        std::vector<std::pair<float, int>> scored;
        for (int c : candidates) {
            float d = 1e30f;
            for (const Segment& s : bones[c]) d = std::min(d, distanceToSegment(mesh.positions[v], s));
            const float w = 1.0f / std::pow(d + eps, 4.0f);
            scored.push_back({c == o ? 1.5f * w : w, c});
        }
        std::sort(scored.begin(), scored.end(), [](const auto& x, const auto& y) { return x.first > y.first || (x.first == y.first && x.second < y.second); });
        scored.resize(std::min<size_t>(scored.size(), 4));
        double sum = 0.0;
        for (const auto& s : scored) sum += s.first;
        glm::u16vec4 ji(0);
        glm::vec4 wi(0.0f);
        for (size_t q = 0; q < scored.size(); ++q) {
            ji[static_cast<int>(q)] = static_cast<uint16_t>(scored[q].second);
            wi[static_cast<int>(q)] = static_cast<float>(scored[q].first / sum);
        }
        // Unused slots point at the dominant joint with weight 0.
        for (size_t q = scored.size(); q < 4; ++q) ji[static_cast<int>(q)] = ji[0];
        wi[0] = 1.0f - (wi[1] + wi[2] + wi[3]);
        mesh.joints[v] = ji;
        mesh.weights[v] = wi;
    }
    mesh.validate();
    return mesh;
}

}  // namespace momask::character
