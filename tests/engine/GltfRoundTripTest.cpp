// glTF 2.0 I/O: writeGlb -> readGltf round trips, the animation as tinygltf sees it, bad files,
// and the Khronos skinned samples in ../shared/data/gltf-samples (skipped where absent).
#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <fstream>
#include <functional>
#include <iostream>

#include <pthread.h>
#include <sys/resource.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include "SyntheticMotion.h"
#include "Mannequin.h"
#include "TestData.h"
#include "engine/character/BodyRoles.h"
#include "engine/character/CharacterBuilder.h"
#include "engine/character/GltfReader.h"
#include "engine/character/GltfWriter.h"
#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"

using namespace momask;
using character::SkinnedMesh;

namespace {

float maxDifference(const glm::mat4& a, const glm::mat4& b) {
    float worst = 0.0f;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) worst = std::max(worst, std::abs(a[c][r] - b[c][r]));
    return worst;
}

void expectSameMesh(const SkinnedMesh& a, const SkinnedMesh& b, float tolerance) {
    ASSERT_EQ(a.jointNames, b.jointNames);
    ASSERT_EQ(a.jointParents, b.jointParents);
    ASSERT_EQ(a.positions.size(), b.positions.size());
    ASSERT_EQ(a.colors.size(), b.colors.size());
    EXPECT_EQ(a.indices, b.indices);
    float restWorst = 0.0f, bindWorst = 0.0f, positionWorst = 0.0f, normalWorst = 0.0f, weightWorst = 0.0f, colourWorst = 0.0f;
    int jointMismatch = 0;
    for (int j = 0; j < a.jointCount(); ++j) {
        restWorst = std::max(restWorst, maxDifference(a.restLocal[j], b.restLocal[j]));
        bindWorst = std::max(bindWorst, maxDifference(a.inverseBind[j], b.inverseBind[j]));
    }
    for (size_t v = 0; v < a.positions.size(); ++v) {
        positionWorst = std::max(positionWorst, glm::length(a.positions[v] - b.positions[v]));
        normalWorst = std::max(normalWorst, glm::length(a.normals[v] - b.normals[v]));
        if (!a.colors.empty()) colourWorst = std::max(colourWorst, glm::length(a.colors[v] - b.colors[v]));
        for (int k = 0; k < 4; ++k) {
            weightWorst = std::max(weightWorst, std::abs(a.weights[v][k] - b.weights[v][k]));
            jointMismatch += a.weights[v][k] > 0.0f && a.joints[v][k] != b.joints[v][k];
        }
    }
    EXPECT_LT(restWorst, tolerance);
    EXPECT_LT(bindWorst, tolerance);
    EXPECT_LT(positionWorst, tolerance);
    EXPECT_LT(normalWorst, 1e-5f);
    EXPECT_LT(weightWorst, 1e-5f);
    EXPECT_LT(colourWorst, 1e-6f);
    EXPECT_EQ(jointMismatch, 0);
}

tinygltf::Model loadWithTinygltf(const std::filesystem::path& file) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    EXPECT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, file.string())) << err;
    EXPECT_EQ(warn, "");
    return model;
}

std::vector<float> floatsOf(const tinygltf::Model& model, int accessor) {
    const tinygltf::Accessor& a = model.accessors.at(accessor);
    const tinygltf::BufferView& v = model.bufferViews.at(a.bufferView);
    const int width = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
    std::vector<float> out(a.count * width);
    std::memcpy(out.data(), model.buffers.at(v.buffer).data.data() + v.byteOffset + a.byteOffset, out.size() * sizeof(float));
    return out;
}

bool mentions(const std::string& message, const std::string& part) { return message.find(part) != std::string::npos; }

std::string base64(const std::string& bytes) {
    static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const size_t n = std::min<size_t>(3, bytes.size() - i);   // bytes in this group
        uint32_t word = 0;
        for (size_t k = 0; k < 3; ++k) word = word << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
        for (size_t k = 0; k < 4; ++k) out += k <= n ? digits[(word >> (18 - 6 * k)) & 63] : '=';
    }
    return out;
}

// A minimal skinned glTF made in code, for the malformed-file tests: node 0 holds a triangle whose
// three vertices are wholly on skin joint 0; nodes 1..joints are the skin's joints, a parent chain.
// One buffer (a data URI): bufferView 0 the positions (36 bytes), 1 the JOINTS_0 (unsigned bytes, 12),
// 2 the WEIGHTS_0 (48); accessors 0, 1, 2 read them.
nlohmann::json skinnedTriangle(int joints) {
    std::string data;
    const auto floats = [&](std::initializer_list<float> values) {
        for (float v : values) data.append(reinterpret_cast<const char*>(&v), sizeof v);
    };
    floats({0, 0, 0, 1, 0, 0, 0, 1, 0});
    data.append(12, '\0');
    floats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0});
    nlohmann::json nodes = nlohmann::json::array({{{"mesh", 0}, {"skin", 0}}});
    nlohmann::json jointNodes = nlohmann::json::array();
    for (int k = 1; k <= joints; ++k) {
        nlohmann::json node = {{"name", "j" + std::to_string(k)}};
        if (k < joints) node["children"] = {k + 1};
        nodes.push_back(std::move(node));
        jointNodes.push_back(k);
    }
    const auto view = [](int offset, int length) { return nlohmann::json{{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}}; };
    const auto accessor = [](int bufferView, int componentType, const char* type) {
        return nlohmann::json{{"bufferView", bufferView}, {"componentType", componentType}, {"count", 3}, {"type", type}};
    };
    return {{"asset", {{"version", "2.0"}}},
            {"nodes", std::move(nodes)},
            {"skins", {{{"joints", std::move(jointNodes)}}}},
            {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}, {"JOINTS_0", 1}, {"WEIGHTS_0", 2}}}}}}}}},
            {"accessors", {accessor(0, 5126, "VEC3"), accessor(1, 5121, "VEC4"), accessor(2, 5126, "VEC4")}},
            {"bufferViews", {view(0, 36), view(36, 12), view(48, 48)}},
            {"buffers", {{{"byteLength", data.size()}, {"uri", "data:application/octet-stream;base64," + base64(data)}}}}};
}

// Runs `action` on a thread with a stack of `bytes` (a recursion per node or joint overflows a small
// one), and rethrows what it throws.
void onSmallStack(size_t bytes, const std::function<void()>& action) {
    struct Job {
        const std::function<void()>& action;
        std::exception_ptr failure;
    } job{action, nullptr};
    const auto run = [](void* argument) -> void* {
        Job& j = *static_cast<Job*>(argument);
        try {
            j.action();
        } catch (...) {
            j.failure = std::current_exception();
        }
        return nullptr;
    };
    pthread_attr_t attributes;
    ASSERT_EQ(pthread_attr_init(&attributes), 0);
    ASSERT_EQ(pthread_attr_setstacksize(&attributes, bytes), 0);
    pthread_t thread;
    ASSERT_EQ(pthread_create(&thread, &attributes, run, &job), 0);
    pthread_join(thread, nullptr);
    pthread_attr_destroy(&attributes);
    if (job.failure) std::rethrow_exception(job.failure);
}

// The address space of this process in MB (VmSize of /proc/self/status).
double addressSpaceMegabytes() {
    std::ifstream in("/proc/self/status");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("VmSize:", 0) == 0) return std::stod(line.substr(7)) / 1024.0;
    return 0.0;
}

// skinnedTriangle(1) whose skin has inverseBindMatrices: an accessor of `count` MAT4 without a bufferView.
nlohmann::json withZeroFilledInverseBinds(size_t count) {
    nlohmann::json gltf = skinnedTriangle(1);
    gltf["skins"][0]["inverseBindMatrices"] = 3;
    gltf["accessors"].push_back({{"componentType", 5126}, {"count", count}, {"type", "MAT4"}});
    return gltf;
}

// readGltf's error for `gltf` written as NAME.gltf ("(no error)" where it loads).
std::string gltfError(const nlohmann::json& gltf, const std::string& name) {
    const std::filesystem::path file = test::scratchDir() / (name + ".gltf");
    writeFileAtomically(file, gltf.dump());
    return test::errorOf([&] { character::readGltf(file); });
}

}  // namespace

TEST(GltfRoundTrip, WriteThenReadGivesTheSameMesh) {
    const std::filesystem::path dir = test::scratchDir();
    const SkinnedMesh mesh = test::bandaiMannequin();
    character::writeGlb(mesh, dir / "mannequin.glb");
    EXPECT_FALSE(std::filesystem::exists(dir / "mannequin.glb.tmp"));
    expectSameMesh(mesh, character::readGltf(dir / "mannequin.glb"), 1e-4f);
    // Centimetres in the file, read as centimetres.
    character::GlbOptions cm;
    cm.metresPerUnit = 1.0f;
    character::writeGlb(mesh, dir / "mannequin-cm.glb", std::nullopt, cm);
    character::GltfReadOptions asIs;
    asIs.centimetresPerUnit = 1.0f;
    expectSameMesh(mesh, character::readGltf(dir / "mannequin-cm.glb", asIs), 1e-4f);
}

TEST(GltfRoundTrip, FileIsMetresWithOneSkinAndTheMeshBesideTheRoot) {
    const std::filesystem::path dir = test::scratchDir();
    const SkinnedMesh mesh = test::bandaiMannequin();
    character::writeGlb(mesh, dir / "mannequin.glb");
    const tinygltf::Model model = loadWithTinygltf(dir / "mannequin.glb");
    ASSERT_EQ(model.skins.size(), 1u);
    EXPECT_EQ(model.skins[0].joints.size(), 21u);
    ASSERT_EQ(model.nodes.size(), 22u);
    ASSERT_EQ(model.scenes.size(), 1u);
    EXPECT_EQ(model.scenes[0].nodes, (std::vector<int>{0, 21}));
    EXPECT_EQ(model.nodes[21].skin, 0);
    EXPECT_EQ(model.nodes[21].mesh, 0);
    EXPECT_EQ(model.nodes[0].name, "Hips");
    EXPECT_NEAR(model.nodes[0].translation.at(1), 0.9, 1e-6);   // hips at 90 cm
    const tinygltf::Primitive& prim = model.meshes.at(0).primitives.at(0);
    for (const char* attribute : {"POSITION", "NORMAL", "COLOR_0", "JOINTS_0", "WEIGHTS_0"}) EXPECT_EQ(prim.attributes.count(attribute), 1u) << attribute;
    const tinygltf::Accessor& position = model.accessors.at(prim.attributes.at("POSITION"));
    ASSERT_EQ(position.maxValues.size(), 3u);
    EXPECT_GT(position.maxValues[1], 1.5);
    EXPECT_LT(position.maxValues[1], 1.7);
    EXPECT_EQ(model.accessors.at(prim.attributes.at("JOINTS_0")).componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
    EXPECT_EQ(model.accessors.at(prim.indices).componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
    for (const tinygltf::BufferView& view : model.bufferViews) EXPECT_EQ(view.byteOffset % 4, 0u);
    EXPECT_TRUE(model.animations.empty());
}

TEST(GltfRoundTrip, AnimationHasARotationChannelPerJointAndARootTrack) {
    const std::filesystem::path dir = test::scratchDir();
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    const SkinnedMesh mesh = test::bandaiMannequin();
    const motion::Motion walk = test::walkingMotion(c, 45, 30.0f);
    character::writeGlb(mesh, dir / "walk.glb", walk);
    character::GlbOptions inPlace;
    inPlace.rootMotion = false;
    character::writeGlb(mesh, dir / "walk-in-place.glb", walk, inPlace);

    for (const bool moving : {true, false}) {
        const tinygltf::Model model = loadWithTinygltf(dir / (moving ? "walk.glb" : "walk-in-place.glb"));
        ASSERT_EQ(model.animations.size(), 1u);
        const tinygltf::Animation& a = model.animations[0];
        ASSERT_EQ(a.channels.size(), 22u);
        int rotations = 0, translations = 0;
        for (const tinygltf::AnimationChannel& ch : a.channels) {
            const tinygltf::AnimationSampler& s = a.samplers.at(ch.sampler);
            EXPECT_EQ(s.interpolation, "LINEAR");
            const std::vector<float> times = floatsOf(model, s.input);
            ASSERT_EQ(times.size(), 45u);
            for (size_t t = 0; t < times.size(); ++t) EXPECT_NEAR(times[t], t / 30.0f, 1e-6f);
            const std::vector<float> out = floatsOf(model, s.output);
            if (ch.target_path == "rotation") {
                ++rotations;
                ASSERT_EQ(out.size(), 45u * 4);
                const int j = ch.target_node;
                for (int t = 0; t < 45; ++t) {
                    const glm::quat q(out[4 * t + 3], out[4 * t], out[4 * t + 1], out[4 * t + 2]);
                    EXPECT_NEAR(glm::length(q), 1.0f, 1e-5f);
                    EXPECT_NEAR(std::abs(glm::dot(q, walk.localRotation(t, j))), 1.0f, 1e-5f);
                }
            } else {
                ++translations;
                EXPECT_EQ(ch.target_path, "translation");
                EXPECT_EQ(ch.target_node, 0);
                ASSERT_EQ(out.size(), 45u * 3);
                const glm::vec3 last(out[3 * 44], out[3 * 44 + 1], out[3 * 44 + 2]);
                const glm::vec3 expected = walk.rootPosition(44) * 0.01f;
                EXPECT_NEAR(last.y, expected.y, 1e-6f);
                EXPECT_NEAR(last.z, moving ? expected.z : walk.rootPosition(0).z * 0.01f, 1e-6f);
            }
        }
        EXPECT_EQ(rotations, 21);
        EXPECT_EQ(translations, 1);
    }
    // The mesh itself reads back unchanged from an animated file.
    expectSameMesh(mesh, character::readGltf(dir / "walk.glb"), 1e-4f);
}

TEST(GltfRoundTrip, AnimationOnAnotherSkeletonNamesTheJoint) {
    const std::filesystem::path dir = test::scratchDir();
    const SkinnedMesh mesh = test::bandaiMannequin();
    const test::SyntheticCharacter cmu = test::cmuLikeCharacter();
    const std::string message = test::errorOf([&] { character::writeGlb(mesh, dir / "bad.glb", test::walkingMotion(cmu, 10, 30.0f)); });
    EXPECT_TRUE(mentions(message, "bad.glb")) << message;
    EXPECT_TRUE(mentions(message, "'Spine'")) << message;
    EXPECT_FALSE(std::filesystem::exists(dir / "bad.glb"));
}

TEST(GltfRoundTrip, BadFilesGiveErrorsNamingTheFile) {
    const std::filesystem::path dir = test::scratchDir();
    const SkinnedMesh mesh = test::bandaiMannequin();
    character::writeGlb(mesh, dir / "good.glb");
    const std::string bytes = readFileBytes(dir / "good.glb");

    const std::string missing = test::errorOf([&] { character::readGltf(dir / "missing.glb"); });
    EXPECT_TRUE(mentions(missing, "missing.glb")) << missing;

    for (const size_t keep : {size_t{10}, size_t{100}, bytes.size() / 2, bytes.size() - 4}) {
        writeFileAtomically(dir / "truncated.glb", std::string_view(bytes).substr(0, keep));
        const std::string message = test::errorOf([&] { character::readGltf(dir / "truncated.glb"); });
        EXPECT_TRUE(mentions(message, "truncated.glb")) << keep << ": " << message;
    }

    writeFileAtomically(dir / "garbage.gltf", "this is not json");
    EXPECT_TRUE(mentions(test::errorOf([&] { character::readGltf(dir / "garbage.gltf"); }), "garbage.gltf"));

    // One triangle, no skin (buffer as a data URI: 3 float positions).
    const std::string triangle =
        R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
        R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
        R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],)"
        R"("bufferViews":[{"buffer":0,"byteLength":36}],)"
        R"("buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]})";
    writeFileAtomically(dir / "unskinned.gltf", triangle);
    const std::string noSkin = test::errorOf([&] { character::readGltf(dir / "unskinned.gltf"); });
    EXPECT_TRUE(mentions(noSkin, "unskinned.gltf")) << noSkin;
    EXPECT_TRUE(mentions(noSkin, "no skin")) << noSkin;

    // A skin whose mesh has no JOINTS_0, and one whose accessor runs past its buffer view.
    std::string skinned = triangle;
    skinned.replace(skinned.find(R"("nodes":[{"mesh":0}])"), 20, R"("nodes":[{"mesh":0,"skin":0},{"name":"root"}],"skins":[{"joints":[1]}])");
    writeFileAtomically(dir / "nojoints.gltf", skinned);
    const std::string noJoints = test::errorOf([&] { character::readGltf(dir / "nojoints.gltf"); });
    EXPECT_TRUE(mentions(noJoints, "nojoints.gltf") && mentions(noJoints, "missing attribute JOINTS_0")) << noJoints;
    std::string overrun = skinned;
    overrun.replace(overrun.find(R"("count":3)"), 9, R"("count":300)");
    overrun.replace(overrun.find(R"("attributes":{"POSITION":0})"), 26, R"("attributes":{"POSITION":0,"JOINTS_0":0,"WEIGHTS_0":0})");
    writeFileAtomically(dir / "overrun.gltf", overrun);
    const std::string overrunMessage = test::errorOf([&] { character::readGltf(dir / "overrun.gltf"); });
    EXPECT_TRUE(mentions(overrunMessage, "overrun.gltf")) << overrunMessage;
    EXPECT_NE(overrunMessage, "(no error)");
}

TEST(GltfRoundTrip, TheSkinnedTriangleMadeInCodeLoads) {
    const std::filesystem::path file = test::scratchDir() / "triangle.gltf";
    writeFileAtomically(file, skinnedTriangle(2).dump());
    const SkinnedMesh m = character::readGltf(file);
    EXPECT_EQ(m.jointNames, (std::vector<std::string>{"j1", "j2"}));
    EXPECT_EQ(m.vertexCount(), 3);
    EXPECT_EQ(m.triangleCount(), 1);
}

// Issue 16: byte offsets near 2^64 wrapped the bounds sum round and the reader read outside the buffer.
TEST(GltfRoundTrip, OffsetsNear2To64AreErrorsNotReadsOutsideTheBuffer) {
    nlohmann::json gltf = skinnedTriangle(1);
    gltf["accessors"][0]["byteOffset"] = 18446744073709551612ull;   // 2^64 - 4: the old bounds sum wrapped to 32
    std::string e = gltfError(gltf, "accessor-offset");
    EXPECT_TRUE(mentions(e, "accessor-offset.gltf: mesh 0 primitive 0 POSITION (accessor 0): 3 elements of 12 bytes")) << e;
    EXPECT_TRUE(mentions(e, "byteOffset 18446744073709551612, need more than 2^64 bytes of bufferView 0, which has 36")) << e;

    gltf = skinnedTriangle(1);
    gltf["bufferViews"][2]["byteOffset"] = 18446744073709551600ull;
    e = gltfError(gltf, "view-offset");
    EXPECT_TRUE(mentions(e, "view-offset.gltf: mesh 0 primitive 0 WEIGHTS_0 (accessor 2): bufferView 2 (byteOffset 18446744073709551600")) << e;
    EXPECT_TRUE(mentions(e, "lies outside its buffer (96 bytes)")) << e;

    gltf = skinnedTriangle(1);
    gltf["bufferViews"][2]["byteLength"] = 18446744073709551600ull;
    e = gltfError(gltf, "view-length");
    EXPECT_TRUE(mentions(e, "view-length.gltf: mesh 0 primitive 0 WEIGHTS_0 (accessor 2): bufferView 2")) << e;
    EXPECT_TRUE(mentions(e, "lies outside its buffer (96 bytes)")) << e;

    gltf = skinnedTriangle(1);
    gltf["bufferViews"][0]["byteStride"] = 252;   // 2 * 252 + 12 bytes for 3 positions
    e = gltfError(gltf, "stride");
    EXPECT_TRUE(mentions(e, "stride.gltf: mesh 0 primitive 0 POSITION (accessor 0): 3 elements of 12 bytes, 252 apart")) << e;
    EXPECT_TRUE(mentions(e, "need 516 bytes of bufferView 0, which has 36")) << e;
}

// Issue 16: the node hierarchy was resolved by recursion, one stack frame per ancestor (a 25,000-node
// chain overflowed the stack), and the joints were ordered by recursion and named uniquely in O(J^2).
TEST(GltfRoundTrip, DeepHierarchiesLoadWithoutRecursion) {
    nlohmann::json gltf = skinnedTriangle(25000);
    gltf["skins"][0]["joints"] = {25000};   // one joint below 24,999 plain nodes
    const std::filesystem::path dir = test::scratchDir();
    writeFileAtomically(dir / "deep-nodes.gltf", gltf.dump());
    SkinnedMesh deep;
    onSmallStack(512 * 1024, [&] { deep = character::readGltf(dir / "deep-nodes.gltf"); });
    EXPECT_EQ(deep.jointNames, (std::vector<std::string>{"j25000"}));

    const int J = 65535;
    writeFileAtomically(dir / "deep-joints.gltf", skinnedTriangle(J).dump());
    const auto start = std::chrono::steady_clock::now();
    SkinnedMesh chain;
    onSmallStack(512 * 1024, [&] {   // what `momask character info` does with it
        chain = character::readGltf(dir / "deep-joints.gltf");
        std::vector<glm::vec3> rest;
        for (const glm::mat4& w : character::restWorld(chain)) rest.push_back(glm::vec3(w[3]));
        character::guessBodyRoles(chain.jointNames, chain.jointParents, rest);
    });
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "a chain of " << J << " joints reads, and its body roles are guessed, in " << seconds << " s\n";
    EXPECT_LT(seconds, 3.0);   // linear (0.34 s); 8.9 s here while naming the joints was quadratic
    ASSERT_EQ(chain.jointCount(), J);
    for (int j = 0; j < J; ++j) ASSERT_EQ(chain.jointParents[j], j - 1) << j;
    EXPECT_EQ(chain.jointNames.back(), "j65535");

    gltf = skinnedTriangle(3);
    gltf["nodes"][3]["children"] = {1};   // 1 -> 2 -> 3 -> 1
    const std::string e = gltfError(gltf, "cycle");
    EXPECT_TRUE(mentions(e, "cycle.gltf: node ") && mentions(e, " is its own ancestor")) << e;
}

// Issue 16: "a_2", "a", "a" became "a_2", "a", "a_2".
TEST(GltfRoundTrip, RepeatedJointNamesBecomeUnique) {
    const auto namesAfterReading = [](const std::vector<std::string>& names) {
        nlohmann::json gltf = skinnedTriangle(static_cast<int>(names.size()));
        for (size_t k = 0; k < names.size(); ++k) gltf["nodes"][k + 1]["name"] = names[k];
        const std::filesystem::path file = test::scratchDir() / "names.gltf";
        writeFileAtomically(file, gltf.dump());
        return character::readGltf(file).jointNames;
    };
    using Names = std::vector<std::string>;
    EXPECT_EQ(namesAfterReading({"a_2", "a", "a"}), (Names{"a_2", "a", "a_3"}));
    EXPECT_EQ(namesAfterReading({"a", "a", "a_1", "a"}), (Names{"a", "a_2", "a_1", "a_3"}));
    EXPECT_EQ(namesAfterReading({"b", "a", "b", "b_2", "b_3"}), (Names{"b", "a", "b_4", "b_2", "b_3"}));
}

// Issue 16: counts were allocated before they were checked against the bytes behind them
// (1.2 GB for 2^23 MAT4 without a bufferView; 2^28 of them threw std::bad_alloc).
TEST(GltfRoundTrip, AccessorCountsAreCheckedBeforeAllocating) {
    const double peakBefore = test::peakResidentMegabytes();
    for (const size_t count : {size_t{1} << 23, size_t{1} << 28}) {
        const std::string e = gltfError(withZeroFilledInverseBinds(count), "zero-filled");
        EXPECT_TRUE(mentions(e, "zero-filled.gltf: skin 0 inverseBindMatrices (accessor 3): count " + std::to_string(count) +
                                    " without a bufferView (zeros): at most 1048576 such elements are read")) << e;
    }
    nlohmann::json gltf = skinnedTriangle(1);
    gltf["accessors"][2]["count"] = size_t{1} << 24;
    const std::string e = gltfError(gltf, "long-weights");
    EXPECT_TRUE(mentions(e, "long-weights.gltf: mesh 0 primitive 0 WEIGHTS_0 (accessor 2): 16777216 elements of 16 bytes")) << e;
    EXPECT_TRUE(mentions(e, "need 268435456 bytes of bufferView 2, which has 48")) << e;
    EXPECT_LE(test::peakResidentMegabytes() - peakBefore, 256.0);
}

// Primitives that share accessors multiply the vertices without adding bytes: five of 4,000,000
// zero-filled vertices loaded 20 million; the sum is capped before any vertex is read.
TEST(GltfRoundTrip, PrimitivesSharingAccessorsAreCappedBeforeReading) {
    nlohmann::json gltf = skinnedTriangle(1);
    for (const char* type : {"VEC3", "VEC4", "VEC4"})
        gltf["accessors"].push_back({{"componentType", 5126}, {"count", 4000000}, {"type", type}});
    const nlohmann::json primitive = {{"attributes", {{"POSITION", 3}, {"JOINTS_0", 4}, {"WEIGHTS_0", 5}}}};
    gltf["accessors"][4]["componentType"] = 5121;
    gltf["meshes"][0]["primitives"] = std::vector<nlohmann::json>(5, primitive);
    const double peakBefore = test::peakResidentMegabytes();
    const std::string e = gltfError(gltf, "shared");
    EXPECT_TRUE(mentions(e, "shared.gltf: the triangle primitives of the meshes using skin 0 hold more than 16777216 vertices")) << e;
    EXPECT_LE(test::peakResidentMegabytes() - peakBefore, 256.0);
}

// Issue 16: a std::bad_alloc (or any other std::exception) left readGltf; run out of memory on
// purpose, in a child process whose address space is limited, and expect a momask::Error.
TEST(GltfRoundTripDeathTest, RunningOutOfMemoryIsAnErrorNamingTheFile) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const std::filesystem::path file = test::scratchDir() / "big-zero-filled.gltf";
    writeFileAtomically(file, withZeroFilledInverseBinds(size_t{1} << 20).dump());   // 128 MB of doubles: allowed, but not here
    const auto readWithLittleMemory = [&] {
        const rlim_t limit = static_cast<rlim_t>((addressSpaceMegabytes() + 48.0) * 1024 * 1024);
        const rlimit addressSpace{limit, limit};
        setrlimit(RLIMIT_AS, &addressSpace);
        try {
            character::readGltf(file);
        } catch (const Error& e) {
            std::cerr << e.what() << "\n";
            std::exit(0);
        }
        std::exit(1);
    };
    EXPECT_EXIT(readWithLittleMemory(), ::testing::ExitedWithCode(0), "big-zero-filled.gltf: not enough memory to read it \\(std::bad_alloc\\)");
}

TEST(GltfRoundTrip, KhronosSkinnedSamplesLoad) {
    const auto data = test::mocapDir();
    const std::filesystem::path dir = data ? *data / "gltf-samples" : std::filesystem::path();
    if (!data || !std::filesystem::exists(dir / "CesiumMan.glb"))
        GTEST_SKIP() << "needs ../shared/data/gltf-samples (unpacked into the build tree as mocap/gltf-samples); not present on this machine";
    const std::filesystem::path scratch = test::scratchDir();
    struct Sample { const char* file; int joints; float centimetresPerUnit; float minHeight, maxHeight; };
    for (const Sample& s : {Sample{"RiggedSimple.glb", 2, 100.0f, 100.0f, 1000.0f}, Sample{"RiggedFigure.glb", 19, 100.0f, 100.0f, 250.0f},
                            Sample{"CesiumMan.glb", 19, 100.0f, 130.0f, 180.0f}, Sample{"Fox.glb", 24, 1.0f, 50.0f, 120.0f}}) {
        SCOPED_TRACE(s.file);
        character::GltfReadOptions options;
        options.centimetresPerUnit = s.centimetresPerUnit;
        SkinnedMesh m;
        ASSERT_NO_THROW(m = character::readGltf(dir / s.file, options));
        EXPECT_EQ(m.jointCount(), s.joints);
        glm::vec3 lo(1e30f), hi(-1e30f);
        for (const glm::vec3& p : m.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
        std::cout << s.file << ": " << m.jointCount() << " joints, " << m.vertexCount() << " vertices, " << m.triangleCount()
                  << " triangles, bounds (" << lo.x << ", " << lo.y << ", " << lo.z << ") - (" << hi.x << ", " << hi.y << ", " << hi.z
                  << ") cm, colours " << (m.colors.empty() ? "none" : "yes") << "\n";
        EXPECT_GT(hi.y - lo.y, s.minHeight);   // Y up after the files' root transforms
        EXPECT_LT(hi.y - lo.y, s.maxHeight);
        // The rest pose of these files is their bind pose: skinning with it leaves the mesh in place.
        const std::vector<glm::vec3> skinned = character::skinPositions(m, character::restWorld(m));
        float worst = 0.0f;
        for (size_t v = 0; v < skinned.size(); ++v) worst = std::max(worst, glm::length(skinned[v] - m.positions[v]));
        std::cout << "  rest-pose skinning moves vertices by at most " << worst << " cm\n";
        // Our writer takes it and our reader gives it back.
        const std::filesystem::path out = scratch / s.file;
        character::GlbOptions w;
        w.metresPerUnit = 1.0f / s.centimetresPerUnit;
        ASSERT_NO_THROW(character::writeGlb(m, out, std::nullopt, w));
        const SkinnedMesh back = character::readGltf(out, options);
        EXPECT_EQ(back.jointNames, m.jointNames);
        EXPECT_EQ(back.vertexCount(), m.vertexCount());
    }
}
