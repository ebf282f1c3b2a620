#include "engine/data/CaptionText.h"

#include <cctype>
#include <cstring>
#include <map>

namespace momask::data {

namespace {

bool isLetter(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }
bool isTokenChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '\''; }

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// `replacement` with the case pattern of `original`: UPPER (two or more letters, all upper), Capitalised, lower.
std::string withCaseOf(const std::string& original, std::string replacement) {
    bool allUpper = original.size() > 1;
    for (char c : original) allUpper = allUpper && !std::islower(static_cast<unsigned char>(c));
    if (allUpper) {
        for (char& c : replacement) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    } else if (!original.empty() && std::isupper(static_cast<unsigned char>(original[0]))) {
        replacement = capitalise(replacement);
    }
    return replacement;
}

const std::map<std::string, std::string>& sideSwaps() {
    static const std::map<std::string, std::string> swaps = [] {
        std::map<std::string, std::string> m;
        const std::pair<const char*, const char*> pairs[] = {
            {"left", "right"},         {"leftward", "rightward"},   {"leftwards", "rightwards"},
            {"leftmost", "rightmost"}, {"lefthand", "righthand"},   {"lefthanded", "righthanded"},
            {"counterclockwise", "clockwise"}, {"anticlockwise", "clockwise"}};
        for (const auto& [a, b] : pairs) {
            m[a] = b;
            m.emplace(b, a);   // clockwise -> counterclockwise (the first pair that names it)
        }
        return m;
    }();
    return swaps;
}

// Tokens split at every non-token character (hyphens included), lower-cased.
std::vector<std::string> tokens(const std::string& text) {
    std::vector<std::string> out;
    std::string current;
    for (char c : text) {
        if (isTokenChar(c)) {
            current += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        } else if (!current.empty()) {
            out.push_back(current);
            current.clear();
        }
    }
    if (!current.empty()) out.push_back(current);
    return out;
}

}  // namespace

std::string mirrorCaption(const std::string& caption) {
    std::string out;
    size_t i = 0;
    while (i < caption.size()) {
        if (!isLetter(caption[i])) {
            out += caption[i++];
            continue;
        }
        size_t end = i;
        while (end < caption.size() && isLetter(caption[end])) ++end;
        std::string word = caption.substr(i, end - i);
        const std::string key = lower(word);
        // "counter-clockwise" / "anti-clockwise": the prefix and the hyphen belong to the word.
        if (key == "counter" || key == "anti") {
            const size_t next = end + 1;
            if (end < caption.size() && caption[end] == '-' && next < caption.size()) {
                size_t close = next;
                while (close < caption.size() && isLetter(caption[close])) ++close;
                if (lower(caption.substr(next, close - next)) == "clockwise" &&
                    (close == caption.size() || !isTokenChar(caption[close]))) {
                    out += withCaseOf(word, "clockwise");
                    i = close;
                    continue;
                }
            }
        }
        const auto swap = sideSwaps().find(key);
        out += swap == sideSwaps().end() ? word : withCaseOf(word, swap->second);
        i = end;
    }
    return out;
}

std::vector<std::string> words(const std::string& text) {
    std::vector<std::string> out;
    std::string current;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        const bool innerHyphen = c == '-' && !current.empty() && i + 1 < text.size() && isTokenChar(text[i + 1]);
        if (isTokenChar(c) || innerHyphen) {
            current += c;
        } else if (!current.empty()) {
            out.push_back(current);
            current.clear();
        }
    }
    if (!current.empty()) out.push_back(current);
    return out;
}

int wordCount(const std::string& text) { return static_cast<int>(words(text).size()); }

bool containsWord(const std::string& text, const std::string& word) {
    const std::string w = lower(word);
    for (const std::string& t : tokens(text))
        if (t == w) return true;
    return false;
}

bool containsPhrase(const std::string& text, const std::string& phrase) {
    const std::vector<std::string> haystack = tokens(text), needle = tokens(phrase);
    if (needle.empty() || needle.size() > haystack.size()) return false;
    for (size_t i = 0; i + needle.size() <= haystack.size(); ++i) {
        size_t k = 0;
        while (k < needle.size() && haystack[i + k] == needle[k]) ++k;
        if (k == needle.size()) return true;
    }
    return false;
}

std::string presentTense(const std::string& verb) {
    if (verb == "have") return "has";
    if (verb == "be") return "is";
    auto endsWith = [&](const char* tail) {
        const std::string t(tail);
        return verb.size() >= t.size() && verb.compare(verb.size() - t.size(), t.size(), t) == 0;
    };
    if (endsWith("s") || endsWith("sh") || endsWith("ch") || endsWith("x") || endsWith("z") || endsWith("o"))
        return verb + "es";
    if (verb.size() > 1 && verb.back() == 'y' && !std::strchr("aeiou", verb[verb.size() - 2]))
        return verb.substr(0, verb.size() - 1) + "ies";
    return verb + "s";
}

std::string presentParticiple(const std::string& verb) {
    // One-syllable verbs ending consonant-vowel-consonant that double the last letter.
    static const char* doubling[] = {"run", "jog", "stop", "step", "sidestep", "spin", "drop", "skip", "hop",
                                     "trot", "strut", "bob", "nod", "tap", "get", "sit", "put", "set", "plod", "swat"};
    for (const char* d : doubling)
        if (verb == d) return verb + verb.back() + "ing";
    if (verb.size() > 2 && verb.compare(verb.size() - 2, 2, "ie") == 0) return verb.substr(0, verb.size() - 2) + "ying";
    if (verb.size() > 2 && verb.back() == 'e' && !std::strchr("eoy", verb[verb.size() - 2]))
        return verb.substr(0, verb.size() - 1) + "ing";
    return verb + "ing";
}

std::string capitalise(std::string text) {
    for (char& c : text) {
        if (isLetter(c)) {
            c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
            break;
        }
    }
    return text;
}

std::string joinNonEmpty(const std::vector<std::string>& parts, const std::string& separator) {
    std::string out;
    for (const std::string& p : parts) {
        if (p.empty()) continue;
        if (!out.empty()) out += separator;
        out += p;
    }
    return out;
}

std::string numberWord(int n) {
    static const char* names[] = {"zero",    "one",     "two",       "three",    "four",     "five",    "six",
                                  "seven",   "eight",   "nine",      "ten",      "eleven",   "twelve",  "thirteen",
                                  "fourteen", "fifteen", "sixteen",  "seventeen", "eighteen", "nineteen", "twenty"};
    return n >= 0 && n <= 20 ? names[n] : std::to_string(n);
}

}  // namespace momask::data
