#include "engine/eval/PromptCheck.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "engine/model/JsonFields.h"
#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"

namespace momask::eval {

namespace {

using data::Direction;

std::string format(const char* pattern, double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, pattern, value);
    return buffer;
}

Side sideFromName(model::JsonFields& fields, const std::string& key) {
    const std::string name = fields.get<std::string>(key);
    if (name == "left") return Side::Left;
    if (name == "right") return Side::Right;
    if (name == "both") return Side::Both;
    if (name == "none") return Side::None;
    throw fields.error(key, "expected left, right, both or none, got '" + name + "'");
}

Direction directionFromName(model::JsonFields& fields, const std::string& key, bool allowNone) {
    const std::string name = fields.get<std::string>(key);
    if (name == "forward") return Direction::Forward;
    if (name == "backward") return Direction::Backward;
    if (name == "left") return Direction::Left;
    if (name == "right") return Direction::Right;
    if (allowNone && name == "none") return Direction::None;
    throw fields.error(key, std::string("expected forward, backward, left") + (allowNone ? ", right or none" : " or right") +
                                ", got '" + name + "'");
}

template <typename T>
std::optional<T> optional(model::JsonFields& fields, const std::string& key) {
    if (!fields.has(key)) return std::nullopt;
    return fields.get<T>(key);
}

PromptExpectation parseExpectation(const nlohmann::json& json, const std::string& where) {
    model::JsonFields fields(json, where);
    PromptExpectation e;
    e.moves = optional<bool>(fields, "moves");
    if (fields.has("gait")) {
        const std::string gait = fields.get<std::string>("gait");
        if (gait == "walk") e.gait = Gait::Walk;
        else if (gait == "run") e.gait = Gait::Run;
        else throw fields.error("gait", "expected walk or run, got '" + gait + "'");
    }
    e.minCadence = optional<float>(fields, "min_cadence");
    e.maxCadence = optional<float>(fields, "max_cadence");
    if (e.minCadence && e.maxCadence && *e.minCadence > *e.maxCadence)
        throw fields.error("max_cadence", "below min_cadence");
    if (fields.has("direction")) e.direction = directionFromName(fields, "direction", false);
    if (fields.has("turn")) {
        e.turn = directionFromName(fields, "turn", true);
        if (*e.turn == Direction::Forward || *e.turn == Direction::Backward)
            throw fields.error("turn", "expected left, right or none");
    }
    e.minSpeedMetersPerSecond = optional<float>(fields, "min_speed_mps");
    e.maxSpeedMetersPerSecond = optional<float>(fields, "max_speed_mps");
    if (fields.has("hand_up")) e.handUp = sideFromName(fields, "hand_up");
    if (fields.has("waves")) e.waves = sideFromName(fields, "waves");
    e.minBowDegrees = optional<float>(fields, "min_bow_deg");
    if (e.minSpeedMetersPerSecond && e.maxSpeedMetersPerSecond && *e.minSpeedMetersPerSecond > *e.maxSpeedMetersPerSecond)
        throw fields.error("max_speed_mps", "below min_speed_mps");
    fields.rejectUnknown();
    return e;
}

// The sectors a coarse direction accepts: itself and its two diagonal neighbours.
bool within(Direction measured, Direction coarse) {
    switch (coarse) {
        case Direction::Forward:
            return measured == Direction::Forward || measured == Direction::ForwardLeft || measured == Direction::ForwardRight;
        case Direction::Backward:
            return measured == Direction::Backward || measured == Direction::BackwardLeft ||
                   measured == Direction::BackwardRight;
        case Direction::Left:
            return measured == Direction::Left || measured == Direction::ForwardLeft || measured == Direction::BackwardLeft;
        case Direction::Right:
            return measured == Direction::Right || measured == Direction::ForwardRight ||
                   measured == Direction::BackwardRight;
        default: return measured == coarse;
    }
}

Side sideOf(bool left, bool right) {
    if (left && right) return Side::Both;
    if (left) return Side::Left;
    return right ? Side::Right : Side::None;
}

}  // namespace

std::string gaitName(Gait gait) { return gait == Gait::Run ? "run" : "walk"; }

std::string sideName(Side side) {
    switch (side) {
        case Side::Left: return "left";
        case Side::Right: return "right";
        case Side::Both: return "both";
        case Side::None: return "none";
    }
    return "?";
}

bool CheckVerdict::pass() const {
    for (const CriterionResult& c : criteria)
        if (!c.pass) return false;
    return true;
}

std::vector<PromptCheck> parsePromptChecks(const std::string& jsonText, const std::string& source) {
    nlohmann::json json;
    try {
        json = nlohmann::json::parse(jsonText);
    } catch (const nlohmann::json::exception& e) {
        throw errorAt(source, 0, std::string("not valid JSON: ") + e.what());
    }
    if (!json.is_array() || json.empty()) throw errorAt(source, 0, "expected a non-empty JSON array of prompt checks");
    std::vector<PromptCheck> checks;
    for (size_t i = 0; i < json.size(); ++i) {
        const std::string where = source + ": entry " + std::to_string(i + 1);
        model::JsonFields fields(json[i], where);
        PromptCheck check;
        check.prompt = fields.get<std::string>("prompt");
        if (check.prompt.empty()) throw fields.error("prompt", "empty");
        check.seconds = fields.get<float>("seconds");
        if (!(check.seconds > 0.0f) || !std::isfinite(check.seconds))
            throw fields.error("seconds", "must be a positive number of seconds");
        if (fields.has("category")) {
            check.category = fields.get<std::string>("category");
            if (check.category.empty()) throw fields.error("category", "empty");
        }
        check.expect = parseExpectation(fields.get<nlohmann::json>("expect"), where + ": expect");
        fields.rejectUnknown();
        checks.push_back(std::move(check));
    }
    return checks;
}

std::vector<PromptCheck> readPromptChecks(const std::filesystem::path& path) {
    return parsePromptChecks(readFileBytes(path), path.string());
}

CheckVerdict checkMotion(const data::MotionFacts& facts, const PromptExpectation& expect, const data::MotionFactsConfig& k) {
    CheckVerdict verdict;
    auto add = [&](std::string name, std::string expected, std::string measured, bool pass) {
        verdict.criteria.push_back({std::move(name), std::move(expected), std::move(measured), pass});
    };
    const float scale = facts.bodyScale;
    // Every number of the stepping decision, the failing ones marked with the bound they miss.
    auto steppingDetail = [&] {
        std::string d = format("%.1f m path", facts.pathLengthCm / 100.0);
        if (!facts.locomotes) d += " (no locomotion)";
        d += format("; %.0f alternating steps", facts.alternatingContactSteps);
        if (facts.alternatingContactSteps < k.minSteps) d += format(" < %.0f", k.minSteps);
        d += format("; cadence %.0f/min", facts.contactCadenceStepsPerMinute);
        if (facts.contactCadenceStepsPerMinute < k.minCadenceStepsPerMinute) d += format(" < %.0f", k.minCadenceStepsPerMinute);
        if (facts.contactCadenceStepsPerMinute > k.maxCadenceStepsPerMinute) d += format(" > %.0f", k.maxCadenceStepsPerMinute);
        d += format("; foot skate %.0f cm/s", facts.footSkateCmPerSecond);
        if (facts.footSkateCmPerSecond > facts.footSkateLimitCmPerSecond) d += format(" > %.0f", facts.footSkateLimitCmPerSecond);
        return d;
    };
    if (expect.moves) {
        if (*expect.moves)
            add("moves", "yes", std::string(facts.stepping ? "yes (" : "no (") + steppingDetail() + ")", facts.stepping);
        else
            add("moves", "no",
                (facts.locomotes ? "yes (" : "no (") + format("%.1f m path", facts.pathLengthCm / 100.0) +
                    format(", moving %.1f s)", facts.movingSeconds),
                !facts.locomotes);
    }
    if (expect.gait) {
        const bool run = *expect.gait == Gait::Run;
        const bool pass = run ? facts.running : facts.stepping && !facts.running;
        std::string measured;
        if (!facts.stepping) {
            measured = "no stepping (" + format("%.2f m/s; ", facts.meanSpeedMetersPerSecond()) + steppingDetail() + ")";
        } else {
            // The run rule's numbers, marked where a run prompt's motion misses them.
            measured = std::string(facts.running ? "run" : "walk") + format(" (%.2f m/s", facts.meanSpeedMetersPerSecond());
            if (run && facts.meanSpeedCmPerSecond < k.runSpeedCmPerSecond * scale)
                measured += format(" < %.2f", k.runSpeedCmPerSecond * scale / 100.0);
            measured += format(", cadence %.0f/min", facts.contactCadenceStepsPerMinute);
            if (run && facts.contactCadenceStepsPerMinute < k.runCadenceStepsPerMinute)
                measured += format(" < %.0f", k.runCadenceStepsPerMinute);
            measured += format(", flight %.0f %%", 100.0 * facts.flightFraction);
            if (run && facts.flightFraction < k.minRunFlightFraction) measured += format(" < %.0f", 100.0 * k.minRunFlightFraction);
            measured += ")";
        }
        add("gait", gaitName(*expect.gait), measured, pass);
    }
    if (expect.minCadence)
        add("min_cadence", format(">= %.0f steps/min", *expect.minCadence), format("%.0f steps/min", facts.contactCadenceStepsPerMinute),
            facts.contactCadenceStepsPerMinute >= *expect.minCadence);
    if (expect.maxCadence)
        add("max_cadence", format("<= %.0f steps/min", *expect.maxCadence), format("%.0f steps/min", facts.contactCadenceStepsPerMinute),
            facts.contactCadenceStepsPerMinute <= *expect.maxCadence);
    if (expect.direction)
        add("direction", data::directionName(*expect.direction),
            data::directionName(facts.displacementDirection) + format(" (%.1f m)", facts.netDisplacementCm / 100.0),
            within(facts.displacementDirection, *expect.direction));
    if (expect.turn)
        add("turn", data::directionName(*expect.turn),
            data::directionName(facts.turn) + format(" (%+.0f deg)", facts.headingChangeDegrees), facts.turn == *expect.turn);
    const float speed = facts.meanSpeedMetersPerSecond();
    if (expect.minSpeedMetersPerSecond)
        add("min_speed_mps", format(">= %.2f m/s", *expect.minSpeedMetersPerSecond), format("%.2f m/s", speed),
            speed >= *expect.minSpeedMetersPerSecond);
    if (expect.maxSpeedMetersPerSecond)
        add("max_speed_mps", format("<= %.2f m/s", *expect.maxSpeedMetersPerSecond), format("%.2f m/s", speed),
            speed <= *expect.maxSpeedMetersPerSecond);
    if (expect.handUp) {
        const Side up = sideOf(facts.leftHand.aboveShoulder, facts.rightHand.aboveShoulder);
        add("hand_up", sideName(*expect.handUp),
            sideName(up) + format(" (left %+.0f cm", facts.leftHand.peakAboveShoulderCm) +
                format(", right %+.0f cm)", facts.rightHand.peakAboveShoulderCm),
            up == *expect.handUp);
    }
    if (expect.waves) {
        const Side waving = sideOf(facts.leftHand.waves, facts.rightHand.waves);
        add("waves", sideName(*expect.waves),
            sideName(waving) + format(" (reversals left %.0f", static_cast<double>(facts.leftHand.waveReversals)) +
                format(", right %.0f)", static_cast<double>(facts.rightHand.waveReversals)),
            waving == *expect.waves);
    }
    if (expect.minBowDegrees)
        add("min_bow_deg", format(">= %.0f deg", *expect.minBowDegrees), format("%.0f deg", facts.peakForwardLeanDegrees),
            facts.peakForwardLeanDegrees >= *expect.minBowDegrees);
    return verdict;
}

void CategoryTallies::add(const std::string& category, int motions, int obeyed) {
    const std::string name = category.empty() ? "(none)" : category;
    auto it = std::find_if(tallies_.begin(), tallies_.end(), [&](const CategoryTally& t) { return t.category == name; });
    if (it == tallies_.end()) it = tallies_.insert(tallies_.end(), CategoryTally{name});
    it->prompts += 1;
    it->motions += motions;
    it->obeyed += obeyed;
    it->promptsFullyObeyed += obeyed == motions;
}

std::string CategoryTallies::table() const {
    std::string t = "| category | prompts | motions obey | % | prompts obeyed by every sample |\n|---|---|---|---|---|\n";
    int prompts = 0, motions = 0, obeyed = 0, full = 0;
    auto row = [&](const std::string& name, int p, int m, int o, int f) {
        t += "| " + name + " | " + std::to_string(p) + " | " + std::to_string(o) + "/" + std::to_string(m) + " | " +
             format("%.0f", m > 0 ? 100.0 * o / m : 0.0) + " | " + std::to_string(f) + "/" + std::to_string(p) + " |\n";
    };
    for (const CategoryTally& c : tallies_) {
        row(c.category, c.prompts, c.motions, c.obeyed, c.promptsFullyObeyed);
        prompts += c.prompts;
        motions += c.motions;
        obeyed += c.obeyed;
        full += c.promptsFullyObeyed;
    }
    row("**all**", prompts, motions, obeyed, full);
    return t;
}

}  // namespace momask::eval
