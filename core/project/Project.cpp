// The .oaproj file (docs/project-format.md): JSON written with nlohmann, read back field by field
// so every fault names its JSON pointer, and saved through a temporary file renamed over the target.

#include "project/Project.h"

#include "common/Error.h"

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <system_error>

namespace origamic {

namespace {

using json = nlohmann::ordered_json;  // keys in document order, as docs/project-format.md lists them

constexpr const char* formatName = "origamic-project";

// ---- Bytes: base64 and a checksum ----

constexpr char base64Alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

std::string encodeBase64(const std::string& bytes)
{
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 3 <= bytes.size(); i += 3) {
        const std::uint32_t v = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16 |
                                static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8 |
                                static_cast<unsigned char>(bytes[i + 2]);
        for (int s = 18; s >= 0; s -= 6) out += base64Alphabet[(v >> s) & 63];
    }
    const std::size_t rest = bytes.size() - i;
    if (rest > 0) {
        std::uint32_t v = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16;
        if (rest == 2) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8;
        out += base64Alphabet[(v >> 18) & 63];
        out += base64Alphabet[(v >> 12) & 63];
        out += rest == 2 ? base64Alphabet[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

/// Strict RFC 4648 base64 (no line breaks); nullopt and `why` on any fault.
std::optional<std::string> decodeBase64(const std::string& text, std::string& why)
{
    std::array<int, 256> value{};
    value.fill(-1);
    for (int k = 0; k < 64; ++k) value[static_cast<unsigned char>(base64Alphabet[k])] = k;
    if (text.size() % 4 != 0) {
        why = "length " + std::to_string(text.size()) + " is not a multiple of 4 (truncated?)";
        return std::nullopt;
    }
    std::size_t padding = 0;
    while (padding < 2 && padding < text.size() && text[text.size() - 1 - padding] == '=') ++padding;
    std::string out;
    out.reserve(text.size() / 4 * 3);
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < text.size() - padding; ++i) {
        const int d = value[static_cast<unsigned char>(text[i])];
        if (d < 0) {
            const unsigned char c = static_cast<unsigned char>(text[i]);
            char shown[16];
            if (c >= 0x20 && c < 0x7f) std::snprintf(shown, sizeof shown, "'%c'", c);
            else std::snprintf(shown, sizeof shown, "byte 0x%02x", c);
            why = std::string(shown) + " at offset " + std::to_string(i) + " is not a base64 character";
            return std::nullopt;
        }
        v = v << 6 | static_cast<std::uint32_t>(d);
        if (i % 4 == 3) {
            out += static_cast<char>(v >> 16 & 0xff);
            out += static_cast<char>(v >> 8 & 0xff);
            out += static_cast<char>(v & 0xff);
            v = 0;
        }
    }
    if (padding == 1) {
        out += static_cast<char>(v >> 10 & 0xff);
        out += static_cast<char>(v >> 2 & 0xff);
    } else if (padding == 2) {
        out += static_cast<char>(v >> 4 & 0xff);
    }
    return out;
}

/// FNV-1a, 64 bits: catches a copy edited into other valid base64; not a defence against tampering.
std::uint64_t fnv1a64(std::string_view bytes)
{
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (char c : bytes) {
        h ^= static_cast<unsigned char>(c);
        h *= 0x100000001b3ull;
    }
    return h;
}

std::string hex64(std::uint64_t v)
{
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
    return buf;
}

// ---- Names of enumerations in the file ----

const char* editKindName(GraphEdit::Kind k)
{
    switch (k) {
    case GraphEdit::Kind::MoveToRank: return "move-to-rank";
    case GraphEdit::Kind::Delete: return "delete";
    case GraphEdit::Kind::Merge: return "merge";
    case GraphEdit::Kind::HoldShelf: return "hold-shelf";
    case GraphEdit::Kind::HoldStrip: return "hold-strip";
    case GraphEdit::Kind::HoldAuto: return "hold-auto";
    }
    return "move-to-rank";
}

// ---- Shared checks: what save refuses and load reports ----

/// Field tables shared by writing, reading and finding which parameter validate() objected to.
template <class P>
struct NumberField {
    const char* key;
    double P::*member;
};
constexpr NumberField<CardSpec> cardFields[] = {
    {"width_mm", &CardSpec::widthMm}, {"height_mm", &CardSpec::heightMm}, {"px_per_mm", &CardSpec::pxPerMm}};
constexpr NumberField<ShapeParams> shapeFields[] = {{"k", &ShapeParams::k},
                                                    {"alpha", &ShapeParams::alpha},
                                                    {"beta", &ShapeParams::beta},
                                                    {"canny_high", &ShapeParams::cannyHigh},
                                                    {"canny_low", &ShapeParams::cannyLow}};
constexpr NumberField<LayoutParams> layoutFields[] = {{"delta11", &LayoutParams::delta11},
                                                      {"delta12", &LayoutParams::delta12},
                                                      {"delta21", &LayoutParams::delta21},
                                                      {"delta22", &LayoutParams::delta22},
                                                      {"epsilon", &LayoutParams::epsilon},
                                                      {"min_connection_mm", &LayoutParams::minConnectionMm},
                                                      {"vertical_width_mm", &LayoutParams::verticalWidthMm},
                                                      {"nu", &LayoutParams::nu}};

struct Problem {
    std::string pointer;  ///< JSON pointer of the offending element.
    std::string message;
};

/// validate() names a command-line option; find the file's field it means by trying each field
/// alone on defaults. A fault only a combination shows (canny_low above canny_high) falls back to the group.
std::optional<Problem> paramsProblem(const PipelineParams& p)
{
    std::string overall;
    try {
        p.validate();
        return std::nullopt;
    } catch (const ParameterError& e) {
        overall = e.what();
    }
    std::vector<std::pair<std::string, std::function<void(PipelineParams&)>>> probes;
    const auto probe = [&](std::string pointer, std::function<void(PipelineParams&)> apply) {
        probes.emplace_back(std::move(pointer), std::move(apply));
    };
    for (const auto& f : cardFields)
        probe(std::string("/params/card/") + f.key, [&](PipelineParams& q) { q.card.*f.member = p.card.*f.member; });
    probe("/params/shape/light", [&](PipelineParams& q) { q.shape.light = p.shape.light; });
    for (const auto& f : shapeFields)
        probe(std::string("/params/shape/") + f.key, [&](PipelineParams& q) { q.shape.*f.member = p.shape.*f.member; });
    probe("/params/shape/erode_px", [&](PipelineParams& q) { q.shape.erodePx = p.shape.erodePx; });
    probe("/params/shape/depth_band_mm", [&](PipelineParams& q) { q.shape.depthBandMm = p.shape.depthBandMm; });
    probe("/params/layers/kappa_mm", [&](PipelineParams& q) { q.layers.kappaMm = p.layers.kappaMm; });
    for (const auto& f : layoutFields)
        probe(std::string("/params/layout/") + f.key,
              [&](PipelineParams& q) { q.layout.*f.member = p.layout.*f.member; });
    probe("/params/max_refinements", [&](PipelineParams& q) { q.maxRefinements = p.maxRefinements; });
    probe("/params/refinement/min_layer_area_mm2", [&](PipelineParams& q) { q.refinement.minLayerAreaMm2 = p.refinement.minLayerAreaMm2; });
    probe("/params/refinement/rerank_steps", [&](PipelineParams& q) { q.refinement.reRankSteps = p.refinement.reRankSteps; });
    probe("/params/refinement/max_layers", [&](PipelineParams& q) { q.refinement.maxLayers = p.refinement.maxLayers; });
    for (const auto& [pointer, apply] : probes) {
        PipelineParams q;
        apply(q);
        try {
            q.validate();
        } catch (const ParameterError& e) {
            return Problem{pointer, e.what()};
        }
    }
    return Problem{"/params", overall};
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const Vec2& v) { return std::isfinite(v.x) && std::isfinite(v.y); }

/// The checks modelToCard would make later, made now so a bad placement is refused with its place.
std::optional<Problem> placementProblem(const Placement& pl, const std::string& at)
{
    if (!pl.orientation.valid())
        return Problem{at + "/front", "front (" + axisName(pl.orientation.front) + ") must be perpendicular to up (" +
                                          axisName(pl.orientation.up) + ")"};
    if (!finite(pl.rotationDeg)) return Problem{at + "/rotation_deg", "rotation angles must be finite"};
    if (!std::isfinite(pl.scale) || pl.scale < 0)
        return Problem{at + "/scale_mm_per_unit", "must be a finite number ≥ 0 (0 = fit to the card)"};
    if (!(pl.fitFraction > 0 && pl.fitFraction <= 1)) return Problem{at + "/fit_fraction", "must be in (0, 1]"};
    if (!finite(pl.offsetMm)) return Problem{at + "/offset_mm", "offset must be finite"};
    return std::nullopt;
}

/// Points must be finite: JSON has no NaN or infinity, so they could not be read back.
std::optional<Problem> editsProblem(const PipelineParams& p)
{
    for (std::size_t g = 0; g < p.merges.size(); ++g)
        for (std::size_t k = 0; k < p.merges[g].size(); ++k)
            if (!finite(p.merges[g][k]))
                return Problem{"/params/merges/" + std::to_string(g) + "/points_mm/" + std::to_string(k),
                               "merge point must be finite"};
    for (std::size_t e = 0; e < p.edits.size(); ++e)
        if (!finite(p.edits[e].anchorMm) || !finite(p.edits[e].otherMm))
            return Problem{"/params/graph_edits/" + std::to_string(e), "edit points must be finite"};
    return std::nullopt;
}

// ---- Writing ----

json vec(const Vec3& v) { return json::array({v.x, v.y, v.z}); }
json vec(const Vec2& v) { return json::array({v.x, v.y}); }

json embedded(const std::string& bytes)
{
    return {{"size_bytes", bytes.size()}, {"fnv1a64", hex64(fnv1a64(bytes))}, {"base64", encodeBase64(bytes)}};
}

json toJson(const Project& project)
{
    json j;
    j["format"] = formatName;
    j["version"] = projectFormatVersion;
    j["units"] = {{"length", "mm"}, {"angle", "degrees"}};
    j["models"] = json::array();
    for (const ProjectModel& m : project.models) {
        json file = {{"name", m.file.name}};
        file.update(embedded(m.file.bytes));
        file["companions"] = json::array();
        for (const auto& [uri, bytes] : m.file.companions) {
            json c = {{"uri", uri}};
            c.update(embedded(bytes));
            file["companions"].push_back(c);
        }
        const Placement& pl = m.placement;
        j["models"].push_back({{"path", m.path.generic_string()},
                               {"file", file},
                               {"placement",
                                {{"up", axisName(pl.orientation.up)},
                                 {"front", axisName(pl.orientation.front)},
                                 {"rotation_deg", vec(pl.rotationDeg)},
                                 {"scale_mm_per_unit", pl.scale},
                                 {"fit_fraction", pl.fitFraction},
                                 {"offset_mm", vec(pl.offsetMm)}}}});
    }

    const PipelineParams& p = project.params;
    json card = json::object(), shape = json::object(), layout = json::object();
    for (const auto& f : cardFields) card[f.key] = p.card.*f.member;
    shape["light"] = vec(p.shape.light);
    for (const auto& f : shapeFields) shape[f.key] = p.shape.*f.member;
    shape["erode_px"] = p.shape.erodePx;
    shape["depth_band_mm"] = p.shape.depthBandMm;
    shape["depth_band_search"] = p.shape.searchDepthBands;
    for (const auto& f : layoutFields) layout[f.key] = p.layout.*f.member;
    json merges = json::array();
    for (const MergeGroup& g : p.merges) {
        json points = json::array();
        for (const Vec2& q : g) points.push_back(vec(q));
        merges.push_back({{"points_mm", points}});
    }
    json edits = json::array();
    for (const GraphEdit& e : p.edits)
        edits.push_back({{"kind", editKindName(e.kind)},
                         {"anchor_mm", vec(e.anchorMm)},
                         {"other_mm", vec(e.otherMm)},
                         {"rank", e.rank},
                         {"remove_from_card", e.removeFromCard}});
    j["params"] = {{"card", card},
                   {"shape", shape},
                   {"layers",
                    {{"depth_mode", depthModeName(p.layers.mode)},
                     {"depth_mode_search", p.layers.searchDepthModes},
                     {"kappa_mm", p.layers.kappaMm}}},
                   {"layout", layout},
                   {"max_refinements", p.maxRefinements},
                   {"refinement",
                    {{"min_layer_area_mm2", p.refinement.minLayerAreaMm2},
                     {"rerank_steps", p.refinement.reRankSteps},
                     {"max_layers", p.refinement.maxLayers}}},
                   {"merges", merges},
                   {"graph_edits", edits}};
    json ui = json::object();
    for (const auto& [k, v] : project.uiState) ui[k] = v;
    j["ui_state"] = ui;
    return j;
}

[[noreturn]] void saveFailed(const std::filesystem::path& path, const std::string& step, int error)
{
    throw std::runtime_error(path.string() + ": cannot save the project (" + step + ": " + std::strerror(error) +
                             "); the previous file is unchanged");
}

/// Writes `text` to a fresh file beside `target`, flushes it to disk and renames it over the target.
void replaceAtomically(const std::filesystem::path& target, const std::string& text)
{
    const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : ".";
    std::random_device rd;
    std::filesystem::path temp;
    int fd = -1;
    for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
        temp = folder / ("." + target.filename().string() + ".saving-" + std::to_string(rd()));
        fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0 && errno != EEXIST) saveFailed(target, "creating a temporary file in " + folder.string(), errno);
    }
    if (fd < 0) saveFailed(target, "creating a temporary file in " + folder.string(), EEXIST);

    const auto fail = [&](const std::string& step) {
        const int error = errno;
        if (fd >= 0) ::close(fd);
        ::unlink(temp.c_str());
        saveFailed(target, step, error);
    };
    // Keep the permissions the user gave the old file (a private project stays private).
    struct stat old {};
    if (::stat(target.c_str(), &old) == 0 && ::fchmod(fd, old.st_mode & 07777) != 0) fail("copying permissions");
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) fail("writing");
        done += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0) fail("flushing to disk");
    const int closed = ::close(fd);
    fd = -1;
    if (closed != 0) fail("closing");
    if (std::rename(temp.c_str(), target.c_str()) != 0) fail("replacing the old file");
    // Make the rename itself durable; a failure here leaves a complete file either way.
    const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
}

// ---- Reading ----

const char* typeName(const json& v)
{
    switch (v.type()) {
    case json::value_t::null: return "null";
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned: return "an integer";
    case json::value_t::number_float: return "a number";
    default: return "binary data";
    }
}

std::string escapePointer(const std::string& key)
{
    std::string out;
    for (char c : key) {
        if (c == '~') out += "~0";
        else if (c == '/') out += "~1";
        else out += c;
    }
    return out;
}

/// Reads fields out of the parsed document; every fault names the file and the JSON pointer.
class Reader {
public:
    explicit Reader(std::string file) : file_(std::move(file)) {}

    [[noreturn]] void fail(const std::string& pointer, const std::string& message) const
    {
        throw InputError(file_, pointer, message);
    }

    const json& field(const json& object, const std::string& at, const char* key) const
    {
        const auto it = object.find(key);
        if (it == object.end()) fail(at + "/" + key, "missing");
        return *it;
    }
    const json& typed(const json& object, const std::string& at, const char* key, json::value_t type,
                      const char* wanted) const
    {
        const json& v = field(object, at, key);
        if (v.type() != type) fail(at + "/" + key, std::string("expected ") + wanted + ", found " + typeName(v));
        return v;
    }
    const json& object(const json& o, const std::string& at, const char* key) const
    {
        return typed(o, at, key, json::value_t::object, "an object");
    }
    const json& array(const json& o, const std::string& at, const char* key) const
    {
        return typed(o, at, key, json::value_t::array, "an array");
    }
    std::string string(const json& o, const std::string& at, const char* key) const
    {
        return typed(o, at, key, json::value_t::string, "a string").get<std::string>();
    }
    bool boolean(const json& o, const std::string& at, const char* key) const
    {
        return typed(o, at, key, json::value_t::boolean, "true or false").get<bool>();
    }
    double number(const json& v, const std::string& pointer) const
    {
        if (!v.is_number()) fail(pointer, std::string("expected a number, found ") + typeName(v));
        return v.get<double>();
    }
    double number(const json& o, const std::string& at, const char* key) const
    {
        return number(field(o, at, key), at + "/" + key);
    }
    std::int64_t integer(const json& o, const std::string& at, const char* key, std::int64_t lo, std::int64_t hi) const
    {
        const json& v = field(o, at, key);
        const std::string pointer = at + "/" + key;
        if (!v.is_number_integer()) fail(pointer, std::string("expected an integer, found ") + typeName(v));
        if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi))
            fail(pointer, "integer out of range");
        const std::int64_t n = v.get<std::int64_t>();
        if (n < lo || n > hi) fail(pointer, "integer out of range");
        return n;
    }
    int integer(const json& o, const std::string& at, const char* key) const
    {
        return static_cast<int>(
            integer(o, at, key, std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
    }
    template <std::size_t N>
    std::array<double, N> numbers(const json& o, const std::string& at, const char* key) const
    {
        const json& v = array(o, at, key);
        const std::string pointer = at + "/" + key;
        if (v.size() != N)
            fail(pointer, "expected " + std::to_string(N) + " numbers, found " + std::to_string(v.size()));
        std::array<double, N> out{};
        for (std::size_t i = 0; i < N; ++i) out[i] = number(v[i], pointer + "/" + std::to_string(i));
        return out;
    }
    Vec3 vec3(const json& o, const std::string& at, const char* key) const
    {
        const auto a = numbers<3>(o, at, key);
        return {a[0], a[1], a[2]};
    }
    Vec2 vec2(const json& o, const std::string& at, const char* key) const
    {
        const auto a = numbers<2>(o, at, key);
        return {a[0], a[1]};
    }
    Axis axis(const json& o, const std::string& at, const char* key) const
    {
        const std::string text = string(o, at, key);
        const auto a = parseAxis(text);
        if (!a) fail(at + "/" + key, "\"" + text + "\" is not an axis (+x, -x, +y, -y, +z, -z)");
        return *a;
    }
    /// An embedded copy: checks size and checksum so a damaged copy is refused here, not in a reader.
    std::string bytes(const json& o, const std::string& at) const
    {
        const std::int64_t size = integer(o, at, "size_bytes", 0, std::numeric_limits<std::int64_t>::max());
        const std::string sum = string(o, at, "fnv1a64");
        std::string why;
        const auto decoded = decodeBase64(string(o, at, "base64"), why);
        if (!decoded) fail(at + "/base64", "corrupt base64: " + why);
        if (static_cast<std::int64_t>(decoded->size()) != size)
            fail(at + "/base64", "decodes to " + std::to_string(decoded->size()) + " bytes, size_bytes says " +
                                     std::to_string(size) + " (damaged copy)");
        if (hex64(fnv1a64(*decoded)) != sum)
            fail(at + "/fnv1a64", "checksum " + sum + " does not match the decoded bytes (" + hex64(fnv1a64(*decoded)) +
                                      "): the embedded copy is damaged");
        return *decoded;
    }

private:
    std::string file_;
};

ProjectModel readModel(const Reader& r, const json& m, const std::string& at)
{
    if (!m.is_object()) r.fail(at, std::string("expected an object, found ") + typeName(m));
    ProjectModel model;
    model.path = r.string(m, at, "path");
    const std::string fileAt = at + "/file";
    const json& file = r.object(m, at, "file");
    model.file.name = r.string(file, fileAt, "name");
    if (model.file.name.empty() || std::filesystem::path(model.file.name).filename() != model.file.name)
        r.fail(fileAt + "/name", "\"" + model.file.name + "\" is not a plain file name");
    model.file.bytes = r.bytes(file, fileAt);
    const json& companions = r.array(file, fileAt, "companions");
    for (std::size_t i = 0; i < companions.size(); ++i) {
        const std::string cAt = fileAt + "/companions/" + std::to_string(i);
        if (!companions[i].is_object())
            r.fail(cAt, std::string("expected an object, found ") + typeName(companions[i]));
        const std::string uri = r.string(companions[i], cAt, "uri");
        if (model.file.companions.count(uri)) r.fail(cAt + "/uri", "\"" + uri + "\" appears twice");
        model.file.companions[uri] = r.bytes(companions[i], cAt);
    }

    const std::string pAt = at + "/placement";
    const json& pl = r.object(m, at, "placement");
    Placement& p = model.placement;
    p.orientation.up = r.axis(pl, pAt, "up");
    p.orientation.front = r.axis(pl, pAt, "front");
    p.rotationDeg = r.vec3(pl, pAt, "rotation_deg");
    p.scale = r.number(pl, pAt, "scale_mm_per_unit");
    p.fitFraction = r.number(pl, pAt, "fit_fraction");
    p.offsetMm = r.vec3(pl, pAt, "offset_mm");
    if (const auto problem = placementProblem(p, pAt)) r.fail(problem->pointer, problem->message);
    return model;
}

PipelineParams readParams(const Reader& r, const json& top)
{
    PipelineParams p;
    const json& params = r.object(top, "", "params");
    const std::string at = "/params";
    const json& card = r.object(params, at, "card");
    for (const auto& f : cardFields) p.card.*f.member = r.number(card, at + "/card", f.key);

    const json& shape = r.object(params, at, "shape");
    p.shape.light = r.vec3(shape, at + "/shape", "light");
    for (const auto& f : shapeFields) p.shape.*f.member = r.number(shape, at + "/shape", f.key);
    p.shape.erodePx = r.integer(shape, at + "/shape", "erode_px");
    if (shape.contains("depth_band_mm"))  // projects saved before depth bands keep the thesis' segments
        p.shape.depthBandMm = r.number(shape, at + "/shape", "depth_band_mm");
    // Projects saved before the search keep the segments they were made with.
    p.shape.searchDepthBands = shape.contains("depth_band_search") && r.boolean(shape, at + "/shape", "depth_band_search");

    const json& layers = r.object(params, at, "layers");
    const std::string mode = r.string(layers, at + "/layers", "depth_mode");
    if (mode == "rank") p.layers.mode = DepthMode::Rank;
    else if (mode == "longest-path") p.layers.mode = DepthMode::LongestPath;
    else if (mode == "measured") p.layers.mode = DepthMode::Measured;
    else r.fail(at + "/layers/depth_mode", "\"" + mode + "\" is not a depth mode (rank, longest-path or measured)");
    // Projects saved before the search keep the quantization they were made with.
    p.layers.searchDepthModes = layers.contains("depth_mode_search") && r.boolean(layers, at + "/layers", "depth_mode_search");
    p.layers.kappaMm = r.number(layers, at + "/layers", "kappa_mm");

    const json& layout = r.object(params, at, "layout");
    for (const auto& f : layoutFields) p.layout.*f.member = r.number(layout, at + "/layout", f.key);
    p.maxRefinements = r.integer(params, at, "max_refinements");
    if (params.contains("refinement")) {  // projects saved before the repairs keep the defaults
        const json& refinement = r.object(params, at, "refinement");
        p.refinement.minLayerAreaMm2 = r.number(refinement, at + "/refinement", "min_layer_area_mm2");
        p.refinement.reRankSteps = r.number(refinement, at + "/refinement", "rerank_steps");
        p.refinement.maxLayers = r.integer(refinement, at + "/refinement", "max_layers");
    }

    const json& merges = r.array(params, at, "merges");
    for (std::size_t g = 0; g < merges.size(); ++g) {
        const std::string gAt = at + "/merges/" + std::to_string(g);
        if (!merges[g].is_object()) r.fail(gAt, std::string("expected an object, found ") + typeName(merges[g]));
        const json& points = r.array(merges[g], gAt, "points_mm");
        MergeGroup group;
        for (std::size_t k = 0; k < points.size(); ++k) {
            const std::string kAt = gAt + "/points_mm/" + std::to_string(k);
            if (!points[k].is_array() || points[k].size() != 2)
                r.fail(kAt, std::string("expected a point [x, y], found ") + typeName(points[k]));
            group.push_back({r.number(points[k][0], kAt + "/0"), r.number(points[k][1], kAt + "/1")});
        }
        p.merges.push_back(std::move(group));
    }

    const json& edits = r.array(params, at, "graph_edits");
    for (std::size_t i = 0; i < edits.size(); ++i) {
        const std::string eAt = at + "/graph_edits/" + std::to_string(i);
        if (!edits[i].is_object()) r.fail(eAt, std::string("expected an object, found ") + typeName(edits[i]));
        GraphEdit e;
        const std::string kind = r.string(edits[i], eAt, "kind");
        if (kind == "move-to-rank") e.kind = GraphEdit::Kind::MoveToRank;
        else if (kind == "delete") e.kind = GraphEdit::Kind::Delete;
        else if (kind == "merge") e.kind = GraphEdit::Kind::Merge;
        else if (kind == "hold-shelf") e.kind = GraphEdit::Kind::HoldShelf;
        else if (kind == "hold-strip") e.kind = GraphEdit::Kind::HoldStrip;
        else if (kind == "hold-auto") e.kind = GraphEdit::Kind::HoldAuto;
        else r.fail(eAt + "/kind", "\"" + kind + "\" is not an edit (move-to-rank, delete, merge, hold-shelf, hold-strip or hold-auto)");
        e.anchorMm = r.vec2(edits[i], eAt, "anchor_mm");
        e.otherMm = r.vec2(edits[i], eAt, "other_mm");
        e.rank = r.integer(edits[i], eAt, "rank");
        e.removeFromCard = r.boolean(edits[i], eAt, "remove_from_card");
        p.edits.push_back(e);
    }
    if (const auto problem = paramsProblem(p)) r.fail(problem->pointer, problem->message);
    return p;
}

/// "line L, column C" of the byte nlohmann stopped at (1-based, as editors count).
std::string lineColumn(const std::string& text, std::size_t byte)
{
    std::size_t line = 1, column = 1;
    const std::size_t end = std::min(byte > 0 ? byte - 1 : 0, text.size());
    for (std::size_t i = 0; i < end; ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

std::string readText(const std::filesystem::path& path)
{
    const std::string file = path.string();
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (!std::filesystem::exists(status)) throw InputError(file, "", "file not found");
    if (!std::filesystem::is_regular_file(status)) throw InputError(file, "", "not a regular file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(file, "", std::string("cannot open for reading: ") + std::strerror(errno));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw InputError(file, "", "could not read the whole file");
    return text;
}

} // namespace

ProjectModel projectModelFromFile(const std::filesystem::path& path, const Placement& placement)
{
    ProjectModel model;
    std::error_code ec;
    // Absolute, so modelFileState does not depend on the folder the studio runs in.
    model.path = std::filesystem::absolute(path, ec).lexically_normal();
    if (ec) model.path = path;
    model.file = readMeshFile(path);
    model.placement = placement;
    return model;
}

void saveProject(const Project& project, const std::filesystem::path& path)
{
    project.params.validate();
    if (const auto problem = editsProblem(project.params)) throw ParameterError(problem->pointer, problem->message);
    for (std::size_t i = 0; i < project.models.size(); ++i) {
        const std::string at = "/models/" + std::to_string(i);
        if (const auto problem = placementProblem(project.models[i].placement, at + "/placement"))
            throw ParameterError(problem->pointer, problem->message);
        const std::string& name = project.models[i].file.name;
        if (name.empty() || std::filesystem::path(name).filename() != name)
            throw ParameterError(at + "/file/name", "\"" + name + "\" is not a plain file name");
    }
    std::error_code ec;
    // Replace what a symbolic link points at, not the link.
    const std::filesystem::path target =
        std::filesystem::is_symlink(path, ec) ? std::filesystem::canonical(path, ec) : path;
    // A path that is not UTF-8 (possible on Linux) gets U+FFFD rather than making the project unsaveable.
    const std::string text = toJson(project).dump(2, ' ', false, json::error_handler_t::replace) + "\n";
    replaceAtomically(ec ? path : target, text);
}

Project loadProject(const std::filesystem::path& path)
{
    const std::string file = path.string();
    const std::string text = readText(path);
    if (text.empty()) throw InputError(file, "", "empty file (0 bytes), not an Origamic project");
    json top;
    try {
        top = json::parse(text);
    } catch (const json::parse_error& e) {
        std::string what = e.what();
        // nlohmann's text is "[json.exception...] parse error at line L, column C: why"; keep the why.
        const std::size_t column = what.find("column ");
        const std::size_t colon = column == std::string::npos ? std::string::npos : what.find(": ", column);
        if (colon != std::string::npos) what = what.substr(colon + 2);
        throw InputError(file, lineColumn(text, e.byte), "not valid JSON: " + what);
    } catch (const json::out_of_range& e) {
        // A number beyond a double ("1e400") is out_of_range, not a parse error, and carries no place
        // (it escaped loadProject and ended the studio, issue 16): find the number nlohmann quotes.
        const std::string what = e.what();
        const std::size_t open = what.find('\''), close = what.rfind('\'');
        const std::string number = open < close ? what.substr(open + 1, close - open - 1) : std::string();
        const std::size_t at = number.empty() ? std::string::npos : text.find(number);
        throw InputError(file, at == std::string::npos ? std::string() : lineColumn(text, at + 1),
                         "not valid JSON: the number " + number + " is too large for a double");
    }
    const Reader r(file);
    if (!top.is_object()) r.fail("", std::string("not an Origamic project: the document is ") + typeName(top));
    const auto format = top.find("format");
    if (format == top.end() || !format->is_string())
        r.fail("/format", "missing: not an Origamic project (expected \"format\": \"origamic-project\")");
    if (*format != formatName)
        r.fail("/format", "\"" + format->get<std::string>() + "\" is not an Origamic project (expected \"" +
                              formatName + "\")");
    const std::int64_t version = r.integer(top, "", "version", std::numeric_limits<std::int64_t>::min(),
                                           std::numeric_limits<std::int64_t>::max());
    if (version > projectFormatVersion)
        r.fail("/version", "written by a newer Origamic Studio: version " + std::to_string(version) +
                               ", this one reads up to " + std::to_string(projectFormatVersion));
    if (version < 1) r.fail("/version", "version " + std::to_string(version) + " does not exist (versions start at 1)");
    const json& units = r.object(top, "", "units");
    if (r.string(units, "/units", "length") != "mm") r.fail("/units/length", "only \"mm\" is supported");
    if (r.string(units, "/units", "angle") != "degrees") r.fail("/units/angle", "only \"degrees\" is supported");

    Project project;
    const json& models = r.array(top, "", "models");
    for (std::size_t i = 0; i < models.size(); ++i)
        project.models.push_back(readModel(r, models[i], "/models/" + std::to_string(i)));
    project.params = readParams(r, top);
    const json& ui = r.object(top, "", "ui_state");
    for (const auto& [key, value] : ui.items()) {
        if (!value.is_string())
            r.fail("/ui_state/" + escapePointer(key), std::string("expected a string, found ") + typeName(value));
        project.uiState[key] = value.get<std::string>();
    }
    return project;
}

Scene sceneOf(const Project& project, const std::string& projectFile)
{
    Scene scene;
    for (std::size_t i = 0; i < project.models.size(); ++i) {
        const ProjectModel& m = project.models[i];
        try {
            scene.models.push_back({loadMeshFromBytes(m.file), m.placement});
        } catch (const InputError& e) {
            const std::string inner = e.location().empty() ? e.message() : e.location() + ": " + e.message();
            throw InputError(projectFile.empty() ? m.path.string() : projectFile,
                             "/models/" + std::to_string(i) + "/file",
                             "the embedded copy of " + m.file.name + " does not load: " + inner);
        }
    }
    return scene;
}

ModelFileState modelFileState(const ProjectModel& model)
{
    std::error_code ec;
    if (!std::filesystem::is_regular_file(model.path, ec)) return ModelFileState::Missing;
    try {
        const MeshFile onDisk = readMeshFile(model.path);
        const bool same = onDisk.bytes == model.file.bytes && onDisk.companions == model.file.companions;
        return same ? ModelFileState::Unchanged : ModelFileState::Changed;
    } catch (const InputError&) {
        // Readable before, unreadable now (a companion vanished): not the model we embedded.
        return ModelFileState::Changed;
    }
}

std::filesystem::path recoveryPathFor(const std::filesystem::path& projectOrEmpty)
{
    std::filesystem::path state;
    const char* xdg = std::getenv("XDG_STATE_HOME");
    const char* home = std::getenv("HOME");
    // The XDG spec says a relative XDG_STATE_HOME is invalid and must be ignored.
    if (xdg && *xdg && std::filesystem::path(xdg).is_absolute()) state = xdg;
    else if (home && *home) state = std::filesystem::path(home) / ".local" / "state";
    else state = std::filesystem::temp_directory_path();
    const std::filesystem::path folder = state / "origamic" / "recovery";
    if (projectOrEmpty.empty()) return folder / "untitled.oaproj";
    std::error_code ec;
    std::filesystem::path absolute = std::filesystem::absolute(projectOrEmpty, ec);
    if (ec) absolute = projectOrEmpty;
    // Two projects of the same name in different folders must not share a recovery file.
    const std::string key = absolute.lexically_normal().generic_string();
    return folder / (projectOrEmpty.stem().string() + "-" + hex64(fnv1a64(key)) + ".oaproj");
}

} // namespace origamic
