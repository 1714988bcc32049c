#pragma once
// Reading one JSON object of a project file with every check the format promises: types,
// ranges, and no unknown keys (a typo in a hand-edited file is an error, not a silent default).
// Failures throw ProjectJsonReader::BadValue with the key's path ("materials[1].opacity: ...").

#include <cstdint>
#include <glm/glm.hpp>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>

namespace diaphane {

class ProjectJsonReader {
public:
    using Json = nlohmann::ordered_json;
    struct BadValue : std::runtime_error {
        using std::runtime_error::runtime_error;
    };
    /// An inclusive or exclusive numeric range for the messages and the checks.
    struct Range {
        double lo = -std::numeric_limits<double>::infinity();
        double hi = std::numeric_limits<double>::infinity();
        bool loOpen = false;
        bool hiOpen = false;
        static Range any() { return {}; }
        static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
        static Range atLeast(double lo) {
            return {lo, std::numeric_limits<double>::infinity(), false, false};
        }
        static Range above(double lo) {
            return {lo, std::numeric_limits<double>::infinity(), true, false};
        }
        bool contains(double v) const;
        std::string text() const;
    };

    /// `where` is the path of j in the document ("" for the root).
    ProjectJsonReader(const Json& j, std::string where);

    bool has(const char* key) const { return j_.contains(key); }
    /// The path of a key below this object, for messages.
    std::string path(const std::string& key) const;
    [[noreturn]] void fail(const std::string& key, const std::string& reason) const;

    /// Each reads an optional key (fallback when absent), marking it as known.
    double number(const char* key, double fallback, Range range = Range::any());
    float number32(const char* key, float fallback, Range range = Range::any());
    std::int64_t integer(const char* key, std::int64_t fallback, std::int64_t lo, std::int64_t hi);
    bool boolean(const char* key, bool fallback);
    std::string string(const char* key, const std::string& fallback);
    glm::dvec3 vec3(const char* key, glm::dvec3 fallback, Range range = Range::any());
    glm::vec3 vec3f(const char* key, glm::vec3 fallback, Range range = Range::any());
    /// A child object; an absent key reads as an empty object (every key at its default).
    ProjectJsonReader object(const char* key);
    /// A child array (empty when absent); throws when present and not an array.
    const Json& array(const char* key);
    /// Marks a key as known without reading it (the caller reads it another way).
    const Json* raw(const char* key);

    /// Throws for any key of the object that was not read.
    void finish() const;

private:
    const Json& j_;
    std::string where_;
    std::set<std::string> known_;
};

}  // namespace diaphane
