#include "engine/lexicon/CaptionVocabulary.h"

#include <algorithm>
#include <charconv>
#include <utility>

#include "engine/data/TextLines.h"
#include "engine/lexicon/TextPieces.h"
#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"

namespace momask::lexicon {

namespace {

constexpr const char* kHeader = "# momask caption words 1";

}  // namespace

CaptionVocabulary CaptionVocabulary::fromCaptions(const std::vector<std::string>& captions) {
    CaptionVocabulary v;
    for (const std::string& caption : captions)
        for (const std::string& word : lowerCaseWords(caption)) ++v.counts_[word];
    return v;
}

CaptionVocabulary CaptionVocabulary::load(const std::filesystem::path& file) {
    const std::vector<std::string> lines = data::splitLines(readFileBytes(file));
    if (lines.empty() || data::trim(lines[0]) != kHeader)
        throw Error(file.string() + ":1: not a caption word list (expected '" + kHeader + "')");
    CaptionVocabulary v;
    for (size_t i = 1; i < lines.size(); ++i) {
        const std::string line = data::trim(lines[i]);
        if (line.empty()) continue;
        const std::string where = file.string() + ":" + std::to_string(i + 1);
        const size_t space = line.find(' ');
        int64_t count = 0;
        const char* end = line.data() + line.size();
        if (space == std::string::npos || std::from_chars(line.data() + space + 1, end, count).ptr != end || count < 1)
            throw Error(where + ": expected 'WORD COUNT' with a positive count, got '" + line + "'");
        const std::string word = line.substr(0, space);
        if (lowerCaseWords(word) != std::vector<std::string>{word})
            throw Error(where + ": '" + word + "' is not a lower-case word");
        if (!v.counts_.emplace(word, count).second) throw Error(where + ": '" + word + "' is listed twice");
    }
    return v;
}

void CaptionVocabulary::save(const std::filesystem::path& file) const {
    std::vector<std::pair<std::string, int64_t>> ordered(counts_.begin(), counts_.end());
    std::stable_sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    std::string text = std::string(kHeader) + "\n";
    for (const auto& [word, count] : ordered) text += word + " " + std::to_string(count) + "\n";
    writeFileAtomically(file, text);
}

int64_t CaptionVocabulary::count(const std::string& word) const {
    const auto it = counts_.find(word);
    return it == counts_.end() ? 0 : it->second;
}

}  // namespace momask::lexicon
