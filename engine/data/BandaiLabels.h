#pragma once
// Labels of the Bandai Namco Research Motion Dataset.
//   cfg/content_label.txt, cfg/style_label.txt: one label per line, "dataset-N_<label>" (the last
//   line may lack its newline; CR, surrounding spaces and trailing empty lines are ignored; an
//   empty line before the last label is an error, it would shift every index after it).
//   data/<name>.json: {"content": i, "style": j}, 0-based line indices into those files.
// A json whose name follows "dataset-N_<content>_<style>_<take>" must agree with it.
// Every problem is a momask::Error naming the file, and the line or field.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/data/CaptionDrafter.h"

namespace momask::data {

class BandaiLabels {
public:
    // Reads `cfgDir`/content_label.txt and `cfgDir`/style_label.txt.
    static BandaiLabels load(const std::filesystem::path& cfgDir);

    const std::string& dataset() const { return dataset_; }   // the shared "dataset-N" prefix
    const std::vector<std::string>& contents() const { return contents_; }   // without the prefix
    const std::vector<std::string>& styles() const { return styles_; }

    // Parses and validates one label file.
    ClipLabels read(const std::filesystem::path& jsonFile) const;
    // Same, from text; `jsonFile` names the source in errors and is checked against the labels.
    ClipLabels parse(const std::string& text, const std::filesystem::path& jsonFile) const;

private:
    std::string dataset_;
    std::filesystem::path contentFile_, styleFile_;
    std::vector<std::string> contents_, styles_;
};

}  // namespace momask::data
