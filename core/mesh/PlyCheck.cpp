// PLY pre-validation: our own header parser and a walk over the body that checks every count
// against the bytes left, so vtkPLYReader never sees absurd sizes, truncation or NaN.

#include "common/Error.h"
#include "mesh/MeshReaders.h"

#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <string_view>
#include <vector>

namespace origamic::detail {

namespace {

enum class Encoding { Ascii, Little, Big };

struct Property {
    std::string name;
    int size = 0;          ///< Bytes of a scalar, or of each list item.
    bool isFloat = false;
    bool isList = false;
    int countSize = 0;     ///< Bytes of a list's length field.
    bool countFloat = false;
};

struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> properties;
    std::size_t line = 0;
};

/// Byte size and float-ness of a PLY scalar type name; size 0 if unknown.
std::pair<int, bool> scalarType(std::string_view t)
{
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return {1, false};
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return {2, false};
    if (t == "int" || t == "uint" || t == "int32" || t == "uint32") return {4, false};
    if (t == "float" || t == "float32") return {4, true};
    if (t == "double" || t == "float64") return {8, true};
    return {0, false};
}



/// Reads one binary scalar of `size` bytes at `p` as a double, honouring the file's byte order.
double readScalar(const char* p, int size, bool isFloat, Encoding enc)
{
    unsigned char b[8];
    std::memcpy(b, p, static_cast<std::size_t>(size));
    const bool swap = (enc == Encoding::Big) != (std::endian::native == std::endian::big);
    if (swap)
        for (int i = 0; i < size / 2; ++i) std::swap(b[i], b[size - 1 - i]);
    if (isFloat) {
        if (size == 4) {
            float f;
            std::memcpy(&f, b, 4);
            return f;
        }
        double d;
        std::memcpy(&d, b, 8);
        return d;
    }
    // Integers: signedness does not matter for the checks here beyond sign of counts/indices.
    switch (size) {
    case 1: return static_cast<double>(b[0]);
    case 2: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
    default: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
    }
}

} // namespace

void checkPly(const std::string& bytes, const std::string& file)
{
    // ---- Header ----
    if (bytes.compare(0, 3, "ply") != 0 || bytes.size() < 4 || (bytes[3] != '\n' && bytes[3] != '\r'))
        throw InputError(file, "header", "not a PLY file: missing 'ply' magic");
    const std::size_t headerEnd = bytes.find("end_header");
    if (headerEnd == std::string::npos || headerEnd > (std::size_t{1} << 20))
        throw InputError(file, "header", "no 'end_header' line");
    std::size_t bodyStart = bytes.find('\n', headerEnd);
    if (bodyStart == std::string::npos) bodyStart = bytes.size();
    else ++bodyStart;

    Encoding enc = Encoding::Ascii;
    bool haveFormat = false;
    std::vector<Element> elements;
    std::size_t lineNo = 0, pos = 0;
    while (pos < bodyStart) {
        std::size_t end = bytes.find('\n', pos);
        if (end == std::string::npos || end > bodyStart) end = bodyStart;
        ++lineNo;
        const auto w = split(std::string_view(bytes).substr(pos, end - pos));
        pos = end + 1;
        if (w.empty() || w[0] == "ply" || w[0] == "comment" || w[0] == "obj_info" || w[0] == "end_header") continue;
        if (w[0] == "format") {
            if (w.size() < 2) throw InputError(file, at(lineNo), "format line without a format");
            if (w[1] == "ascii") enc = Encoding::Ascii;
            else if (w[1] == "binary_little_endian") enc = Encoding::Little;
            else if (w[1] == "binary_big_endian") enc = Encoding::Big;
            else throw InputError(file, at(lineNo), "unknown PLY format '" + std::string(w[1]) + "'");
            haveFormat = true;
        } else if (w[0] == "element") {
            std::int64_t n = 0;
            if (w.size() < 3 || !parseInt(w[2], n) || n < 0)
                throw InputError(file, at(lineNo), "element line needs a name and a non-negative count");
            elements.push_back({std::string(w[1]), static_cast<std::uint64_t>(n), {}, lineNo});
        } else if (w[0] == "property") {
            if (elements.empty()) throw InputError(file, at(lineNo), "property before any element");
            Property p;
            if (w.size() >= 5 && w[1] == "list") {
                const auto [cs, cf] = scalarType(w[2]);
                const auto [is, isf] = scalarType(w[3]);
                if (cs == 0 || is == 0) throw InputError(file, at(lineNo), "unknown type in list property");
                p = {std::string(w[4]), is, isf, true, cs, cf};
            } else if (w.size() >= 3) {
                const auto [s, f] = scalarType(w[1]);
                if (s == 0) throw InputError(file, at(lineNo), "unknown property type '" + std::string(w[1]) + "'");
                p = {std::string(w[2]), s, f, false, 0, false};
            } else {
                throw InputError(file, at(lineNo), "malformed property line");
            }
            elements.back().properties.push_back(p);
        } else {
            throw InputError(file, at(lineNo), "unknown header keyword '" + std::string(w[0]).substr(0, 32) + "'");
        }
    }
    if (!haveFormat) throw InputError(file, "header", "no 'format' line");
    const Element* vertex = nullptr;
    for (const Element& e : elements)
        if (e.name == "vertex") vertex = &e;
    if (!vertex) throw InputError(file, "header", "no 'vertex' element");
    int xyz[3] = {-1, -1, -1};
    for (std::size_t k = 0; k < vertex->properties.size(); ++k)
        for (int a = 0; a < 3; ++a)
            if (vertex->properties[k].name == std::string(1, static_cast<char>('x' + a)) && !vertex->properties[k].isList)
                xyz[a] = static_cast<int>(k);
    if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0) throw InputError(file, "header", "vertex element lacks x, y or z");

    const auto isCoordinate = [&xyz](std::size_t k) {
        const int i = static_cast<int>(k);
        return i == xyz[0] || i == xyz[1] || i == xyz[2];
    };

    // ---- Plausibility of the declared counts, before anything is walked or allocated ----
    const std::uint64_t body = bytes.size() - bodyStart;
    long double minBytes = 0;  // long double: 10^12 entries times a few bytes must not wrap around
    for (const Element& e : elements) {
        std::uint64_t perEntry = 0;
        for (const Property& p : e.properties)
            perEntry += enc == Encoding::Ascii ? 2 : static_cast<std::uint64_t>(p.isList ? p.countSize : p.size);
        minBytes += static_cast<long double>(e.count) * static_cast<long double>(perEntry);
        if (e.count > std::numeric_limits<std::uint32_t>::max() || minBytes > static_cast<long double>(body) + 1)
            throw InputError(file, "header",
                             "element '" + e.name + "' declares " + std::to_string(e.count) +
                                 " entries, impossible in the " + std::to_string(body) + " bytes of data");
    }

    // ---- Walk the body ----
    if (enc != Encoding::Ascii) {
        std::size_t p = bodyStart;
        for (const Element& e : elements) {
            for (std::uint64_t i = 0; i < e.count; ++i) {
                for (std::size_t k = 0; k < e.properties.size(); ++k) {
                    const Property& prop = e.properties[k];
                    const auto need = static_cast<std::size_t>(prop.isList ? prop.countSize : prop.size);
                    if (bytes.size() - p < need)
                        throw InputError(file, "byte " + std::to_string(p),
                                         "truncated: data ends inside " + e.name + " " + std::to_string(i) + " of " +
                                             std::to_string(e.count));
                    if (prop.isList) {
                        const double n = readScalar(bytes.data() + p, prop.countSize, prop.countFloat, enc);
                        p += need;
                        if (!(n >= 0) || n * prop.size > static_cast<double>(bytes.size() - p))
                            throw InputError(file, "byte " + std::to_string(p - need),
                                             "truncated: " + e.name + " " + std::to_string(i) + ": list length " +
                                                 std::to_string(static_cast<long long>(n)) + " runs past the end of the file");
                        p += static_cast<std::size_t>(n) * static_cast<std::size_t>(prop.size);
                    } else {
                        if (&e == vertex && isCoordinate(k)) {
                            const double v = readScalar(bytes.data() + p, prop.size, prop.isFloat, enc);
                            if (!std::isfinite(v))
                                throw InputError(file, "vertex " + std::to_string(i),
                                                 std::string("coordinate is ") + (std::isnan(v) ? "NaN" : "infinite"));
                        }
                        p += need;
                    }
                }
            }
        }
        return;
    }

    // ASCII: one entry per line is customary but not required, so walk tokens and track lines.
    std::size_t p = bodyStart, line = lineNo + 1;
    auto nextToken = [&]() -> std::string_view {
        while (p < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[p]))) {
            if (bytes[p] == '\n') ++line;
            ++p;
        }
        const std::size_t start = p;
        while (p < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[p]))) ++p;
        return std::string_view(bytes).substr(start, p - start);
    };
    for (const Element& e : elements) {
        for (std::uint64_t i = 0; i < e.count; ++i) {
            for (std::size_t k = 0; k < e.properties.size(); ++k) {
                const Property& prop = e.properties[k];
                std::string_view t = nextToken();
                double v = 0;
                if (t.empty())
                    throw InputError(file, at(line), "truncated: data ends inside " + e.name + " " + std::to_string(i) +
                                                         " of " + std::to_string(e.count));
                if (!parseDouble(t, v))
                    throw InputError(file, at(line), e.name + " " + std::to_string(i) + ": bad number '" +
                                                         std::string(t.substr(0, 32)) + "'");
                if (prop.isList) {
                    if (!(v >= 0) || v * 2 > static_cast<double>(bytes.size() - p) + 1)
                        throw InputError(file, at(line), "truncated: " + e.name + " " + std::to_string(i) + ": list length " +
                                                             std::string(t.substr(0, 32)) + " runs past the end of the file");
                    const auto n = static_cast<std::size_t>(v);
                    for (std::size_t j = 0; j < n; ++j) {
                        t = nextToken();
                        double item = 0;
                        if (t.empty() || !parseDouble(t, item))
                            throw InputError(file, at(line), e.name + " " + std::to_string(i) + ": " +
                                                                 (t.empty() ? "truncated list" : "bad list item '" + std::string(t.substr(0, 32)) + "'"));
                    }
                } else if (&e == vertex && !std::isfinite(v) && isCoordinate(k)) {
                    throw InputError(file, at(line), "vertex " + std::to_string(i) + " has a " +
                                                         (std::isnan(v) ? "NaN" : "infinite") + " coordinate");
                }
            }
        }
    }
}

} // namespace origamic::detail
