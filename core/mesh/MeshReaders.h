#pragma once
// Private to core/mesh: the per-format readers and the shared raw-mesh-to-Mesh conversion.
// Not installed and not included outside core/mesh; still free of VTK so it stays cheap to include.

#include "mesh/LoadProgress.h"
#include "mesh/Mesh.h"

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace origamic::detail {

/// Polygons as read, before triangulation and validation. Indices stay signed so a reader can
/// pass through whatever the file said and let buildMesh report it with the right location.
struct RawMesh {
    std::vector<Vec3> positions;
    std::vector<std::size_t> faceStart{0};  ///< CSR offsets into `indices`; faces = size() - 1.
    std::vector<std::int64_t> indices;
    std::vector<std::size_t> faceLine;    ///< Source line per face when known (text formats), else empty.
    std::vector<std::size_t> vertexLine;  ///< Source line per vertex when known, else empty.
    std::size_t linesOrPoints = 0;        ///< Line and point cells the reader already dropped.
    std::size_t degenerateDropped = 0;    ///< Degenerate triangles the reader (VTK) already dropped.

    std::size_t faceCount() const { return faceStart.size() - 1; }
    void endFace() { faceStart.push_back(indices.size()); }
};

/// The share [from, to] of a load's progress that one step covers. report() passes how far the step has come
/// to the load's LoadProgress and throws LoadCancelled when that says stop; with no LoadProgress it does nothing.
class ProgressSpan {
public:
    ProgressSpan() = default;
    ProgressSpan(const LoadProgress* progress, double from, double to) : progress_(progress), from_(from), to_(to) {}
    /// `done` of this step, from 0 to 1.
    void report(double done) const
    {
        if (progress_ && *progress_ && !(*progress_)(from_ + (to_ - from_) * std::clamp(done, 0.0, 1.0)))
            throw LoadCancelled();
    }
    /// The share [from, to] of this step, for a part of it.
    ProgressSpan part(double from, double to) const
    {
        return {progress_, from_ + (to_ - from_) * from, from_ + (to_ - from_) * to};
    }

private:
    const LoadProgress* progress_ = nullptr;
    double from_ = 0, to_ = 1;
};

/// Validates and triangulates `raw` into a Mesh: fans polygons, drops degenerate triangles,
/// rejects NaN/Inf and out-of-range indices, computes normals. Throws InputError.
Mesh buildMesh(RawMesh raw, const std::string& file, const std::string& format, const ProgressSpan& progress = {});

/// Whole-file helpers; they throw InputError naming `file`.
std::string readWholeFile(const std::filesystem::path& path, const std::string& file);

/// Parses a decimal number the way the text formats write them ("1", "-2.5e3", "+4", "nan").
bool parseDouble(std::string_view token, double& out);
bool parseInt(std::string_view token, std::int64_t& out);

/// The OFF reader (no VTK reader exists). `bytes` is the whole file, already known to be non-empty.
RawMesh readOff(const std::string& bytes, const std::string& file, const ProgressSpan& progress = {});

// Pre-validation run before a file is handed to VTK; each throws InputError on a fault.
void checkObjText(const std::string& bytes, const std::string& file);
/// Returns true for binary STL; `declaredTriangles` is the facet count the file declares.
bool checkStl(const std::string& bytes, const std::string& file, std::size_t& declaredTriangles);
void checkPly(const std::string& bytes, const std::string& file);
void checkGltf(const std::filesystem::path& path, const std::string& bytes, const std::string& file);

// VTK-backed readers (VtkReaders.cpp); they assume the checks above passed.
enum class VtkFormat { Obj, Ply, Stl, Gltf, Glb };
/// `progress` hears the reader's own ProgressEvents; a stop asks the reader to abort and throws LoadCancelled after it.
RawMesh readWithVtk(VtkFormat format, const std::filesystem::path& path, const std::string& file,
                    const ProgressSpan& progress = {});

/// Whitespace-separated tokens of a text line, shared by the text-format checks.
inline std::vector<std::string_view> split(std::string_view line)
{
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        const std::size_t start = i;
        while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
    return out;
}

/// "line N", the location of an error in a text file.
inline std::string at(std::size_t line) { return "line " + std::to_string(line); }

/// A token for an error message: at most 32 characters, unprintable ones shown as '?'.
inline std::string quoted(std::string_view token)
{
    std::string s(token.substr(0, 32));
    for (char& c : s)
        if (!std::isprint(static_cast<unsigned char>(c))) c = '?';
    return "'" + s + (token.size() > 32 ? "...'" : "'");
}

} // namespace origamic::detail
