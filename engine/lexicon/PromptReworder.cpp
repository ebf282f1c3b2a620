#include "engine/lexicon/PromptReworder.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <utility>

#include "engine/lexicon/TextPieces.h"

namespace momask::lexicon {

namespace {

constexpr PartOfSpeech kSearchOrder[] = {PartOfSpeech::Verb, PartOfSpeech::Adjective, PartOfSpeech::Adverb,
                                         PartOfSpeech::Noun};

// Words WordNet has no part of speech for (prepositions, pronouns, auxiliaries, conjunctions) but
// reads as a rare noun or adjective ("behind" -> "slow", "can" -> "put up"): never reworded.
const std::set<std::string>& functionWords() {
    static const std::set<std::string> words = {
        "about", "above", "across", "after", "against", "along", "amid", "among", "around", "away", "before", "behind",
        "below", "beneath", "beside", "besides", "between", "beyond", "but", "can", "cannot", "could", "despite", "down",
        "each", "either", "every", "few", "front", "her", "hers", "herself", "him", "himself", "his", "how", "inside",
        "its", "itself", "just", "last", "less", "many", "may", "me", "middle", "might", "mine", "more", "much", "must",
        "my", "near", "nor", "onto", "our", "ours", "out", "outside", "over", "past", "per", "quite", "rather", "round",
        "shall", "she", "should", "since", "some", "such", "than", "their", "theirs", "these", "those", "though", "thus",
        "till", "too", "towards", "under", "unless", "upon", "via", "was", "we", "were", "what", "when", "where", "which",
        "who", "whom", "whose", "why", "will", "with", "within", "would", "yet", "you", "your"};
    return words;
}

// Light verbs and catch-all hypernyms: a word read as one of these says less than the word itself
// and may put motion into a prompt that has none ("startled" -> "moves", "bump" -> "runs into").
bool lightLemma(const std::string& lemma) {
    static const std::set<std::string> lemmas = {"be", "have", "do", "make", "take", "get", "go", "come", "move", "put",
                                                 "give", "change", "cover", "bring", "run into", "travel"};
    return lemmas.count(lemma) > 0;
}

std::vector<std::string> wordsOf(const std::string& lemma) {
    std::vector<std::string> words;
    size_t start = 0;
    for (size_t space = lemma.find(' '); space != std::string::npos; space = lemma.find(' ', start)) {
        words.push_back(lemma.substr(start, space - start));
        start = space + 1;
    }
    words.push_back(lemma.substr(start));
    return words;
}

}  // namespace

PromptReworder::PromptReworder(CaptionVocabulary vocabulary, const WordNet& wordNet)
    : vocabulary_(std::move(vocabulary)), wordNet_(wordNet) {
    for (const auto& [word, count] : vocabulary_.counts()) {
        if (count < kKnownCount) continue;
        for (PartOfSpeech pos : kSearchOrder)
            for (const std::string& lemma : wordNet_.baseForms(word, pos)) {
                knownForms_[{lemma, pos}].emplace(formOf(word, lemma), word);
            }
    }
}

PromptReworder::Form PromptReworder::formOf(const std::string& word, const std::string& lemma) {
    if (word == lemma) return Form::Base;
    return endsWith(word, "ing") ? Form::Ing : endsWith(word, "s") ? Form::S : Form::Past;
}

std::string PromptReworder::knownWord(const std::string& lemma, PartOfSpeech pos, Form form) const {
    const auto it = knownForms_.find({lemma, pos});
    if (it == knownForms_.end()) return {};
    const auto same = it->second.find(form);
    if (same != it->second.end()) return same->second;
    // Another form of a known lemma says the same motion ("lifted" read as "lifts").
    for (Form other : {Form::S, Form::Base, Form::Ing, Form::Past}) {
        const auto any = it->second.find(other);
        if (any != it->second.end()) return any->second;
    }
    return {};
}

std::string PromptReworder::knownSurface(const std::string& lemma, PartOfSpeech pos, Form form, PartOfSpeech sourcePos) const {
    const std::vector<std::string> words = wordsOf(lemma);
    if (words.size() > 1) {
        // A collocation: the head word inflected ("backs away"), every other word known as is.
        std::string head = knownWord(words[0], pos, form);
        if (head.empty()) return {};
        for (size_t i = 1; i < words.size(); ++i) {
            if (!known(words[i])) return {};
            head += " " + words[i];
        }
        return head;
    }
    if (sourcePos == PartOfSpeech::Adverb && pos == PartOfSpeech::Adjective) {
        std::string adverb = endsWith(lemma, "y") ? lemma.substr(0, lemma.size() - 1) + "ily" : lemma + "ly";
        if (known(adverb)) return adverb;
    }
    return knownWord(lemma, pos, form);
}

std::string PromptReworder::replacement(const std::string& word) const {
    // The word's readings: (part of speech, lemma) pairs, and how often WordNet saw each tagged.
    struct Reading {
        PartOfSpeech pos;
        std::string lemma;
        int tagged;
    };
    std::vector<Reading> readings;
    for (PartOfSpeech pos : kSearchOrder)
        for (const std::string& lemma : wordNet_.baseForms(word, pos)) readings.push_back({pos, lemma, wordNet_.taggedCount(lemma, pos)});
    // Likeliest first: the longest lemma ("bees" is "bee", not "be"), then the one WordNet saw
    // tagged most ("man" is a noun, not "to man a post"), then verbs first.
    std::stable_sort(readings.begin(), readings.end(), [](const Reading& a, const Reading& b) {
        return a.lemma.size() != b.lemma.size() ? a.lemma.size() > b.lemma.size() : a.tagged > b.tagged;
    });
    // Its own lemma in a form the captions had ("ran" -> "runs", "held" -> "holds").
    for (const Reading& r : readings) {
        if (lightLemma(r.lemma)) continue;
        const std::string same = knownWord(r.lemma, r.pos, formOf(word, r.lemma));
        // Only the prompt's own words may say a side ("departing" is not read as "left", the past of "leave").
        if (!same.empty() && !sideWord(same)) return same;
    }
    // Else the nearest known neighbour of its likeliest reading that is not a light verb. Nouns
    // stay: in a prompt they are the setting and the clothes, and their neighbours are other
    // things ("wasp" -> "white", the person) that can only mislead.
    if (readings.empty() || readings.front().pos == PartOfSpeech::Noun) return {};
    const Reading& likeliest = readings.front();
    for (const WordNet::Neighbour& n : wordNet_.neighbours(likeliest.lemma, likeliest.pos, kMaxDistance)) {
        if (lightLemma(n.lemma)) continue;
        const std::string surface = knownSurface(n.lemma, n.pos, formOf(word, likeliest.lemma), likeliest.pos);
        if (!surface.empty() && !sideWord(surface)) return surface;
    }
    return {};
}

std::string swapList(const std::vector<WordSwap>& swaps) {
    std::string out;
    for (const WordSwap& s : swaps) out += (out.empty() ? "'" : ", '") + s.from + "' -> '" + s.to + "'";
    return out;
}

std::string readingNote(const Rewording& reading) {
    if (reading.swaps.empty() && reading.dropped.empty()) return "";
    std::string left;
    for (const std::string& d : reading.dropped) left += (left.empty() ? "'" : ", '") + d + "'";
    std::string why;
    if (!left.empty()) why = "left out: " + left;
    if (!reading.swaps.empty()) why += (why.empty() ? "" : "; ") + std::string("words the model's captions lacked: ") + swapList(reading.swaps);
    return "read as \"" + reading.text + "\" (" + why + ")";
}

bool PromptReworder::sharesKnownStem(const std::string& word) const {
    // Sentencepiece reads such a word as a known stem and a suffix ("deep" as in "deeply",
    // "straightens" as "straight"), and the model learnt that stem: keep it rather than swap in a
    // synonym of one sense ("deep" -> "heavy").
    for (const auto& [known, count] : vocabulary_.counts()) {
        if (count < kKnownCount) continue;
        const size_t shorter = std::min(word.size(), known.size());
        size_t common = 0;
        while (common < shorter && word[common] == known[common]) ++common;
        if (common >= 4 && common + 2 >= shorter) return true;
    }
    return false;
}

Rewording PromptReworder::reword(const std::string& prompt) const {
    Rewording out;
    for (const TextPiece& piece : textPieces(prompt)) {
        const std::string word = lowerCase(piece.text);
        std::string to;
        if (piece.word && word.size() >= 3 && !known(word) && !functionWords().count(word) && !sharesKnownStem(word))
            to = replacement(word);
        if (to.empty()) {
            out.text += piece.text;
            continue;
        }
        if (std::isupper(static_cast<unsigned char>(piece.text[0]))) to[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(to[0])));
        out.swaps.push_back({piece.text, to});
        out.text += to;
    }
    return out;
}

}  // namespace momask::lexicon
