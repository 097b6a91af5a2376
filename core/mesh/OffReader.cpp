// OFF / COFF / NOFF / STOFF / 4OFF reader. VTK has none, so this is a careful single pass over
// the bytes: every count is checked against what is left before anything is reserved.

#include "common/Error.h"
#include "common/Plural.h"
#include "mesh/MeshReaders.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <limits>
#include <string_view>

namespace origamic::detail {

namespace {

/// Whitespace tokens with their line numbers; '#' starts a comment up to the end of the line.
class Tokens {
public:
    explicit Tokens(std::string_view text) : text_(text) {}

    /// Next token, crossing lines; empty at end of input.
    std::string_view next()
    {
        skipSpace(true);
        return take();
    }
    /// Next token on the current line only; empty if the line has no more.
    std::string_view nextOnLine()
    {
        skipSpace(false);
        if (pos_ < text_.size() && text_[pos_] == '\n') return {};
        return take();
    }
    void skipRestOfLine()
    {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    }
    std::size_t line() const { return line_; }
    std::size_t remaining() const { return text_.size() - pos_; }
    std::size_t offset() const { return pos_; }

private:
    void skipSpace(bool crossLines)
    {
        while (pos_ < text_.size()) {
            const char c = text_[pos_];
            if (c == '#') {
                skipRestOfLine();
            } else if (c == '\n') {
                if (!crossLines) return;
                ++line_;
                ++pos_;
            } else if (std::isspace(static_cast<unsigned char>(c))) {
                ++pos_;
            } else {
                return;
            }
        }
    }
    std::string_view take()
    {
        const std::size_t start = pos_;
        while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])) && text_[pos_] != '#')
            ++pos_;
        return text_.substr(start, pos_ - start);
    }

    std::string_view text_;
    std::size_t pos_ = 0;
    std::size_t line_ = 1;
};



/// Header keyword flags; `valid` false when the word is not an OFF keyword.
struct OffHeader {
    bool valid = false, texture = false, colour = false, normal = false, homogeneous = false, dimension = false;
};

OffHeader parseKeyword(std::string_view word)
{
    OffHeader h;
    if (word.size() < 3 || word.substr(word.size() - 3) != "OFF") return h;
    std::string_view p = word.substr(0, word.size() - 3);
    auto eat = [&p](std::string_view prefix) {
        if (p.substr(0, prefix.size()) != prefix) return false;
        p.remove_prefix(prefix.size());
        return true;
    };
    h.texture = eat("ST");
    h.colour = eat("C");
    h.normal = eat("N");
    h.homogeneous = eat("4");
    h.dimension = eat("n");
    h.valid = p.empty();
    return h;
}

} // namespace

RawMesh readOff(const std::string& bytes, const std::string& file, const ProgressSpan& progress)
{
    if (bytes.find('\0') != std::string::npos)
        throw InputError(file, "byte " + std::to_string(bytes.find('\0')),
                         "binary data in an OFF file (binary OFF is not supported)");
    Tokens tok(bytes);
    std::string_view first = tok.next();
    std::size_t headerLine = tok.line();
    const OffHeader header = parseKeyword(first);
    if (!header.valid) {
        std::int64_t probe = 0;
        // The keyword is optional; without it the file must start straight with the counts.
        if (!parseInt(first, probe)) throw InputError(file, at(headerLine), "not an OFF file: expected 'OFF', found " + quoted(first));
    }
    int dims = 3;
    if (header.valid && header.dimension) {
        std::int64_t d = 0;
        const std::string_view t = tok.next();
        if (!parseInt(t, d)) throw InputError(file, at(tok.line()), "expected the dimension after nOFF, found " + quoted(t));
        if (d != 3) throw InputError(file, at(tok.line()), "only 3-dimensional OFF is supported (file says " + std::to_string(d) + ")");
    }
    if (header.homogeneous) dims = 4;

    // Counts: vertices, faces and (ignored) edges, on the keyword's line or the next; edges may be omitted.
    std::int64_t counts[3] = {0, 0, 0};
    std::string_view t = header.valid ? tok.next() : first;
    if (t == "BINARY") throw InputError(file, at(headerLine), "binary OFF is not supported");
    headerLine = tok.line();
    for (int k = 0; k < 3; ++k) {
        if (k > 0) t = tok.nextOnLine();
        if (t.empty() && k == 2) break;
        if (!parseInt(t, counts[k]) || counts[k] < 0)
            throw InputError(file, at(headerLine),
                             std::string("expected the ") + (k == 0 ? "vertex" : k == 1 ? "face" : "edge") +
                                 " count, found " + (t.empty() ? "end of line" : quoted(t)));
    }
    tok.skipRestOfLine();
    const auto nv = static_cast<std::uint64_t>(counts[0]);
    const auto nf = static_cast<std::uint64_t>(counts[1]);
    // Every vertex takes at least 2 bytes per coordinate and every face at least "0\n".
    const std::uint64_t minBytes = nv * 2 * static_cast<std::uint64_t>(dims) + nf * 2;
    if (nv > std::numeric_limits<std::uint32_t>::max() || nf > std::numeric_limits<std::uint32_t>::max() ||
        minBytes > tok.remaining() + 1)
        throw InputError(file, at(headerLine),
                         "header declares " + counted(nv, "vertex", "vertices") + " and " + counted(nf, "face", "faces") +
                             " but only " + counted(tok.remaining(), "byte follows", "bytes follow") +
                             ": the file is truncated or the counts are absurd");

    RawMesh raw;
    raw.positions.reserve(nv);
    raw.vertexLine.reserve(nv);
    // Progress by the bytes read: vertices and faces take them at about the same pace.
    const auto reportEvery = [&](std::uint64_t element) {
        if (element % 16384 == 0)
            progress.report(static_cast<double>(tok.offset()) / static_cast<double>(bytes.size()));
    };
    for (std::uint64_t i = 0; i < nv; ++i) {
        reportEvery(i);
        double c[4] = {0, 0, 0, 1};
        std::size_t line = 0;
        for (int k = 0; k < dims; ++k) {
            t = tok.next();
            if (k == 0) line = tok.line();
            if (t.empty())
                throw InputError(file, at(tok.line()), "unexpected end of file: truncated after " + std::to_string(i) +
                                                           " of " + counted(nv, "vertex", "vertices"));
            if (!parseDouble(t, c[k]))
                throw InputError(file, at(tok.line()), "vertex " + std::to_string(i) + ": bad coordinate " + quoted(t));
        }
        tok.skipRestOfLine();  // normals, colours and texture coordinates follow on the same line
        if (dims == 4) {
            if (c[3] == 0) throw InputError(file, at(line), "vertex " + std::to_string(i) + ": homogeneous weight is 0");
            c[0] /= c[3], c[1] /= c[3], c[2] /= c[3];
        }
        raw.positions.push_back({c[0], c[1], c[2]});
        raw.vertexLine.push_back(line);
    }

    raw.faceLine.reserve(nf);
    raw.faceStart.reserve(nf + 1);
    raw.indices.reserve(std::min<std::uint64_t>(nf * 3, tok.remaining() / 2 + 1));
    for (std::uint64_t f = 0; f < nf; ++f) {
        reportEvery(f);
        t = tok.next();
        const std::size_t line = tok.line();
        if (t.empty())
            throw InputError(file, at(line), "unexpected end of file: truncated after " + std::to_string(f) + " of " +
                                                 counted(nf, "face", "faces"));
        std::int64_t k = 0;
        if (!parseInt(t, k) || k < 0)
            throw InputError(file, at(line), "face " + std::to_string(f) + ": bad corner count " + quoted(t));
        if (static_cast<std::uint64_t>(k) * 2 > tok.remaining() + 1)
            throw InputError(file, at(line), "face " + std::to_string(f) + " declares " + counted(static_cast<std::uint64_t>(k), "corner", "corners") +
                                                 ", more than the remaining bytes can hold (truncated or corrupt)");
        for (std::int64_t j = 0; j < k; ++j) {
            t = tok.next();
            std::int64_t v = 0;
            if (t.empty())
                throw InputError(file, at(tok.line()), "unexpected end of file inside face " + std::to_string(f));
            if (!parseInt(t, v))
                throw InputError(file, at(tok.line()), "face " + std::to_string(f) + ": bad vertex index " + quoted(t));
            raw.indices.push_back(v);
        }
        tok.skipRestOfLine();  // per-face colour
        raw.endFace();
        raw.faceLine.push_back(line);
    }
    progress.report(1);
    return raw;
}

} // namespace origamic::detail
