#include "engine/data/CaptionDrafter.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <utility>

#include "engine/data/CaptionText.h"
#include "engine/data/MotionFacts.h"
#include "engine/data/StyleVocabulary.h"

namespace momask::data {

namespace {

constexpr int kMinWords = 30, kMaxWords = 60;

// splitmix64: deterministic on every platform.
class Random {
public:
    explicit Random(uint64_t seed) : state_(seed) {}
    uint64_t next() {
        uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    int below(int n) { return n <= 1 ? 0 : static_cast<int>(next() % static_cast<uint64_t>(n)); }
    bool chance(double p) { return static_cast<double>(next() >> 11) * 0x1.0p-53 < p; }
    template <typename T>
    const T& pick(const std::vector<T>& options) { return options[below(static_cast<int>(options.size()))]; }
    template <typename T>
    void shuffle(std::vector<T>& v) {
        for (int i = static_cast<int>(v.size()) - 1; i > 0; --i) std::swap(v[i], v[below(i + 1)]);
    }

private:
    uint64_t state_;
};

// "up over the head" -> "over the head": for verbs that already end in "up" ("put up", "bring up").
std::string withoutLeadingUp(const std::string& level) {
    return level.rfind("up ", 0) == 0 ? level.substr(3) : level;
}

// A verb in its base form and what follows it: {"walk", "forward about three meters"}.
struct Verb {
    std::string verb, rest;
};
// Coordinated verbs sharing one subject: "raises the right hand, waves it and lowers it".
using Clause = std::vector<Verb>;

std::string render(const Clause& clause, bool participle) {
    std::vector<std::string> parts;
    for (const Verb& v : clause)
        parts.push_back(joinNonEmpty({participle ? presentParticiple(v.verb) : presentTense(v.verb), v.rest}, " "));
    std::string out;
    for (size_t i = 0; i < parts.size(); ++i) {
        if (i > 0) out += i + 1 == parts.size() ? " and " : ", ";
        out += parts[i];
    }
    return out;
}

// One measured event, at `time` seconds, with alternative wordings (each a true statement).
struct Beat {
    float time = 0.0f;
    int priority = 0;             // 2 = dropped first when a caption runs too long, 0 = never
    std::vector<Clause> options;
    bool setting = false;         // true for the whole clip (standing in place, a labelled gesture): told first
};

std::string aboutSeconds(float s) {
    if (s < 0.75f) return "about half a second";
    if (s < 1.25f) return "about a second";
    if (s < 1.75f) return "about one and a half seconds";
    if (s < 2.25f) return "about two seconds";
    if (s < 2.75f) return "about two and a half seconds";
    return "about " + numberWord(static_cast<int>(std::lround(s))) + " seconds";
}

std::string aboutMeters(float cm) {
    if (cm < 70.0f) return "a short distance";
    if (cm < 125.0f) return "about a meter";
    if (cm < 175.0f) return "about one and a half meters";
    return "about " + numberWord(static_cast<int>(std::lround(cm / 100.0f))) + " meters";
}

// Ways to say when something at `t` happens in a clip of `duration` seconds; "" = say nothing.
std::vector<std::string> whenPhrases(float t, float duration) {
    if (t < 0.4f) return {""};
    if (t > 0.75f * duration && duration - t < 2.5f) return {"near the end", "toward the end", ""};
    if (std::abs(t / duration - 0.5f) < 0.08f && duration > 3.0f) return {"halfway through", "midway through", ""};
    return {"after " + aboutSeconds(t), ""};
}

struct Pace {
    std::vector<Verb> verbs;   // how it moves: {"walk", "at a steady pace"}
    std::string gerund;        // "walking": for "continues walking"
    bool slow = false;
};

// Pace words from the mean ground speed while moving (cm/s).
Pace paceFor(float speed) {
    if (speed < 50.0f)
        return {{{"shuffle", ""}, {"walk", "very slowly"}, {"creep", ""}, {"inch", "along"}, {"totter", ""}}, "shuffling", true};
    if (speed < 90.0f)
        return {{{"walk", "slowly"}, {"stroll", ""}, {"amble", ""}, {"saunter", ""}, {"walk", "at a leisurely pace"}}, "walking", true};
    if (speed < 150.0f)
        return {{{"walk", ""}, {"walk", "at a steady pace"}, {"walk", "at a normal pace"}, {"step", ""}}, "walking", false};
    if (speed < 200.0f)
        return {{{"walk", "briskly"}, {"stride", "quickly"}, {"walk", "at a brisk pace"}, {"march", ""}, {"hurry", ""}}, "walking", false};
    if (speed < 300.0f)
        return {{{"jog", ""}, {"run", "at a moderate pace"}, {"jog", "steadily"}, {"trot", ""}, {"run", "lightly"}}, "jogging", false};
    if (speed < 450.0f) return {{{"run", ""}, {"run", "fast"}, {"race", ""}, {"dash", ""}, {"rush", ""}}, "running", false};
    return {{{"sprint", ""}, {"dash", "at full speed"}, {"sprint", "flat out"}, {"run", "as fast as possible"}}, "sprinting", false};
}

// Where it goes, relative to its initial facing; `straight` allows "straight ahead".
std::vector<std::string> directionPhrases(Direction d, bool straight) {
    switch (d) {
        case Direction::Forward:
            return straight ? std::vector<std::string>{"forward", "straight ahead", "ahead"}
                            : std::vector<std::string>{"forward", "ahead"};
        case Direction::Backward: return {"backward", "backwards"};
        case Direction::Left: return {"sideways to the left", "to the left"};
        case Direction::Right: return {"sideways to the right", "to the right"};
        case Direction::ForwardLeft: return {"diagonally forward and to the left", "forward and to the left"};
        case Direction::ForwardRight: return {"diagonally forward and to the right", "forward and to the right"};
        case Direction::BackwardLeft: return {"backward and to the left", "diagonally back to the left"};
        case Direction::BackwardRight: return {"backward and to the right", "diagonally back to the right"};
        case Direction::None: break;
    }
    return {""};
}

bool isOneOf(const std::string& s, std::initializer_list<const char*> options) {
    for (const char* o : options)
        if (s == o) return true;
    return false;
}

class Drafter {
public:
    Drafter(const MotionFacts& facts, const ClipLabels& labels)
        : f_(facts), labels_(labels), style_(styleWords(labels.style)) {}

    // `layoutHint` rotates the sentence layout between the variants of one clip.
    std::string draft(Random& random, int layoutHint) const {
        const std::vector<Beat> beats = collectBeats();
        const int target = 34 + random.below(19);   // 34..52 words
        std::string text;
        for (int attempt = 0; attempt < 12; ++attempt) {
            // After four tries with every beat, beats of priority 2, then 1, are left out.
            std::vector<Beat> kept = beats;
            const int maxPriority = 2 - std::min(attempt / 4, 2);
            kept.erase(std::remove_if(kept.begin(), kept.end(), [&](const Beat& b) { return b.priority > maxPriority; }),
                       kept.end());
            text = compose(kept, target, layoutHint + attempt, random);
            const int words = wordCount(text);
            if (words >= kMinWords && words <= kMaxWords) break;
        }
        return text;
    }

    // A short caption: the events alone, without the sentences about the clip as a whole, and every
    // other time without the minor beats (pauses, stops, standing still).
    std::string core(Random& random, int layoutHint) const {
        std::vector<Beat> kept = collectBeats();
        if (random.chance(0.5))
            kept.erase(std::remove_if(kept.begin(), kept.end(), [](const Beat& b) { return b.priority == 2; }), kept.end());
        return compose(kept, 0, layoutHint, random);
    }

private:
    const MotionFacts& f_;
    const ClipLabels& labels_;
    StyleWords style_;

    // Mean ground speed while moving, cm/s.
    float movingSpeed() const { return f_.movingSeconds > 0.0f ? f_.pathLengthCm / f_.movingSeconds : 0.0f; }
    bool locomotes() const { return f_.locomotes; }
    bool bows() const {
        return !locomotes() && f_.peakForwardLeanDegrees >= 25.0f && f_.peakForwardLeanDegrees - f_.meanForwardLeanDegrees >= 10.0f;
    }
    // A lasting forward lean (not one caused by a bow).
    bool hunched() const { return f_.meanForwardLeanDegrees >= 8.0f && !bows(); }
    bool standsInPlace() const {
        return !locomotes() && f_.pathLengthCm < 50.0f * f_.bodyScale && f_.displacementDirection == Direction::None;
    }
    bool stepping() const { return f_.stepCount >= 3; }
    bool slowPace() const { return locomotes() && movingSpeed() < 90.0f; }
    const std::string& content() const { return labels_.content; }

    std::vector<Beat> collectBeats() const {
        std::vector<Beat> beats;
        addGestureBeat(beats);
        addLocomotionBeats(beats);
        addTurnBeat(beats);
        addHandBeats(beats);
        addBowBeat(beats);
        addCrouchBeat(beats);
        std::stable_sort(beats.begin(), beats.end(), [](const Beat& a, const Beat& b) { return a.time < b.time; });
        return beats;
    }

    // Contents that the facts cannot check (a punch, a dance) are told as the label says, without
    // timing or counts; contents the facts can check are told only through the facts.
    void addGestureBeat(std::vector<Beat>& beats) const {
        const std::string& c = content();
        std::vector<Clause> options;
        if (c == "punch") options = {{{"throw", "punches"}}, {{"punch", "at the air"}}, {{"throw", "punches into the air"}}};
        else if (c == "kick") options = {{{"kick", "out"}}, {{"throw", "a kick"}}, {{"kick", "at the air"}}};
        else if (c == "slash") options = {{{"slash", "through the air as if wielding a blade"}}, {{"swing", "an imaginary sword"}}};
        else if (c == "guide") options = {{{"gesture", "as if showing someone the way"}}, {{"guide", "someone with an open hand"}}};
        else if (c == "call") options = {{{"call", "out to someone"}}, {{"call", "to someone in the distance"}}};
        else if (c == "respond") options = {{{"respond", "to someone with a gesture"}}, {{"react", "as if answering someone"}}};
        else if (c == "dance-long" || c == "dance-short")
            options = {{{"dance", ""}}, {{"perform", "a dance"}}, {{"break", "into a dance"}}};
        if (!options.empty()) beats.push_back({0.0f, 0, options, true});
    }

    void addLocomotionBeats(std::vector<Beat>& beats) const {
        if (!locomotes()) {
            if (standsInPlace())
                beats.push_back({0.0f, 2, {{{"stand", "in place"}}, {{"stand", "on the spot"}}, {{"remain", "in one place"}}}, true});
            return;
        }
        if (!f_.movingAtStart && f_.moving.start >= 0.7f)
            beats.push_back({0.0f, 2,
                             {{{"stay", "in place for " + aboutSeconds(f_.moving.start)}},
                              {{"remain", "on the spot for " + aboutSeconds(f_.moving.start)}},
                              {{"wait", "for " + aboutSeconds(f_.moving.start) + " before moving off"}}}});
        const Pace pace = paceFor(movingSpeed());
        const bool turns = f_.turn != Direction::None;
        const Direction d = f_.startDirection != Direction::None ? f_.startDirection : f_.displacementDirection;
        const bool sideways = d == Direction::Left || d == Direction::Right;
        const std::string distance = turns ? "" : "for " + aboutMeters(f_.pathLengthCm);
        std::vector<Clause> options;
        for (const std::string& dir : directionPhrases(d, !turns)) {
            for (const Verb& v : pace.verbs) {
                options.push_back({{v.verb, joinNonEmpty({dir, v.rest}, " ")}});
                if (!distance.empty()) options.push_back({{v.verb, joinNonEmpty({dir, v.rest, distance}, " ")}});
            }
        }
        if (d == Direction::Backward && movingSpeed() < 200.0f)
            for (const Verb& v : std::vector<Verb>{{"back", "up"}, {"step", "backwards"}, {"retreat", ""}, {"move", "backwards"}})
                options.push_back({{v.verb, joinNonEmpty({v.rest, distance}, " ")}});
        if (sideways && movingSpeed() < 150.0f)
            options.push_back({{"sidestep", joinNonEmpty({d == Direction::Left ? "to the left" : "to the right", distance}, " ")}});
        if (!f_.movingAtStart)
            options.push_back({{"set", "off " + directionPhrases(d, !turns).front()}, pace.verbs.front()});
        beats.push_back({f_.movingAtStart ? 0.0f : f_.moving.start, 0, options});
        if (!f_.movingAtEnd)
            beats.push_back({f_.moving.end, 2,
                             {{{"come", "to a stop"}}, {{"stop", ""}}, {{"come", "to a halt"}}, {{"stop", ""}, {"stand", "still"}}}});
    }

    void addTurnBeat(std::vector<Beat>& beats) const {
        if (f_.turn == Direction::None) return;
        const float angle = std::abs(f_.headingChangeDegrees);
        const std::string side = f_.turn == Direction::Left ? "left" : "right";
        const std::string spin = f_.turn == Direction::Left ? "counterclockwise" : "clockwise";
        std::vector<Verb> turnVerbs;
        if (angle < 60.0f)
            turnVerbs = {{"turn", "slightly to the " + side}, {"veer", "a little to the " + side}, {"drift", "to the " + side},
                         {"bear", "slightly " + side}, {"curve", "gently to the " + side}};
        else if (angle < 120.0f) {
            turnVerbs = {{"turn", side},
                         {"make", "a " + side + " turn"},
                         {"turn", "to the " + side},
                         {"veer", "off to the " + side},
                         {"curve", "to the " + side},
                         {"bear", side},
                         {"swing", "around to the " + side},
                         {"change", "direction to the " + side},
                         {"head", "off to the " + side}};
            if (angle >= 75.0f && angle <= 105.0f) turnVerbs.push_back({"turn", "about ninety degrees to the " + side});
        } else if (angle < 160.0f) {
            turnVerbs = {{"turn", "sharply to the " + side}, {"make", "a sharp " + side + " turn"}, {"swing", "hard to the " + side},
                         {"wheel", "around to the " + side}};
        } else if (angle < 220.0f) {
            turnVerbs = {{"turn", "around to the " + side}, {"turn", spin + " all the way around"},
                         {"swing", "all the way around to the " + side}};
        } else if (angle < 320.0f) {
            turnVerbs = {{"turn", "about three quarters of the way around to the " + side}, {"turn", spin + " most of the way around"}};
        } else {
            const int turnsCount = static_cast<int>(std::lround(angle / 360.0f));
            const std::string times = turnsCount == 1 ? "a full circle" : numberWord(turnsCount) + " full circles";
            turnVerbs = {{"spin", times + " to the " + side}, {"spin", spin + " through " + times}};
        }
        const std::vector<std::string> whens = whenPhrases(f_.turning.start, f_.durationSeconds);
        const Pace pace = paceFor(movingSpeed());
        const bool continues = locomotes() && f_.moving.end > f_.turning.end + 0.5f;
        std::vector<Clause> options;
        for (const Verb& v : turnVerbs) {
            for (const std::string& when : whens) {
                std::vector<std::string> manners{""};
                if (f_.turnsWhileMoving) manners = continues ? std::vector<std::string>{"", "without stopping"}
                                                             : std::vector<std::string>{"while still " + pace.gerund};
                else if (!locomotes()) manners = {"in place", "on the spot"};
                for (const std::string& manner : manners) {
                    Clause clause{{v.verb, joinNonEmpty({v.rest, when, manner}, " ")}};
                    if (continues) clause.push_back({"continue", pace.gerund});
                    options.push_back(clause);
                }
            }
        }
        beats.push_back({f_.turning.start, 0, options});
    }

    struct HandGroup {
        std::string part;      // "the right hand", "both hands"
        std::string pronoun;   // "it", "them"
        HandFacts hand;        // for both hands: what holds for each of them
        bool lowers, keepsUp;  // lowered before the end (every hand) / kept up to the end (every hand)
    };

    // What is true of both hands: the later start, the lower level, the shorter hold, the fewer waves.
    static HandFacts bothHands(const HandFacts& l, const HandFacts& r) {
        HandFacts b = l;
        b.aboveShoulder = l.aboveShoulder && r.aboveShoulder;
        b.aboveHead = l.aboveHead && r.aboveHead;
        b.raise = {std::max(l.raise.start, r.raise.start), std::max(l.raise.end, r.raise.end)};
        b.raisedSeconds = std::min(l.raisedSeconds, r.raisedSeconds);
        b.waveReversals = std::min(l.waveReversals, r.waveReversals);
        b.waveAmplitudeCm = std::min(l.waveAmplitudeCm, r.waveAmplitudeCm);
        const float waveStart = std::max(l.wave.start, r.wave.start);   // the overlap of the two waves
        b.wave = {waveStart, std::max(waveStart, std::min(l.wave.end, r.wave.end))};
        return b;
    }

    void addHandBeats(std::vector<Beat>& beats) const {
        const HandFacts& l = f_.leftHand;
        const HandFacts& r = f_.rightHand;
        const float endBy = f_.durationSeconds - 0.4f;   // lowered before this = "lowers it"
        std::vector<HandGroup> groups;
        if (l.raised && r.raised && std::abs(l.raise.start - r.raise.start) < 0.5f && l.waves == r.waves &&
            l.raiseCount == r.raiseCount) {
            groups.push_back({"both hands", "them", bothHands(l, r), std::max(l.raise.end, r.raise.end) < endBy,
                              std::min(l.raise.end, r.raise.end) >= endBy});
        } else {
            if (l.raised) groups.push_back({"the left hand", "it", l, l.raise.end < endBy, l.raise.end >= endBy});
            if (r.raised) groups.push_back({"the right hand", "it", r, r.raise.end < endBy, r.raise.end >= endBy});
        }
        for (const HandGroup& g : groups) beats.push_back(handBeat(g));
    }

    Beat handBeat(const HandGroup& g) const {
        const HandFacts& h = g.hand;
        const bool both = g.pronoun == "them";
        const std::string armPart = both ? "both arms" : g.part.substr(0, g.part.rfind(' ')) + " arm";
        std::vector<std::string> levels;
        if (h.aboveHead) levels = {"above the head", "high over the head", "up over the head"};
        else if (h.aboveShoulder) levels = {"above the shoulder", "up high"};
        else levels = {"to shoulder height", "up to about shoulder level"};
        if (both && h.aboveShoulder && !h.aboveHead) levels = {"above the shoulders", "up high"};
        if (both && !h.aboveShoulder) levels = {"to shoulder height", "to about shoulder level"};

        std::vector<Clause> options;
        const std::vector<std::string> whens = whenPhrases(h.raise.start, f_.durationSeconds);
        const bool goodbye = isOneOf(content(), {"bye", "byebye"});
        for (int k = 0; k < 6; ++k) {
            const std::string part = k % 2 == 0 ? g.part : armPart;
            const std::string& level = levels[k % levels.size()];
            const std::string& when = whens[k % whens.size()];
            Clause clause;
            // raise / lift / put up / bring up: the same fact in the words people use.
            const std::string times = h.raiseCount == 2 ? "twice" : h.raiseCount == 3 ? "three times" : "several times";
            const std::string after = h.raiseCount >= 2 ? times : when;
            switch (k % 4) {
                case 0: clause.push_back({"raise", joinNonEmpty({part, level, after}, " ")}); break;
                case 1: clause.push_back({"lift", joinNonEmpty({part, level, after}, " ")}); break;
                // "puts the right hand up over the head", not "... up up over the head".
                case 2: clause.push_back({"put", joinNonEmpty({part, "up", withoutLeadingUp(level), after}, " ")}); break;
                default: clause.push_back({"bring", joinNonEmpty({part, "up", withoutLeadingUp(level), after}, " ")}); break;
            }
            if (h.waves) {
                clause.push_back(waveVerb(h, g.pronoun, goodbye, k));
            } else if (h.raiseCount == 1 && h.raisedSeconds >= 1.0f && k % 3 != 2) {
                clause.push_back({"hold", g.pronoun + " there for " + aboutSeconds(h.raisedSeconds)});
            }
            if (h.raiseCount == 1 && g.lowers)
                clause.push_back(k % 3 == 0 ? Verb{"lower", g.pronoun + " again"}
                                 : k % 3 == 1 ? Verb{"bring", g.pronoun + " back down"}
                                              : Verb{"lower", g.pronoun + " to the side" + (both ? "s" : "")});
            else if (h.raiseCount == 1 && g.keepsUp)
                clause.push_back({"keep", g.pronoun + " up until the end"});
            options.push_back(clause);
        }
        return {h.raise.start, 1, options};
    }

    // A side-to-side oscillation of the fingertips; in a punch, slash, kick or dance it is no greeting.
    Verb waveVerb(const HandFacts& h, const std::string& pronoun, bool goodbye, int k) const {
        const int cycles = (h.waveReversals + 1) / 2;
        // Between the first and the last reversal lie (reversals - 1) half cycles.
        const float hertz = h.wave.seconds() > 0.0f ? 0.5f * (h.waveReversals - 1) / h.wave.seconds() : 0.0f;
        std::string how = h.waveAmplitudeCm < 15.0f ? "gently" : h.waveAmplitudeCm > 50.0f ? "in big, sweeping arcs" : "";
        if (hertz > 1.8f) how = joinNonEmpty({how, "quickly"}, how.empty() ? "" : " and ");
        std::string count;
        if (cycles >= 2 && cycles <= 10) count = "about " + numberWord(cycles) + " times";
        const std::string duration = h.wave.seconds() >= 1.0f ? "for " + aboutSeconds(h.wave.seconds()) : "";
        if (isOneOf(content(), {"punch", "kick", "slash", "dance-long", "dance-short"}))
            return {"swing", joinNonEmpty({pronoun, "from side to side", how}, " ")};
        switch (k % 3) {
            case 0: return {"wave", joinNonEmpty({pronoun, goodbye ? "goodbye" : "from side to side", how, count}, " ")};
            case 1: return {"wave", joinNonEmpty({pronoun, "back and forth", how, duration}, " ")};
            default: return {"wave", joinNonEmpty({pronoun, how, count.empty() ? duration : count}, " ")};
        }
    }

    // A bow: a lean of at least 25 degrees, well above the mean, while not travelling.
    void addBowBeat(std::vector<Beat>& beats) const {
        if (!bows()) return;
        const float peak = f_.peakForwardLeanDegrees;
        const float t = std::max(0.0f, f_.peakLeanSeconds - 0.5f);
        const std::vector<std::string> whens = whenPhrases(t, f_.durationSeconds);
        std::vector<Clause> options;
        for (const std::string& when : whens) {
            if (content() == "bow") {
                options.push_back({{"bow", joinNonEmpty({peak >= 45.0f ? "deeply" : "politely", when}, " ")}});
                options.push_back({{"bend", joinNonEmpty({"forward at the waist in a bow", when}, " ")}});
            } else {
                options.push_back({{"lean", joinNonEmpty({peak >= 45.0f ? "far forward" : "forward", when}, " ")}});
                options.push_back({{"bend", joinNonEmpty({"forward at the waist", when}, " ")}});
            }
        }
        beats.push_back({t, 1, options});
    }

    void addCrouchBeat(std::vector<Beat>& beats) const {
        if (!f_.crouches) return;
        const bool rises = f_.crouch.end < f_.durationSeconds - 0.4f;
        std::vector<Clause> options;
        for (const std::string& when : whenPhrases(f_.crouch.start, f_.durationSeconds)) {
            Clause c{{"crouch", joinNonEmpty({"down low", when}, " ")}};
            if (rises) c.push_back({"stand", "back up"});
            options.push_back(c);
            Clause b{{"bend", joinNonEmpty({"the knees deeply into a crouch", when}, " ")}};
            if (rises) b.push_back({"rise", "again"});
            options.push_back(b);
        }
        beats.push_back({f_.crouch.start, 1, options});
    }

    // Whole sentences about the clip as a whole, each a fact or a style word; `who` refers back.
    std::vector<std::string> extras(const std::string& who, bool saidDuration, Random& random) const {
        std::vector<std::string> out;
        const std::string Who = capitalise(who);
        auto either = [&](std::string a, std::string b) { out.push_back(random.chance(0.5) ? std::move(a) : std::move(b)); };
        std::vector<std::string> manners = style_.manners;   // each used once
        random.shuffle(manners);
        if (!style_.adverbs.empty()) {
            out.push_back(Who + " moves " + random.pick(style_.adverbs) + " throughout, " + manners.back() + ".");
            manners.pop_back();
        }
        std::vector<std::string> adverbial;   // manners that can follow "is performed"
        for (const std::string& m : manners)
            for (const char* head : {"with ", "in ", "as ", "like "})
                if (m.rfind(head, 0) == 0) adverbial.push_back(m);
        if (!adverbial.empty())
            out.push_back(random.pick(std::vector<std::string>{"The whole motion is performed ", "Everything is done ",
                                                               "The movement is carried out "}) +
                          random.pick(adverbial) + ".");
        if (hunched()) {
            std::vector<std::string> lean = style_.whenHunched;
            lean.push_back(f_.meanForwardLeanDegrees >= 15.0f ? "bent well forward" : "leaning slightly forward");
            either("Throughout, " + who + (locomotes() ? " moves " : " stands ") + random.pick(lean) + ".",
                   "The upper body " + std::string(f_.meanForwardLeanDegrees >= 15.0f ? "leans well forward" : "leans slightly forward") +
                       " the whole time.");
        } else if (f_.meanForwardLeanDegrees <= -6.0f) {
            either(Who + " leans slightly back the whole time.", "The upper body leans slightly back throughout.");
        } else if (std::abs(f_.meanForwardLeanDegrees) < 4.0f && !f_.crouches && f_.peakForwardLeanDegrees < 20.0f) {
            either("The torso stays upright throughout.", Who + " keeps an upright posture.");
        }
        if (f_.meanHipHeightRatio < 0.88f && !f_.crouches)
            either(Who + " keeps the knees noticeably bent.", "The knees stay noticeably bent.");
        const float stepCm = f_.cadenceStepsPerMinute > 0.0f ? movingSpeed() / (f_.cadenceStepsPerMinute / 60.0f) : 0.0f;
        // Steps longer than 1.2 m mean missed foot plants (brief contacts when running): say nothing about them.
        if (locomotes() && stepping() && stepCm > 0.0f && stepCm <= 120.0f) {
            std::vector<std::string> steps;
            if (f_.cadenceStepsPerMinute > 130.0f) steps.push_back("quick");
            else if (f_.cadenceStepsPerMinute < 95.0f) steps.push_back("slow");
            if (stepCm < 55.0f) steps.push_back("short");
            else if (stepCm > 85.0f) steps.push_back("long");
            const std::string noun = stepCm > 85.0f ? "strides" : "steps";
            const std::string measured = steps.empty() ? "even, regular " + noun : joinNonEmpty(steps, ", ") + " " + noun;
            if (!style_.whenStepping.empty() && random.chance(0.5)) out.push_back(Who + " moves " + random.pick(style_.whenStepping) + ".");
            else either(Who + " moves with " + measured + ".", "The gait has " + measured + ".");
        }
        if (slowPace() && !style_.whenSlow.empty()) out.push_back(Who + " moves " + random.pick(style_.whenSlow) + " the whole way.");
        if (locomotes() && f_.turn != Direction::None)
            either("In total, " + who + " covers " + aboutMeters(f_.pathLengthCm) + ".",
                   "The path is " + aboutMeters(f_.pathLengthCm) + " long in all.");
        if (!locomotes() && !standsInPlace())
            either(Who + " stays near the same spot the whole time.", "The feet stay near the same place throughout.");
        if (!locomotes() && f_.stepCount == 0) either(Who + " does not take a single step.", "No steps are taken.");
        if (f_.turn == Direction::None && std::abs(f_.headingChangeDegrees) < 15.0f)
            either("The body keeps facing the same direction throughout.", Who + " keeps facing the same way the whole time.");
        const bool leftDown = !f_.leftHand.raised && f_.leftHand.peakAboveShoulderCm < -25.0f * f_.bodyScale;
        const bool rightDown = !f_.rightHand.raised && f_.rightHand.peakAboveShoulderCm < -25.0f * f_.bodyScale;
        if (leftDown && rightDown) either("Both arms stay down at the sides.", "Neither hand comes up near the shoulders.");
        else if (leftDown != rightDown && (f_.leftHand.raised || f_.rightHand.raised))
            either("The other arm stays down at the side.", "The other hand stays low the whole time.");
        if (!saidDuration)
            out.push_back(random.pick(std::vector<std::string>{"The whole clip lasts ", "It all takes ", "The motion lasts "}) +
                          aboutSeconds(f_.durationSeconds) + ".");
        random.shuffle(out);
        return out;
    }

    // The beats in time order (settings first), one of four layouts, then extra sentences up to `target` words.
    std::string compose(const std::vector<Beat>& beats, int target, int layoutHint, Random& random) const {
        const StyleSubject& subject = random.pick(style_.subjects);
        std::vector<Clause> settings, events;
        for (const Beat& b : beats) (b.setting ? settings : events).push_back(random.pick(b.options));
        if (settings.empty() && events.empty()) {
            // Nothing measurable stands out: it neither travels nor stands still enough to say so.
            if (f_.netDisplacementCm < 50.0f) settings.push_back({{"stay", "close to the same spot"}});
            else settings.push_back({{"shift", "position by " + aboutMeters(f_.netDisplacementCm)}});
        }
        Clause setting;   // the settings as one clause: "throws punches and stands in place"
        for (const Clause& c : settings) setting.insert(setting.end(), c.begin(), c.end());

        // A style word right after the subject, when one fits.
        std::vector<std::string> inserts;
        for (const std::string& adverb : style_.adverbs)
            if (subject.indefinite.find(adverb.substr(0, 4)) == std::string::npos) inserts.push_back(" " + adverb);
        if (hunched() && !style_.whenHunched.empty()) inserts.push_back(", " + random.pick(style_.whenHunched) + ",");
        const std::string insert = !inserts.empty() && random.chance(0.6) ? random.pick(inserts) : "";

        const std::vector<std::string> thens = {"then", "after that", "next", "afterwards"};
        const std::vector<std::string> finals = events.size() >= 3 ? std::vector<std::string>{"finally", "lastly", "in the end"}
                                                                   : std::vector<std::string>{"then", "after that"};
        std::string previous;   // no connector twice in a row
        auto connector = [&](size_t i) {
            const std::vector<std::string>& from = i + 1 == events.size() ? finals : thens;
            std::string c = random.pick(from);
            if (c == previous) c = from[(std::find(from.begin(), from.end(), c) - from.begin() + 1) % from.size()];
            previous = c;
            return c;
        };
        std::string opener = capitalise(subject.indefinite);
        const int layout = layoutHint % 4;
        bool saidDuration = false;
        if (layout == 3) {
            const int frame = random.below(3);
            saidDuration = frame == 1;
            opener = std::string(frame == 0 ? "In this clip, " : frame == 1 ? "Over " + aboutSeconds(f_.durationSeconds) + ", "
                                                                            : "Throughout the clip, ") +
                     subject.indefinite;
        }

        std::string text;
        if (layout == 2 && (setting.empty() ? events.size() >= 2 : !events.empty())) {
            // "Standing in place, an elderly person raises ..., then ..."
            size_t next = 0;
            const Clause& lead = !setting.empty() ? setting : events[next++];
            text = capitalise(render(lead, true)) + ", " + subject.indefinite + insert;
            for (size_t i = next; i < events.size(); ++i)
                text += (i == next ? " " : i + 1 == events.size() ? ", and " + connector(i) + " " : ", " + connector(i) + " ") +
                        render(events[i], false);
            text += ".";
        } else if (layout == 1) {
            // One sentence per beat.
            size_t next = 0;
            const Clause& lead = !setting.empty() ? setting : events[next++];
            text = opener + insert + " " + render(lead, false) + ".";
            for (size_t i = next; i < events.size(); ++i) {
                const std::string conn = i == 0 ? random.pick(std::vector<std::string>{"meanwhile", "along the way", "during this"})
                                                : connector(i);
                text += " " + capitalise(conn) + ", " + subject.definite + " " + render(events[i], false) + ".";
            }
        } else {
            // Chains of up to three beats per sentence, the settings joined by "and".
            text = opener + insert + " ";
            size_t inSentence = 0;
            if (!setting.empty()) {
                text += render(setting, false);
                inSentence = 1;
            }
            for (size_t i = 0; i < events.size(); ++i) {
                if (inSentence == 0) {
                    text += render(events[i], false);
                } else if (inSentence == 3) {
                    text += ". " + capitalise(connector(i)) + ", " + subject.definite + " " + render(events[i], false);
                    inSentence = 0;
                } else if (i == 0) {
                    text += " and " + render(events[i], false);
                } else {
                    text += (i + 1 == events.size() ? ", and " : ", ") + connector(i) + " " + render(events[i], false);
                }
                ++inSentence;
            }
            text += ".";
        }

        // The style words of the insert, without its spaces and commas: not repeated by an extra.
        const size_t first = insert.find_first_not_of(" ,"), last = insert.find_last_not_of(" ,");
        const std::string insertWords = first == std::string::npos ? "" : insert.substr(first, last - first + 1);
        for (const std::string& extra : extras(subject.definite, saidDuration, random)) {
            const int words = wordCount(text);
            if (words >= target) break;
            if (words + wordCount(extra) > kMaxWords) continue;
            if (!insertWords.empty() && extra.find(insertWords) != std::string::npos) continue;   // said already
            text += " " + extra;
        }
        return text;
    }
};

}  // namespace

std::vector<std::string> draftCaptions(const motion::Motion& motion, const ClipLabels& labels, int variants, uint64_t seed,
                                       int coreVariants) {
    const MotionFacts facts = analyseMotion(motion);
    const Drafter drafter(facts, labels);
    std::vector<std::string> out;
    const int firstLayout = static_cast<int>(Random(seed).next() % 4);
    for (int v = 0; v < variants + coreVariants; ++v) {
        Random random(seed ^ (0xD1B54A32D192ED03ull * static_cast<uint64_t>(v + 1)));
        const bool core = v >= variants;
        auto draft = [&](int layout) { return core ? drafter.core(random, layout) : drafter.draft(random, layout); };
        std::string text = draft(firstLayout + v);
        for (int retry = 1; retry <= 8 && std::find(out.begin(), out.end(), text) != out.end(); ++retry)
            text = draft(firstLayout + v + retry);
        out.push_back(std::move(text));
    }
    return out;
}

}  // namespace momask::data
