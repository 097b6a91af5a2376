// PLY pre-validation: our own header parser and a walk over the body that checks every count
// against the bytes left, so vtkPLYReader never sees absurd sizes, truncation or NaN. The walk
// also holds the file to what vtkPLYReader's parser (VTK 9.1) can take without reading out of
// bounds: one ASCII entry a line, short lines ending in '\n', the properties it looks up by name in
// the shape it expects, vertex and face first, and every face corner a vertex that exists.

#include "common/Error.h"
#include "common/Plural.h"
#include "mesh/MeshReaders.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <sstream>
#include <string_view>
#include <vector>

namespace origamic::detail {

namespace {

enum class Encoding { Ascii, Little, Big };

struct Scalar {
    int size = 0;  ///< Bytes in a binary file; 0 for an unknown type name.
    bool isFloat = false;
    bool isSigned = false;
};

struct Property {
    std::string name;
    Scalar type;        ///< The scalar, or each list item.
    bool isList = false;
    Scalar count;       ///< A list's length field.
    std::size_t line = 0;
};

struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> properties;
    std::size_t line = 0;
};

/// The PLY parser's line buffer is 4096 bytes; a longer line (with its '\n' and the NUL) is cut and misread.
constexpr std::size_t maxLineLength = 4093;
/// vtkPLYReader keeps a face's corner count in an unsigned char and copies corners into 256 slots.
constexpr double maxCorners = 255;

Scalar scalarType(std::string_view t)
{
    if (t == "char" || t == "int8") return {1, false, true};
    if (t == "uchar" || t == "uint8") return {1, false, false};
    if (t == "short" || t == "int16") return {2, false, true};
    if (t == "ushort" || t == "uint16") return {2, false, false};
    if (t == "int" || t == "int32") return {4, false, true};
    if (t == "uint" || t == "uint32") return {4, false, false};
    if (t == "float" || t == "float32") return {4, true, true};
    if (t == "double" || t == "float64") return {8, true, true};
    return {};
}

/// Words as the PLY parser splits them: only ' ', '\t' and '\r' separate (a '\v' or '\f' does not).
std::vector<std::string_view> plyWords(std::string_view line)
{
    std::vector<std::string_view> out;
    const auto gap = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && gap(line[i])) ++i;
        const std::size_t start = i;
        while (i < line.size() && !gap(line[i])) ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
    return out;
}

/// Properties vtkPLYReader reads by name: true if it reads this one as a list, false if as a single
/// value, nothing if it does not read it.
std::optional<bool> readAsList(const std::string& element, const std::string& name)
{
    static const char* vertexScalars[] = {"x", "y", "z", "u", "v", "texture_u", "texture_v", "nx", "ny", "nz", "red",
                                          "green", "blue", "alpha", "diffuse_red", "diffuse_green", "diffuse_blue"};
    static const char* faceScalars[] = {"intensity", "red", "green", "blue", "alpha"};
    static const char* faceLists[] = {"vertex_indices", "vertex_index", "texcoord"};
    const auto in = [&name](const auto& names) {
        return std::any_of(std::begin(names), std::end(names), [&name](const char* n) { return name == n; });
    };
    if (element == "vertex" && in(vertexScalars)) return false;
    if (element == "face" && in(faceScalars)) return false;
    if (element == "face" && in(faceLists)) return true;
    return std::nullopt;
}

bool isCornerList(const Element& e, const Property& p)
{
    return e.name == "face" && p.isList && (p.name == "vertex_indices" || p.name == "vertex_index");
}

/// A value for a message: whole numbers without a fraction or exponent.
std::string number(double v)
{
    if (v == std::floor(v) && std::fabs(v) < 1e18) return std::to_string(static_cast<long long>(v));
    std::ostringstream s;
    s << v;
    return s.str();
}

/// Reads one binary scalar at `p` as a double, honouring the file's byte order and the type's sign.
double readScalar(const char* p, const Scalar& t, Encoding enc)
{
    unsigned char b[8];
    std::memcpy(b, p, static_cast<std::size_t>(t.size));
    const bool swap = (enc == Encoding::Big) != (std::endian::native == std::endian::big);
    if (swap)
        for (int i = 0; i < t.size / 2; ++i) std::swap(b[i], b[t.size - 1 - i]);
    if (t.isFloat) {
        if (t.size == 4) {
            float f;
            std::memcpy(&f, b, 4);
            return f;
        }
        double d;
        std::memcpy(&d, b, 8);
        return d;
    }
    switch (t.size) {
    case 1: return t.isSigned ? double(std::int8_t(b[0])) : double(b[0]);
    case 2: {
        std::uint16_t v;
        std::memcpy(&v, b, 2);
        return t.isSigned ? double(std::int16_t(v)) : double(v);
    }
    default: {
        std::uint32_t v;
        std::memcpy(&v, b, 4);
        return t.isSigned ? double(std::int32_t(v)) : double(v);
    }
    }
}

/// Values of a binary body, one after the other.
class BinaryValues {
public:
    BinaryValues(const std::string& bytes, std::size_t start, Encoding enc) : bytes_(bytes), p_(start), enc_(enc) {}
    bool next(const Scalar& t, double& v)
    {
        if (bytes_.size() - p_ < static_cast<std::size_t>(t.size)) return false;
        v = readScalar(bytes_.data() + p_, t, enc_);
        p_ += static_cast<std::size_t>(t.size);
        return true;
    }
    /// Whether `n` list items of type `t` can still follow.
    bool room(double n, const Scalar& t) const { return n * t.size <= static_cast<double>(bytes_.size() - p_); }
    /// A mark for the place of the next value, and the location it names in a message.
    std::size_t mark() const { return p_; }
    static std::string where(std::size_t mark) { return "byte " + std::to_string(mark); }
    static std::string pastEnd(const std::string& what) { return "truncated: " + what + " runs past the end of the file"; }

private:
    const std::string& bytes_;
    std::size_t p_;
    Encoding enc_;
};

/// Values of one ASCII entry: the words of its line, which must hold the whole entry.
class AsciiValues {
public:
    AsciiValues(std::vector<std::string_view> words, std::size_t line, const std::string& file)
        : words_(std::move(words)), line_(line), file_(file)
    {
    }
    bool next(const Scalar&, double& v)
    {
        if (k_ == words_.size()) return false;
        const std::string_view w = words_[k_++];
        if (!parseDouble(w, v)) throw InputError(file_, at(line_), "bad number " + quoted(w));
        return true;
    }
    bool room(double n, const Scalar&) const { return n <= static_cast<double>(words_.size() - k_); }
    std::size_t left() const { return words_.size() - k_; }
    std::size_t mark() const { return line_; }
    static std::string where(std::size_t mark) { return at(mark); }
    static std::string pastEnd(const std::string& what)
    {
        return what + " runs past the end of its line (the PLY reader needs the whole entry on one line)";
    }

private:
    std::vector<std::string_view> words_;
    std::size_t k_ = 0, line_;
    const std::string& file_;
};

/// Walks entry `i` of `e`, checking what the reader will do with it. Messages are built only on a fault.
template <typename Values>
void checkEntry(Values& in, const Element& e, std::uint64_t i, bool isVertex, const int xyz[3], std::uint64_t vertices,
                const std::string& file)
{
    const auto entry = [&] { return e.name + " " + std::to_string(i); };
    const auto value = [&](const Scalar& t) {
        double v = 0;
        if (!in.next(t, v))
            throw InputError(file, Values::where(in.mark()),
                             "truncated: data ends inside " + entry() + " of " + std::to_string(e.count));
        return v;
    };
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const Property& prop = e.properties[k];
        const std::size_t mark = in.mark();
        if (!prop.isList) {
            const double v = value(prop.type);
            if (isVertex && (int(k) == xyz[0] || int(k) == xyz[1] || int(k) == xyz[2]) && !std::isfinite(v))
                throw InputError(file, Values::where(mark),
                                 entry() + " has a " + (std::isnan(v) ? "NaN" : "infinite") + " coordinate");
            continue;
        }
        const double n = value(prop.count);
        if (!(n >= 0) || n != std::floor(n))
            throw InputError(file, Values::where(mark), entry() + ": list length " + number(n) + " is not a count");
        if (!in.room(n, prop.type))
            throw InputError(file, Values::where(mark), Values::pastEnd(entry() + ": list length " + number(n)));
        const bool corners = isCornerList(e, prop);
        if (corners && n > maxCorners)
            throw InputError(file, Values::where(mark), entry() + " has " + number(n) +
                                                            " corners; the PLY reader takes at most " +
                                                            number(maxCorners) + " a face");
        for (double j = 0; j < n; ++j) {
            const std::size_t itemMark = in.mark();
            const double v = value(prop.type);
            if (corners && !(v >= 0 && v < static_cast<double>(vertices) && v == std::floor(v)))
                throw InputError(file, Values::where(itemMark),
                                 entry() + " refers to vertex " + number(v) + ", out of range (the file has " +
                                     counted(vertices, "vertex", "vertices") + ")");
        }
    }
}

} // namespace

void checkPly(const std::string& bytes, const std::string& file)
{
    // ---- Header, a line at a time up to the first 'end_header' line ----
    if (bytes.compare(0, 3, "ply") != 0 || bytes.size() < 4 || (bytes[3] != '\n' && bytes[3] != '\r'))
        throw InputError(file, "header", "not a PLY file: missing 'ply' magic");
    Encoding enc = Encoding::Ascii;
    bool haveFormat = false, ended = false;
    std::vector<Element> elements;
    std::size_t lineNo = 0, pos = 0;
    while (!ended) {
        if (pos >= bytes.size() || pos > (std::size_t{1} << 20)) throw InputError(file, "header", "no 'end_header' line");
        std::size_t end = bytes.find('\n', pos);
        if (end == std::string::npos) end = bytes.size();
        ++lineNo;
        const std::string_view text = std::string_view(bytes).substr(pos, end - pos);
        pos = end + 1;
        if (text.size() > maxLineLength)
            throw InputError(file, at(lineNo), "header line longer than " + std::to_string(maxLineLength) + " characters");
        for (const char c : text)
            if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\r')
                throw InputError(file, at(lineNo), "binary or garbage data in the PLY header");
        const auto w = plyWords(text);
        // The PLY parser loses the properties after a blank header line and then reads what it never set up.
        if (w.empty()) throw InputError(file, at(lineNo), "blank line in the PLY header");
        if (w[0] == "ply" || w[0] == "comment" || w[0] == "obj_info") continue;
        if (w[0] == "end_header") {
            ended = true;
        } else if (w[0] == "format") {
            double version = 0;
            if (w.size() < 3 || !parseDouble(w[2], version))
                throw InputError(file, at(lineNo), "format line needs a format and a version ('format ascii 1.0')");
            if (w[1] == "ascii") enc = Encoding::Ascii;
            else if (w[1] == "binary_little_endian") enc = Encoding::Little;
            else if (w[1] == "binary_big_endian") enc = Encoding::Big;
            else throw InputError(file, at(lineNo), "unknown PLY format " + quoted(w[1]));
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
                p = {std::string(w[4]), scalarType(w[3]), true, scalarType(w[2])};
                if (p.type.size == 0 || p.count.size == 0) throw InputError(file, at(lineNo), "unknown type in list property");
            } else if (w.size() >= 3 && w[1] != "list") {
                p = {std::string(w[2]), scalarType(w[1]), false, {}};
                if (p.type.size == 0) throw InputError(file, at(lineNo), "unknown property type " + quoted(w[1]));
            } else {
                throw InputError(file, at(lineNo), "malformed property line");
            }
            Element& e = elements.back();
            const std::optional<bool> list = readAsList(e.name, p.name);
            if (list && *list != p.isList)
                throw InputError(file, at(lineNo), "property '" + p.name + "' of element '" + e.name + "' is " +
                                                       (p.isList ? "a list; the PLY reader needs a single value"
                                                                 : "a single value; the PLY reader needs a list"));
            p.line = lineNo;
            e.properties.push_back(p);
        } else {
            throw InputError(file, at(lineNo), "unknown header keyword " + quoted(w[0]));
        }
    }
    const std::size_t bodyStart = std::min(pos, bytes.size());
    if (!haveFormat) throw InputError(file, "header", "no 'format' line");

    // An element of entries without properties has nothing to read: vtkPLYReader frees memory it
    // never allocated on closing such a file (found by fuzz_ply).
    for (const Element& e : elements)
        if (e.properties.empty() && e.count > 0)
            throw InputError(file, at(e.line), "element '" + e.name + "' declares " + counted(e.count, "entry", "entries") +
                                                   " but no properties: there is nothing of it to read");

    // ---- What vtkPLYReader can read: one vertex element, then at most one face element ----
    const Element* vertex = nullptr;
    const Element* face = nullptr;
    const bool hasFace = std::any_of(elements.begin(), elements.end(), [](const Element& e) { return e.name == "face"; });
    for (const Element& e : elements) {
        if (e.name == "vertex" || e.name == "face") {
            const Element*& slot = e.name == "vertex" ? vertex : face;
            if (slot) throw InputError(file, at(e.line), "a second '" + e.name + "' element");
            if (e.name == "face" && !vertex)
                throw InputError(file, at(e.line), "the 'face' element comes before the 'vertex' element");
            slot = &e;
        } else if (!vertex || (hasFace && !face)) {
            // The reader passes over other elements without reading their data, so what follows is misread.
            throw InputError(file, at(e.line), "element '" + e.name + "' comes before the '" +
                                                   std::string(vertex ? "face" : "vertex") +
                                                   "' element; the PLY reader cannot skip it");
        }
    }
    if (!vertex) throw InputError(file, "header", "no 'vertex' element");
    int xyz[3] = {-1, -1, -1};
    for (std::size_t k = 0; k < vertex->properties.size(); ++k)
        for (int a = 0; a < 3; ++a)
            if (vertex->properties[k].name == std::string(1, static_cast<char>('x' + a))) xyz[a] = static_cast<int>(k);
    if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0) throw InputError(file, "header", "vertex element lacks x, y or z");
    if (face && std::none_of(face->properties.begin(), face->properties.end(),
                             [face](const Property& p) { return isCornerList(*face, p); })) {
        std::string names;
        for (const Property& p : face->properties) names += (names.empty() ? "" : ", ") + p.name;
        throw InputError(file, at(face->line), "the 'face' element has no 'vertex_indices' list" +
                                                   (names.empty() ? std::string(" (it has no properties)")
                                                                  : " (its properties: " + names.substr(0, 200) + ")"));
    }

    // In ASCII the PLY parser walks a list it does not store through memory it never set (a crash), so the
    // vertex and face elements may hold only the lists vtkPLYReader reads: one corner list and 'texcoord'.
    if (enc == Encoding::Ascii)
        for (const Element* e : {vertex, face}) {
            bool corners = false;
            for (const Property& p : e ? e->properties : std::vector<Property>{}) {
                if (!p.isList) continue;
                const bool read = p.name == "texcoord" || (isCornerList(*e, p) && !corners);
                corners = corners || isCornerList(*e, p);
                if (!read)
                    throw InputError(file, at(p.line), "list property '" + p.name + "' of element '" + e->name +
                                                           "': the PLY reader does not read it and cannot skip it in "
                                                           "an ASCII file");
            }
        }

    // ---- Plausibility of the declared counts, before anything is walked or allocated ----
    const std::uint64_t body = bytes.size() - bodyStart;
    long double minBytes = 0;  // long double: 10^12 entries times a few bytes must not wrap around
    for (const Element& e : elements) {
        std::uint64_t perEntry = 0;
        for (const Property& p : e.properties)
            perEntry += enc == Encoding::Ascii ? 2 : static_cast<std::uint64_t>(p.isList ? p.count.size : p.type.size);
        minBytes += static_cast<long double>(e.count) * static_cast<long double>(perEntry);
        if (e.count > std::numeric_limits<std::uint32_t>::max() || minBytes > static_cast<long double>(body) + 1)
            throw InputError(file, "header",
                             "element '" + e.name + "' declares " + counted(e.count, "entry", "entries") +
                                 ", impossible in the " + counted(body, "byte", "bytes") + " of data");
    }

    // ---- Walk the body, only as far as the reader reads: the vertex and face elements ----
    const Element* lastRead = face ? face : vertex;
    if (enc != Encoding::Ascii) {
        BinaryValues in(bytes, bodyStart, enc);
        for (const Element& e : elements) {
            for (std::uint64_t i = 0; i < e.count; ++i) checkEntry(in, e, i, &e == vertex, xyz, vertex->count, file);
            if (&e == lastRead) break;
        }
        return;
    }
    // ASCII: the reader takes one entry a line, each line ending in '\n'.
    std::size_t line = lineNo;
    pos = bodyStart;
    for (const Element& e : elements) {
        for (std::uint64_t i = 0; i < e.count; ++i) {
            ++line;
            const std::size_t end = bytes.find('\n', pos);
            const std::string_view text =
                std::string_view(bytes).substr(pos, end == std::string::npos ? std::string::npos : end - pos);
            pos = end == std::string::npos ? bytes.size() : end + 1;
            const auto entry = [&] { return e.name + " " + std::to_string(i); };
            if (text.size() > maxLineLength)
                throw InputError(file, at(line), entry() + ": line longer than " + std::to_string(maxLineLength) +
                                                     " characters, more than the PLY reader takes");
            for (const char c : text)
                if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\r')
                    throw InputError(file, at(line), "binary or garbage data in " + entry() + " (byte " +
                                                         std::to_string(static_cast<unsigned char>(c)) + ")");
            auto words = plyWords(text);
            if (words.empty())
                throw InputError(file, at(line), pos >= bytes.size() && end == std::string::npos
                                                     ? "truncated: data ends before " + entry() + " of " + std::to_string(e.count)
                                                     : "blank line where " + entry() + " should be");
            if (end == std::string::npos)
                throw InputError(file, at(line), entry() + ": the last line does not end with a newline, which the PLY "
                                                         "reader needs");
            AsciiValues in(std::move(words), line, file);
            checkEntry(in, e, i, &e == vertex, xyz, vertex->count, file);
            if (in.left() > 0)
                throw InputError(file, at(line), entry() + " has " + std::to_string(in.left()) +
                                                     " more values than its properties; the PLY reader needs one " + e.name +
                                                     " a line");
        }
        if (&e == lastRead) break;
    }
}

} // namespace origamic::detail
