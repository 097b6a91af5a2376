// The broken meshes kept under broken/: each once crashed a reader (VTK's, behind our checks) and
// must now be refused with an InputError that names the file, the place and what is wrong.

#include "MeshTestUtil.h"
#include "TestPaths.h"
#include "common/Plural.h"

#include <algorithm>
#include <map>
#include <set>

using namespace origamic;

namespace {

struct Expected {
    std::vector<std::string> fragments;  ///< Each must appear in the message, besides the file name.
};

/// Every file in broken/ and what its error must say.
const std::map<std::string, Expected>& brokenFiles()
{
    static const std::map<std::string, Expected> files{
        // The four kinds of issue 16.
        {"ply_corners_ascii.ply", {{"line 7", "'face' element has no 'vertex_indices' list", "corners"}}},
        {"ply_corners_binary.ply", {{"line 7", "'face' element has no 'vertex_indices' list", "corners"}}},
        {"ply_far_index_binary.ply", {{"byte 214", "face 0 refers to vertex 2000000000", "out of range", "3 vertices"}}},
        {"obj_normal_without_vn.obj", {{"line 4", "normal index 3 out of range", "0 normals"}}},
        {"obj_texture_out_of_range.obj", {{"line 6", "texture coordinate index 100000000 out of range", "1 texture coordinates"}}},
        {"obj_texture_index_zero.obj", {{"line 4", "texture coordinate index 0", "'1/0'"}}},
        // Found by mutating small files.
        {"ply_float_index_binary.ply", {{"byte 216", "face 0 refers to vertex 1e+30", "out of range"}}},
        {"ply_negative_count_binary.ply", {{"byte 204", "face 0", "list length -3 is not a count"}}},
        {"ply_scalar_indices.ply", {{"line 8", "'vertex_indices' of element 'face' is a single value", "needs a list"}}},
        {"ply_scalar_texcoord.ply", {{"line 9", "'texcoord' of element 'face' is a single value"}}},
        {"ply_list_colour.ply", {{"line 9", "'red' of element 'face' is a list", "needs a single value"}}},
        {"ply_face_before_vertex.ply", {{"line 3", "'face' element comes before the 'vertex' element"}}},
        {"ply_element_before_face.ply", {{"line 7", "element 'edge' comes before the 'face' element", "cannot skip"}}},
        {"ply_face_split_over_lines.ply", {{"line 13", "face 0: list length 3 runs past the end of its line"}}},
        {"ply_vertices_on_one_line.ply", {{"line 10", "vertex 0 has 6 more values than its properties"}}},
        {"ply_long_line.ply", {{"line 10", "vertex 0", "longer than 4093 characters"}}},
        {"ply_no_final_newline.ply", {{"line 13", "face 0", "does not end with a newline"}}},
        {"ply_vertical_tab.ply", {{"line 13", "garbage data in face 0", "byte 11"}}},
        {"ply_zero_vertices.ply", {{"line 10", "face 0 refers to vertex 0", "0 vertices"}}},
        {"ply_256_corners.ply", {{"line 13", "face 0 has 256 corners", "at most 255"}}},
        {"ply_blank_header_line.ply", {{"line 5", "blank line in the PLY header"}}},
        {"ply_unread_list_ascii.ply", {{"line 9", "list property 'flags' of element 'face'", "cannot skip it"}}},
        {"ply_two_corner_lists_ascii.ply", {{"line 9", "list property 'vertex_index' of element 'face'"}}},
        // Found by the fuzz targets (tests/fuzz, docs/reliability.md).
        {"obj_corner_ends_with_slash.obj", {{"line 5", "corner '2/' ends with '/'", "texture coordinate index is missing"}}},
        {"obj_corner_missing_normal.obj", {{"line 6", "corner '2//' ends with '/'", "normal index is missing"}}},
        {"gltf_view_unknown_target.gltf", {{"bufferView 0", "unknown target 54962", "34962 for vertex data"}}},
        {"gltf_accessor_without_view.gltf", {{"accessor 1", "has no bufferView", "accessors without data are not supported"}}},
        {"gltf_position_not_vec3.gltf", {{"mesh 0 primitive 0", "POSITION accessor 1 is SCALAR of componentType 5123", "not VEC3 of float"}}},
        {"gltf_indices_not_scalar.gltf", {{"mesh 0 primitive 0", "indices accessor 1 is VEC3, not SCALAR"}}},
        {"gltf_data_uri_not_base64.gltf", {{"buffer 0", "data URI: byte 45 of the uri is not a base64 character"}}},
        {"gltf_accessor_min_not_numbers.gltf", {{"accessor 0", "min holds a value that is not a number"}}},
        {"stl_solid_read_as_binary.stl", {{"byte 80", "starts with 'solid' but 30 of its first 150 bytes are not text",
                                             "read as binary STL", "header declares"}}},
    };
    return files;
}

} // namespace

TEST(MeshBrokenFiles, EachIsRefusedWithWhereAndWhat)
{
    for (const auto& [name, expected] : brokenFiles()) {
        SCOPED_TRACE(name);
        const auto path = test::brokenMeshDir() / name;
        ASSERT_TRUE(std::filesystem::is_regular_file(path)) << path;
        try {
            const Mesh m = loadMesh(path);
            ADD_FAILURE() << "loaded " << m.triangles.size() << " triangles";
        } catch (const InputError& e) {
            const std::string what = e.what();
            EXPECT_EQ(e.file(), path.string());
            EXPECT_NE(what.find(name), std::string::npos) << what;
            for (const auto& f : expected.fragments) EXPECT_NE(what.find(f), std::string::npos) << "missing '" << f << "' in: " << what;
        }
    }
}

TEST(MeshBrokenFiles, EveryKeptFileIsChecked)
{
    // A file added to broken/ without an expectation here would never be run.
    std::set<std::string> onDisk;
    for (const auto& entry : std::filesystem::directory_iterator(test::brokenMeshDir())) onDisk.insert(entry.path().filename().string());
    std::set<std::string> listed;
    for (const auto& [name, expected] : brokenFiles()) listed.insert(name);
    EXPECT_EQ(onDisk, listed);
}

TEST(MeshBrokenFiles, SameFilesLoadFromMemory)
{
    // The studio loads models from bytes (projects embed them); the message names the model, not a temporary copy.
    for (const char* name : {"ply_corners_binary.ply", "obj_normal_without_vn.obj", "ply_far_index_binary.ply"}) {
        SCOPED_TRACE(name);
        MeshFile file = readMeshFile(test::brokenMeshDir() / name);
        try {
            loadMeshFromBytes(file);
            ADD_FAILURE() << "loaded";
        } catch (const InputError& e) {
            EXPECT_EQ(e.file(), name);
            EXPECT_FALSE(e.location().empty()) << e.what();
        }
    }
}

TEST(MeshBrokenFiles, ACountOfOneIsSingular)
{
    // Messages read as the user would say them: "the file has 1 vertex", never "1 vertices".
    const std::map<std::string, std::vector<std::string>> cases{
        {"OFF\n1 1 0\n0 0 0\n3 0 1 2\n", {"(the file has 1 vertex)"}},
        {"OFF\n1 0 0\n0 0 0\n", {"(1 vertex but no faces)"}},
        {"OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n", {"truncated after 0 of 1 face"}},
        {"OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n", {"(its one triangle is degenerate)"}},
    };
    for (const auto& [bytes, fragments] : cases) {
        SCOPED_TRACE(bytes);
        try {
            loadMeshFromBytes({"small.off", bytes, {}});
            ADD_FAILURE() << "loaded";
        } catch (const InputError& e) {
            const std::string what = e.what();
            for (const auto& f : fragments) EXPECT_NE(what.find(f), std::string::npos) << "missing '" << f << "' in: " << what;
            EXPECT_EQ(what.find(" 1 vertices"), std::string::npos) << what;
        }
    }
    EXPECT_EQ(counted(1, "face", "faces"), "1 face");
    EXPECT_EQ(counted(0, "face", "faces"), "0 faces");
    EXPECT_EQ(counted(2, "vertex", "vertices"), "2 vertices");
}
