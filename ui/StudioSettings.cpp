#include "ui/StudioSettings.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <system_error>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"
#include "engine/util/JsonDepth.h"

namespace momask::ui {
namespace {

using nlohmann::json;

// Whether the number `j` can become a T without overflow (converting a double beyond T's range is
// undefined behaviour, and an infinite float would be saved as null).
template <typename T>
bool fits(const json& j) {
    if constexpr (std::is_floating_point_v<T>) {
        return !j.is_number_float() || std::abs(j.get<double>()) <= static_cast<double>(std::numeric_limits<T>::max());
    } else {
        static_assert(std::is_signed_v<T>, "signed integer fields only");
        constexpr double bound = -static_cast<double>(std::numeric_limits<T>::min());   // 2^31 for int
        if (j.is_number_float()) return j.get<double>() >= -bound && j.get<double>() < bound;
        if (j.is_number_unsigned()) return j.get<unsigned long long>() <= static_cast<unsigned long long>(std::numeric_limits<T>::max());
        const long long v = j.get<long long>();
        return v >= std::numeric_limits<T>::min() && v <= std::numeric_limits<T>::max();
    }
}

template <typename T>
void read(const json& section, const char* key, T& value) {
    const auto it = section.find(key);
    if (it == section.end() || it->is_null()) return;
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
        if (it->is_number() && !fits<T>(*it)) throw Error(std::string("\"") + key + "\": " + it->dump() + " is out of range");
    }
    value = it->get<T>();
}

// The object under `name`, or null when there is none (a value that is not an object is ignored).
const json* section(const json& j, const char* name) {
    const auto it = j.find(name);
    return it != j.end() && it->is_object() ? &*it : nullptr;
}

}  // namespace

void PanelSizes::clamp() {
    left = std::clamp(left, 200.0f, 900.0f);
    right = std::clamp(right, 160.0f, 900.0f);
    bottom = std::clamp(bottom, 90.0f, 600.0f);
}

StudioSettings StudioSettings::load(const std::filesystem::path& file, std::string& warning) {
    StudioSettings s;
    std::error_code missing;
    if (!std::filesystem::exists(file, missing)) {
        if (missing) warning = file.string() + ": settings ignored (" + missing.message() + ")";
        return s;
    }
    try {
        bool tooDeep = false;
        const json j = parseJsonWithin(readFileBytes(file), kMaxJsonDepth, tooDeep, /*allowExceptions=*/true);
        if (tooDeep) throw Error("nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
        if (!j.is_object()) throw Error("not a JSON object");
        if (const json* p = section(j, "panels")) {
            read(*p, "left", s.panels.left);
            read(*p, "right", s.panels.right);
            read(*p, "bottom", s.panels.bottom);
        }
        if (const json* v = section(j, "view")) {
            read(*v, "character", s.view.character);
            read(*v, "figure", s.view.figure);
            read(*v, "side_by_side", s.view.sideBySide);
            read(*v, "centre_figure", s.view.centreFigure);
            read(*v, "trail", s.view.trail);
            read(*v, "contacts", s.view.contacts);
            read(*v, "follow", s.view.follow);
        }
        if (const json* g = section(j, "generate")) {
            read(*g, "seconds", s.prompt.seconds);
            read(*g, "seed", s.prompt.seed);
            read(*g, "steps", s.prompt.steps);
            read(*g, "guidance", s.prompt.guidance);
            read(*g, "variants", s.prompt.variants);
        }
        if (const json* r = section(j, "rewrite")) {
            read(*r, "enabled", s.rewrite.enabled);
            read(*r, "base_url", s.rewrite.baseUrl);
            read(*r, "model", s.rewrite.model);
            read(*r, "timeout_seconds", s.rewrite.timeoutSeconds);
        }
        if (const auto it = j.find("recent_files"); it != j.end() && it->is_array()) {
            for (auto f = it->rbegin(); f != it->rend(); ++f)   // oldest first, so the newest ends up first
                if (f->is_string()) s.recent.add(f->get<std::string>());
        }
    } catch (const std::exception& e) {
        warning = file.string() + ": settings ignored (" + e.what() + ")";
        return StudioSettings{};
    }
    s.panels.clamp();
    s.rewrite.timeoutSeconds = std::clamp(s.rewrite.timeoutSeconds, 1.0, 300.0);
    return s;
}

void StudioSettings::save(const std::filesystem::path& file) const {
    nlohmann::json j = {
        {"panels", {{"left", panels.left}, {"right", panels.right}, {"bottom", panels.bottom}}},
        {"view",
         {{"character", view.character}, {"figure", view.figure}, {"side_by_side", view.sideBySide},
          {"centre_figure", view.centreFigure}, {"trail", view.trail}, {"contacts", view.contacts}, {"follow", view.follow}}},
        {"generate",
         {{"seconds", prompt.seconds}, {"seed", prompt.seed}, {"steps", prompt.steps}, {"guidance", prompt.guidance},
          {"variants", prompt.variants}}},
        {"rewrite",
         {{"enabled", rewrite.enabled}, {"base_url", rewrite.baseUrl}, {"model", rewrite.model},
          {"timeout_seconds", rewrite.timeoutSeconds}}},
        {"recent_files", nlohmann::json::array()}};
    for (const std::filesystem::path& f : recent.files()) j["recent_files"].push_back(f.string());
    // A file name that is not UTF-8 (Linux allows any bytes) is written with U+FFFD, not refused.
    writeFileAtomically(file, j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

std::filesystem::path settingsDirectory() {
    const char* xdg = std::getenv("XDG_CONFIG_HOME");
    const char* home = std::getenv("HOME");
    const std::filesystem::path base =
        xdg && *xdg ? std::filesystem::path(xdg) : (home && *home ? std::filesystem::path(home) / ".config" : std::filesystem::temp_directory_path());
    return base / "momask-studio";
}

}  // namespace momask::ui
