// Model files held in memory: reading one with its glTF companions, and loading one through a
// private temporary folder (every reader, VTK's included, wants a path).

#include "mesh/Mesh.h"

#include "common/Error.h"
#include "mesh/MeshReaders.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <random>
#include <system_error>

namespace origamic {

namespace {

std::string lowerExtension(const std::filesystem::path& path)
{
    std::string e = path.extension().string();
    for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

/// The glTF JSON of a .gltf or the JSON chunk of a .glb; empty when there is none to read.
std::string_view gltfJson(const std::string& bytes)
{
    if (bytes.compare(0, 4, "glTF") != 0) return bytes;
    if (bytes.size() < 20) return {};
    std::uint32_t length = 0;
    std::memcpy(&length, bytes.data() + 12, 4);  // GLB is little-endian, as are the hosts we build for
    if (20 + std::uint64_t{length} > bytes.size()) return {};
    return std::string_view(bytes).substr(20, length);
}

/// A companion's uri can be recreated inside a temporary folder: relative, and never climbing out.
bool staysInFolder(const std::filesystem::path& uri)
{
    if (uri.empty() || uri.is_absolute() || uri.has_root_name()) return false;
    for (const auto& part : uri)
        if (part == "..") return false;
    return true;
}

void addCompanions(const std::filesystem::path& path, MeshFile& file)
{
    // A glTF the check rejects will be reported by loadMesh with its proper location; here we only collect.
    const std::string_view json = gltfJson(file.bytes);
    const nlohmann::json root = nlohmann::json::parse(json.begin(), json.end(), nullptr, false);
    if (!root.is_object()) return;
    for (const char* list : {"buffers", "images"}) {
        const auto it = root.find(list);
        if (it == root.end() || !it->is_array()) continue;
        for (std::size_t i = 0; i < it->size(); ++i) {
            const nlohmann::json& entry = (*it)[i];
            if (!entry.is_object() || !entry.contains("uri") || !entry["uri"].is_string()) continue;
            const std::string uri = entry["uri"].get<std::string>();
            if (uri.rfind("data:", 0) == 0 || file.companions.count(uri)) continue;
            const std::string where = std::string(list) + "[" + std::to_string(i) + "]";
            const bool needed = std::strcmp(list, "buffers") == 0;  // geometry needs buffers; images are optional
            if (!staysInFolder(uri)) {
                if (!needed) continue;
                throw InputError(path.string(), where,
                                 "external buffer '" + uri + "' lies outside the model's folder; cannot embed it");
            }
            const auto companion = path.parent_path() / uri;
            std::error_code ec;
            if (!std::filesystem::is_regular_file(companion, ec)) {
                if (!needed) continue;
                throw InputError(path.string(), where, "external buffer '" + uri + "' cannot be read");
            }
            file.companions[uri] = detail::readWholeFile(companion, companion.string());
        }
    }
}

/// A fresh folder only this process uses; removed with everything in it when the object dies.
class PrivateFolder {
public:
    PrivateFolder()
    {
        std::random_device rd;
        const auto base = std::filesystem::temp_directory_path();
        for (int attempt = 0; attempt < 100; ++attempt) {
            const auto candidate = base / ("origamic-model-copy-" + std::to_string(rd()) + std::to_string(rd()));
            std::error_code ec;
            // create_directory is false when the name exists: another process owns it, draw again.
            if (std::filesystem::create_directory(candidate, ec)) {
                path_ = candidate;
                std::filesystem::permissions(path_, std::filesystem::perms::owner_all,
                                             std::filesystem::perm_options::replace, ec);
                return;
            }
        }
        throw std::runtime_error("cannot create a temporary folder in " + base.string());
    }
    ~PrivateFolder()
    {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    PrivateFolder(const PrivateFolder&) = delete;
    PrivateFolder& operator=(const PrivateFolder&) = delete;
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

void writeBytes(const std::filesystem::path& path, const std::string& bytes)
{
    std::filesystem::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) throw std::runtime_error("cannot write the temporary copy " + path.string());
}

} // namespace

MeshFile readMeshFile(const std::filesystem::path& path)
{
    const std::string name = path.string();
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw InputError(name, "", "file not found");
    if (!std::filesystem::is_regular_file(path, ec)) throw InputError(name, "", "not a regular file");
    MeshFile file;
    file.name = path.filename().string();
    file.bytes = detail::readWholeFile(path, name);
    const std::string ext = lowerExtension(path);
    if (ext == ".gltf" || ext == ".glb") addCompanions(path, file);
    return file;
}

Mesh loadMeshFromBytes(const MeshFile& file)
{
    const std::filesystem::path name = std::filesystem::path(file.name).filename();
    if (name.empty() || name == "." || name == ".." || name != file.name)
        throw InputError(file.name, "", "an in-memory model needs a plain file name (no folder) with its extension");
    for (const auto& [uri, bytes] : file.companions)
        if (!staysInFolder(uri))
            throw InputError(file.name, "companion '" + uri + "'", "lies outside the model's folder");

    const PrivateFolder folder;
    const auto modelPath = folder.path() / name;
    writeBytes(modelPath, file.bytes);
    for (const auto& [uri, bytes] : file.companions) writeBytes(folder.path() / uri, bytes);
    try {
        Mesh mesh = loadMesh(modelPath);
        mesh.name = name.stem().string();
        return mesh;
    } catch (const InputError& e) {
        // Name the model as the user knows it, not the temporary copy (a companion keeps its uri).
        const bool aboutModel = e.file() == modelPath.string();
        const std::string shown = aboutModel ? file.name : std::filesystem::relative(e.file(), folder.path()).string();
        throw InputError(aboutModel ? file.name : file.name + " (companion " + shown + ")", e.location(), e.message());
    }
}

} // namespace origamic
