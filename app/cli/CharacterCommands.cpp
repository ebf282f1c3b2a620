// momask character build [--model DIR] [--pose FILE.bvh --frame N] -o OUT.glb
// momask character info FILE.glb|FILE.gltf [--units-cm C]
#include <cstdio>
#include <string>

#include "app/cli/Command.h"
#include "engine/character/BodyRoles.h"
#include "engine/character/CharacterBuilder.h"
#include "engine/character/GltfReader.h"
#include "engine/character/GltfWriter.h"
#include "engine/character/StandingPose.h"
#include "engine/model/ModelDirectory.h"
#include "engine/model/MotionModel.h"
#include "engine/motion/Bvh.h"
#include "engine/util/Error.h"

namespace momask::cli {
namespace {

struct BuildArgs {
    std::string model, pose, out;
    int frame = 0;
};

void build(const BuildArgs& a) {
    const std::filesystem::path dir = a.model.empty() ? model::defaultModelDirectory(model::executableDirectory()) : std::filesystem::path(a.model);
    motion::Skeleton skeleton = model::ModelDirectory(dir).skeleton();
    const glm::vec3 root = skeleton.joint(0).offset;
    skeleton.setOffset(0, {0.0f, root.y, 0.0f});   // the mannequin stands at the origin (motions place the root themselves)
    std::vector<glm::quat> example;
    if (!a.pose.empty()) {
        const motion::Motion m = motion::readBvh(a.pose);
        for (const motion::Joint& j : skeleton.joints())
            if (m.skeleton().find(j.name) < 0) throw Error(a.pose + ": has no joint '" + j.name + "' of the model skeleton");
        if (a.frame < 0 || a.frame >= m.frameCount())
            throw Error("--frame " + std::to_string(a.frame) + ": " + a.pose + " has " + std::to_string(m.frameCount()) + " frames");
        for (const motion::Joint& j : skeleton.joints()) example.push_back(m.localRotation(a.frame, m.skeleton().find(j.name)));
    }
    const std::vector<glm::quat> bind = character::standingPose(skeleton, character::skeletonRoles(skeleton), example);
    const character::SkinnedMesh mesh = character::buildCharacter(skeleton, bind);
    character::writeGlb(mesh, a.out);
    std::printf("%s: %d joints, %d vertices, %d triangles, bind pose from %s (model %s)\n", a.out.c_str(), mesh.jointCount(),
                mesh.vertexCount(), mesh.triangleCount(), a.pose.empty() ? "the skeleton's axes" : (a.pose + " frame " + std::to_string(a.frame)).c_str(),
                dir.c_str());
}

void info(const std::string& file, float unitsCm) {
    const character::SkinnedMesh mesh = character::readGltf(file, {unitsCm});
    std::vector<glm::vec3> rest;
    for (const glm::mat4& w : character::restWorld(mesh)) rest.push_back(glm::vec3(w[3]));
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const glm::vec3& p : mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    std::printf("%s\n  %d joints, %d vertices, %d triangles\n  bounds (%.1f, %.1f, %.1f) .. (%.1f, %.1f, %.1f) cm\n", file.c_str(),
                mesh.jointCount(), mesh.vertexCount(), mesh.triangleCount(), lo.x, lo.y, lo.z, hi.x, hi.y, hi.z);
    const character::BodyRoleGuess g = character::guessBodyRoles(mesh.jointNames, mesh.jointParents, rest);
    std::printf("  body roles (from %s):\n", g.fromNames ? "joint names" : "the rest pose's structure");
    for (int r = 0; r < character::kBodyRoleCount; ++r) {
        const int j = g.roles[r];
        std::printf("    %-16s %s\n", character::bodyRoleName(static_cast<character::BodyRole>(r)), j >= 0 ? mesh.jointNames[j].c_str() : "-");
    }
}

}  // namespace

void addCharacterCommands(CLI::App& app) {
    CLI::App* group = app.add_subcommand("character", "Make and inspect skinned characters (glTF 2.0)");
    group->require_subcommand(1);

    static BuildArgs b;
    CLI::App* buildCmd = group->add_subcommand("build", "Build the default mannequin around a model's skeleton and write it as .glb");
    buildCmd->add_option("--model", b.model, "model directory whose skeleton to use (default: the shipped one)");
    buildCmd->add_option("--pose", b.pose, "BVH on the model skeleton whose frame gives the joints' twist (optional)")->check(CLI::ExistingFile);
    buildCmd->add_option("--frame", b.frame, "frame of --pose");
    buildCmd->add_option("-o,--out", b.out, "output .glb")->required();
    buildCmd->callback([] { build(b); });

    static std::string file;
    static float unitsCm = 100.0f;
    CLI::App* infoCmd = group->add_subcommand("info", "Print a character's joints, size and guessed body roles");
    infoCmd->add_option("file", file, ".glb or .gltf")->required()->check(CLI::ExistingFile);
    infoCmd->add_option("--units-cm", unitsCm, "centimetres per file unit (glTF: metres = 100)")->check(CLI::PositiveNumber);
    infoCmd->callback([] { info(file, unitsCm); });
}

}  // namespace momask::cli
