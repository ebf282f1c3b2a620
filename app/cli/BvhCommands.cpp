// momask bvh info FILE | momask bvh roundtrip IN.bvh OUT.bvh | momask bvh roundtrip FOLDER | momask bvh retarget IN.bvh OUT.bvh
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/cli/Command.h"
#include "app/cli/ProgressBar.h"
#include "engine/character/GltfReader.h"
#include "engine/features/FeatureCodec.h"
#include "engine/features/RoundTrip.h"
#include "engine/motion/Bvh.h"
#include "engine/motion/ForwardKinematics.h"
#include "engine/timeline/Retarget.h"
#include "engine/util/AssetPaths.h"
#include "engine/util/Error.h"

namespace momask::cli {
namespace {

void printInfo(const std::string& path) {
    const motion::Motion m = motion::readBvh(path);
    const motion::Skeleton& s = m.skeleton();
    std::printf("%s\n  frames %d at %.3g fps (%.2f s)\n  joints %d, root '%s'\n", path.c_str(), m.frameCount(), m.fps(),
                m.durationSeconds(), s.jointCount(), s.joint(0).name.c_str());
    for (int j = 0; j < s.jointCount(); ++j) {
        const motion::Joint& joint = s.joint(j);
        std::printf("  %2d %-16s parent %-16s offset (%.2f, %.2f, %.2f) order %s%s\n", j, joint.name.c_str(),
                    joint.parent >= 0 ? s.joint(joint.parent).name.c_str() : "-", joint.offset.x, joint.offset.y,
                    joint.offset.z, joint.rotationOrder.c_str(), joint.endSite ? " +end site" : "");
    }
    if (m.frameCount() > 0) {
        const glm::vec3 a = m.rootPosition(0), b = m.rootPosition(m.frameCount() - 1);
        std::printf("  root from (%.1f, %.1f, %.1f) to (%.1f, %.1f, %.1f)\n", a.x, a.y, a.z, b.x, b.y, b.z);
    }
}

void roundTripFile(const std::string& in, const std::string& out) {
    const motion::Motion source = motion::readBvh(in);
    const features::FeatureCodec codec(source.skeleton());
    features::FeatureAnchor anchor;
    const features::FeatureRows rows = codec.encode(source, &anchor);
    motion::writeBvh(codec.decode(rows, source.fps(), &anchor), out);
    const features::PositionError e = features::comparePositions(source, motion::readBvh(out));
    std::printf("%s -> %d x %d feature rows -> %s\njoint-position error over %d frames x %d joints: max %.4f cm "
                "(frame %d, joint %s), mean %.5f cm\n",
                in.c_str(), rows.frames, rows.layout.dim(), out.c_str(), e.frames, e.joints, e.maxCm, e.worstFrame,
                source.skeleton().joint(e.worstJoint).name.c_str(), e.meanCm);
}

// Every .bvh below `folder`, in path order; files that do not parse are listed, not fatal.
void roundTripFolder(const std::string& folder) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(folder))
        if (entry.is_regular_file() && entry.path().extension() == ".bvh") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) throw Error(folder + ": no .bvh files below this folder");
    const auto start = std::chrono::steady_clock::now();
    double worst = 0.0, weightedMean = 0.0;
    long samples = 0, frames = 0;
    std::string worstFile;
    std::vector<std::string> failures;
    ProgressBar bar("round trip");
    for (size_t i = 0; i < files.size(); ++i) {
        try {
            const features::PositionError e = features::bvhRoundTrip(files[i]);
            if (e.maxCm >= worst) {
                worst = e.maxCm;
                worstFile = files[i].string();
            }
            weightedMean += e.meanCm * e.frames * e.joints;
            samples += static_cast<long>(e.frames) * e.joints;
            frames += e.frames;
        } catch (const Error& e) {
            failures.push_back(e.what());
        }
        bar.update(static_cast<long>(i + 1), static_cast<long>(files.size()));
    }
    bar.finish();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%zu files, %ld frames in %.1f s: joint-position error max %.5f cm (%s), mean %.2e cm\n",
                files.size() - failures.size(), frames, seconds, worst, worstFile.c_str(),
                samples ? weightedMean / samples : 0.0);
    for (const std::string& f : failures) std::printf("  failed: %s\n", f.c_str());
    if (!failures.empty()) throw Error(std::to_string(failures.size()) + " of " + std::to_string(files.size()) + " files failed");
}

void retargetFile(const std::string& in, const std::string& out, float fps) {
    const motion::Motion take = motion::readBvh(in);
    const character::SkinnedMesh ours = character::readGltf(findAsset("characters/default.glb"));
    const motion::Motion result = timeline::retargetToOurSkeleton(take, ours, fps);
    motion::writeBvh(result, out);
    const std::vector<std::vector<glm::vec3>> p = motion::jointPositions(result);
    float lowest = 1e9f;
    for (const auto& frame : p)
        for (const glm::vec3& joint : frame) lowest = std::min(lowest, joint.y);
    std::printf("%s (%d joints, %d frames at %.3g fps) -> %s: our %d-joint skeleton, %d frames at %.3g fps, lowest joint %.1f cm\n",
                in.c_str(), take.jointCount(), take.frameCount(), take.fps(), out.c_str(), result.jointCount(), result.frameCount(),
                result.fps(), lowest);
}

}  // namespace

void addBvhCommands(CLI::App& app) {
    CLI::App* bvh = app.add_subcommand("bvh", "Inspect and convert BVH files");
    bvh->require_subcommand(1);

    static std::string infoPath;
    CLI::App* info = bvh->add_subcommand("info", "Print the skeleton and timing of a BVH file");
    info->add_option("FILE", infoPath, "BVH file")->required()->check(CLI::ExistingFile);
    info->callback([] { printInfo(infoPath); });

    static std::string inPath, outPath;
    CLI::App* roundtrip = bvh->add_subcommand(
        "roundtrip",
        "BVH -> feature rows -> BVH: writes OUT and prints the joint-position error in cm; with a folder as IN, "
        "checks every .bvh below it and prints the worst and mean error");
    roundtrip->add_option("IN", inPath, "input BVH, or a folder of them")->required()->check(CLI::ExistingPath);
    roundtrip->add_option("OUT", outPath, "output BVH (when IN is a file)");
    static std::string retargetIn, retargetOut;
    static float retargetFps = 30.0f;
    CLI::App* retarget = bvh->add_subcommand(
        "retarget", "A take on another humanoid skeleton (CMU, Mixamo, ...) onto our model skeleton, at our proportions");
    retarget->add_option("IN", retargetIn, "input BVH")->required()->check(CLI::ExistingFile);
    retarget->add_option("OUT", retargetOut, "output BVH on our skeleton")->required();
    retarget->add_option("--fps", retargetFps, "frame rate of the output (the model's: 30)")->check(CLI::PositiveNumber);
    retarget->callback([] { retargetFile(retargetIn, retargetOut, retargetFps); });

    roundtrip->callback([] {
        if (std::filesystem::is_directory(inPath)) {
            roundTripFolder(inPath);
            return;
        }
        if (outPath.empty()) throw Error("bvh roundtrip: OUT is required when IN is a file");
        roundTripFile(inPath, outPath);
    });
}

}  // namespace momask::cli
