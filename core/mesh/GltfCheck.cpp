// glTF 2.0 / GLB pre-validation: container sizes, JSON syntax, and every index and byte range the
// loader will follow (buffers, views, accessors, node graph), so VTK never reads past a buffer,
// recurses forever on a cyclic node graph, or sizes an allocation from a bogus count.

#include "common/Error.h"
#include "common/Plural.h"
#include "mesh/MeshReaders.h"

#include <vtk_jsoncpp.h>

#include <cstring>
#include <memory>
#include <sstream>
#include <string_view>
#include <vector>

namespace origamic::detail {

namespace {

class Checker {
public:
    Checker(const std::filesystem::path& path, const std::string& file, std::uint64_t glbBinLength, bool glb)
        : path_(path), file_(file), glbBin_(glbBinLength), glb_(glb)
    {
    }

    void run(const Json::Value& root)
    {
        if (!root.isObject()) fail("json", "top level is not a JSON object");
        const Json::Value& asset = root["asset"];
        if (!asset.isObject() || !asset["version"].isString() || asset["version"].asString().rfind("2.", 0) != 0)
            fail("asset", "not glTF 2.0 (asset.version must be \"2.x\")");
        checkBuffers(root);
        checkViews(root);
        checkAccessors(root);
        checkMeshes(root);
        checkNodes(root);
        checkRest(root);
    }

private:
    [[noreturn]] void fail(const std::string& where, const std::string& what) const { throw InputError(file_, where, what); }

    const Json::Value& array(const Json::Value& root, const char* key) const
    {
        static const Json::Value empty(Json::arrayValue);
        const Json::Value& v = root[key];
        if (v.isNull()) return empty;
        if (!v.isArray()) fail(key, std::string("'") + key + "' is not an array");
        return v;
    }
    /// A required or optional index into an array of `size` entries; returns -1 when absent and optional.
    std::int64_t index(const Json::Value& v, std::size_t size, const std::string& where, const char* what, bool required) const
    {
        if (v.isNull()) {
            if (required) fail(where, std::string("missing ") + what);
            return -1;
        }
        if (!v.isUInt64() || v.asUInt64() >= size)
            fail(where, std::string(what) + " " + v.toStyledString().substr(0, 24) + " out of range (" +
                            std::to_string(size) + " available)");
        return static_cast<std::int64_t>(v.asUInt64());
    }
    std::uint64_t number(const Json::Value& v, const std::string& where, const char* what, std::uint64_t fallback) const
    {
        if (v.isNull()) return fallback;
        if (!v.isUInt64()) fail(where, std::string(what) + " is not a non-negative integer");
        return v.asUInt64();
    }

    void checkBuffers(const Json::Value& root)
    {
        const Json::Value& buffers = array(root, "buffers");
        for (Json::ArrayIndex i = 0; i < buffers.size(); ++i) {
            const std::string where = "buffer " + std::to_string(i);
            const Json::Value& b = buffers[i];
            if (!b.isObject()) fail(where, "not an object");
            const std::uint64_t length = number(b["byteLength"], where, "byteLength", ~std::uint64_t{0});
            if (length == ~std::uint64_t{0}) fail(where, "missing byteLength");
            std::uint64_t available = 0;
            if (b["uri"].isNull()) {
                if (!glb_ || i != 0) fail(where, "buffer without uri outside a GLB binary chunk");
                available = glbBin_;
            } else if (!b["uri"].isString()) {
                fail(where, "uri is not a string");
            } else {
                const std::string uri = b["uri"].asString();
                if (uri.rfind("data:", 0) == 0) {
                    const std::size_t comma = uri.find(',');
                    if (comma == std::string::npos || uri.find(";base64", 0) > comma)
                        fail(where, "data URI is not base64");
                    // VTK decodes whatever follows the comma; a stray byte gives it a length it cannot hold.
                    const std::string_view data = std::string_view(uri).substr(comma + 1);
                    const std::size_t bad = data.find_first_not_of(
                        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/=");
                    if (bad != std::string_view::npos)
                        fail(where, "data URI: byte " + std::to_string(comma + 1 + bad) + " of the uri is not a base64 character");
                    const std::size_t firstPad = data.find('=');
                    if (firstPad != std::string_view::npos && data.size() - firstPad > 2)
                        fail(where, "data URI: '=' padding at byte " + std::to_string(comma + 1 + firstPad) + ", before the end");
                    std::size_t chars = uri.size() - comma - 1;
                    std::size_t pad = 0;
                    while (pad < 2 && chars > pad && uri[uri.size() - 1 - pad] == '=') ++pad;
                    const std::size_t rem = chars % 4;
                    available = chars / 4 * 3 + (rem == 2 ? 1 : rem == 3 ? 2 : 0) - (rem == 0 ? pad : 0);
                } else {
                    std::error_code ec;
                    const auto external = path_.parent_path() / uri;
                    available = std::filesystem::file_size(external, ec);
                    if (ec) fail(where, "external buffer '" + uri + "' cannot be read");
                }
            }
            if (length > available)
                fail(where, "declares " + counted(length, "byte", "bytes") + " but only " + std::to_string(available) +
                                (available == 1 ? " is" : " are") + " present (truncated)");
            bufferLengths_.push_back(length);
        }
    }

    void checkViews(const Json::Value& root)
    {
        const Json::Value& views = array(root, "bufferViews");
        for (Json::ArrayIndex i = 0; i < views.size(); ++i) {
            const std::string where = "bufferView " + std::to_string(i);
            const Json::Value& v = views[i];
            if (!v.isObject()) fail(where, "not an object");
            const auto buffer = index(v["buffer"], bufferLengths_.size(), where, "buffer", true);
            const std::uint64_t offset = number(v["byteOffset"], where, "byteOffset", 0);
            const std::uint64_t length = number(v["byteLength"], where, "byteLength", 0);
            const std::uint64_t stride = number(v["byteStride"], where, "byteStride", 0);
            if (length == 0) fail(where, "missing or zero byteLength");
            if (stride > 252) fail(where, "byteStride above 252");
            // vtkGLTFDocumentLoader crashes on a view whose target is neither vertex data nor indices.
            const std::uint64_t target = number(v["target"], where, "target", 34962);
            if (target != 34962 && target != 34963)
                fail(where, "unknown target " + std::to_string(target) + " (34962 for vertex data, 34963 for indices)");
            if (offset > bufferLengths_[static_cast<std::size_t>(buffer)] ||
                length > bufferLengths_[static_cast<std::size_t>(buffer)] - offset)
                fail(where, "byte range " + std::to_string(offset) + "+" + std::to_string(length) +
                                " runs past the end of buffer " + std::to_string(buffer));
            views_.push_back({length, stride});
        }
    }

    void checkAccessors(const Json::Value& root)
    {
        const Json::Value& accessors = array(root, "accessors");
        for (Json::ArrayIndex i = 0; i < accessors.size(); ++i) {
            const std::string where = "accessor " + std::to_string(i);
            const Json::Value& a = accessors[i];
            if (!a.isObject()) fail(where, "not an object");
            const std::uint64_t type = number(a["componentType"], where, "componentType", 0);
            std::uint64_t componentSize = 0;
            if (type == 5120 || type == 5121) componentSize = 1;
            else if (type == 5122 || type == 5123) componentSize = 2;
            else if (type == 5125 || type == 5126) componentSize = 4;
            else fail(where, "unknown componentType " + std::to_string(type));
            const std::string kind = a["type"].isString() ? a["type"].asString() : "";
            std::uint64_t components = 0;
            if (kind == "SCALAR") components = 1;
            else if (kind == "VEC2") components = 2;
            else if (kind == "VEC3") components = 3;
            else if (kind == "VEC4" || kind == "MAT2") components = 4;
            else if (kind == "MAT3") components = 9;
            else if (kind == "MAT4") components = 16;
            else fail(where, "unknown type '" + kind.substr(0, 16) + "'");
            const std::uint64_t count = number(a["count"], where, "count", 0);
            if (count == 0) fail(where, "missing or zero count");
            if (!a["sparse"].isNull()) fail(where, "sparse accessors are not supported");
            // vtkGLTFDocumentLoader reads the bounds as numbers, and a jsoncpp exception escapes it otherwise.
            for (const char* key : {"min", "max"}) {
                const Json::Value& bound = a[key];
                if (bound.isNull()) continue;
                if (!bound.isArray() || bound.size() != components)
                    fail(where, std::string(key) + " is not an array of " + std::to_string(components) + " numbers");
                for (const Json::Value& x : bound)
                    if (!x.isNumeric()) fail(where, std::string(key) + " holds a value that is not a number");
            }
            const std::uint64_t element = componentSize * components;
            const auto view = index(a["bufferView"], views_.size(), where, "bufferView", false);
            if (view < 0) {
                // No view means all zeros (glTF 2.0, 3.6.2): nothing a mesh can use, and vtkGLTFDocumentLoader
                // crashes reading the data that is not there.
                fail(where, "has no bufferView: accessors without data are not supported");
            } else {
                const auto& v = views_[static_cast<std::size_t>(view)];
                const std::uint64_t offset = number(a["byteOffset"], where, "byteOffset", 0);
                const std::uint64_t stride = v.stride ? v.stride : element;
                // Divide rather than multiply so a huge count cannot overflow the check itself.
                if (offset > v.length || v.length - offset < element || (v.length - offset - element) / stride < count - 1)
                    fail(where, counted(count, "element", "elements") + " of " + counted(element, "byte", "bytes") +
                                    (count == 1 ? " does" : " do") + " not fit in bufferView " + std::to_string(view) +
                                    " (" + counted(v.length, "byte", "bytes") + ")");
            }
            accessorCount_.push_back(count);
            accessorType_.push_back(type);
            accessorKind_.push_back(kind);
        }
    }

    void checkMeshes(const Json::Value& root)
    {
        const Json::Value& meshes = array(root, "meshes");
        meshCount_ = meshes.size();
        for (Json::ArrayIndex m = 0; m < meshes.size(); ++m) {
            const Json::Value& prims = meshes[m]["primitives"];
            if (!meshes[m].isObject() || !prims.isArray()) fail("mesh " + std::to_string(m), "no primitives array");
            for (Json::ArrayIndex p = 0; p < prims.size(); ++p) {
                const std::string where = "mesh " + std::to_string(m) + " primitive " + std::to_string(p);
                const Json::Value& prim = prims[p];
                if (!prim.isObject() || !prim["attributes"].isObject()) fail(where, "no attributes");
                checkAttributes(prim["attributes"], where, true);
                const auto ind = index(prim["indices"], accessorCount_.size(), where, "indices accessor", false);
                if (ind >= 0) {
                    const auto t = accessorType_[static_cast<std::size_t>(ind)];
                    if (t != 5121 && t != 5123 && t != 5125) fail(where, "indices must be unsigned integers");
                    if (accessorKind_[static_cast<std::size_t>(ind)] != "SCALAR")
                        fail(where, "indices accessor " + std::to_string(ind) + " is " +
                                        accessorKind_[static_cast<std::size_t>(ind)] + ", not SCALAR");
                }
                const auto position = index(prim["attributes"]["POSITION"], accessorCount_.size(), where, "attribute POSITION", true);
                {
                    const auto at = static_cast<std::size_t>(position);
                    if (accessorKind_[at] != "VEC3" || accessorType_[at] != 5126)
                        fail(where, "POSITION accessor " + std::to_string(position) + " is " + accessorKind_[at] +
                                        " of componentType " + std::to_string(accessorType_[at]) + ", not VEC3 of float (5126)");
                }
                if (number(prim["mode"], where, "mode", 4) > 6) fail(where, "unknown primitive mode");
                index(prim["material"], array(root, "materials").size(), where, "material", false);
                const Json::Value& targets = prim["targets"];
                if (!targets.isNull()) {
                    if (!targets.isArray()) fail(where, "targets is not an array");
                    for (const Json::Value& t : targets) {
                        if (!t.isObject()) fail(where, "morph target is not an object");
                        checkAttributes(t, where + " target", false);
                    }
                }
            }
        }
    }
    void checkAttributes(const Json::Value& attributes, const std::string& where, bool needPosition)
    {
        for (const std::string& name : attributes.getMemberNames())
            index(attributes[name], accessorCount_.size(), where, ("attribute " + name).c_str(), true);
        if (needPosition && attributes["POSITION"].isNull()) fail(where, "no POSITION attribute");
    }

    void checkNodes(const Json::Value& root)
    {
        const Json::Value& nodes = array(root, "nodes");
        const std::size_t skins = array(root, "skins").size();
        const std::size_t cameras = array(root, "cameras").size();
        for (Json::ArrayIndex n = 0; n < nodes.size(); ++n) {
            const std::string where = "node " + std::to_string(n);
            const Json::Value& node = nodes[n];
            if (!node.isObject()) fail(where, "not an object");
            index(node["mesh"], meshCount_, where, "mesh", false);
            index(node["skin"], skins, where, "skin", false);
            index(node["camera"], cameras, where, "camera", false);
            for (const char* key : {"matrix", "translation", "rotation", "scale"}) {
                const Json::Value& v = node[key];
                const Json::ArrayIndex want = key[0] == 'm' ? 16 : key[0] == 'r' ? 4 : 3;
                if (v.isNull()) continue;
                if (!v.isArray() || v.size() != want) fail(where, std::string(key) + " has the wrong size");
                for (const Json::Value& x : v)
                    if (!x.isNumeric()) fail(where, std::string(key) + " holds a non-number");
            }
            const Json::Value& children = node["children"];
            if (!children.isNull() && !children.isArray()) fail(where, "children is not an array");
            for (const Json::Value& c : children) index(c, nodes.size(), where, "child", true);
        }
        // The loader walks children recursively: refuse cycles and shared children (a node with two parents).
        std::vector<int> parents(nodes.size(), 0);
        for (const Json::Value& node : nodes)
            for (const Json::Value& c : node["children"])
                if (++parents[c.asUInt()] > 1) fail("node " + std::to_string(c.asUInt()), "has more than one parent");
        std::vector<char> seen(nodes.size(), 0);
        for (Json::ArrayIndex n = 0; n < nodes.size(); ++n) {
            if (parents[n] != 0) continue;
            std::vector<Json::ArrayIndex> stack{n};
            while (!stack.empty()) {
                const Json::ArrayIndex cur = stack.back();
                stack.pop_back();
                seen[cur] = 1;
                for (const Json::Value& c : nodes[cur]["children"]) stack.push_back(c.asUInt());
            }
        }
        for (Json::ArrayIndex n = 0; n < nodes.size(); ++n)
            if (!seen[n]) fail("node " + std::to_string(n), "is part of a cycle in the node hierarchy");
        nodeCount_ = nodes.size();
        const Json::Value& skinList = array(root, "skins");
        for (Json::ArrayIndex s = 0; s < skinList.size(); ++s) {
            const std::string where = "skin " + std::to_string(s);
            index(skinList[s]["inverseBindMatrices"], accessorCount_.size(), where, "inverseBindMatrices", false);
            index(skinList[s]["skeleton"], nodes.size(), where, "skeleton", false);
            const Json::Value& joints = skinList[s]["joints"];
            if (!joints.isArray()) fail(where, "joints is not an array");
            for (const Json::Value& j : joints) index(j, nodes.size(), where, "joint", true);
        }
    }

    void checkRest(const Json::Value& root)
    {
        const Json::Value& scenes = array(root, "scenes");
        for (Json::ArrayIndex s = 0; s < scenes.size(); ++s) {
            const Json::Value& list = scenes[s]["nodes"];
            if (!list.isNull() && !list.isArray()) fail("scene " + std::to_string(s), "nodes is not an array");
            for (const Json::Value& n : list) index(n, nodeCount_, "scene " + std::to_string(s), "node", true);
        }
        index(root["scene"], scenes.size(), "scene", "default scene", false);
        const Json::Value& animations = array(root, "animations");
        for (Json::ArrayIndex a = 0; a < animations.size(); ++a) {
            const std::string where = "animation " + std::to_string(a);
            const Json::Value& samplers = animations[a]["samplers"];
            const Json::Value& channels = animations[a]["channels"];
            if (!samplers.isArray() || !channels.isArray()) fail(where, "needs samplers and channels arrays");
            for (const Json::Value& s : samplers) {
                index(s["input"], accessorCount_.size(), where, "sampler input", true);
                index(s["output"], accessorCount_.size(), where, "sampler output", true);
            }
            for (const Json::Value& c : channels) {
                index(c["sampler"], samplers.size(), where, "channel sampler", true);
                index(c["target"]["node"], nodeCount_, where, "channel target node", false);
            }
        }
        const Json::Value& images = array(root, "images");
        for (Json::ArrayIndex i = 0; i < images.size(); ++i)
            index(images[i]["bufferView"], views_.size(), "image " + std::to_string(i), "bufferView", false);
        const Json::Value& textures = array(root, "textures");
        for (Json::ArrayIndex t = 0; t < textures.size(); ++t) {
            index(textures[t]["source"], images.size(), "texture " + std::to_string(t), "source", false);
            index(textures[t]["sampler"], array(root, "samplers").size(), "texture " + std::to_string(t), "sampler", false);
        }
    }

    struct View {
        std::uint64_t length, stride;
    };
    const std::filesystem::path& path_;
    const std::string& file_;
    std::uint64_t glbBin_;
    bool glb_;
    std::vector<std::uint64_t> bufferLengths_;
    std::vector<View> views_;
    std::vector<std::uint64_t> accessorCount_, accessorType_;
    std::vector<std::string> accessorKind_;
    std::size_t meshCount_ = 0, nodeCount_ = 0;
};

std::uint32_t le32(const std::string& bytes, std::size_t at)
{
    std::uint32_t v = 0;
    std::memcpy(&v, bytes.data() + at, 4);  // GLB is little-endian, as are the hosts we build for
    return v;
}

} // namespace

void checkGltf(const std::filesystem::path& path, const std::string& bytes, const std::string& file)
{
    const bool glb = bytes.compare(0, 4, "glTF") == 0;
    std::string_view json = bytes;
    std::uint64_t binLength = 0;
    if (glb) {
        if (bytes.size() < 20) throw InputError(file, "header", "truncated GLB: " + std::to_string(bytes.size()) + " bytes");
        if (le32(bytes, 4) != 2) throw InputError(file, "header", "GLB version " + std::to_string(le32(bytes, 4)) + ", only 2 is supported");
        if (le32(bytes, 8) != bytes.size())
            throw InputError(file, "header", "GLB declares " + std::to_string(le32(bytes, 8)) + " bytes but the file has " +
                                                 std::to_string(bytes.size()) + (le32(bytes, 8) > bytes.size() ? " (truncated)" : ""));
        const std::uint64_t jsonLength = le32(bytes, 12);
        if (le32(bytes, 16) != 0x4E4F534Au) throw InputError(file, "byte 16", "first GLB chunk is not JSON");
        if (20 + jsonLength > bytes.size()) throw InputError(file, "byte 12", "JSON chunk runs past the end of the file");
        json = std::string_view(bytes).substr(20, jsonLength);
        const std::uint64_t next = 20 + jsonLength;
        if (next + 8 <= bytes.size()) {
            binLength = le32(bytes, next);
            if (le32(bytes, next + 4) != 0x004E4942u) throw InputError(file, "byte " + std::to_string(next + 4), "second GLB chunk is not BIN");
            if (next + 8 + binLength > bytes.size())
                throw InputError(file, "byte " + std::to_string(next), "BIN chunk runs past the end of the file (truncated)");
        }
    }
    Json::CharReaderBuilder builder;
    builder["collectComments"] = false;
    builder["failIfExtra"] = true;
    builder["rejectDupKeys"] = true;
    builder["stackLimit"] = 200;  // deeply nested hostile JSON must not blow our stack
    std::unique_ptr<Json::CharReader> reader(builder.newCharReader());
    Json::Value root;
    std::string errors;
    bool parsed = false;
    try {
        parsed = reader->parse(json.data(), json.data() + json.size(), &root, &errors);
    } catch (const Json::Exception& e) {
        errors = e.what();  // jsoncpp throws rather than reports when the nesting limit is hit
    }
    if (!parsed) {
        std::istringstream first(errors);
        std::string line;
        std::getline(first, line);
        throw InputError(file, "json", "not valid glTF JSON: " + line.substr(0, 200));
    }
    try {
        Checker(path, file, binLength, glb).run(root);
    } catch (const Json::Exception& e) {
        throw InputError(file, "json", std::string("malformed glTF: ") + e.what());
    }
}

} // namespace origamic::detail
