#include "engine/model/ModelDirectory.h"

#include "engine/timeline/MotionJson.h"
#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"

namespace momask::model {
namespace {

struct PartInfo { const char* file; const char* madeBy; };

PartInfo info(ModelPart part) {
    switch (part) {
        case ModelPart::Stats: return {"stats.safetensors", "momask train tokenizer"};
        case ModelPart::TextTokenizer: return {"tokenizer.model", "momask train tokenizer"};
        case ModelPart::MotionTokenizer: return {"tokenizer.safetensors", "momask train tokenizer"};
        case ModelPart::TextEncoder: return {"text_encoder.safetensors", "momask train transformer"};
        case ModelPart::Transformer: return {"transformer.safetensors", "momask train transformer"};
        case ModelPart::Refiner: return {"refiner.safetensors", "momask train refiner"};
        case ModelPart::Evaluator: return {"evaluator.safetensors", "momask train evaluator"};
        case ModelPart::CaptionWords: return {"caption_words.txt", "momask train words"};
    }
    throw Error("unknown model part");
}

glm::vec3 vec3From(const nlohmann::json& j, const std::string& where) {
    if (!j.is_array() || j.size() != 3) throw Error(where + ": expected [x, y, z]");
    return {j[0].get<float>(), j[1].get<float>(), j[2].get<float>()};
}

}  // namespace

ModelDirectory::ModelDirectory(std::filesystem::path dir) : dir_(std::move(dir)) {}

std::filesystem::path ModelDirectory::file(ModelPart part) const { return dir_ / info(part).file; }

bool ModelDirectory::has(ModelPart part) const { return std::filesystem::is_regular_file(file(part)); }

void ModelDirectory::require(ModelPart part) const {
    if (has(part)) return;
    const PartInfo i = info(part);
    throw Error("model directory " + dir_.string() + " has no " + i.file + ": run `" + i.madeBy + " --model " + dir_.string() + "`");
}

nlohmann::json ModelDirectory::config() const {
    if (!std::filesystem::exists(configFile())) return nlohmann::json::object();
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(readFileBytes(configFile()));
    } catch (const nlohmann::json::exception& e) {
        throw Error(configFile().string() + ": not valid JSON (" + e.what() + ")");
    }
    if (!j.is_object()) throw Error(configFile().string() + ": expected a JSON object");
    if (j.contains("format") && j["format"] != kFormat)
        throw Error(configFile().string() + ": field 'format' is " + j["format"].dump() + ", this build reads " + std::to_string(kFormat));
    return j;
}

bool ModelDirectory::hasSection(const std::string& name) const { return config().contains(name); }

nlohmann::json ModelDirectory::section(const std::string& name) const {
    const nlohmann::json j = config();
    if (!j.contains(name)) throw Error(configFile().string() + ": no section '" + name + "'");
    return j[name];
}

void ModelDirectory::setSection(const std::string& name, const nlohmann::json& value) const {
    nlohmann::json j = config();
    j["format"] = kFormat;
    j[name] = value;
    writeFileAtomically(configFile(), j.dump(2) + "\n");
}

motion::Skeleton ModelDirectory::skeleton() const { return skeletonFromJson(section("skeleton"), configFile().string() + ": skeleton"); }

float ModelDirectory::fps() const {
    const nlohmann::json f = section("fps");
    if (!f.is_number() || f.get<float>() <= 0) throw Error(configFile().string() + ": field 'fps' must be a positive number");
    return f.get<float>();
}

void ModelDirectory::setSkeleton(const motion::Skeleton& skeleton, float fps) const {
    setSection("skeleton", skeletonToJson(skeleton));
    setSection("fps", fps);
}

nlohmann::json skeletonToJson(const motion::Skeleton& skeleton) {
    nlohmann::json joints = nlohmann::json::array();
    for (const motion::Joint& j : skeleton.joints()) {
        nlohmann::json o = {{"name", j.name}, {"parent", j.parent}, {"offset", {j.offset.x, j.offset.y, j.offset.z}},
                            {"rotation_order", j.rotationOrder}};
        if (j.endSite) o["end_site"] = {j.endSite->x, j.endSite->y, j.endSite->z};
        joints.push_back(o);
    }
    return joints;
}

motion::Skeleton skeletonFromJson(const nlohmann::json& json, const std::string& where) {
    if (!json.is_array() || json.empty()) throw Error(where + ": expected a non-empty array of joints");
    std::vector<motion::Joint> joints;
    for (size_t i = 0; i < json.size(); ++i) {
        const std::string at = where + "[" + std::to_string(i) + "]";
        const nlohmann::json& o = json[i];
        try {
            motion::Joint j;
            j.name = o.at("name").get<std::string>();
            // -1 or an earlier joint, checked as the JSON number: 4294967296 must not become joint 0.
            j.parent = static_cast<int>(timeline::integerAt(o.at("parent"), at + ".parent", -1, static_cast<long long>(i) - 1));
            j.offset = vec3From(o.at("offset"), at + ".offset");
            j.rotationOrder = o.value("rotation_order", std::string("ZXY"));
            if (o.contains("end_site")) j.endSite = vec3From(o["end_site"], at + ".end_site");
            joints.push_back(std::move(j));
        } catch (const nlohmann::json::exception& e) {
            throw Error(at + ": " + e.what());
        }
    }
    return motion::Skeleton(std::move(joints));
}

}  // namespace momask::model
