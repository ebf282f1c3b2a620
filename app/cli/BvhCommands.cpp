// momask bvh info FILE | momask bvh roundtrip IN.bvh OUT.bvh
#include <cstdio>
#include <string>

#include "app/cli/Command.h"
#include "engine/features/FeatureCodec.h"
#include "engine/features/RoundTrip.h"
#include "engine/motion/Bvh.h"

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
        "roundtrip", "BVH -> feature rows -> BVH; writes OUT and prints the joint-position error in cm");
    roundtrip->add_option("IN", inPath, "input BVH")->required()->check(CLI::ExistingFile);
    roundtrip->add_option("OUT", outPath, "output BVH")->required();
    roundtrip->callback([] {
        const motion::Motion source = motion::readBvh(inPath);
        const features::FeatureCodec codec(source.skeleton());
        features::FeatureAnchor anchor;
        const features::FeatureRows rows = codec.encode(source, &anchor);
        motion::writeBvh(codec.decode(rows, source.fps(), &anchor), outPath);
        const features::PositionError e = features::comparePositions(source, motion::readBvh(outPath));
        std::printf("%s -> %d x %d feature rows -> %s\njoint-position error over %d frames x %d joints: max %.4f cm "
                    "(frame %d, joint %s), mean %.5f cm\n",
                    inPath.c_str(), rows.frames, rows.layout.dim(), outPath.c_str(), e.frames, e.joints, e.maxCm,
                    e.worstFrame, source.skeleton().joint(e.worstJoint).name.c_str(), e.meanCm);
    });
}

}  // namespace momask::cli
