#include "BackgroundMask.h"

#include <algorithm>

namespace diaphane::io {

bool isGel(std::uint8_t r, [[maybe_unused]] std::uint8_t g, std::uint8_t b) {
    return int(b) > int(r) + 30 && int(b) >= 50;
}

bool isTissue(std::uint8_t r, [[maybe_unused]] std::uint8_t g, std::uint8_t b) {
    return int(r) > int(b) + 6 && int(r) >= 30;
}

BackgroundMaskResult maskBackground(const std::uint8_t* rgb, int w, int h) {
    const std::size_t n = std::size_t(w) * std::size_t(h);
    std::vector<std::uint8_t> tissue(n), gel(n);
    std::size_t gelCount = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint8_t* p = rgb + 3 * i;
        tissue[i] = isTissue(p[0], p[1], p[2]);
        gel[i] = isGel(p[0], p[1], p[2]);
        gelCount += gel[i];
    }
    // 4-connected components of tissue pixels.
    std::vector<int> label(n, -1);
    std::vector<std::size_t> area;
    std::vector<std::size_t> ringGel, ringAll;
    std::vector<std::size_t> stack;
    for (std::size_t s = 0; s < n; ++s) {
        if (!tissue[s] || label[s] >= 0) continue;
        const int id = int(area.size());
        area.push_back(0);
        stack.push_back(s);
        label[s] = id;
        while (!stack.empty()) {
            const std::size_t i = stack.back();
            stack.pop_back();
            ++area[std::size_t(id)];
            const int x = int(i % std::size_t(w)), y = int(i / std::size_t(w));
            const int nx[4] = {x - 1, x + 1, x, x};
            const int ny[4] = {y, y, y - 1, y + 1};
            for (int k = 0; k < 4; ++k) {
                if (nx[k] < 0 || ny[k] < 0 || nx[k] >= w || ny[k] >= h) continue;
                const std::size_t j = std::size_t(ny[k]) * std::size_t(w) + std::size_t(nx[k]);
                if (tissue[j] && label[j] < 0) {
                    label[j] = id;
                    stack.push_back(j);
                }
            }
        }
    }
    // What surrounds each component from outside: the non-tissue pixels the image border
    // reaches (holes such as the dark lungs do not count), and how many of them are gel.
    std::vector<std::uint8_t> outside(n, 0);
    auto flood = [&](std::vector<std::uint8_t>& mark, auto passable) {
        auto push = [&](std::size_t i) {
            if (!mark[i] && passable(i)) {
                mark[i] = 1;
                stack.push_back(i);
            }
        };
        for (int x = 0; x < w; ++x) {
            push(std::size_t(x));
            push(std::size_t(h - 1) * std::size_t(w) + std::size_t(x));
        }
        for (int y = 0; y < h; ++y) {
            push(std::size_t(y) * std::size_t(w));
            push(std::size_t(y) * std::size_t(w) + std::size_t(w - 1));
        }
        while (!stack.empty()) {
            const std::size_t i = stack.back();
            stack.pop_back();
            const std::size_t x = i % std::size_t(w), y = i / std::size_t(w);
            if (x > 0) push(i - 1);
            if (x + 1 < std::size_t(w)) push(i + 1);
            if (y > 0) push(i - std::size_t(w));
            if (y + 1 < std::size_t(h)) push(i + std::size_t(w));
        }
    };
    flood(outside, [&](std::size_t i) { return !tissue[i]; });
    // The skin edge is a band of in-between colours, so look past it: grow each component into
    // the outside region (breadth first, nearest component wins) and count gel in a band 3 to
    // 12 pixels out.
    constexpr int kBandNear = 3, kBandFar = 12;
    ringGel.assign(area.size(), 0);
    ringAll.assign(area.size(), 0);
    {
        std::vector<int> owner(n, -1);
        std::vector<std::uint8_t> dist(n, 0);
        std::vector<std::size_t> frontier, next;
        for (std::size_t i = 0; i < n; ++i) {
            if (label[i] >= 0) {
                owner[i] = label[i];
                frontier.push_back(i);
            }
        }
        for (int d = 1; d <= kBandFar && !frontier.empty(); ++d) {
            next.clear();
            for (const std::size_t i : frontier) {
                const std::size_t x = i % std::size_t(w), y = i / std::size_t(w);
                const std::size_t nb[4] = {x > 0 ? i - 1 : i, x + 1 < std::size_t(w) ? i + 1 : i,
                                           y > 0 ? i - std::size_t(w) : i,
                                           y + 1 < std::size_t(h) ? i + std::size_t(w) : i};
                for (const std::size_t j : nb) {
                    if (owner[j] >= 0 || !outside[j]) continue;
                    owner[j] = owner[i];
                    dist[j] = std::uint8_t(d);
                    next.push_back(j);
                    if (d >= kBandNear) {
                        ++ringAll[std::size_t(owner[i])];
                        ringGel[std::size_t(owner[i])] += gel[j];
                    }
                }
            }
            frontier.swap(next);
        }
    }
    std::size_t largest = 0, largestId = 0;
    for (std::size_t c = 0; c < area.size(); ++c) {
        if (area[c] > largest) largest = area[c], largestId = c;
    }
    const bool hasGel = gelCount > n / 20;
    const std::size_t minArea = std::max<std::size_t>(64, n / 2000);
    std::vector<std::uint8_t> keep(area.size(), 0);
    BackgroundMaskResult r;
    for (std::size_t c = 0; c < area.size(); ++c) {
        if (area[c] < minArea) continue;
        // The largest warm region is the body (a tight crop leaves little gel around it);
        // other regions must lie in the gel: a label against the edge of the gel block does not.
        const bool inGel = ringAll[c] > 0 && ringGel[c] * 4 >= ringAll[c] * 3;
        if (c == largestId || (hasGel ? inGel : area[c] * 20 >= largest)) {
            keep[c] = 1;
            ++r.bodyRegions;
        }
    }
    // Background = everything not kept that the image border reaches without crossing a kept
    // region; enclosed holes stay with the body.
    r.background.assign(n, 0);
    std::vector<std::uint8_t> body(n, 0);
    for (std::size_t i = 0; i < n; ++i) body[i] = label[i] >= 0 && keep[std::size_t(label[i])];
    flood(r.background, [&](std::size_t i) { return !body[i]; });
    // Gel trapped between body parts (between an arm and the chest) is still gel.
    for (std::size_t i = 0; i < n; ++i) {
        if (!body[i] && gel[i]) r.background[i] = 1;
        r.backgroundPixels += r.background[i];
    }
    return r;
}

}  // namespace diaphane::io
