// A mesh too big for the memory left (issue 16): the reader's allocation fails and the user gets a
// message naming the file, never an abort. The process's address space is capped a little above what
// it uses, so a 1.6-million-triangle PLY cannot be read; the cap is lifted again afterwards.

#include "common/Error.h"
#include "mesh/Mesh.h"

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

using namespace origamic;

namespace {

/// A flat grid of n x n quads, two triangles each, as binary PLY.
void writeGridPly(const std::filesystem::path& path, int n)
{
    std::ofstream out(path, std::ios::binary);
    const int side = n + 1;
    out << "ply\nformat binary_little_endian 1.0\nelement vertex " << side * side
        << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << 2 * n * n
        << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x) {
            const float p[3] = {static_cast<float>(x), static_cast<float>(y), static_cast<float>((x * y) % 7)};
            out.write(reinterpret_cast<const char*>(p), sizeof p);
        }
    const auto face = [&](std::int32_t a, std::int32_t b, std::int32_t c) {
        const char three = 3;
        const std::int32_t idx[3] = {a, b, c};
        out.write(&three, 1);
        out.write(reinterpret_cast<const char*>(idx), sizeof idx);
    };
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const std::int32_t i = y * side + x;
            face(i, i + 1, i + side + 1);
            face(i, i + side + 1, i + side);
        }
}

/// Bytes of address space the process holds now (/proc/self/statm, first field, in pages).
std::uint64_t addressSpaceBytes()
{
    std::ifstream statm("/proc/self/statm");
    std::uint64_t pages = 0;
    statm >> pages;
    return pages * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
}

} // namespace

TEST(MeshMemory, AMeshTooBigForTheMemoryLeftIsRefusedWithAMessage)
{
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space: a cap cannot be set under it";
#else
    const std::filesystem::path path = std::filesystem::temp_directory_path() / "origamic-mesh-memory-test.ply";
    writeGridPly(path, 900);  // 1,620,000 triangles, 22 MiB: reading needs over 150 MiB
    ASSERT_NO_THROW(loadMesh(path));  // it reads with the memory there is

    rlimit before{};
    ASSERT_EQ(getrlimit(RLIMIT_AS, &before), 0);
    // Each cap makes another allocation fail first: in VTK's reader, in ours, in the normals.
    int refused = 0;
    for (const std::uint64_t mib : {16, 48, 96, 144}) {
        rlimit capped = before;
        capped.rlim_cur = addressSpaceBytes() + (mib << 20);
        ASSERT_EQ(setrlimit(RLIMIT_AS, &capped), 0);
        std::string message;
        try {
            loadMesh(path);
        } catch (const InputError& e) {
            message = e.what();
        } catch (const std::exception& e) {
            message = std::string("not an InputError: ") + e.what();
        }
        ASSERT_EQ(setrlimit(RLIMIT_AS, &before), 0);
        if (message.empty()) continue;  // enough after all
        ++refused;
        EXPECT_NE(message.find(path.string()), std::string::npos) << mib << " MiB: " << message;
        EXPECT_NE(message.find("not enough memory to read this"), std::string::npos) << mib << " MiB: " << message;
    }
    std::filesystem::remove(path);
    EXPECT_GE(refused, 2);  // the smallest caps cannot hold it
#endif
}
