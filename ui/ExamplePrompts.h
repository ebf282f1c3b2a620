#pragma once
// The prompts Help ▸ Example prompts offers: ones the shipped model is measured to obey
// (assets/prompts/example-prompts.json, picked from the prompt checks; its "made_by" says how).
#include <filesystem>
#include <string>
#include <vector>

namespace momask::ui {

struct ExamplePrompt {
    std::string prompt;
    float seconds = 4.0f;   // the duration it was checked at
    std::string category;   // "walk", "raise left", ...
};

// Reads a JSON file {"made_by": "...", "prompts": [{"prompt", "seconds", "category"}, ...]};
// throws std::runtime_error naming the file and what is wrong.
std::vector<ExamplePrompt> loadExamplePrompts(const std::filesystem::path& file);

}  // namespace momask::ui
