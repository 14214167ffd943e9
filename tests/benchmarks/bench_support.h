#pragma once

#include <algorithm>
#include <chrono>
#include <ctime>
#include <functional>
#include <vector>

namespace gw::bench {

/// Keeps the compiler from dropping the computation of `value` (as Google Benchmark's DoNotOptimize).
template <typename T> inline void keep(const T &value)
{
    asm volatile("" : : "r,m"(value) : "memory");
}

/// The median wall time of `runs` calls of work(i), in microseconds; before(i), when given, runs
/// untimed ahead of each call (to bring what work(i) reads into cache, say).
inline double medianMicros(int runs, const std::function<void(int)> &work, const std::function<void(int)> &before = {})
{
    std::vector<double> t(runs);
    for (int i = 0; i < runs; ++i) {
        if (before)
            before(i);
        const auto start = std::chrono::steady_clock::now();
        work(i);
        t[i] = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    }
    std::nth_element(t.begin(), t.begin() + runs / 2, t.end());
    return t[runs / 2];
}

/// The median CPU time of this thread over `runs` calls of work(i), in microseconds: on a shared
/// machine it leaves out the time other processes hold the core.
inline double medianCpuMicros(int runs, const std::function<void(int)> &work)
{
    const auto now = [] {
        timespec t{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
        return 1e6 * double(t.tv_sec) + 1e-3 * double(t.tv_nsec);
    };
    std::vector<double> t(runs);
    for (int i = 0; i < runs; ++i) {
        const double start = now();
        work(i);
        t[i] = now() - start;
    }
    std::nth_element(t.begin(), t.begin() + runs / 2, t.end());
    return t[runs / 2];
}

} // namespace gw::bench
