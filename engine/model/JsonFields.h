#pragma once
// Strict reading of one JSON config object: every read names the field on error, and
// rejectUnknown() refuses keys nobody read (a typo in a config must not pass silently).
// Errors read "WHERE: field 'KEY': WHY".
#include <cmath>
#include <filesystem>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"

namespace momask::model {

// The error of one config field: "WHERE: field 'KEY': WHY".
inline Error fieldError(const std::string& where, const std::string& field, const std::string& why) {
    return Error(where + ": field '" + field + "': " + why);
}

// JSON has no NaN: a value that is not finite is written as null, which stands for "none".
inline nlohmann::json numberOrNull(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr); }

class JsonFields {
public:
    JsonFields(const nlohmann::json& object, std::string where) : object_(object), where_(std::move(where)) {
        if (!object_.is_object()) throw Error(where_ + ": expected a JSON object");
    }

    // The object is read by reference: it must outlive the JsonFields (a temporary would dangle).
    JsonFields(nlohmann::json&&, std::string) = delete;

    bool has(const std::string& key) const { return object_.contains(key); }

    template <typename T>
    T get(const std::string& key) {
        const auto it = object_.find(key);
        if (it == object_.end()) throw error(key, "missing");
        used_.insert(key);
        try {
            return it->template get<T>();
        } catch (const nlohmann::json::exception&) {
            throw error(key, "wrong type (" + std::string(it->type_name()) + ")");
        }
    }

    template <typename T>
    T getOr(const std::string& key, T fallback) {
        return has(key) ? get<T>(key) : fallback;
    }

    // A positive integer field.
    int positive(const std::string& key) {
        const int value = get<int>(key);
        if (value <= 0) throw error(key, "must be positive, got " + std::to_string(value));
        return value;
    }

    void rejectUnknown() const {
        for (const auto& item : object_.items())
            if (!used_.count(item.key())) throw error(item.key(), "unknown field");
    }

    Error error(const std::string& key, const std::string& why) const {
        return fieldError(where_, key, why);
    }

private:
    const nlohmann::json& object_;
    std::string where_;
    std::set<std::string> used_;
};

// The JSON document in `path`; momask::Error naming the file when it cannot be read or parsed.
inline nlohmann::json readJsonFile(const std::filesystem::path& path) {
    const std::string text = readFileBytes(path);
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw errorAt(path.string(), 0, std::string("not valid JSON: ") + e.what());
    }
}

}  // namespace momask::model
