#pragma once
// Runs a program with a shell and captures what it prints, for tests of the command-line tool.

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace origamic::test {

struct ProcessResult {
    int exitCode = -1;
    std::string output;  ///< stdout and stderr together.
};

inline ProcessResult runCommand(const std::string& command)
{
    ProcessResult r;
    FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
    if (!pipe) return r;
    std::array<char, 4096> buf{};
    std::size_t n = 0;
    while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
    const int status = ::pclose(pipe);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

inline std::string quoted(const std::string& s) { return "'" + s + "'"; }

} // namespace origamic::test
