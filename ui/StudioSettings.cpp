#include "ui/StudioSettings.h"

#include <algorithm>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "engine/util/AtomicFile.h"

namespace momask::ui {
namespace {

template <typename T>
void read(const nlohmann::json& j, const char* key, T& value) {
    if (j.contains(key) && !j[key].is_null()) value = j[key].get<T>();
}

}  // namespace

void PanelSizes::clamp() {
    left = std::clamp(left, 200.0f, 900.0f);
    right = std::clamp(right, 160.0f, 900.0f);
    bottom = std::clamp(bottom, 90.0f, 600.0f);
}

StudioSettings StudioSettings::load(const std::filesystem::path& file, std::string& warning) {
    StudioSettings s;
    if (!std::filesystem::exists(file)) return s;
    try {
        const nlohmann::json j = nlohmann::json::parse(readFileBytes(file));
        if (const auto p = j.value("panels", nlohmann::json::object()); p.is_object()) {
            read(p, "left", s.panels.left);
            read(p, "right", s.panels.right);
            read(p, "bottom", s.panels.bottom);
        }
        if (const auto v = j.value("view", nlohmann::json::object()); v.is_object()) {
            read(v, "character", s.view.character);
            read(v, "figure", s.view.figure);
            read(v, "side_by_side", s.view.sideBySide);
            read(v, "centre_figure", s.view.centreFigure);
            read(v, "trail", s.view.trail);
            read(v, "contacts", s.view.contacts);
            read(v, "follow", s.view.follow);
        }
        if (const auto g = j.value("generate", nlohmann::json::object()); g.is_object()) {
            read(g, "seconds", s.prompt.seconds);
            read(g, "seed", s.prompt.seed);
            read(g, "steps", s.prompt.steps);
            read(g, "guidance", s.prompt.guidance);
            read(g, "variants", s.prompt.variants);
        }
        if (const auto r = j.value("rewrite", nlohmann::json::object()); r.is_object()) {
            read(r, "enabled", s.rewrite.enabled);
            read(r, "base_url", s.rewrite.baseUrl);
            read(r, "model", s.rewrite.model);
            read(r, "timeout_seconds", s.rewrite.timeoutSeconds);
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
    const nlohmann::json j = {
        {"panels", {{"left", panels.left}, {"right", panels.right}, {"bottom", panels.bottom}}},
        {"view",
         {{"character", view.character}, {"figure", view.figure}, {"side_by_side", view.sideBySide},
          {"centre_figure", view.centreFigure}, {"trail", view.trail}, {"contacts", view.contacts}, {"follow", view.follow}}},
        {"generate",
         {{"seconds", prompt.seconds}, {"seed", prompt.seed}, {"steps", prompt.steps}, {"guidance", prompt.guidance},
          {"variants", prompt.variants}}},
        {"rewrite",
         {{"enabled", rewrite.enabled}, {"base_url", rewrite.baseUrl}, {"model", rewrite.model},
          {"timeout_seconds", rewrite.timeoutSeconds}}}};
    writeFileAtomically(file, j.dump(2) + "\n");
}

std::filesystem::path settingsDirectory() {
    const char* xdg = std::getenv("XDG_CONFIG_HOME");
    const char* home = std::getenv("HOME");
    const std::filesystem::path base =
        xdg && *xdg ? std::filesystem::path(xdg) : (home && *home ? std::filesystem::path(home) / ".config" : std::filesystem::temp_directory_path());
    return base / "momask-studio";
}

}  // namespace momask::ui
