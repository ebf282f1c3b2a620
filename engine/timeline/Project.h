#pragma once
// Everything a .momask project holds: the timeline, the character the user chose, and the app's view
// settings (a free JSON object the app owns; the engine stores it untouched).
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/timeline/Timeline.h"

namespace momask::timeline {

// A user character (a .glb/.gltf) and how its joints follow the motion's. The mapping is by NAME
// (character joint name -> skeleton joint name), which survives joint reordering in either file and
// re-exports of the character; joints absent from the map are unmapped (they keep their rest pose
// relative to their parent). An empty map means "guess it again" (BodyRoles).
struct CharacterBinding {
    std::filesystem::path file;              // as the user chose it (absolute, or relative to the project file)
    float centimetresPerUnit = 100.0f;       // GltfReadOptions::centimetresPerUnit
    std::map<std::string, std::string> jointMap;

    bool operator==(const CharacterBinding& o) const {
        return file == o.file && centimetresPerUnit == o.centimetresPerUnit && jointMap == o.jointMap;
    }
};

struct Project {
    Timeline timeline;
    std::optional<CharacterBinding> character;   // none: the default mannequin
    nlohmann::json view = nlohmann::json::object();
};

}  // namespace momask::timeline
