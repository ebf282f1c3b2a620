#include "engine/lexicon/PromptCondenser.h"

#include <algorithm>
#include <cctype>

#include "engine/lexicon/TextPieces.h"

namespace momask::lexicon {

namespace {

bool contains(const std::set<std::string>& set, const std::string& word) { return set.count(word) > 0; }

const std::set<std::string>& bodyParts() {
    static const std::set<std::string> words = {"hand",  "hands", "arm",   "arms",     "head",  "waist",  "shoulder",
                                                "shoulders", "foot", "feet", "leg",    "legs",  "knee",   "knees",
                                                "elbow", "elbows", "torso", "chest",   "hip",   "hips",   "palm",
                                                "palms", "fist",  "fists", "body"};
    return words;
}

// Directions, heights and the words of speed and gait that say how the body moves.
const std::set<std::string>& motionWords() {
    static const std::set<std::string> words = {
        "forward", "forwards", "backward", "backwards", "ahead", "sideways", "overhead", "upward", "upwards", "both",
        "fast", "faster", "quick", "quickly", "slow", "slowly", "brisk", "briskly", "rapid", "rapidly", "swift",
        "swiftly", "speed", "pace", "paces", "step", "steps", "stride", "strides", "degrees", "quarter", "half"};
    return words;
}

// Motion verbs read as nouns after an article: "takes a bow", "a wave of the hand", "a left turn",
// "a few steps". Plural "waves" is not among them ("the waves crash").
const std::set<std::string>& motionNouns() {
    static const std::set<std::string> words = {"bow", "wave", "turn", "jog", "run", "walk", "stroll",
                                                "sprint", "dash", "jump", "salute"};
    return words;
}

const std::set<std::string>& prepositions() {
    static const std::set<std::string> words = {
        "in", "on", "at", "along", "through", "across", "into", "onto", "near", "beside", "past", "under", "over",
        "of", "by", "from", "around", "toward", "towards", "behind", "inside", "outside", "among", "between",
        "within", "beneath", "with", "without", "for", "to", "down", "off", "during", "like", "amid", "against",
        "above", "below", "beyond", "upon", "out"};
    return words;
}

// Words that open a new clause.
const std::set<std::string>& clauseWords() {
    static const std::set<std::string> words = {"then", "while", "before", "after", "as", "until", "when", "but",
                                                "once", "whereas", "because", "though", "although"};
    return words;
}

// Words after which a verb form is read as a noun.
const std::set<std::string>& determiners() {
    static const std::set<std::string> words = {"the", "a", "an", "his", "her", "its", "their", "my", "your", "our",
                                                "this", "that", "these", "those", "some", "any", "each", "every",
                                                "no", "one", "another", "few"};
    return words;
}

bool clausePunctuation(char c) { return c == ',' || c == ';' || c == ':' || c == '.' || c == '!' || c == '?'; }

bool wordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }

}  // namespace

const std::set<std::string>& PromptCondenser::motionVerbLemmas() {
    static const std::set<std::string> lemmas = {
        "walk",  "stroll", "amble",  "saunter", "stride", "march",  "shuffle", "trudge", "plod",   "limp",  "tiptoe",
        "pace",  "step",   "run",    "jog",     "trot",   "sprint", "dash",    "race",   "hurry",  "rush",  "scurry",
        "turn",  "veer",   "pivot",  "spin",    "swivel", "rotate", "raise",   "lift",   "hoist",  "wave",  "greet",
        "salute", "beckon", "bow",   "bend",    "lean",   "crouch", "kneel",   "squat",  "stand",  "wait",  "stop",
        "halt",  "pause",  "jump",   "hop",     "back",   "retreat", "advance", "backpedal"};
    return lemmas;
}

std::vector<PromptCondenser::Token> PromptCondenser::tokens(const std::string& prompt) {
    std::vector<Token> out;
    size_t i = 0;
    while (i < prompt.size()) {
        const char c = prompt[i];
        if (wordChar(c)) {
            size_t end = i;
            // Inner apostrophes and hyphens stay inside a word: "person's", "robot-like".
            while (end < prompt.size() &&
                   (wordChar(prompt[end]) ||
                    ((prompt[end] == '\'' || prompt[end] == '-') && end + 1 < prompt.size() && wordChar(prompt[end + 1]))))
                ++end;
            const std::string text = prompt.substr(i, end - i);
            out.push_back({text, lowerCase(text), true});
            i = end;
        } else if (clausePunctuation(c) || c == '-' || static_cast<unsigned char>(c) == 0xE2) {
            // 0xE2: the UTF-8 lead byte of an en or em dash (and of curly quotes: a break there is harmless).
            size_t end = i + 1;
            if (static_cast<unsigned char>(c) == 0xE2) end = std::min(prompt.size(), i + 3);
            out.push_back({std::string(1, clausePunctuation(c) ? c : ','), "", false});
            i = end;
        } else {
            ++i;   // spaces, quotes, brackets
        }
    }
    return out;
}

bool PromptCondenser::motionVerb(const std::string& word) const {
    const std::set<std::string>& seeds = motionVerbLemmas();
    const std::vector<std::string> lemmas = wordNet_.baseForms(word, PartOfSpeech::Verb);
    if (std::any_of(lemmas.begin(), lemmas.end(), [&](const std::string& l) { return contains(seeds, l); })) return true;
    // Through a synonym or hypernym only when the word is read as a verb at least as often as a
    // noun: "ambles" -> walk, but "spring" (the season) and "clothes" are not motion.
    int verbCount = 0, nounCount = 0;
    for (const std::string& l : lemmas) verbCount = std::max(verbCount, wordNet_.taggedCount(l, PartOfSpeech::Verb));
    for (const std::string& l : wordNet_.baseForms(word, PartOfSpeech::Noun))
        nounCount = std::max(nounCount, wordNet_.taggedCount(l, PartOfSpeech::Noun));
    if (verbCount < nounCount) return false;
    for (const std::string& lemma : lemmas)
        for (const WordNet::Neighbour& n : wordNet_.neighbours(lemma, PartOfSpeech::Verb, 1))
            if (contains(seeds, n.lemma)) return true;
    return false;
}

PromptCondenser::Role PromptCondenser::roleOf(const std::vector<Token>& tokens, size_t i, size_t begin) const {
    const std::string& w = tokens[i].lower;
    const std::string previous = i > begin ? tokens[i - 1].lower : "";
    const bool next = i + 1 < tokens.size() && tokens[i + 1].word;
    const std::string following = next ? tokens[i + 1].lower : "";
    if (sideWord(w)) {
        // A side: "turns left", "to her right", "the left hand", "right and left"; not "the right
        // moment", "right after lunch", "left the kettle on", "the tram has already left".
        static const std::set<std::string> subjects = {"has", "have", "had", "having", "is", "was", "were", "already",
                                                       "just", "he", "she", "they", "it", "who", "i", "we", "you"};
        if (w == "left" && contains(subjects, previous)) return Role::Other;
        if (contains(bodyParts(), following) || following == "side" || following == "sides" || following == "turn")
            return Role::MotionWord;
        const bool endsHere = !next || contains(prepositions(), following) || contains(clauseWords(), following) ||
                              following == "and" || following == "or" || following == "again" || endsWith(following, "ly");
        return endsHere && i > begin ? Role::MotionWord : Role::Other;
    }
    if (contains(bodyParts(), w) || contains(motionWords(), w)) return Role::MotionWord;
    // "it turns out", "she stands out": a phrasal verb, not a preposition.
    if (w == "out" && (previous.rfind("turn", 0) == 0 || previous.rfind("stand", 0) == 0 || previous == "stood"))
        return Role::Other;
    if (contains(prepositions(), w)) return Role::Preposition;
    if (contains(determiners(), previous)) return contains(motionNouns(), w) ? Role::MotionWord : Role::Other;
    // Phrasal verbs that say nothing about the body: "it turns out", "she stands out".
    if (following == "out" && (w.rfind("turn", 0) == 0 || w.rfind("stand", 0) == 0 || w.rfind("stood", 0) == 0)) return Role::Other;
    return motionVerb(w) ? Role::MotionVerb : Role::Other;
}

Condensing PromptCondenser::condense(const std::string& prompt) const {
    const std::vector<Token> all = tokens(prompt);

    // Clauses [begin, end) of word tokens, cut at punctuation and before clause words ("and then" whole).
    struct Clause {
        size_t begin, end;
        int sentence;
        bool sentenceStart;        // the first clause of its sentence
        bool keptBefore = false;   // an earlier clause of its sentence is kept (set below)
    };
    std::vector<Clause> clauses;
    bool sentenceStart = true;
    int sentence = 0;
    size_t begin = 0;
    auto close = [&](size_t end) {
        if (end <= begin) return;
        clauses.push_back({begin, end, sentence, sentenceStart});
        sentenceStart = false;
    };
    for (size_t i = 0; i < all.size(); ++i) {
        if (!all[i].word) {
            close(i);
            begin = i + 1;
            const char mark = all[i].text[0];
            if ((mark == '.' || mark == '!' || mark == '?') && !sentenceStart) {
                sentenceStart = true;
                ++sentence;
            }
            continue;
        }
        const bool opens = contains(clauseWords(), all[i].lower) ||
                           (all[i].lower == "and" && i + 1 < all.size() && all[i + 1].lower == "then");
        if (opens && i > begin && !(i > 0 && all[i - 1].lower == "and")) {
            close(i);
            begin = i;
        }
    }
    close(all.size());

    Condensing result;
    struct Kept {
        std::string text;
        int sentence;
    };
    std::vector<Kept> kept;
    bool anyMotion = false;
    for (Clause& clause : clauses) {
        clause.keptBefore = !kept.empty() && kept.back().sentence == clause.sentence;
        std::vector<Role> roles;
        for (size_t i = clause.begin; i < clause.end; ++i) roles.push_back(roleOf(all, i, clause.begin));
        auto textOf = [&](size_t from, size_t to) {
            std::string s;
            for (size_t i = from; i < to; ++i) s += (s.empty() ? "" : " ") + all[i].text;
            return s;
        };
        const bool simile = all[clause.begin].lower == "as" && clause.begin + 1 < clause.end &&
                            (all[clause.begin + 1].lower == "if" || all[clause.begin + 1].lower == "though");
        const bool motion = std::any_of(roles.begin(), roles.end(), [](Role r) { return r == Role::MotionVerb || r == Role::MotionWord; });
        if (!motion || simile) {
            result.dropped.push_back(textOf(clause.begin, clause.end));
            continue;
        }
        anyMotion = true;
        auto role = [&](size_t i) { return roles[i - clause.begin]; };
        std::string text;
        auto append = [&](size_t from, size_t to) {
            const std::string s = textOf(from, to);
            if (!s.empty()) text += (text.empty() ? "" : " ") + s;
        };
        // A sentence's first kept clause may start where a dropped one left off ("then turns right"):
        // the opener goes.
        size_t i = clause.begin;
        auto opener = [&](const std::string& w) { return contains(clauseWords(), w) || w == "and" || w == "or" || w == "so"; };
        if (!clause.keptBefore)
            while (i + 1 < clause.end && opener(all[i].lower)) ++i;
        const size_t head = i;
        while (i < clause.end) {
            if (role(i) != Role::Preposition) {
                append(i, i + 1);
                ++i;
                continue;
            }
            size_t stop = i + 1;
            // A verb in -ing belongs to the phrase ("in hiking boots", "at a walking pace", "without
            // ever turning"); another form ends it ("in a red cap walks").
            auto endsPhrase = [&](size_t k) {
                return role(k) == Role::Preposition || (role(k) == Role::MotionVerb && !endsWith(all[k].lower, "ing"));
            };
            while (stop < clause.end && !endsPhrase(stop)) ++stop;
            const std::string after = stop == i + 1 ? "" : all[i + 1].lower;
            const bool particle = stop == i + 1 || role(i + 1) == Role::MotionWord || after == "and" || after == "or" || after == "then";
            bool says = particle;
            for (size_t k = i + 1; k < stop && !says; ++k) says = role(k) == Role::MotionWord;
            if (says) {
                append(i, stop);
            } else {
                // "near the aisle and lifts": the phrase goes, the conjunction before the verb stays.
                const std::string& last = all[stop - 1].lower;
                const bool conjunction = stop < clause.end && (last == "and" || last == "or" || last == "then");
                result.dropped.push_back(textOf(i, conjunction ? stop - 1 : stop));
                if (conjunction) append(stop - 1, stop);
            }
            i = stop;
        }
        // A subject left out with its clause ("An old man in a coat, carrying nothing, walks ...")
        // becomes the captions' own: "a person walks".
        if (!clause.keptBefore && !clause.sentenceStart && role(head) == Role::MotionVerb && endsWith(all[head].lower, "s"))
            text = "a person " + text;
        kept.push_back({text, clause.sentence});
    }
    if (!anyMotion || result.dropped.empty()) return {prompt, {}};

    // Clauses of one sentence joined by ", ", sentences by ". ".
    std::string text;
    for (size_t k = 0; k < kept.size(); ++k) {
        std::string clause = kept[k].text;
        const bool opensSentence = k == 0 || kept[k].sentence != kept[k - 1].sentence;
        if (opensSentence) clause[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(clause[0])));
        text += k == 0 ? clause : (opensSentence ? ". " : ", ") + clause;
    }
    result.text = text + ".";
    return result;
}

}  // namespace momask::lexicon
