#pragma once
// Command-line options of one subcommand: "--name value" pairs and "--flag" switches. Every
// option must be declared; anything else is an error naming the option.

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace diaphane::cli {

class Args {
public:
    /// valued: options that take a value; flags: switches. Throws UsageError on unknown options,
    /// a missing value or a repeated option.
    Args(const std::vector<std::string>& argv, const std::set<std::string>& valued,
         const std::set<std::string>& flags, int maxPositional = 0);

    bool has(const std::string& name) const;
    bool flag(const std::string& name) const { return flags_.count(name) > 0; }
    std::optional<std::string> get(const std::string& name) const;
    std::string getOr(const std::string& name, const std::string& fallback) const;
    /// Parsed numbers; throw UsageError naming the option and the bad value.
    int getInt(const std::string& name, int fallback, int min, int max) const;
    double getDouble(const std::string& name, double fallback, double min, double max) const;
    /// "WxH".
    glm::ivec2 getSize(const std::string& name, glm::ivec2 fallback) const;
    /// "X,Y,Z".
    std::optional<glm::dvec3> getVec3(const std::string& name) const;
    const std::vector<std::string>& positional() const { return positional_; }

private:
    std::map<std::string, std::string> values_;
    std::set<std::string> flags_;
    std::vector<std::string> positional_;
};

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace diaphane::cli
