#include "engine/timeline/ProjectFile.h"

#include <cmath>
#include <limits>

#include "engine/timeline/MotionJson.h"
#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"

namespace momask::timeline {
namespace {

using nlohmann::json;

// `where` is a field path ("FILE: clips[2]": a member is ".key") or a file prefix ("FILE: ").
const json& field(const json& o, const char* key, const std::string& where) {
    if (!o.contains(key)) throw Error(where + (!where.empty() && where.back() == ' ' ? "" : ".") + key + ": missing");
    return o[key];
}

std::string stringAt(const json& v, const std::string& where) {
    if (!v.is_string()) throw Error(where + ": expected a string, got " + std::string(v.type_name()));
    return v.get<std::string>();
}

double numberAt(const json& v, const std::string& where) {
    if (!v.is_number()) throw Error(where + ": expected a number, got " + std::string(v.type_name()));
    const double d = v.get<double>();
    if (!std::isfinite(d)) throw Error(where + ": the number is not finite");
    return d;
}

constexpr long long kIntMax = std::numeric_limits<int>::max();

json settingsJson(const GenerationSettings& s) {
    return {{"prompt", s.prompt}, {"seconds", compactNumber(s.seconds)}, {"seed", s.seed}, {"steps", s.steps},
            {"guidance", compactNumber(s.guidance)}};
}

GenerationSettings settingsFrom(const json& v, const std::string& where) {
    if (!v.is_object()) throw Error(where + ": expected an object");
    GenerationSettings s;
    s.prompt = stringAt(field(v, "prompt", where), where + ".prompt");
    s.seconds = static_cast<float>(numberAt(field(v, "seconds", where), where + ".seconds"));
    if (!(s.seconds > 0.0f)) throw Error(where + ".seconds: must be positive");
    const json& seed = field(v, "seed", where);
    if (!seed.is_number_unsigned() && !(seed.is_number_integer() && seed.get<long long>() >= 0))
        throw Error(where + ".seed: expected a non-negative integer");
    s.seed = seed.get<std::uint64_t>();
    s.steps = static_cast<int>(integerAt(field(v, "steps", where), where + ".steps", 1, 10000));
    s.guidance = static_cast<float>(numberAt(field(v, "guidance", where), where + ".guidance"));
    return s;
}

}  // namespace

json projectToJson(const Project& p) {
    const Timeline& t = p.timeline;
    json clips = json::array(), transitions = json::array();
    for (const Clip& c : t.clips()) {
        json o = {{"id", c.id}, {"name", c.name}, {"source", c.source}, {"trim", {c.trimFirst, c.trimLast}},
                  {"motion", motionToJson(*c.motion)}};
        if (c.settings) o["settings"] = settingsJson(*c.settings);
        clips.push_back(std::move(o));
    }
    for (const Transition& tr : t.transitions()) {
        json o = {{"kind", transitionKindName(tr.kind)}, {"window_seconds", compactNumber(tr.windowSeconds)}};
        if (tr.prompt) o["prompt"] = *tr.prompt;
        if (tr.generated) o["generated"] = motionToJson(*tr.generated);
        transitions.push_back(std::move(o));
    }
    json character = nullptr;
    if (p.character) {
        character = {{"file", p.character->file.generic_string()},
                     {"centimetres_per_unit", compactNumber(p.character->centimetresPerUnit)},
                     {"joint_map", p.character->jointMap}};
    }
    return {{"format", "momask-project"},
            {"version", kProjectFormatVersion},
            {"fps", compactNumber(t.fps())},
            {"skeleton", t.empty() ? json(nullptr) : skeletonToJson(t.skeleton())},
            {"next_clip_number", t.nextIdNumber()},
            {"clips", std::move(clips)},
            {"transitions", std::move(transitions)},
            {"character", std::move(character)},
            {"view", p.view.is_null() ? json::object() : p.view}};
}

Project projectFromJson(const json& v, const std::string& where) {
    if (!v.is_object()) throw Error(where + ": expected a JSON object (a .momask project)");
    if (!v.contains("format") || v["format"] != "momask-project") throw Error(where + ": format: expected \"momask-project\"");
    const std::string at = where + ": ";
    const long long version = integerAt(field(v, "version", at), at + "version", 1, kIntMax);
    if (version > kProjectFormatVersion)
        throw Error(where + ": version: the file is format " + std::to_string(version) + ", this build reads up to " +
                    std::to_string(kProjectFormatVersion) + " (a newer MoMask Studio wrote it)");
    const double fps = numberAt(field(v, "fps", at), at + "fps");
    if (!(fps > 0.0) || fps > 1000.0) throw Error(at + "fps: expected 0 < fps <= 1000, got " + std::to_string(fps));
    Project p;
    p.timeline = Timeline(static_cast<float>(fps));
    const json& clips = field(v, "clips", at);
    if (!clips.is_array()) throw Error(at + "clips: expected an array");
    const json& transitions = field(v, "transitions", at);
    if (!transitions.is_array()) throw Error(at + "transitions: expected an array");
    if (!clips.empty() && transitions.size() != clips.size() - 1)
        throw Error(at + "transitions: expected " + std::to_string(clips.size() - 1) + " transitions for " +
                    std::to_string(clips.size()) + " clips, got " + std::to_string(transitions.size()));
    if (clips.empty() && !transitions.empty()) throw Error(at + "transitions: expected none for a project without clips");

    motion::Skeleton skeleton;
    if (!clips.empty()) skeleton = skeletonFromJson(field(v, "skeleton", at), at + "skeleton");

    std::vector<Transition> parsedTransitions;
    for (size_t i = 0; i < transitions.size(); ++i) {
        const std::string w = at + "transitions[" + std::to_string(i) + "]";
        const json& o = transitions[i];
        if (!o.is_object()) throw Error(w + ": expected an object");
        Transition tr;
        tr.kind = parseTransitionKind(stringAt(field(o, "kind", w), w + ".kind"), w + ".kind");
        tr.windowSeconds = static_cast<float>(numberAt(field(o, "window_seconds", w), w + ".window_seconds"));
        if (o.contains("prompt") && !o["prompt"].is_null()) tr.prompt = stringAt(o["prompt"], w + ".prompt");
        if (o.contains("generated") && !o["generated"].is_null())
            tr.generated = std::make_shared<const motion::Motion>(motionFromJson(o["generated"], skeleton, w + ".generated"));
        parsedTransitions.push_back(std::move(tr));
    }
    for (size_t i = 0; i < clips.size(); ++i) {
        const std::string w = at + "clips[" + std::to_string(i) + "]";
        const json& o = clips[i];
        if (!o.is_object()) throw Error(w + ": expected an object");
        Clip c;
        c.id = stringAt(field(o, "id", w), w + ".id");
        if (c.id.empty()) throw Error(w + ".id: must not be empty");
        c.name = stringAt(field(o, "name", w), w + ".name");
        c.source = o.contains("source") ? stringAt(o["source"], w + ".source") : std::string();
        if (o.contains("settings") && !o["settings"].is_null()) c.settings = settingsFrom(o["settings"], w + ".settings");
        c.motion = std::make_shared<const motion::Motion>(motionFromJson(field(o, "motion", w), skeleton, w + ".motion"));
        const json& trim = field(o, "trim", w);
        if (!trim.is_array() || trim.size() != 2) throw Error(w + ".trim: expected [first, last]");
        c.trimFirst = static_cast<int>(integerAt(trim[0], w + ".trim[0]", 0, c.motion->frameCount()));
        c.trimLast = static_cast<int>(integerAt(trim[1], w + ".trim[1]", 0, c.motion->frameCount()));
        if (c.trimLast - c.trimFirst < 2)
            throw Error(w + ".trim: [" + std::to_string(c.trimFirst) + ", " + std::to_string(c.trimLast) + ") must lie in 0.." +
                        std::to_string(c.motion->frameCount()) + " and hold at least 2 frames");
        try {
            p.timeline.add(std::move(c), i > 0 ? parsedTransitions[i - 1] : Transition{});
        } catch (const Error& e) {
            throw Error(w + ": " + e.what());
        }
    }
    // add() clears generated windows of transitions it creates; put the stored ones back.
    for (size_t i = 0; i < parsedTransitions.size(); ++i) {
        try {
            p.timeline.setTransition(static_cast<int>(i), parsedTransitions[i]);
        } catch (const Error& e) {
            throw Error(at + "transitions[" + std::to_string(i) + "]: " + e.what());
        }
    }
    if (v.contains("next_clip_number")) {
        p.timeline.setNextIdNumber(static_cast<int>(integerAt(v["next_clip_number"], at + "next_clip_number", 1, kIntMax)));
    }
    if (v.contains("character") && !v["character"].is_null()) {
        const std::string w = at + "character";
        const json& o = v["character"];
        if (!o.is_object()) throw Error(w + ": expected an object or null");
        CharacterBinding b;
        b.file = stringAt(field(o, "file", w), w + ".file");
        if (o.contains("centimetres_per_unit")) {
            b.centimetresPerUnit = static_cast<float>(numberAt(o["centimetres_per_unit"], w + ".centimetres_per_unit"));
            if (!(b.centimetresPerUnit > 0.0f)) throw Error(w + ".centimetres_per_unit: must be positive");
        }
        if (o.contains("joint_map")) {
            const json& m = o["joint_map"];
            if (!m.is_object()) throw Error(w + ".joint_map: expected an object {\"character joint\": \"skeleton joint\"}");
            for (auto it = m.begin(); it != m.end(); ++it) {
                const std::string target = stringAt(it.value(), w + ".joint_map." + it.key());
                if (!clips.empty() && skeleton.find(target) < 0)
                    throw Error(w + ".joint_map." + it.key() + ": the skeleton has no joint '" + target + "'");
                b.jointMap[it.key()] = target;
            }
        }
        p.character = std::move(b);
    }
    if (v.contains("view")) {
        if (!v["view"].is_object()) throw Error(at + "view: expected an object");
        p.view = v["view"];
    }
    return p;
}

void saveProject(const Project& project, const std::filesystem::path& file) {
    std::string text;
    try {
        text = projectToJson(project).dump();
    } catch (const json::exception& e) {   // e.g. a clip name that is not valid UTF-8
        throw Error(file.string() + ": cannot write the project (" + e.what() + "); the file was not changed");
    }
    writeFileAtomically(file, text);
}

Project loadProject(const std::filesystem::path& file) {
    const std::string bytes = readFileBytes(file);
    json v;
    try {
        v = json::parse(bytes);
    } catch (const json::exception& e) {   // a syntax error, or a number beyond a double (1e400)
        throw Error(file.string() + ": not a valid project file (JSON: " + e.what() + ")");
    }
    try {
        return projectFromJson(v, file.string());
    } catch (const json::exception& e) {   // a JSON access the field checks did not foresee
        throw Error(file.string() + ": not a valid project file (" + e.what() + ")");
    }
}

}  // namespace momask::timeline
