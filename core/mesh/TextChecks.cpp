// Pre-validation of OBJ and STL before VTK sees them: VTK's readers turn NaN into 0, pass
// out-of-range OBJ indices straight through, and guess the STL flavour; we check all of that here.

#include "common/Error.h"
#include "common/Plural.h"
#include "mesh/MeshReaders.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <string_view>
#include <utility>
#include <vector>

namespace origamic::detail {

namespace {



/// Calls fn(lineNumber, line) for each line, without the trailing "\r\n".
template <typename Fn>
void forEachLine(std::string_view text, Fn&& fn)
{
    std::size_t line = 1, pos = 0;
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string_view::npos) end = text.size();
        std::string_view l = text.substr(pos, end - pos);
        if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
        fn(line, l);
        pos = end + 1;
        ++line;
    }
}


/// Rejects text files with control bytes (other than whitespace): they are binary or corrupt.
void requireText(const std::string& bytes, const std::string& file, const char* what)
{
    std::size_t line = 1;
    for (std::size_t i = 0; i < bytes.size(); ++i) {
        const auto c = static_cast<unsigned char>(bytes[i]);
        if (c == '\n') ++line;
        if (c < 0x20 && c != '\n' && c != '\r' && c != '\t' && c != '\f' && c != '\v')
            throw InputError(file, at(line), std::string("binary or garbage data in ") + what + " text (byte " +
                                                 std::to_string(i) + ")");
    }
}

void checkCoordinates(const std::vector<std::string_view>& words, std::size_t first, std::size_t line,
                      const std::string& file, const char* what)
{
    if (words.size() < first + 3)
        throw InputError(file, at(line), std::string(what) + " needs three coordinates");
    for (std::size_t k = first; k < first + 3; ++k) {
        double v = 0;
        if (!parseDouble(words[k], v))
            throw InputError(file, at(line), std::string("bad ") + what + " coordinate " + quoted(words[k]));
        if (!std::isfinite(v))
            throw InputError(file, at(line), std::string(what) + " has a " + (std::isnan(v) ? "NaN" : "infinite") +
                                                 " coordinate " + quoted(words[k]));
    }
}

} // namespace

void checkObjText(const std::string& bytes, const std::string& file)
{
    requireText(bytes, file, "OBJ");
    // A corner is v, v/vt, v//vn or v/vt/vn; vtkOBJReader indexes its arrays with each without a check.
    static const char* kinds[] = {"vertex", "texture coordinate", "normal"};
    static const char* statements[] = {"vertices", "texture coordinates ('vt' lines)", "normals ('vn' lines)"};
    std::int64_t defined[3] = {0, 0, 0};
    struct Forward {
        std::size_t line;
        int kind;
        std::int64_t index;
    };
    std::vector<Forward> forward;  // indices ahead of what is defined so far
    std::size_t recognised = 0;
    forEachLine(bytes, [&](std::size_t line, std::string_view text) {
        const auto words = split(text);
        if (words.empty() || words[0].front() == '#') return;
        const std::string_view key = words[0];
        if (key == "v") {
            checkCoordinates(words, 1, line, file, "vertex");
            ++defined[0];
            ++recognised;
        } else if (key == "f" || key == "l" || key == "p") {
            ++recognised;
            if (words.size() < 2) throw InputError(file, at(line), std::string("'") + std::string(key) + "' without vertices");
            for (std::size_t k = 1; k < words.size(); ++k) {
                std::string_view rest = words[k];
                for (int kind = 0; kind < 3; ++kind) {
                    const std::size_t slash = rest.find('/');
                    const std::string_view ref = rest.substr(0, slash);
                    rest = slash == std::string_view::npos ? std::string_view{} : rest.substr(slash + 1);
                    if (kind > 0 && ref.empty()) {
                        // "2/" or "2//": vtkOBJReader reads an index that is not there (a crash, issue 16).
                        if (slash == std::string_view::npos)
                            throw InputError(file, at(line), "corner " + quoted(words[k]) + " ends with '/': its " +
                                                                 kinds[kind] + " index is missing");
                        continue;  // "1//3": no texture coordinate
                    }
                    std::int64_t idx = 0;
                    if (!parseInt(ref, idx))
                        throw InputError(file, at(line), std::string("bad ") + kinds[kind] + " index " + quoted(words[k]));
                    if (idx == 0)
                        throw InputError(file, at(line), std::string(kinds[kind]) + " index 0 in " + quoted(words[k]) +
                                                             " (OBJ indices start at 1)");
                    if (idx < 0) {
                        // Relative index: counts back from the last one defined so far.
                        if (-idx > defined[kind])
                            throw InputError(file, at(line), std::string("relative ") + kinds[kind] + " index " +
                                                                 std::to_string(idx) + " in " + quoted(words[k]) +
                                                                 " points before the first (" +
                                                                 std::to_string(defined[kind]) + " defined so far)");
                    } else if (idx > defined[kind]) {
                        forward.push_back({line, kind, idx});
                    }
                    if (slash == std::string_view::npos) break;
                    if (kind == 2) throw InputError(file, at(line), "corner " + quoted(words[k]) + " has more than three parts");
                }
            }
        } else if (key == "vt" || key == "vn") {
            ++defined[key == "vt" ? 1 : 2];
            ++recognised;
        } else if (key == "vp" || key == "g" || key == "o" || key == "s" || key == "usemtl" || key == "mtllib") {
            ++recognised;
        }
    });
    for (const Forward& f : forward)
        if (f.index > defined[f.kind])
            throw InputError(file, at(f.line), std::string(kinds[f.kind]) + " index " + std::to_string(f.index) +
                                                   " out of range (the file has " + std::to_string(defined[f.kind]) + " " +
                                                   statements[f.kind] + ")");
    if (recognised == 0) throw InputError(file, "", "not an OBJ file: no OBJ statements found");
    if (defined[0] == 0) throw InputError(file, "", "no vertices ('v' lines) in the OBJ file");
}

bool checkStl(const std::string& bytes, const std::string& file, std::size_t& declaredTriangles)
{
    if (bytes.size() >= 84) {
        std::uint32_t n = 0;
        std::memcpy(&n, bytes.data() + 80, sizeof n);  // STL is little-endian, as is every host we build for
        const std::uint64_t expected = 84 + 50 * static_cast<std::uint64_t>(n);
        if (bytes.size() == expected) {
            for (std::uint32_t t = 0; t < n; ++t) {
                float c[12];
                std::memcpy(c, bytes.data() + 84 + 50 * static_cast<std::size_t>(t), sizeof c);
                for (int k = 3; k < 12; ++k)  // the facet normal (first three) is ignored, so may be junk
                    if (!std::isfinite(c[k]))
                        throw InputError(file, "face " + std::to_string(t),
                                         std::string("triangle has a ") + (std::isnan(c[k]) ? "NaN" : "infinite") +
                                             " coordinate");
            }
            declaredTriangles = n;
            if (n == 0) throw InputError(file, "byte 80", "binary STL declares 0 triangles: no triangles");
            return true;
        }
    }
    std::size_t s = 0;
    while (s < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[s]))) ++s;
    const bool solid = bytes.compare(s, 5, "solid") == 0;
    // vtkSTLReader reads a file as binary when 5 % or more of its first 256 bytes are not text (vtksys
    // DetectFileType: text is 0x20..0x7F, tab, CR, LF), "solid" or not; such a file is judged as binary here too,
    // or VTK trusts a triangle count made of text (issue 16: 800 million triangles allocated).
    const std::size_t head = std::min<std::size_t>(bytes.size(), 256);
    std::size_t notText = 0;
    for (std::size_t i = 0; i < head; ++i) {
        const auto c = static_cast<unsigned char>(bytes[i]);
        if (!((c >= 0x20 && c <= 0x7F) || c == '\n' || c == '\r' || c == '\t')) ++notText;
    }
    const bool readAsBinary = head > 0 && static_cast<double>(notText) / static_cast<double>(head) >= 0.05;
    if (!solid || bytes.find('\0') != std::string::npos || readAsBinary) {
        if (bytes.size() < 84)
            throw InputError(file, "byte " + std::to_string(bytes.size()),
                             "truncated binary STL: " + std::to_string(bytes.size()) + " bytes, the header alone needs 84");
        std::uint32_t n = 0;
        std::memcpy(&n, bytes.data() + 80, sizeof n);
        const std::uint64_t expected = 84 + 50 * static_cast<std::uint64_t>(n);
        const std::string why = solid && bytes.find('\0') == std::string::npos
            ? "starts with 'solid' but " + std::to_string(notText) + " of its first " + std::to_string(head) +
                  " bytes are not text, so it is read as binary STL, and as such it is "
            : std::string();
        throw InputError(file, "byte 80",
                         why + std::string(bytes.size() < expected ? "truncated" : "corrupt") + " binary STL: header declares " +
                             counted(n, "triangle", "triangles") + " (" + std::to_string(expected) +
                             " bytes) but the file has " + counted(bytes.size(), "byte", "bytes"));
    }
    requireText(bytes, file, "ASCII STL");
    std::size_t facets = 0, vertices = 0, lastLine = 0;
    bool ended = false;
    forEachLine(bytes, [&](std::size_t line, std::string_view text) {
        lastLine = line;
        const auto words = split(text);
        if (words.empty()) return;
        if (words[0] == "facet") {
            if (vertices != facets * 3)
                throw InputError(file, at(line), "facet " + std::to_string(facets) + " starts before the previous one has 3 vertices");
            ++facets;
        } else if (words[0] == "vertex") {
            checkCoordinates(words, 1, line, file, "vertex");
            if (++vertices > facets * 3) throw InputError(file, at(line), "more than 3 vertices in a facet");
        } else if (words[0] == "endsolid") {
            ended = true;
        }
    });
    if (vertices != facets * 3)
        throw InputError(file, at(lastLine), "truncated ASCII STL: the last facet has " +
                                                 std::to_string(vertices - (facets - 1) * 3) + " of 3 vertices");
    if (!ended) throw InputError(file, at(lastLine), "truncated ASCII STL: no 'endsolid'");
    if (facets == 0) throw InputError(file, "", "no triangles (ASCII STL without facets)");
    declaredTriangles = facets;
    return false;
}

} // namespace origamic::detail
