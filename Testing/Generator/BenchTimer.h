// Timing helpers shared by the benchmark executables: run a callable N times, report the median.
#pragma once

#include <algorithm>
#include <chrono>
#include <vector>

namespace polycube
{
namespace testing
{

/// Wall-clock seconds of each of `runs` calls of `work`, and their median.
template <typename Work>
double MedianSeconds(int runs, Work&& work)
{
  std::vector<double> seconds;
  for (int i = 0; i < runs; ++i)
  {
    const auto start = std::chrono::steady_clock::now();
    work();
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(seconds.begin(), seconds.end());
  const size_t n = seconds.size();
  return n % 2 ? seconds[n / 2] : 0.5 * (seconds[n / 2 - 1] + seconds[n / 2]);
}

} // namespace testing
} // namespace polycube
