#include "ui/ExamplePrompts.h"

#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace momask::ui {

std::vector<ExamplePrompt> loadExamplePrompts(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw std::runtime_error("cannot read the example prompts " + file.string());
    std::vector<ExamplePrompt> prompts;
    try {
        const nlohmann::json doc = nlohmann::json::parse(in);
        for (const nlohmann::json& p : doc.at("prompts"))
            prompts.push_back({p.at("prompt").get<std::string>(), p.at("seconds").get<float>(), p.value("category", std::string())});
    } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(file.string() + ": not an example prompt list: " + e.what());
    }
    return prompts;
}

}  // namespace momask::ui
