// make_big_mesh IN LEVELS OUT.ply: splits every triangle of IN into four (edge midpoints shared), LEVELS
// times, and writes binary PLY: the bunny's 4,968 triangles become 5,087,232 after 5 levels. For the
// large-mesh measurements of docs/reliability.md; the mesh is made in the build tree, never committed.

#include "mesh/Mesh.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unordered_map>

using namespace origamic;

namespace {

void subdivide(Mesh& m)
{
    std::unordered_map<std::uint64_t, std::uint32_t> midpoints;
    midpoints.reserve(m.triangles.size() * 2);
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
        const std::uint64_t key = a < b ? (std::uint64_t{a} << 32 | b) : (std::uint64_t{b} << 32 | a);
        const auto [it, inserted] = midpoints.try_emplace(key, static_cast<std::uint32_t>(m.positions.size()));
        if (inserted) m.positions.push_back((m.positions[a] + m.positions[b]) * 0.5);
        return it->second;
    };
    std::vector<std::array<std::uint32_t, 3>> out;
    out.reserve(m.triangles.size() * 4);
    for (const auto& [a, b, c] : m.triangles) {
        const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
        out.push_back({a, ab, ca});
        out.push_back({ab, b, bc});
        out.push_back({ca, bc, c});
        out.push_back({ab, bc, ca});
    }
    m.triangles = std::move(out);
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 4) {
        std::fprintf(stderr, "usage: make_big_mesh IN LEVELS OUT.ply\n");
        return 2;
    }
    try {
        Mesh m = loadMesh(argv[1]);
        for (int level = std::atoi(argv[2]); level > 0; --level) subdivide(m);
        std::ofstream out(argv[3], std::ios::binary);
        out << "ply\nformat binary_little_endian 1.0\nelement vertex " << m.positions.size()
            << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << m.triangles.size()
            << "\nproperty list uchar int vertex_indices\nend_header\n";
        for (const Vec3& p : m.positions) {
            const float xyz[3] = {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
            out.write(reinterpret_cast<const char*>(xyz), sizeof xyz);
        }
        for (const auto& t : m.triangles) {
            const char three = 3;
            const std::int32_t idx[3] = {static_cast<std::int32_t>(t[0]), static_cast<std::int32_t>(t[1]),
                                         static_cast<std::int32_t>(t[2])};
            out.write(&three, 1);
            out.write(reinterpret_cast<const char*>(idx), sizeof idx);
        }
        if (!out) throw std::runtime_error(std::string(argv[3]) + ": cannot write");
        std::printf("%zu vertices, %zu triangles\n", m.positions.size(), m.triangles.size());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "make_big_mesh: %s\n", e.what());
        return 1;
    }
    return 0;
}
