// The VTK side of loading: run a reader with its output window silenced and its errors caught,
// then copy points and cells into a RawMesh. Files reach here only after the pre-validation.

#include "common/Error.h"
#include "mesh/MeshReaders.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCommand.h>
#include <vtkCompositeDataIterator.h>
#include <vtkDataObject.h>
#include <vtkGLTFReader.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkOutputWindow.h>
#include <vtkExecutive.h>
#include <vtkPLYReader.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>

#include <atomic>
#include <mutex>
#include <random>

namespace origamic::detail {

namespace {

/// Collects the first error a reader reports; its text becomes the InputError message.
class ErrorCatcher : public vtkCommand {
public:
    static ErrorCatcher* New() { return new ErrorCatcher; }
    void Execute(vtkObject*, unsigned long, void* callData) override
    {
        if (message.empty()) message = callData ? static_cast<const char*>(callData) : "unknown VTK error";
    }
    std::string message;
};

/// Passes a reader's ProgressEvents on; once told to stop it asks the reader to abort (those that look).
class ProgressRelay : public vtkCommand {
public:
    static ProgressRelay* New() { return new ProgressRelay; }
    void Execute(vtkObject* caller, unsigned long, void* callData) override
    {
        if (stopped) return;
        try {
            span.report(callData ? *static_cast<const double*>(callData) : 0.0);
        } catch (const LoadCancelled&) {
            stopped = true;  // not thrown through VTK: the reader unwinds by itself and readWithVtk throws
            if (auto* algorithm = vtkAlgorithm::SafeDownCast(caller)) algorithm->SetAbortExecute(1);
        }
    }
    ProgressSpan span;
    bool stopped = false;
};

/// Replaces VTK's terminal output window: loading must stay quiet, and errors raised by objects we
/// cannot observe (the glTF document loader, the executive) are kept per thread for the message.
class QuietOutputWindow : public vtkOutputWindow {
public:
    static QuietOutputWindow* New() { return new QuietOutputWindow; }
    void DisplayText(const char* text) override
    {
        if (lastError().empty() && text) lastError() = text;
    }
    void DisplayErrorText(const char* text) override { DisplayText(text); }
    void DisplayGenericWarningText(const char*) override {}
    void DisplayWarningText(const char*) override {}
    void DisplayDebugText(const char*) override {}
    static std::string& lastError()
    {
        thread_local std::string message;
        return message;
    }
};

void silenceVtk()
{
    // GlobalWarningDisplayOff would also suppress the ErrorEvents we rely on, so swap the window instead.
    static std::once_flag once;
    std::call_once(once, [] {
        vtkNew<QuietOutputWindow> window;
        vtkOutputWindow::SetInstance(window);
    });
    QuietOutputWindow::lastError().clear();
}

/// VTK messages start with a "ERROR: In file, line N\nvtkFoo (0x...): " preamble; keep the text.
std::string tidy(std::string message)
{
    const std::size_t colon = message.find("): ");
    if (colon != std::string::npos) message.erase(0, colon + 3);
    while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
    return message.substr(0, 300);
}

void appendPolyData(vtkPolyData* poly, RawMesh& raw)
{
    if (!poly) return;
    const std::int64_t base = static_cast<std::int64_t>(raw.positions.size());
    vtkPoints* points = poly->GetPoints();
    const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
    raw.positions.reserve(raw.positions.size() + static_cast<std::size_t>(n));
    for (vtkIdType i = 0; i < n; ++i) {
        double p[3];
        points->GetPoint(i, p);
        raw.positions.push_back({p[0], p[1], p[2]});
    }
    raw.linesOrPoints += static_cast<std::size_t>(poly->GetNumberOfVerts() + poly->GetNumberOfLines());
    if (vtkCellArray* polys = poly->GetPolys()) {
        auto it = vtk::TakeSmartPointer(polys->NewIterator());
        for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell()) {
            vtkIdType count = 0;
            const vtkIdType* ids = nullptr;
            it->GetCurrentCell(count, ids);
            for (vtkIdType k = 0; k < count; ++k) raw.indices.push_back(base + ids[k]);
            raw.endFace();
        }
    }
    if (vtkCellArray* strips = poly->GetStrips()) {
        // Strips become triangles, flipping every other one to keep a consistent winding.
        auto it = vtk::TakeSmartPointer(strips->NewIterator());
        for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell()) {
            vtkIdType count = 0;
            const vtkIdType* ids = nullptr;
            it->GetCurrentCell(count, ids);
            for (vtkIdType k = 0; k + 2 < count; ++k) {
                const bool odd = (k % 2) != 0;
                raw.indices.push_back(base + ids[k]);
                raw.indices.push_back(base + ids[odd ? k + 2 : k + 1]);
                raw.indices.push_back(base + ids[odd ? k + 1 : k + 2]);
                raw.endFace();
            }
        }
    }
}

/// vtkGLTFReader picks JSON or GLB by the file name, so give it a name with the right extension.
class GltfAlias {
public:
    GltfAlias(const std::filesystem::path& path, bool glb)
    {
        const std::string want = glb ? ".glb" : ".gltf";
        if (path.extension() == want) {
            use_ = path;
            return;
        }
        static std::atomic<unsigned> counter{0};
        std::random_device rd;
        dir_ = std::filesystem::temp_directory_path() /
               ("origamic-gltf-" + std::to_string(rd()) + "-" + std::to_string(counter++));
        std::filesystem::create_directories(dir_);
        use_ = dir_ / ("model" + want);
        std::error_code ec;
        std::filesystem::create_symlink(std::filesystem::absolute(path), use_, ec);
        if (ec) std::filesystem::copy_file(path, use_);
    }
    ~GltfAlias()
    {
        std::error_code ec;
        if (!dir_.empty()) std::filesystem::remove_all(dir_, ec);
    }
    GltfAlias(const GltfAlias&) = delete;
    GltfAlias& operator=(const GltfAlias&) = delete;
    const std::filesystem::path& path() const { return use_; }

private:
    std::filesystem::path dir_, use_;
};

} // namespace

RawMesh readWithVtk(VtkFormat format, const std::filesystem::path& path, const std::string& file,
                    const ProgressSpan& progress)
{
    silenceVtk();
    vtkNew<ErrorCatcher> errors;
    vtkNew<ProgressRelay> relay;
    relay->span = progress;
    progress.report(0);
    RawMesh raw;
    const std::string name = path.string();
    if (format == VtkFormat::Gltf || format == VtkFormat::Glb) {
        const GltfAlias alias(path, format == VtkFormat::Glb);
        vtkNew<vtkGLTFReader> reader;
        reader->AddObserver(vtkCommand::ErrorEvent, errors);
        reader->AddObserver(vtkCommand::ProgressEvent, relay);
        reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
        reader->SetFileName(alias.path().string().c_str());
        reader->SetApplyDeformationsToGeometry(true);  // bake node transforms and morph weights into points
        reader->SetFrameRate(0);                        // no animation sampling
        reader->Update();
        if (relay->stopped) throw LoadCancelled();
        if (!errors->message.empty() || !QuietOutputWindow::lastError().empty() || reader->GetErrorCode() != 0)
            throw InputError(file, "", "glTF reader failed: " + tidy(errors->message.empty() ? QuietOutputWindow::lastError() : errors->message));
        vtkMultiBlockDataSet* blocks = reader->GetOutput();
        if (!blocks) throw InputError(file, "", "glTF reader produced no output");
        auto it = vtk::TakeSmartPointer(blocks->NewIterator());
        for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
            appendPolyData(vtkPolyData::SafeDownCast(it->GetCurrentDataObject()), raw);
        progress.report(1);
        return raw;
    }

    vtkSmartPointer<vtkAbstractPolyDataReader> reader;
    if (format == VtkFormat::Obj) {
        reader = vtkSmartPointer<vtkOBJReader>::New();
    } else if (format == VtkFormat::Ply) {
        reader = vtkSmartPointer<vtkPLYReader>::New();
    } else {
        auto stl = vtkSmartPointer<vtkSTLReader>::New();
        stl->MergingOn();  // STL repeats every corner per facet; merging makes the mesh connected
        reader = stl;
    }
    reader->AddObserver(vtkCommand::ErrorEvent, errors);
    reader->AddObserver(vtkCommand::ProgressEvent, relay);
    reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
    reader->SetFileName(name.c_str());
    reader->Update();
    if (relay->stopped) throw LoadCancelled();
    if (!errors->message.empty() || !QuietOutputWindow::lastError().empty() || reader->GetErrorCode() != 0)
        throw InputError(file, "", "reader failed: " + tidy(errors->message.empty() ? QuietOutputWindow::lastError() : errors->message));
    appendPolyData(reader->GetOutput(), raw);
    progress.report(1);
    return raw;
}

} // namespace origamic::detail
