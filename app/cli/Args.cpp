#include "Args.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace diaphane::cli {

Args::Args(const std::vector<std::string>& argv, const std::set<std::string>& valued,
           const std::set<std::string>& flags, int maxPositional) {
    for (std::size_t i = 0; i < argv.size(); ++i) {
        const std::string& a = argv[i];
        if (a.rfind("--", 0) != 0) {
            if (int(positional_.size()) >= maxPositional) {
                throw UsageError("unexpected argument '" + a + "'");
            }
            positional_.push_back(a);
            continue;
        }
        std::string name = a.substr(2), value;
        bool inlineValue = false;
        if (const auto eq = name.find('='); eq != std::string::npos) {
            value = name.substr(eq + 1);
            name = name.substr(0, eq);
            inlineValue = true;
        }
        if (valued.count(name)) {
            if (!inlineValue) {
                if (i + 1 >= argv.size()) throw UsageError("option --" + name + " needs a value");
                value = argv[++i];
            }
            if (values_.count(name)) throw UsageError("option --" + name + " given twice");
            values_[name] = value;
        } else if (flags.count(name)) {
            if (inlineValue) throw UsageError("option --" + name + " takes no value");
            flags_.insert(name);
        } else {
            throw UsageError("unknown option --" + name);
        }
    }
}

bool Args::has(const std::string& name) const { return values_.count(name) || flags_.count(name); }

std::optional<std::string> Args::get(const std::string& name) const {
    const auto it = values_.find(name);
    if (it == values_.end()) return std::nullopt;
    return it->second;
}

std::string Args::getOr(const std::string& name, const std::string& fallback) const {
    return get(name).value_or(fallback);
}

namespace {
double parseNumber(const std::string& name, const std::string& text) {
    std::istringstream in(text);
    double v;
    if (!(in >> v) || !in.eof() || !std::isfinite(v)) {
        throw UsageError("option --" + name + " expects a number, got '" + text + "'");
    }
    return v;
}
}  // namespace

int Args::getInt(const std::string& name, int fallback, int min, int max) const {
    const auto v = get(name);
    if (!v) return fallback;
    int out = 0;
    const auto [ptr, ec] = std::from_chars(v->data(), v->data() + v->size(), out);
    if (ec != std::errc() || ptr != v->data() + v->size()) {
        throw UsageError("option --" + name + " expects an integer, got '" + *v + "'");
    }
    if (out < min || out > max) {
        throw UsageError("option --" + name + " must be between " + std::to_string(min) + " and " +
                         std::to_string(max) + ", got " + *v);
    }
    return out;
}

double Args::getDouble(const std::string& name, double fallback, double min, double max) const {
    const auto v = get(name);
    if (!v) return fallback;
    const double out = parseNumber(name, *v);
    if (out < min || out > max) {
        std::ostringstream s;
        s << "option --" << name << " must be between " << min << " and " << max << ", got " << *v;
        throw UsageError(s.str());
    }
    return out;
}

glm::ivec2 Args::getSize(const std::string& name, glm::ivec2 fallback) const {
    const auto v = get(name);
    if (!v) return fallback;
    const auto x = v->find('x');
    int w = 0, h = 0;
    auto parse = [](const std::string& s, int& out) {
        const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
        return ec == std::errc() && p == s.data() + s.size() && !s.empty();
    };
    if (x == std::string::npos || !parse(v->substr(0, x), w) || !parse(v->substr(x + 1), h) ||
        w < 1 || h < 1 || w > 16384 || h > 16384) {
        throw UsageError("option --" + name + " expects WxH with 1..16384 pixels, got '" + *v +
                         "'");
    }
    return {w, h};
}

std::optional<glm::dvec3> Args::getVec3(const std::string& name) const {
    const auto v = get(name);
    if (!v) return std::nullopt;
    glm::dvec3 out;
    std::size_t start = 0;
    for (int a = 0; a < 3; ++a) {
        const auto comma = v->find(',', start);
        if ((a < 2) != (comma != std::string::npos)) {
            throw UsageError("option --" + name + " expects X,Y,Z, got '" + *v + "'");
        }
        out[a] = parseNumber(name, v->substr(start, a < 2 ? comma - start : std::string::npos));
        start = comma + 1;
    }
    return out;
}

}  // namespace diaphane::cli
