// loadMesh on every format, on repairs it must count, and on hostile input it must reject cleanly.

#include "MeshTestUtil.h"
#include "TestPaths.h"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <cmath>
#include <sstream>

using namespace origamic;
using origamic::test::TempDir;
using origamic::test::put;

namespace {

std::string cubeObj()
{
    std::ostringstream s;
    s << "# unit cube\no cube\n";
    for (int i = 0; i < 8; ++i) {
        const Vec3 v = test::cubeVertex(i);
        s << "v " << v.x << ' ' << v.y << ' ' << v.z << '\n';
    }
    for (const auto& q : test::cubeQuads()) s << "f " << q[0] + 1 << ' ' << q[1] + 1 << ' ' << q[2] + 1 << ' ' << q[3] + 1 << '\n';
    return s.str();
}

std::string cubeOff(const std::string& keyword, bool colours)
{
    std::ostringstream s;
    s << "# a cube\n\n" << keyword << "\n# counts follow\n8 6 12\n";
    for (int i = 0; i < 8; ++i) {
        const Vec3 v = test::cubeVertex(i);
        s << v.x << ' ' << v.y << ' ' << v.z;
        if (colours) s << " 255 0 0 255";
        s << '\n';
    }
    for (const auto& q : test::cubeQuads()) s << "4 " << q[0] << ' ' << q[1] << ' ' << q[2] << ' ' << q[3] << (colours ? " 0.5 0.5 0.5\n" : "\n");
    return s.str();
}

std::string cubePlyAscii()
{
    std::ostringstream s;
    s << "ply\nformat ascii 1.0\ncomment cube\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 6\nproperty list uchar int vertex_indices\nend_header\n";
    for (int i = 0; i < 8; ++i) {
        const Vec3 v = test::cubeVertex(i);
        s << v.x << ' ' << v.y << ' ' << v.z << '\n';
    }
    for (const auto& q : test::cubeQuads()) s << "4 " << q[0] << ' ' << q[1] << ' ' << q[2] << ' ' << q[3] << '\n';
    return s.str();
}

std::string plyBinaryHeader(std::uint64_t vertices, std::uint64_t faces)
{
    return "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(vertices) +
           "\nproperty float x\nproperty float y\nproperty float z\nelement face " + std::to_string(faces) +
           "\nproperty list uchar int vertex_indices\nend_header\n";
}

std::string cubePlyBinary()
{
    std::string s = plyBinaryHeader(8, 12);
    for (int i = 0; i < 8; ++i) {
        const Vec3 v = test::cubeVertex(i);
        put(s, float(v.x)), put(s, float(v.y)), put(s, float(v.z));
    }
    for (const auto& t : test::cubeTriangles()) {
        put(s, std::uint8_t(3));
        for (int k : t) put(s, std::int32_t(k));
    }
    return s;
}

std::string cubeStlAscii()
{
    std::ostringstream s;
    s << "solid cube\n";
    for (const auto& t : test::cubeTriangles()) {
        s << "  facet normal 0 0 0\n    outer loop\n";
        for (int k : t) {
            const Vec3 v = test::cubeVertex(k);
            s << "      vertex " << v.x << ' ' << v.y << ' ' << v.z << '\n';
        }
        s << "    endloop\n  endfacet\n";
    }
    s << "endsolid cube\n";
    return s.str();
}

std::string stlBinary(const std::vector<std::array<Vec3, 3>>& tris, std::uint32_t declared)
{
    std::string s(80, ' ');
    s.replace(0, 11, "solid fake ");  // a binary STL whose header starts like an ASCII one
    put(s, declared);
    for (const auto& t : tris) {
        for (int k = 0; k < 3; ++k) put(s, 0.0f);
        for (const Vec3& v : t) put(s, float(v.x)), put(s, float(v.y)), put(s, float(v.z));
        put(s, std::uint16_t(0));
    }
    return s;
}

std::vector<std::array<Vec3, 3>> cubeTriangleCorners()
{
    std::vector<std::array<Vec3, 3>> out;
    for (const auto& t : test::cubeTriangles()) out.push_back({test::cubeVertex(t[0]), test::cubeVertex(t[1]), test::cubeVertex(t[2])});
    return out;
}

/// Positions (8 x VEC3 float) then indices (36 x uint16): 168 bytes.
std::string cubeBuffer()
{
    std::string b;
    for (int i = 0; i < 8; ++i) {
        const Vec3 v = test::cubeVertex(i);
        put(b, float(v.x)), put(b, float(v.y)), put(b, float(v.z));
    }
    for (const auto& t : test::cubeTriangles())
        for (int k : t) put(b, std::uint16_t(k));
    return b;
}

std::string gltfJson(const std::string& bufferEntry, std::uint64_t positionCount = 8)
{
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
           R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"mode":4}]}],)"
           R"("buffers":[)" + bufferEntry + R"(],)"
           R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":96},{"buffer":0,"byteOffset":96,"byteLength":72}],)"
           R"("accessors":[{"bufferView":0,"componentType":5126,"count":)" + std::to_string(positionCount) +
           R"(,"type":"VEC3","min":[0,0,0],"max":[1,1,1]},)"
           R"({"bufferView":1,"componentType":5123,"count":36,"type":"SCALAR"}]})";
}

std::string cubeGltf()
{
    return gltfJson(R"({"byteLength":168,"uri":"data:application/octet-stream;base64,)" + test::base64(cubeBuffer()) + R"("})");
}

std::string cubeGlb(bool truncate = false)
{
    std::string json = gltfJson(R"({"byteLength":168})");
    while (json.size() % 4) json += ' ';
    const std::string bin = cubeBuffer();
    std::string s = "glTF";
    put(s, std::uint32_t(2));
    put(s, std::uint32_t(12 + 8 + json.size() + 8 + bin.size()));
    put(s, std::uint32_t(json.size()));
    put(s, std::uint32_t(0x4E4F534A));
    s += json;
    put(s, std::uint32_t(bin.size()));
    put(s, std::uint32_t(0x004E4942));
    s += bin;
    if (truncate) s.resize(s.size() - 40);
    return s;
}

/// Checks a loaded unit cube: counts, bounds, and that every normal points away from the centre.
void expectCube(const Mesh& m, std::size_t vertices = 8)
{
    EXPECT_EQ(m.positions.size(), vertices);
    EXPECT_EQ(m.triangles.size(), 12u);
    ASSERT_EQ(m.normals.size(), m.positions.size());
    const auto [lo, hi] = m.bounds();
    EXPECT_EQ(lo, (Vec3{0, 0, 0}));
    EXPECT_EQ(hi, (Vec3{1, 1, 1}));
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        EXPECT_NEAR(length(m.normals[i]), 1.0, 1e-9);
        EXPECT_GT(dot(m.normals[i], m.positions[i] - Vec3{0.5, 0.5, 0.5}), 0.5) << "vertex " << i;
    }
    double volume = 0;  // divergence theorem: positive only if all triangles wind outward
    for (const auto& t : m.triangles)
        volume += dot(m.positions[t[0]], cross(m.positions[t[1]], m.positions[t[2]])) / 6;
    EXPECT_NEAR(volume, 1.0, 1e-9);
}

} // namespace

// ---- Each format reads a small known mesh ----

TEST(MeshReaderFormats, Obj)
{
    TempDir dir;
    const Mesh m = loadMesh(dir.write("cube.obj", cubeObj()));
    expectCube(m);
    EXPECT_EQ(m.name, "cube");
    EXPECT_EQ(m.report.format, "obj");
    EXPECT_EQ(m.report.polygonsRead, 6u);
    EXPECT_EQ(m.report.polygonsTriangulated, 6u);
}

TEST(MeshReaderFormats, ObjNegativeIndicesAndSlashes)
{
    TempDir dir;
    const auto p = dir.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf -3//1 -2//1 -1//1\n");
    const Mesh m = loadMesh(p);
    EXPECT_EQ(m.triangles.size(), 1u);
    EXPECT_NEAR(m.normals[0].z, 1.0, 1e-12);
}

TEST(MeshReaderFormats, OffVariants)
{
    TempDir dir;
    for (const auto& [name, keyword, colours] : {std::tuple{"off.off", "OFF", false}, std::tuple{"coff.off", "COFF", true}}) {
        const Mesh m = loadMesh(dir.write(name, cubeOff(keyword, colours)));
        expectCube(m);
        EXPECT_EQ(m.report.format, "off");
        EXPECT_EQ(m.report.polygonsTriangulated, 6u);
    }
    // NOFF: normals after the position on each vertex line.
    std::string noff = "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n";
    EXPECT_EQ(loadMesh(dir.write("n.off", noff)).triangles.size(), 1u);
    // No keyword at all, counts on the first line; and keyword and counts on one line.
    EXPECT_EQ(loadMesh(dir.write("bare.off", "3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")).triangles.size(), 1u);
    EXPECT_EQ(loadMesh(dir.write("one.off", "OFF 3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")).triangles.size(), 1u);
    // Upper-case extension.
    EXPECT_EQ(loadMesh(dir.write("CUBE.OFF", cubeOff("OFF", false))).triangles.size(), 12u);
}

TEST(MeshReaderFormats, PlyAscii)
{
    TempDir dir;
    const Mesh m = loadMesh(dir.write("cube.ply", cubePlyAscii()));
    expectCube(m);
    EXPECT_EQ(m.report.format, "ply");
    EXPECT_EQ(m.report.polygonsTriangulated, 6u);
}

TEST(MeshReaderFormats, PlyBinary)
{
    TempDir dir;
    const Mesh m = loadMesh(dir.write("cube.ply", cubePlyBinary()));
    expectCube(m);
    EXPECT_EQ(m.report.polygonsRead, 12u);
    EXPECT_EQ(m.report.polygonsTriangulated, 0u);
}

TEST(MeshReaderFormats, PlyVariantsTheChecksLetThrough)
{
    // The PLY checks hold files to what vtkPLYReader can take; these still load.
    TempDir dir;
    const std::string vertices = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
    const std::string data = "0 0 0\n1 0 0\n0 1 0\n";
    const auto ply = [&](const std::string& face, const std::string& after, const std::string& rows) {
        return "ply\nformat ascii 1.0\n" + vertices + "element face 1\n" + face + after + "end_header\n" + data + rows;
    };
    const std::vector<std::pair<std::string, std::string>> files{
        {"vertex_index.ply", ply("property list uchar int vertex_index\n", "", "3 0 1 2\n")},
        {"texcoord.ply", ply("property list uchar int vertex_indices\nproperty list uchar float texcoord\n", "",
                             "3 0 1 2 6 0 0 1 0 0 1\n")},
        {"edge_after.ply", ply("property list uchar int vertex_indices\n", "element edge 1\nproperty int a\n", "3 0 1 2\n5\n")},
        {"tabs_and_blank_tail.ply", ply("property list uchar int vertex_indices\n", "", "\t3 0\t1 2 \n\n\n")},
    };
    for (const auto& [name, bytes] : files) {
        SCOPED_TRACE(name);
        EXPECT_EQ(loadMesh(dir.write(name, bytes)).triangles.size(), 1u);
    }
    std::string crlf;
    for (const char c : ply("property list uchar int vertex_indices\n", "", "3 0 1 2\n")) crlf += c == '\n' ? "\r\n" : std::string(1, c);
    EXPECT_EQ(loadMesh(dir.write("crlf.ply", crlf)).triangles.size(), 1u);
    // Big-endian binary, with signed and unsigned list lengths.
    for (const char* count : {"uchar", "char", "short", "uint"}) {
        SCOPED_TRACE(count);
        std::string b = "ply\nformat binary_big_endian 1.0\n" + vertices + "element face 1\nproperty list " + count +
                        " int vertex_indices\nend_header\n";
        const auto big = [&b](auto v) {
            char bytes[sizeof v];
            std::memcpy(bytes, &v, sizeof v);
            std::reverse(bytes, bytes + sizeof v);
            b.append(bytes, sizeof v);
        };
        for (float f : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) big(f);
        if (std::string(count) == "short") big(std::int16_t(3));
        else if (std::string(count) == "uint") big(std::uint32_t(3));
        else b += '\3';
        for (std::int32_t k : {0, 1, 2}) big(k);
        EXPECT_EQ(loadMesh(dir.write(std::string(count) + "_be.ply", b)).triangles.size(), 1u);
    }
}

TEST(MeshReaderFormats, ObjTextureAndNormalIndices)
{
    TempDir dir;
    // v/vt/vn with relative indices and a texture coordinate defined after the face naming it; v//vn; v/vt.
    const Mesh m = loadMesh(dir.write("refs.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvn 0 0 1\n"
                                                  "f 1/1/1 2/1/1 3/2/1\nf 2/-1/-1 4/-1/-1 3/-1/1\nvt 1 1\n"));
    EXPECT_EQ(m.triangles.size(), 2u);
    EXPECT_EQ(loadMesh(dir.write("normals.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//-1\n")).triangles.size(), 1u);
    EXPECT_EQ(loadMesh(dir.write("uv.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nf 1/1 2/2 3/-1\n")).triangles.size(), 1u);
    test::expectInputError(dir.write("late.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//2 2//2 3//2\n"),
                           {"line 5", "normal index 2 out of range", "1 normals"});
    test::expectInputError(dir.write("before.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/-2 2/-1 3/-1\n"),
                           {"line 5", "relative texture coordinate index -2", "1 defined so far"});
    test::expectInputError(dir.write("parts.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1/1 2 3\n"),
                           {"line 6", "more than three parts"});
    test::expectInputError(dir.write("word.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//n 2//1 3//1\n"),
                           {"line 5", "bad normal index '1//n'"});
}

TEST(MeshReaderFormats, StlAscii)
{
    TempDir dir;
    const Mesh m = loadMesh(dir.write("cube.stl", cubeStlAscii()));
    expectCube(m);  // vtkSTLReader merges the repeated corners back to 8 vertices
    EXPECT_EQ(m.report.format, "stl");
}

TEST(MeshReaderFormats, StlBinaryWithSolidHeader)
{
    TempDir dir;
    const Mesh m = loadMesh(dir.write("cube.stl", stlBinary(cubeTriangleCorners(), 12)));
    expectCube(m);
}

TEST(MeshReaderFormats, GltfEmbeddedBase64)
{
    TempDir dir;
    const Mesh m = loadMesh(dir.write("cube.gltf", cubeGltf()));
    expectCube(m);
    EXPECT_EQ(m.report.format, "gltf");
}

TEST(MeshReaderFormats, Glb)
{
    TempDir dir;
    const Mesh m = loadMesh(dir.write("cube.glb", cubeGlb()));
    expectCube(m);
    EXPECT_EQ(m.report.format, "gltf");
}

TEST(MeshReaderFormats, SniffsContentForUnknownExtensions)
{
    TempDir dir;
    EXPECT_EQ(loadMesh(dir.write("a.mesh", cubeOff("OFF", false))).report.format, "off");
    EXPECT_EQ(loadMesh(dir.write("b.dat", cubePlyBinary())).report.format, "ply");
    EXPECT_EQ(loadMesh(dir.write("c.bin", stlBinary(cubeTriangleCorners(), 12))).report.format, "stl");
    EXPECT_EQ(loadMesh(dir.write("d.txt", cubeStlAscii())).report.format, "stl");
    const Mesh glb = loadMesh(dir.write("e.model", cubeGlb()));
    EXPECT_EQ(glb.report.format, "gltf");
    EXPECT_EQ(glb.triangles.size(), 12u);
}

TEST(MeshReaderFormats, SupportedExtensions)
{
    const auto& e = supportedMeshExtensions();
    for (const char* x : {".obj", ".ply", ".stl", ".off", ".gltf", ".glb"})
        EXPECT_NE(std::find(e.begin(), e.end(), x), e.end()) << x;
}

// ---- Repairs that are counted ----

TEST(MeshReaderRepairs, PolygonsFannedAndDegeneratesSkipped)
{
    TempDir dir;
    const std::string off = "OFF\n6 5 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n3 0 0\n"
                            "5 0 1 2 3 0\n"  // pentagon with a repeated corner: 3 fan triangles, 1 degenerate
                            "3 0 0 1\n"      // repeated index
                            "3 0 1 4\n"      // collinear: zero area
                            "2 0 1\n"        // a line
                            "4 0 1 2 3\n";   // quad
    const Mesh m = loadMesh(dir.write("repairs.off", off));
    EXPECT_EQ(m.report.polygonsRead, 4u);
    EXPECT_EQ(m.report.polygonsTriangulated, 2u);
    EXPECT_EQ(m.report.degenerateSkipped, 3u);
    EXPECT_EQ(m.report.linesOrPointsSkipped, 1u);
    EXPECT_EQ(m.triangles.size(), 4u);
}

TEST(MeshReaderRepairs, ObjLinesAndPointsCounted)
{
    TempDir dir;
    const Mesh m = loadMesh(dir.write("mixed.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nl 1 2\np 3\nf 1 1 2\n"));
    EXPECT_EQ(m.triangles.size(), 1u);
    EXPECT_EQ(m.report.linesOrPointsSkipped, 2u);
    EXPECT_EQ(m.report.degenerateSkipped, 1u);
}

TEST(MeshReaderRepairs, StlDegenerateCounted)
{
    TempDir dir;
    auto tris = cubeTriangleCorners();
    tris.push_back({Vec3{0, 0, 0}, Vec3{0, 0, 0}, Vec3{1, 1, 1}});
    const Mesh m = loadMesh(dir.write("deg.stl", stlBinary(tris, 13)));
    EXPECT_EQ(m.triangles.size(), 12u);
    EXPECT_EQ(m.report.degenerateSkipped, 1u);
    EXPECT_EQ(m.report.polygonsRead, 13u);
}

// ---- Bad input: specific InputErrors, never a crash ----

TEST(MeshReaderErrors, MissingDirectoryEmpty)
{
    TempDir dir;
    test::expectInputError(dir.path() / "nope.obj", {"not found"});
    std::filesystem::create_directory(dir.path() / "folder.obj");
    test::expectInputError(dir.path() / "folder.obj", {"directory"});
    test::expectInputError(dir.write("empty.stl", ""), {"empty file"});
}

TEST(MeshReaderErrors, UnknownFormatAndGarbage)
{
    TempDir dir;
    test::expectInputError(dir.write("noise.xyz", "\x01\x02 random junk that is no mesh at all\n"), {"unknown format"});
    test::expectInputError(dir.write("garbage.obj", "\x7f\x45\x4c\x46\x02\x01\x01\x00 binary"), {"line 1", "garbage"});
    test::expectInputError(dir.write("words.obj", "hello world\nthis is not obj\n"), {"no OBJ statements"});
    test::expectInputError(dir.write("garbage.off", "OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n"), {"line 4", "bad coordinate"});
    test::expectInputError(dir.write("garbage.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                                    "property float y\nproperty float z\nend_header\n0 0 0\n1 x 0\n0 1 0\n"),
                           {"line 9", "bad number"});
    test::expectInputError(dir.write("garbage.stl", std::string(200, '\x07')), {"byte 80", "binary STL"});
    test::expectInputError(dir.write("garbage.gltf", "{ this is not json"), {"json"});
    test::expectInputError(dir.write("garbage.glb", "glTF\x02\0\0\0garbage"), {"header"});
}

TEST(MeshReaderErrors, APlyElementWithoutPropertiesIsRefused)
{
    // fuzz_ply: VTK's PLY reader frees memory it never allocated when it closes a file with such an
    // element (crashes/ply/ keeps the binary input that found it).
    TempDir dir;
    test::expectInputError(dir.write("bare.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                                 "property float y\nproperty float z\nelement Face 2\nend_header\n"
                                                 "0 0 0\n1 0 0\n0 1 0\n"),
                           {"line 7", "element 'Face'", "2 entries", "no properties"});
}

TEST(MeshReaderErrors, TruncatedBinary)
{
    TempDir dir;
    std::string stl = stlBinary(cubeTriangleCorners(), 12);
    stl.resize(stl.size() - 30);
    test::expectInputError(dir.write("cut.stl", stl), {"byte 80", "truncated", "12 triangles"});
    test::expectInputError(dir.write("tiny.stl", std::string(40, '\x01')), {"truncated"});
    std::string ply = cubePlyBinary();
    ply.resize(ply.size() - 7);
    test::expectInputError(dir.write("cut.ply", ply), {"byte", "truncated", "face 11"});
    test::expectInputError(dir.write("cut.glb", cubeGlb(true)), {"header", "truncated"});
    std::string ascii = cubeOff("OFF", false);
    test::expectInputError(dir.write("cut.off", ascii.substr(0, ascii.size() / 2)), {"line 5", "truncated"});
    test::expectInputError(dir.write("cut_end.off", ascii.substr(0, ascii.size() - 6)),
                           {"line 19", "face 5", "truncated"});
    test::expectInputError(dir.write("cut_faces.off", "OFF\n3 4 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n3 0 1 2\n"),
                           {"unexpected end of file", "3 of 4 faces"});
    test::expectInputError(dir.write("cut_ascii.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"),
                           {"truncated"});
}

TEST(MeshReaderErrors, AbsurdDeclaredCountsFailFast)
{
    TempDir dir;
    test::expectInputError(dir.write("huge.ply", plyBinaryHeader(1000000000000ull, 1) + std::string(64, '\0')),
                           {"header", "1000000000000"});
    test::expectInputError(dir.write("huge_ascii.ply", "ply\nformat ascii 1.0\nelement vertex 1000000000000\nproperty float x\n"
                                                       "property float y\nproperty float z\nend_header\n0 0 0\n"),
                           {"header", "1000000000000"});
    test::expectInputError(dir.write("huge_faces.ply", plyBinaryHeader(3, 4000000000ull) + std::string(36, '\0')),
                           {"header"});
    test::expectInputError(dir.write("huge.off", "OFF\n3 1000000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                           {"line 2", "1000000000000 faces"});
    test::expectInputError(dir.write("huge_corners.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2000000000 0 1 2\n"),
                           {"line 6", "corners"});
    // A list length that points far past the end of the data.
    std::string ply = plyBinaryHeader(3, 1);
    for (int i = 0; i < 9; ++i) put(ply, 0.0f);
    ply += "\xff";
    test::expectInputError(dir.write("longlist.ply", ply), {"list length 255"});
    test::expectInputError(dir.write("huge.gltf", gltfJson(R"({"byteLength":168,"uri":"data:application/octet-stream;base64,)" +
                                                           test::base64(cubeBuffer()) + R"("})", 1000000000000ull)),
                           {"accessor 0", "do not fit"});
}

TEST(MeshReaderErrors, IndexOutOfRange)
{
    TempDir dir;
    test::expectInputError(dir.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 3\nf 1 2 9\n"), {"line 6", "out of range"});
    test::expectInputError(dir.write("bad0.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"), {"line 4", "index 0"});
    test::expectInputError(dir.write("badrel.obj", "v 0 0 0\nv 1 0 0\nf -1 -2 -3\n"), {"line 3", "relative"});
    test::expectInputError(dir.write("bad.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 3\n"),
                           {"line 7", "face 1", "vertex 3", "out of range"});
    test::expectInputError(dir.write("neg.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"), {"line 6", "out of range"});
    std::string ply = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                      "element face 2\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 7\n";
    test::expectInputError(dir.write("bad.ply", ply), {"face 1", "vertex 7", "out of range"});
    std::string buffer = cubeBuffer();
    std::uint16_t bad = 8;
    std::memcpy(buffer.data() + 96 + 10, &bad, 2);
    test::expectInputError(dir.write("bad.gltf", gltfJson(R"({"byteLength":168,"uri":"data:application/octet-stream;base64,)" +
                                                          test::base64(buffer) + R"("})")),
                           {"face", "out of range"});
}

TEST(MeshReaderErrors, NanAndInfCoordinates)
{
    TempDir dir;
    test::expectInputError(dir.write("nan.obj", "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n"), {"line 2", "NaN"});
    test::expectInputError(dir.write("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n"), {"line 3", "infinite"});
    test::expectInputError(dir.write("big.obj", "v 0 0 0\nv 1 0 0\nv 0 1e999 0\nf 1 2 3\n"), {"line 3", "infinite"});
    test::expectInputError(dir.write("nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n"), {"line 4", "vertex 1", "NaN"});
    test::expectInputError(dir.write("inf.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 -inf 0\n3 0 1 2\n"), {"line 5", "infinite"});
    test::expectInputError(dir.write("nan.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                                "property float z\nend_header\n0 0 0\n1 0 0\n0 NaN 0\n"),
                           {"line 10", "vertex 2", "NaN"});
    std::string ply = plyBinaryHeader(3, 1);
    for (float f : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, INFINITY, 0.f}) put(ply, f);
    put(ply, std::uint8_t(3)), put(ply, 0), put(ply, 1), put(ply, 2);
    test::expectInputError(dir.write("inf.ply", ply), {"vertex 2", "infinite"});
    auto tris = cubeTriangleCorners();
    tris[4][1].y = std::nan("");
    test::expectInputError(dir.write("nan.stl", stlBinary(tris, 12)), {"face 4", "NaN"});
    test::expectInputError(dir.write("nan_ascii.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex nan 0 0\n"
                                                      "vertex 0 1 0\nendloop\nendfacet\nendsolid x\n"),
                           {"line 5", "NaN"});
}

TEST(MeshReaderErrors, NoTrianglesLeft)
{
    TempDir dir;
    test::expectInputError(dir.write("degenerate.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n3 0 0 1\n"),
                           {"no triangles", "degenerate"});
    test::expectInputError(dir.write("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\np 1\n"), {"no triangles", "line or point"});
    test::expectInputError(dir.write("points.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                                   "property float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n"),
                           {"no triangles"});
    test::expectInputError(dir.write("nofaces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), {"no triangles"});
    test::expectInputError(dir.write("empty.stl", stlBinary({}, 0)), {"no triangles"});
    test::expectInputError(dir.write("onlydeg.stl", stlBinary({{Vec3{0, 0, 0}, Vec3{0, 0, 0}, Vec3{1, 0, 0}}}, 1)),
                           {"no triangles"});
}

TEST(MeshReaderErrors, HostileGltf)
{
    TempDir dir;
    const std::string data = R"({"byteLength":168,"uri":"data:application/octet-stream;base64,)" + test::base64(cubeBuffer()) + R"("})";
    std::string cyclic = gltfJson(data);
    cyclic.replace(cyclic.find(R"("nodes":[{"mesh":0}])"), 20, R"("nodes":[{"mesh":0,"children":[1]},{"children":[0]}])");
    test::expectInputError(dir.write("cycle.gltf", cyclic), {"node"});
    std::string shortBuffer = R"({"byteLength":999,"uri":"data:application/octet-stream;base64,)" + test::base64(cubeBuffer()) + R"("})";
    test::expectInputError(dir.write("short.gltf", gltfJson(shortBuffer)), {"buffer 0", "truncated"});
    test::expectInputError(dir.write("v1.gltf", R"({"asset":{"version":"1.0"}})"), {"asset", "2.0"});
    test::expectInputError(dir.write("external.gltf", gltfJson(R"({"byteLength":168,"uri":"missing.bin"})")), {"missing.bin"});
    std::string deep(5000, '[');
    test::expectInputError(dir.write("deep.gltf", deep), {"json"});
}

// ---- Real meshes ----

TEST(MeshReaderReal, BundledBunny)
{
    const Mesh m = loadMesh(test::sampleModel());
    EXPECT_EQ(m.positions.size(), 1839u);
    EXPECT_EQ(m.triangles.size(), 3674u);
    EXPECT_EQ(m.name, "bunny");
    const auto [lo, hi] = m.bounds();
    EXPECT_GT(hi.y - lo.y, 0);
}

TEST(MeshReaderReal, CgalMeshes)
{
    struct Expect {
        const char* name;
        std::size_t minVertices;
    };
    for (const Expect& e : {Expect{"cow.off", 2000}, Expect{"elephant.off", 2000}, Expect{"dino.off", 2000},
                            Expect{"pig.off", 400}, Expect{"bunny00.off", 37706}}) {
        SCOPED_TRACE(e.name);
        const auto path = test::cgalMesh(e.name);
        ASSERT_TRUE(std::filesystem::exists(path)) << path;
        const Mesh m = loadMesh(path);
        EXPECT_GE(m.positions.size(), e.minVertices);
        EXPECT_GE(m.triangles.size(), m.positions.size());  // closed-ish surfaces have about 2 triangles per vertex
        EXPECT_EQ(m.normals.size(), m.positions.size());
        EXPECT_EQ(m.report.format, "off");
        if (std::string(e.name) == "bunny00.off") {
            EXPECT_EQ(m.positions.size(), 37706u);
        }
    }
}

TEST(MeshReaderReal, BrokenOnPurposeCgalMeshes)
{
    const char* archive = "/usr/share/doc/libcgal-dev/data.tar.gz";
    if (!std::filesystem::exists(archive)) GTEST_SKIP() << "libcgal-demo archive not installed";
    TempDir dir;
    const std::vector<std::string> members{"hole.off", "holes.off", "open_cube.off", "triangular_hole.off", "hedra_open.off",
                                           "degtri_sliding.off", "cube-ouvert.off", "elephant-with-holes.off",
                                           "mesh_with_border.off", "mesh_with_colors.off", "polygon_mesh.off",
                                           "quads_to_stitch.off", "b9.ply", "colored_tetra.ply", "sphere.ply",
                                           "sphere.stl", "pig.stl"};
    std::string cmd = "tar -xzf " + std::string(archive) + " -C '" + dir.path().string() + "' --strip-components=2";
    for (const auto& m : members) cmd += " data/meshes/" + m;
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    std::size_t loaded = 0;
    for (const auto& name : members) {
        SCOPED_TRACE(name);
        try {
            const Mesh m = loadMesh(dir.path() / name);
            EXPECT_GT(m.triangles.size(), 0u);
            EXPECT_EQ(m.normals.size(), m.positions.size());
            for (const auto& t : m.triangles)
                for (auto i : t) ASSERT_LT(i, m.positions.size());
            ++loaded;
        } catch (const InputError& e) {
            std::cout << "  rejected as expected-or-acceptable: " << e.what() << '\n';
            EXPECT_NE(std::string(e.what()).find(name), std::string::npos);
        }
    }
    EXPECT_GE(loaded, members.size() - 2);  // b9.ply is a point cloud (no faces), the rest should load
    EXPECT_THROW(loadMesh(dir.path() / "b9.ply"), InputError);
}

TEST(MeshReaderFormats, GltfNodeTransformApplied)
{
    TempDir dir;
    std::string json = cubeGltf();
    json.replace(json.find(R"("nodes":[{"mesh":0}])"), 20, R"("nodes":[{"mesh":0,"translation":[10,0,0]}])");
    const Mesh m = loadMesh(dir.write("moved.gltf", json));
    EXPECT_NEAR(m.bounds()[0].x, 10, 1e-6);
    EXPECT_NEAR(m.bounds()[1].x, 11, 1e-6);
}

TEST(MeshReaderErrors, VtkReaderErrorBecomesInputError)
{
    TempDir dir;
    // Texture indices on some corners but not others: vtkOBJReader refuses the file with an error event.
    test::expectInputError(dir.write("mixed.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 1\n"
                                                  "f 1/1 2/2 3/1 4/2\nf 1/2 2/1 3\n"),
                           {"reader failed"});
}
