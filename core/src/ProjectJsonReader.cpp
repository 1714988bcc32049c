#include "ProjectJsonReader.h"

#include <cmath>
#include <cstdio>

namespace diaphane {
namespace {

const ProjectJsonReader::Json& emptyObject() {
    static const ProjectJsonReader::Json kEmpty = ProjectJsonReader::Json::object();
    return kEmpty;
}

const ProjectJsonReader::Json& emptyArray() {
    static const ProjectJsonReader::Json kEmpty = ProjectJsonReader::Json::array();
    return kEmpty;
}

std::string formatNumber(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

std::string shown(const ProjectJsonReader::Json& v) {
    std::string s = v.dump();
    if (s.size() > 60) s = s.substr(0, 57) + "...";
    return s;
}

}  // namespace

bool ProjectJsonReader::Range::contains(double v) const {
    if (!std::isfinite(v)) return false;
    if (loOpen ? !(v > lo) : !(v >= lo)) return false;
    if (hiOpen ? !(v < hi) : !(v <= hi)) return false;
    return true;
}

std::string ProjectJsonReader::Range::text() const {
    const bool noLo = std::isinf(lo), noHi = std::isinf(hi);
    if (noLo && noHi) return "a finite number";
    if (noHi) return std::string("a number ") + (loOpen ? "> " : ">= ") + formatNumber(lo);
    if (noLo) return std::string("a number ") + (hiOpen ? "< " : "<= ") + formatNumber(hi);
    return std::string("a number in ") + (loOpen ? "(" : "[") + formatNumber(lo) + ", " +
           formatNumber(hi) + (hiOpen ? ")" : "]");
}

ProjectJsonReader::ProjectJsonReader(const Json& j, std::string where)
    : j_(j), where_(std::move(where)) {
    if (!j_.is_object()) {
        throw BadValue((where_.empty() ? std::string("the document") : where_) +
                       ": expected an object, got " + shown(j_));
    }
}

std::string ProjectJsonReader::path(const std::string& key) const {
    return where_.empty() ? key : where_ + "." + key;
}

void ProjectJsonReader::fail(const std::string& key, const std::string& reason) const {
    throw BadValue(path(key) + ": " + reason);
}

const ProjectJsonReader::Json* ProjectJsonReader::raw(const char* key) {
    known_.insert(key);
    const auto it = j_.find(key);
    return it == j_.end() ? nullptr : &*it;
}

double ProjectJsonReader::number(const char* key, double fallback, Range range) {
    const Json* v = raw(key);
    if (!v) return fallback;
    if (!v->is_number()) fail(key, "expected " + range.text() + ", got " + shown(*v));
    const double d = v->get<double>();
    if (!range.contains(d)) fail(key, "expected " + range.text() + ", got " + shown(*v));
    return d;
}

float ProjectJsonReader::number32(const char* key, float fallback, Range range) {
    const double d = number(key, double(fallback), range);
    const float f = float(d);
    if (!std::isfinite(f)) fail(key, "out of range for a single-precision value");
    return f;
}

std::int64_t ProjectJsonReader::integer(const char* key, std::int64_t fallback, std::int64_t lo,
                                        std::int64_t hi) {
    const Json* v = raw(key);
    if (!v) return fallback;
    const std::string expected =
        "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got ";
    if (v->is_number_unsigned()) {
        const std::uint64_t u = v->get<std::uint64_t>();
        if (u > std::uint64_t(hi) || std::int64_t(u) < lo) fail(key, expected + shown(*v));
        return std::int64_t(u);
    }
    if (!v->is_number_integer()) fail(key, expected + shown(*v));
    const std::int64_t i = v->get<std::int64_t>();
    if (i < lo || i > hi) fail(key, expected + shown(*v));
    return i;
}

bool ProjectJsonReader::boolean(const char* key, bool fallback) {
    const Json* v = raw(key);
    if (!v) return fallback;
    if (!v->is_boolean()) fail(key, "expected true or false, got " + shown(*v));
    return v->get<bool>();
}

std::string ProjectJsonReader::string(const char* key, const std::string& fallback) {
    const Json* v = raw(key);
    if (!v) return fallback;
    if (!v->is_string()) fail(key, "expected a string, got " + shown(*v));
    return v->get<std::string>();
}

glm::dvec3 ProjectJsonReader::vec3(const char* key, glm::dvec3 fallback, Range range) {
    const Json* v = raw(key);
    if (!v) return fallback;
    const std::string expected = "expected three numbers, each " + range.text() + ", got ";
    if (!v->is_array() || v->size() != 3) fail(key, expected + shown(*v));
    glm::dvec3 out;
    for (int a = 0; a < 3; ++a) {
        const Json& c = (*v)[std::size_t(a)];
        if (!c.is_number() || !range.contains(c.get<double>())) fail(key, expected + shown(*v));
        out[a] = c.get<double>();
    }
    return out;
}

glm::vec3 ProjectJsonReader::vec3f(const char* key, glm::vec3 fallback, Range range) {
    const glm::dvec3 d = vec3(key, glm::dvec3(fallback), range);
    const glm::vec3 f(d);
    for (int a = 0; a < 3; ++a) {
        if (!std::isfinite(f[a])) fail(key, "out of range for single-precision values");
    }
    return f;
}

ProjectJsonReader ProjectJsonReader::object(const char* key) {
    const Json* v = raw(key);
    return ProjectJsonReader(v ? *v : emptyObject(), path(key));
}

const ProjectJsonReader::Json& ProjectJsonReader::array(const char* key) {
    const Json* v = raw(key);
    if (!v) return emptyArray();
    if (!v->is_array()) fail(key, "expected an array, got " + shown(*v));
    return *v;
}

void ProjectJsonReader::finish() const {
    for (const auto& item : j_.items()) {
        if (!known_.count(item.key())) {
            throw BadValue((where_.empty() ? std::string() : where_ + ": ") + "unknown key '" +
                           item.key() + "'");
        }
    }
}

}  // namespace diaphane
