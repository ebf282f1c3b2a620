// momask export IN.bvh|PROJECT.momask -o OUT.glb|OUT.bvh [--character FILE.glb] [--character-units C]
//               [--fps N] [--units cm|m] [--in-place] [--foot-cleanup]
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "app/cli/Command.h"
#include "engine/character/GltfReader.h"
#include "engine/motion/Bvh.h"
#include "engine/timeline/CharacterMapping.h"
#include "engine/timeline/Export.h"
#include "engine/timeline/ProjectFile.h"
#include "engine/util/AssetPaths.h"
#include "engine/util/Error.h"

namespace momask::cli {
namespace {

struct ExportArgs {
    std::string in, out, character, units;
    float characterUnits = 100.0f;
    float fps = 0.0f;
    bool inPlace = false, footCleanup = false;
};

std::string lowerExtension(const std::filesystem::path& p) {
    std::string e = p.extension().string();
    for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

// The motion to export and, for a project, its character binding.
motion::Motion readInput(const std::filesystem::path& in, std::optional<timeline::CharacterBinding>& binding) {
    if (lowerExtension(in) != ".momask") return motion::readBvh(in);
    const timeline::Project project = timeline::loadProject(in);
    if (project.timeline.empty()) throw Error(in.string() + ": the project has no clips to export");
    timeline::RenderedTrack track = project.timeline.render();
    for (const std::string& note : track.notes) std::printf("note: %s\n", note.c_str());
    if (project.character) {
        binding = project.character;
        if (binding->file.is_relative()) binding->file = in.parent_path() / binding->file;
    }
    return std::move(track.motion);
}

void runExport(const ExportArgs& a) {
    const std::filesystem::path in = a.in, out = a.out;
    const std::string kind = lowerExtension(out);
    if (kind != ".glb" && kind != ".bvh") throw Error(out.string() + ": the output must end in .glb or .bvh");
    std::optional<timeline::CharacterBinding> binding;
    const motion::Motion m = readInput(in, binding);

    timeline::ExportOptions options;
    if (a.fps > 0.0f) options.fps = a.fps;
    if (a.units == "cm") options.units = timeline::LengthUnit::Centimetres;
    else if (a.units == "m") options.units = timeline::LengthUnit::Metres;
    options.rootMotion = !a.inPlace;
    options.footSkateCleanup = a.footCleanup;

    if (kind == ".bvh") {
        if (!a.character.empty()) std::printf("note: --character is ignored for BVH output\n");
        timeline::exportBvh(m, out, options);
    } else {
        std::optional<character::SkinnedMesh> defaultCharacter;
        try {
            defaultCharacter = character::readGltf(findAsset("characters/default.glb"));
        } catch (const Error&) {
            if (a.character.empty() && !binding) throw;   // the default character is what we would export
        }
        const character::SkinnedMesh* fallback = defaultCharacter ? &*defaultCharacter : nullptr;
        if (!a.character.empty()) {
            binding = timeline::CharacterBinding{a.character, a.characterUnits, {}};   // the command line wins, mapping guessed
        }
        if (binding) {
            const character::SkinnedMesh mesh = character::readGltf(binding->file, {binding->centimetresPerUnit});
            const character::CharacterRig rig = timeline::makeCharacterRig(mesh, m.skeleton(), fallback, binding->jointMap);
            int mapped = 0;
            for (int s : rig.sourceOf()) mapped += s >= 0;
            std::printf("character %s: %d joints, %d driven by the motion (scale %.3f)\n", binding->file.string().c_str(),
                        mesh.jointCount(), mapped, rig.scale());
            timeline::exportGlb(mesh, &rig, m, out, options);
        } else if (timeline::sameJointLayout(*defaultCharacter, m.skeleton())) {
            timeline::exportGlb(*defaultCharacter, nullptr, m, out, options);
        } else {
            const character::CharacterRig rig = timeline::makeCharacterRig(*defaultCharacter, m.skeleton(), fallback);
            timeline::exportGlb(*defaultCharacter, &rig, m, out, options);
        }
    }
    const float fps = options.fps.value_or(m.fps());
    std::printf("%s -> %s: %d frames at %.3g fps (%.2f s), %s%s%s\n", in.string().c_str(), out.string().c_str(),
                static_cast<int>(std::lround(m.durationSeconds() * fps)), fps, m.durationSeconds(),
                options.units ? (a.units == "m" ? "metres" : "centimetres") : (kind == ".bvh" ? "centimetres" : "metres"),
                options.rootMotion ? "" : ", in place", options.footSkateCleanup ? ", feet planted" : "");
}

}  // namespace

void addExportCommands(CLI::App& app) {
    static ExportArgs a;
    CLI::App* cmd = app.add_subcommand(
        "export",
        "Export a BVH or a whole .momask project (its rendered timeline) as BVH or glTF 2.0 (.glb with a skinned character)");
    cmd->add_option("IN", a.in, "input .bvh or .momask project")->required()->check(CLI::ExistingFile);
    cmd->add_option("-o,--out", a.out, "output .glb or .bvh")->required();
    cmd->add_option("--character", a.character,
                    ".glb/.gltf character to drive (default: the project's character, else the default mannequin)")
        ->check(CLI::ExistingFile);
    cmd->add_option("--character-units", a.characterUnits, "centimetres per unit of --character (glTF: metres = 100)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--fps", a.fps, "resample to this frame rate (default: the motion's)")->check(CLI::PositiveNumber);
    cmd->add_option("--units", a.units, "lengths in the output: cm or m (default: BVH cm, glTF m)")->check(CLI::IsMember({"cm", "m"}));
    cmd->add_flag("--in-place", a.inPlace, "hold the root's X and Z at the first frame's (no root motion)");
    cmd->add_flag("--foot-cleanup", a.footCleanup, "plant the feet where contacts say so (two-bone IK), removing foot skate");
    cmd->callback([] { runExport(a); });
}

}  // namespace momask::cli
