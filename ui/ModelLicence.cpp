#include "ui/ModelLicence.h"

#include <fstream>
#include <regex>
#include <sstream>

namespace momask::ui {

std::string modelLicence(const std::filesystem::path& modelDir) {
    std::ifstream in(modelDir / "MODEL.md");
    if (!in) return {};
    std::stringstream text;
    text << in.rdbuf();
    std::string card = text.str();
    card = std::regex_replace(card, std::regex("\\*\\*|`"), "");
    card = std::regex_replace(card, std::regex("\\s*\\n\\s*"), " ");   // a sentence may wrap
    std::smatch m;
    // From the capitalised word to the first full stop that ends the sentence (not "4.0" or "MODEL.md").
    if (!std::regex_search(card, m, std::regex("\\bLicen[cs]e\\b.*?\\.(?=\\s|$)"))) return {};
    return m.str();
}

}  // namespace momask::ui
