#pragma once
// Broken invariants: a CHECK prints the values involved and aborts. For bad user data throw
// diaphane::Error instead (see Error.h).

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

namespace diaphane::detail {
[[noreturn]] inline void checkFailed(const char* expr, const char* file, int line,
                                     const std::string& values) {
    std::fprintf(stderr, "%s:%d: CHECK failed: %s %s\n", file, line, expr, values.c_str());
    std::abort();
}
template <typename A, typename B>
std::string describe(const A& a, const B& b) {
    std::ostringstream s;
    s << "(" << a << " vs " << b << ")";
    return s.str();
}
}  // namespace diaphane::detail

#define DIAPHANE_CHECK(cond)                                                         \
    do {                                                                             \
        if (!(cond)) ::diaphane::detail::checkFailed(#cond, __FILE__, __LINE__, ""); \
    } while (0)

#define DIAPHANE_CHECK_OP(a, op, b)                                                          \
    do {                                                                                     \
        const auto& checkA_ = (a);                                                           \
        const auto& checkB_ = (b);                                                           \
        if (!(checkA_ op checkB_))                                                           \
            ::diaphane::detail::checkFailed(#a " " #op " " #b, __FILE__, __LINE__,           \
                                            ::diaphane::detail::describe(checkA_, checkB_)); \
    } while (0)

#define DIAPHANE_CHECK_LE(a, b) DIAPHANE_CHECK_OP(a, <=, b)
#define DIAPHANE_CHECK_LT(a, b) DIAPHANE_CHECK_OP(a, <, b)
#define DIAPHANE_CHECK_GE(a, b) DIAPHANE_CHECK_OP(a, >=, b)
#define DIAPHANE_CHECK_EQ(a, b) DIAPHANE_CHECK_OP(a, ==, b)
