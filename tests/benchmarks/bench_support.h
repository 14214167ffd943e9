#pragma once

#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

namespace gw::bench {

/// The median wall time of `runs` calls of work(i), in microseconds.
inline double medianMicros(int runs, const std::function<void(int)> &work)
{
    std::vector<double> t(runs);
    for (int i = 0; i < runs; ++i) {
        const auto start = std::chrono::steady_clock::now();
        work(i);
        t[i] = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    }
    std::nth_element(t.begin(), t.begin() + runs / 2, t.end());
    return t[runs / 2];
}

} // namespace gw::bench
