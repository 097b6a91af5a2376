#pragma once
// Shared helpers for the mesh tests: a private temp directory and small fixture writers.

#include "common/Error.h"
#include "mesh/Mesh.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <random>
#include <string>
#include <vector>

namespace origamic::test {

/// A fresh directory under the system temp dir, removed when the test ends.
class TempDir {
public:
    TempDir()
    {
        std::random_device rd;
        dir_ = std::filesystem::temp_directory_path() /
               ("origamic-mesh-test-" + std::to_string(rd()) + "-" + std::to_string(rd()));
        std::filesystem::create_directories(dir_);
    }
    ~TempDir()
    {
        std::error_code ec;
        std::filesystem::remove_all(dir_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::filesystem::path& path() const { return dir_; }
    std::filesystem::path write(const std::string& name, const std::string& bytes) const
    {
        const auto p = dir_ / name;
        std::ofstream out(p, std::ios::binary);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        return p;
    }

private:
    std::filesystem::path dir_;
};

/// Appends the raw little-endian bytes of a trivially copyable value (the test hosts are little-endian).
template <typename T>
void put(std::string& out, T value)
{
    char b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T));
    out.append(b, sizeof(T));
}

/// Unit cube [0,1]^3: vertex i = (i&1, i>>1&1, i>>2&1); quads counter-clockwise from outside.
inline const std::vector<std::array<int, 4>>& cubeQuads()
{
    static const std::vector<std::array<int, 4>> q{{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                                   {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    return q;
}
inline Vec3 cubeVertex(int i) { return {double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)}; }
inline std::vector<std::array<int, 3>> cubeTriangles()
{
    std::vector<std::array<int, 3>> t;
    for (const auto& q : cubeQuads()) {
        t.push_back({q[0], q[1], q[2]});
        t.push_back({q[0], q[2], q[3]});
    }
    return t;
}

inline std::string base64(const std::string& in)
{
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
        const auto n = (std::uint32_t(std::uint8_t(in[i])) << 16) | (std::uint32_t(std::uint8_t(in[i + 1])) << 8) |
                       std::uint8_t(in[i + 2]);
        for (int k = 3; k >= 0; --k) out += table[(n >> (6 * k)) & 63];
    }
    if (i < in.size()) {
        std::uint32_t n = std::uint32_t(std::uint8_t(in[i])) << 16;
        if (i + 1 < in.size()) n |= std::uint32_t(std::uint8_t(in[i + 1])) << 8;
        out += table[(n >> 18) & 63];
        out += table[(n >> 12) & 63];
        out += i + 1 < in.size() ? table[(n >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

/// Runs loadMesh expecting an InputError whose what() contains the file name and every fragment.
inline void expectInputError(const std::filesystem::path& path, std::initializer_list<std::string> fragments)
{
    try {
        const Mesh m = loadMesh(path);
        ADD_FAILURE() << "expected InputError for " << path << ", got " << m.triangles.size() << " triangles";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(path.filename().string()), std::string::npos) << what;
        for (const auto& f : fragments) EXPECT_NE(what.find(f), std::string::npos) << "missing '" << f << "' in: " << what;
    }
}

} // namespace origamic::test
