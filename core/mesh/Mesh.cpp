// Mesh basics and the loadMesh front door: file checks, format choice, dispatch to a reader.

#include "mesh/Mesh.h"

#include "common/Error.h"
#include "mesh/LoadProgress.h"
#include "mesh/MeshReaders.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <new>
#include <system_error>

namespace origamic {

std::array<Vec3, 2> Mesh::bounds() const
{
    if (positions.empty()) return {Vec3{}, Vec3{}};
    Vec3 lo = positions.front(), hi = positions.front();
    for (const Vec3& p : positions) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    return {lo, hi};
}

void Mesh::computeNormals()
{
    normals.assign(positions.size(), Vec3{});
    for (const auto& t : triangles) {
        const Vec3& a = positions[t[0]];
        // The unnormalised cross product is twice the area, which gives the area weighting for free.
        const Vec3 n = cross(positions[t[1]] - a, positions[t[2]] - a);
        for (std::uint32_t i : t) normals[i] = normals[i] + n;
    }
    for (Vec3& n : normals) {
        const double l = length(n);
        // Unreferenced vertices still get a unit normal (facing the viewer) so the contract holds.
        n = l > 0 ? n * (1.0 / l) : Vec3{0, 0, 1};
    }
}

const std::vector<std::string>& supportedMeshExtensions()
{
    static const std::vector<std::string> extensions{".obj", ".ply", ".stl", ".off", ".gltf", ".glb"};
    return extensions;
}

namespace detail {

bool parseDouble(std::string_view token, double& out)
{
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);
    if (token.empty()) return false;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), out);
    if (ec == std::errc::result_out_of_range) {
        // from_chars refuses overflow; report it as infinity so the caller's finite check names it.
        out = std::numeric_limits<double>::infinity();
        return end == token.data() + token.size();
    }
    return ec == std::errc{} && end == token.data() + token.size();
}

bool parseInt(std::string_view token, std::int64_t& out)
{
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);
    if (token.empty()) return false;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), out);
    return ec == std::errc{} && end == token.data() + token.size();
}

std::string readWholeFile(const std::filesystem::path& path, const std::string& file)
{
    // Beyond this a mesh is not something a pop-up card needs, and we refuse to buffer it.
    constexpr std::uintmax_t maxBytes = std::uintmax_t{2} << 30;
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) throw InputError(file, "", "cannot read file size: " + ec.message());
    if (size > maxBytes) throw InputError(file, "", "file is larger than 2 GiB; refusing to load it");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(file, "", "cannot open file for reading");
    std::string bytes(static_cast<std::size_t>(size), '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(size));
    if (static_cast<std::uintmax_t>(in.gcount()) != size) throw InputError(file, "", "could not read the whole file");
    return bytes;
}

} // namespace detail

namespace {

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

bool isOffKeyword(std::string_view word)
{
    // [ST][C][N][4][n]OFF, the prefixes in that order and each at most once.
    if (word.size() < 3 || word.substr(word.size() - 3) != "OFF") return false;
    std::string_view prefix = word.substr(0, word.size() - 3);
    for (const char* p : {"ST", "C", "N", "4", "n"})
        if (prefix.substr(0, std::strlen(p)) == p) prefix.remove_prefix(std::strlen(p));
    return prefix.empty();
}

/// Guesses the format from content, for files without a known extension; "" if nothing fits.
std::string sniffFormat(const std::string& bytes)
{
    if (bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0) return "glb";
    if (bytes.size() >= 4 && bytes.compare(0, 3, "ply") == 0 && (bytes[3] == '\n' || bytes[3] == '\r')) return "ply";
    std::size_t i = 0;
    // Skip blank space and '#' comment lines, which OFF allows before its keyword.
    while (i < bytes.size()) {
        if (std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
        else if (bytes[i] == '#') i = std::min(bytes.find('\n', i), bytes.size());
        else break;
    }
    std::size_t j = i;
    while (j < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[j])) && j - i < 16) ++j;
    const std::string_view first(bytes.data() + i, j - i);
    if (isOffKeyword(first)) return "off";
    if (first == "solid") return "stl";
    if (bytes.size() >= 84) {
        std::uint32_t n = 0;
        std::memcpy(&n, bytes.data() + 80, 4);  // little-endian hosts only, like the rest of the readers
        if (bytes.size() == 84 + 50 * static_cast<std::uint64_t>(n)) return "stl";
    }
    if (!first.empty() && first.front() == '{' && bytes.find("\"asset\"") != std::string::npos) return "gltf";
    return "";
}

} // namespace

namespace {

/// The shares of a load: reading the bytes, parsing them, building the mesh.
constexpr double readShare = 0.1, parseShare = 0.75;

Mesh loadMeshUnguarded(const std::filesystem::path& path, const detail::ProgressSpan& progress)
{
    using namespace detail;
    const std::string file = path.string();
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (!std::filesystem::exists(status)) throw InputError(file, "", "file not found");
    if (std::filesystem::is_directory(status)) throw InputError(file, "", "is a directory, not a mesh file");
    if (!std::filesystem::is_regular_file(status)) throw InputError(file, "", "not a regular file");
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) throw InputError(file, "", "cannot read file size: " + ec.message());
    if (size == 0) throw InputError(file, "", "empty file (0 bytes)");

    std::string bytes = readWholeFile(path, file);
    progress.report(readShare);
    const ProgressSpan parsing = progress.part(readShare, parseShare);
    std::string format = lower(path.extension().string());
    if (!format.empty()) format.erase(0, 1);
    const auto& known = supportedMeshExtensions();
    if (std::find(known.begin(), known.end(), "." + format) == known.end()) {
        format = sniffFormat(bytes);
        if (format.empty()) throw InputError(file, "", "unknown format (extension '" + path.extension().string() +
                                                           "' not supported and the content is not recognised)");
    }

    RawMesh raw;
    std::string reportFormat = format;
    if (format == "off") {
        raw = readOff(bytes, file, parsing);
    } else {
        VtkFormat vtkFormat = VtkFormat::Gltf;
        std::size_t stlTriangles = 0;
        if (format == "obj") {
            checkObjText(bytes, file);
            vtkFormat = VtkFormat::Obj;
        } else if (format == "ply") {
            checkPly(bytes, file);
            vtkFormat = VtkFormat::Ply;
        } else if (format == "stl") {
            checkStl(bytes, file, stlTriangles);
            vtkFormat = VtkFormat::Stl;
        } else {
            checkGltf(path, bytes, file);
            // Content decides, not the name: VTK needs to know whether to parse JSON or a GLB container.
            vtkFormat = bytes.compare(0, 4, "glTF") == 0 ? VtkFormat::Glb : VtkFormat::Gltf;
            reportFormat = "gltf";
        }
        // VTK reads the file again itself; drop our copy first so peak memory is not doubled.
        std::string().swap(bytes);
        raw = readWithVtk(vtkFormat, path, file, parsing);
        // vtkSTLReader silently drops triangles that collapse when it merges points; count them.
        if (vtkFormat == VtkFormat::Stl && stlTriangles > raw.faceCount())
            raw.degenerateDropped = stlTriangles - raw.faceCount();
    }
    std::string().swap(bytes);
    Mesh mesh = buildMesh(std::move(raw), file, reportFormat, progress.part(parseShare, 1));
    mesh.name = path.stem().string();
    return mesh;
}

Mesh loadMeshGuarded(const std::filesystem::path& path, const detail::ProgressSpan& progress)
{
    try {
        return loadMeshUnguarded(path, progress);
    } catch (const std::bad_alloc&) {
        // A mesh too big for the machine (a 6-million-triangle PLY of 108 MiB peaks at 742 MiB): a message
        // naming the file, not "std::bad_alloc". What the failed read held is freed by now.
        std::error_code ec;
        const double mib = static_cast<double>(std::filesystem::file_size(path, ec)) / double(1 << 20);
        char size[64];
        std::snprintf(size, sizeof size, "%.1f MiB", ec ? 0.0 : mib);
        throw InputError(path.string(), "",
                         std::string("not enough memory to read this ") + size
                             + " model (reading takes several times its size): simplify the mesh or close other programs");
    }
}

} // namespace

Mesh loadMesh(const std::filesystem::path& path) { return loadMeshGuarded(path, {}); }

Mesh loadMesh(const std::filesystem::path& path, const LoadProgress& progress)
{
    return loadMeshGuarded(path, detail::ProgressSpan(&progress, 0, 1));
}

void Mesh::updateClosed()
{
    // Each directed edge must appear exactly once and its reverse once: a closed, consistently wound surface.
    std::vector<std::uint64_t> directed;
    directed.reserve(triangles.size() * 3);
    for (const auto& t : triangles)
        for (int k = 0; k < 3; ++k)
            directed.push_back((std::uint64_t(t[static_cast<std::size_t>(k)]) << 32) | t[static_cast<std::size_t>((k + 1) % 3)]);
    std::sort(directed.begin(), directed.end());
    closedOutward = !directed.empty() && std::adjacent_find(directed.begin(), directed.end()) == directed.end();
    for (std::size_t i = 0; closedOutward && i < directed.size(); ++i) {
        const std::uint64_t reverse = (directed[i] << 32) | (directed[i] >> 32);
        closedOutward = std::binary_search(directed.begin(), directed.end(), reverse);
    }
    if (!closedOutward) return;
    double volume = 0;  // divergence theorem: positive when the triangles face outwards
    for (const auto& t : triangles)
        volume += dot(positions[t[0]], cross(positions[t[1]], positions[t[2]]));
    closedOutward = volume > 0;
}

} // namespace origamic
