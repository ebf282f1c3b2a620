#pragma once
// Caption words for the performance styles of the Bandai Namco data (dataset-1: normal, happy,
// sad, angry, proud, not-confident, masculinity, feminine, childish, old, tired, active, musical,
// giant, chimpira = a Japanese street thug; dataset-2: active, elderly, exhausted, feminine,
// masculine, normal, youthful) and a neutral fallback for any other label.
//
// `subjects`, `adverbs` and `manners` describe the performance style and are used on the label
// alone. The `when*` lists describe something measurable, so the drafter uses them only when the
// motion's facts show it (a forward lean, steps, a slow pace).
#include <string>
#include <vector>

namespace momask::data {

struct StyleSubject {
    std::string indefinite;   // "an elderly person": opens a caption
    std::string definite;     // "the elderly person": refers back to it
};

struct StyleWords {
    std::vector<StyleSubject> subjects;
    std::vector<std::string> adverbs;        // "wearily"
    std::vector<std::string> manners;        // phrases that can follow a clause after a comma: "with a weary air"
    std::vector<std::string> whenHunched;    // the torso leans forward: "with slumped shoulders"
    std::vector<std::string> whenStepping;   // it takes steps: "with heavy, lumbering steps"
    std::vector<std::string> whenSlow;       // its pace is slow: "slowly"
};

// The words for `style` (case-insensitive; "old" = "elderly", "tired" = "exhausted",
// "masculinity" = "masculine"); an unknown non-empty style gets "in a <style> manner", an empty one
// the "normal" words.
StyleWords styleWords(const std::string& style);

}  // namespace momask::data
