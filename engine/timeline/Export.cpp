#include "engine/timeline/Export.h"

#include <cmath>

#include "engine/character/GltfWriter.h"
#include "engine/motion/Bvh.h"
#include "engine/motion/Resample.h"
#include "engine/timeline/CharacterBake.h"
#include "engine/timeline/FootPlanter.h"
#include "engine/util/Error.h"

namespace momask::timeline {

motion::Motion prepareForExport(const motion::Motion& source, const ExportOptions& options) {
    if (source.frameCount() <= 0) throw Error("export: the motion has no frames");
    motion::Motion m = source;
    if (options.fps) {
        if (!(*options.fps > 0.0f) || !std::isfinite(*options.fps) || *options.fps > 1000.0f)
            throw Error("export: fps must be in (0, 1000], got " + std::to_string(*options.fps));
        if (std::fabs(*options.fps - m.fps()) > 1e-4f * m.fps()) m = motion::resample(m, *options.fps);
    }
    if (options.footSkateCleanup && m.frameCount() >= 2) {
        std::optional<FootPlanter> planter;
        try {
            planter.emplace(m.skeleton());
        } catch (const Error& e) {
            throw Error(std::string("export: foot-skate cleanup needs the feet of the skeleton: ") + e.what());
        }
        planter->plant(m, planter->contacts(m));
    }
    if (!options.rootMotion) {
        const glm::vec3 first = m.rootPosition(0);
        for (int t = 0; t < m.frameCount(); ++t) m.rootPosition(t).x = first.x, m.rootPosition(t).z = first.z;
    }
    return m;
}

motion::Motion scaleLengths(const motion::Motion& source, float factor) {
    motion::Motion m = source;
    motion::Skeleton& s = m.skeleton();
    for (int j = 0; j < s.jointCount(); ++j) s.setOffset(j, s.joint(j).offset * factor);
    std::vector<motion::Joint> joints = s.joints();
    bool ends = false;
    for (motion::Joint& j : joints)
        if (j.endSite) *j.endSite *= factor, ends = true;
    if (ends) {
        motion::Motion scaled(motion::Skeleton(std::move(joints)), m.frameCount(), m.fps());
        for (int t = 0; t < m.frameCount(); ++t)
            for (int j = 0; j < m.jointCount(); ++j) scaled.localRotation(t, j) = m.localRotation(t, j);
        m = std::move(scaled);
    }
    for (int t = 0; t < m.frameCount(); ++t) m.rootPosition(t) = source.rootPosition(t) * factor;
    return m;
}

void exportBvh(const motion::Motion& motion, const std::filesystem::path& file, const ExportOptions& options) {
    motion::Motion m = prepareForExport(motion, options);
    if (options.units.value_or(LengthUnit::Centimetres) == LengthUnit::Metres) m = scaleLengths(m, 0.01f);
    motion::writeBvh(m, file);
}

void exportGlb(const character::SkinnedMesh& mesh, const character::CharacterRig* rig, const motion::Motion& motion,
               const std::filesystem::path& file, const ExportOptions& options) {
    const motion::Motion m = prepareForExport(motion, options);
    character::GlbOptions glb;
    glb.metresPerUnit = options.units.value_or(LengthUnit::Metres) == LengthUnit::Metres ? 0.01f : 1.0f;
    glb.rootMotion = options.rootMotion;
    if (rig) writeGlb(mesh, file, bakeCharacterMotion(mesh, *rig, m), glb);
    else writeGlb(mesh, file, m, glb);
}

}  // namespace momask::timeline
