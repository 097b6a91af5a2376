#pragma once
// Wall-clock timing of pipeline stages, reported by the CLI and in the JSON report.

#include <chrono>
#include <string>
#include <vector>

namespace origamic {

struct StageTime {
    std::string stage;
    double milliseconds = 0;
};
using StageTimes = std::vector<StageTime>;

class Stopwatch {
public:
    Stopwatch() : start_(std::chrono::steady_clock::now()) {}
    double elapsedMs() const
    {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
    }
    /// Appends the time since the last lap (or construction) under `stage` and restarts.
    void lap(StageTimes& times, std::string stage)
    {
        times.push_back({std::move(stage), elapsedMs()});
        start_ = std::chrono::steady_clock::now();
    }

private:
    std::chrono::steady_clock::time_point start_;
};

} // namespace origamic
