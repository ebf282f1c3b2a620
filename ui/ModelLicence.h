#pragma once
// The licence a model directory's MODEL.md states: the sentence that starts with "Licence" (or
// "License"), Markdown emphasis removed, e.g. "Licence CC BY-NC 4.0: non-commercial use only,
// attribution required." Empty when the card or the sentence is missing.
#include <filesystem>
#include <string>

namespace momask::ui {

std::string modelLicence(const std::filesystem::path& modelDir);

}  // namespace momask::ui

namespace momask::ui {

// What the shipped default model's weights are under (they derive from the Bandai Namco Research
// Motion Dataset), in one line: shown in About and where a motion the default model made is exported.
inline constexpr const char* kDefaultModelLicenceNote =
    "Default model: weights derived from the Bandai Namco Research Motion Dataset (credit: Bandai Namco "
    "Research Inc.), CC BY-NC 4.0 - non-commercial use only, with attribution";
// The same in a few words, for the export section (the note above as its tooltip).
inline constexpr const char* kDefaultModelLicenceShort = "Licence CC BY-NC 4.0 (non-commercial)";

}  // namespace momask::ui
