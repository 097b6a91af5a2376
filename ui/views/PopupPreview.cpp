#include "views/PopupPreview.h"

#include "output/ExportCommon.h"
#include "popup/Popup.h"
#include "vtk/VtkOpenGLWidget.h"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QElapsedTimer>
#include <QTimer>
#include <QVBoxLayout>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyle.h>
#include <vtkLight.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <utility>

namespace origamic::ui {

namespace {

namespace ex = exportdetail;

constexpr double kDegPerPixel = 0.4;     // orbit speed of a left drag
constexpr double kZoomPerNotch = 1.12;   // one wheel notch
constexpr int kFrameMs = 33;             // animation timer, ~30 frames a second
constexpr double kPlayDegPerMs = 0.06;   // 0° → 180° in three seconds, however slowly frames come
constexpr double kPlayMaxStepDeg = 15;   // after a stall the card steps, it does not jump shut
constexpr double kWiggleRadPerFrame = 0.28;
constexpr double kWiggleMm = 4;      // largest displacement of a wiggled patch
constexpr int kSliderSteps = 10;     // slider ticks per degree
constexpr double kSeamMm = 0.01;     // overlap of a patch's rectangles
constexpr double kSheetGapMm = 0.25; // drawn gap between pressed sheets of the closed card

// Left drag orbits the camera about the card, the wheel zooms; keys are swallowed, since VTK's
// defaults would quit ('e'), reset or switch to wireframe.
class OrbitStyle : public vtkInteractorStyle {
public:
    static OrbitStyle* New();
    vtkTypeMacro(OrbitStyle, vtkInteractorStyle)

        std::function<void(int, int)> orbit; // pixel deltas, VTK display axes (y up)
    std::function<void(double)> zoom;

    void OnLeftButtonDown() override
    {
        pressed = true;
        const int* p = Interactor->GetEventPosition();
        lastX = p[0];
        lastY = p[1];
    }
    void OnLeftButtonUp() override { pressed = false; }
    void OnMouseMove() override
    {
        if (!pressed) return;
        const int* p = Interactor->GetEventPosition();
        if (orbit) orbit(p[0] - lastX, p[1] - lastY);
        lastX = p[0];
        lastY = p[1];
    }
    void OnMouseWheelForward() override
    {
        if (zoom) zoom(kZoomPerNotch);
    }
    void OnMouseWheelBackward() override
    {
        if (zoom) zoom(1 / kZoomPerNotch);
    }
    void OnMiddleButtonDown() override {}
    void OnRightButtonDown() override {}
    void OnChar() override {}
    void OnKeyPress() override {}

private:
    bool pressed = false;
    int lastX = 0, lastY = 0;
};
vtkStandardNewMacro(OrbitStyle)

    QColor toQColor(const ex::Rgb& c)
{
    return QColor::fromRgbF(float(c.r), float(c.g), float(c.b));
}

void setMatrix(vtkMatrix4x4* out, const Mat4& m)
{
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            out->SetElement(r, c, m(r, c));
}

// One patch on screen: its panel, its cut edges and the folds it carries, all in sheet
// coordinates (x, v, 0); the pose is the actors' user matrix. Each actor draws a polydata of its own
// that shares the picture's arrays: a new card's picture is copied into it (shallowly), so the actor,
// its mapper and the mapper's shaders stay from card to card.
struct PatchActors {
    vtkSmartPointer<vtkActor> panel, edges, folds;
    QColor colour;
};

} // namespace

struct PreviewPicture {
    struct Panel {
        // The three share the patch's points, in sheet coordinates (x, v, 0).
        vtkSmartPointer<vtkPolyData> panel, edges, folds;  ///< Its rectangles; its cut edges; its folds, coloured per cell.
        QColor colour;  ///< Before lighting and highlights (PopupPreview::patchColour).
    };
    std::vector<Panel> patches;  ///< Per patch of the layout.
};

namespace {

// Boundaries of each patch's pixels that are cuts (not folds), merged along rows and columns: each
// drawn on both sides' patches. One pass in the map's row order; a pixel that repeats the row above
// costs one comparison.
template <typename Line> void addCutEdges(const SheetLayout& layout, Line&& line, std::vector<vtkSmartPointer<vtkCellArray>>& cells)
{
    const LabelMap& s = layout.sheet;
    const int w = s.width, h = s.height;
    const auto n = static_cast<int>(cells.size());
    std::vector<std::vector<std::pair<int, int>>> foldsAt(static_cast<std::size_t>(h) + 1);  // (lower, higher id) by boundary row
    for (const Fold& f : layout.folds) {
        const long row = std::lround((layout.card.heightMm / 2 - f.vMm) * layout.card.pxPerMm);
        if (row >= 0 && row <= h)
            foldsAt[static_cast<std::size_t>(row)].push_back(
                {std::min(f.verticalPatch, f.horizontalPatch), std::max(f.verticalPatch, f.horizontalPatch)});
    }
    const auto patch = [n](int id) { return id >= 0 && id < n ? id : -1; };
    struct Run {
        int owner = -1, start = -1;
    };
    // A run on one side of a boundary goes on while the same patch owns it; a change ends it.
    const auto step = [&](Run& run, int id, int at, auto&& draw) {
        if (id == run.owner) return;
        if (run.owner >= 0) draw(run.owner, run.start, at);
        run.owner = id;
        run.start = at;
    };
    std::vector<std::array<Run, 2>> across(static_cast<std::size_t>(w) + 1);  // boundary columns, by side
    for (int r = 0; r <= h; ++r) {
        const std::int32_t* up = r > 0 ? s.data() + s.index(0, r - 1) : nullptr;
        const std::int32_t* row = r < h ? s.data() + s.index(0, r) : nullptr;
        const auto& folds = foldsAt[static_cast<std::size_t>(r)];
        const auto cut = [&](int self, int other) {
            if (patch(self) < 0 || self == other) return -1;
            const std::pair<int, int> pair{std::min(self, other), std::max(self, other)};
            return std::find(folds.begin(), folds.end(), pair) == folds.end() ? self : -1;
        };
        const auto alongRow = [&](int id, int from, int to) {
            line(cells[static_cast<std::size_t>(id)], static_cast<std::size_t>(id), layout.xOfColumnLeft(from),
                 layout.vOfRowTop(r), layout.xOfColumnLeft(to), layout.vOfRowTop(r));
        };
        std::array<Run, 2> along;  // the boundary between rows r − 1 and r, by side
        for (int c = 0; c <= w; ++c) {
            // Where this row repeats the one above (pixels c − 1 and c alike), no run starts or
            // ends: skip to the next pixel that differs.
            if (up && row && c > 0 && along[0].owner < 0 && along[1].owner < 0 && up[c - 1] == row[c - 1]) {
                int next = c;
                while (next < w && up[next] == row[next]) ++next;
                c = next;
            }
            const int above = up && c < w ? up[c] : -1, here = row && c < w ? row[c] : -1;
            const bool same = above == here;
            step(along[0], same ? -1 : cut(above, here), c, alongRow);
            step(along[1], same ? -1 : cut(here, above), c, alongRow);
            // Between columns c − 1 and c every boundary is a cut.
            const int left = row && c > 0 ? row[c - 1] : -1;
            const bool inside = left == here;
            const auto down = [&](int id, int from, int to) {
                line(cells[static_cast<std::size_t>(id)], static_cast<std::size_t>(id), layout.xOfColumnLeft(c),
                     layout.vOfRowTop(from), layout.xOfColumnLeft(c), layout.vOfRowTop(to));
            };
            std::array<Run, 2>& column = across[static_cast<std::size_t>(c)];
            step(column[0], inside ? -1 : patch(left), r, down);
            step(column[1], inside ? -1 : patch(here), r, down);
        }
    }
}

} // namespace

// Panels from the sheet raster, pixel rectangles merged per patch (as the layout view draws them).
std::shared_ptr<const PreviewPicture> previewPictureOf(const SheetLayout& layout)
{
    const auto n = layout.patches.size();
    std::vector<vtkSmartPointer<vtkPoints>> points(n);
    std::vector<vtkSmartPointer<vtkCellArray>> quads(n), cutLines(n), foldLines(n);
    std::vector<vtkSmartPointer<vtkUnsignedCharArray>> foldColours(n);
    for (std::size_t i = 0; i < n; ++i) {
        points[i] = vtkSmartPointer<vtkPoints>::New();
        quads[i] = vtkSmartPointer<vtkCellArray>::New();
        cutLines[i] = vtkSmartPointer<vtkCellArray>::New();
        foldLines[i] = vtkSmartPointer<vtkCellArray>::New();
        foldColours[i] = vtkSmartPointer<vtkUnsignedCharArray>::New();
        foldColours[i]->SetNumberOfComponents(3);
    }
    auto point = [&](std::size_t patch, double x, double v) { return points[patch]->InsertNextPoint(x, v, 0); };
    auto line = [&](vtkCellArray* cells, std::size_t patch, double x0, double v0, double x1, double v1) {
        const vtkIdType ids[2] = {point(patch, x0, v0), point(patch, x1, v1)};
        cells->InsertNextCell(2, ids);
    };
    for (const ex::PixelRect& rect : ex::patchRects(layout.sheet)) {
        if (rect.patch < 0 || static_cast<std::size_t>(rect.patch) >= n) continue;
        const auto i = static_cast<std::size_t>(rect.patch);
        // Rectangles overlap by a hair: where they meet in T-junctions rasterisation would
        // otherwise leave pinholes in the paper.
        const double x0 = layout.xOfColumnLeft(rect.c0) - kSeamMm, x1 = layout.xOfColumnLeft(rect.c1) + kSeamMm;
        const double v0 = layout.vOfRowTop(rect.r1) - kSeamMm, v1 = layout.vOfRowTop(rect.r0) + kSeamMm;
        const vtkIdType ids[4] = {point(i, x0, v0), point(i, x1, v0), point(i, x1, v1), point(i, x0, v1)};
        quads[i]->InsertNextCell(4, ids);
    }
    addCutEdges(layout, line, cutLines);
    for (const Fold& f : layout.folds) {
        const auto i = static_cast<std::size_t>(f.verticalPatch);
        if (i >= n) continue;
        line(foldLines[i], i, f.x0Mm, f.vMm, f.x1Mm, f.vMm);
        const QColor c = toQColor(f.kind == FoldKind::Mountain ? ex::kMountainColour : ex::kValleyColour);
        foldColours[i]->InsertNextTuple3(c.red(), c.green(), c.blue());
    }

    const auto shades = ex::patchShades(layout);
    auto out = std::make_shared<PreviewPicture>();
    out->patches.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        PreviewPicture::Panel& panel = out->patches[i];
        panel.colour = i < shades.size() && shades[i] ? toQColor(*shades[i]) : PopupPreview::paperColour();
        auto makeData = [&](vtkCellArray* polys, vtkCellArray* lines) {
            auto data = vtkSmartPointer<vtkPolyData>::New();
            data->SetPoints(points[i]);
            if (polys) data->SetPolys(polys);
            if (lines) data->SetLines(lines);
            return data;
        };
        panel.panel = makeData(quads[i], nullptr);
        panel.edges = makeData(nullptr, cutLines[i]);
        panel.folds = makeData(nullptr, foldLines[i]);
        panel.folds->GetCellData()->SetScalars(foldColours[i]);
    }
    return out;
}

struct PopupPreview::Private {
    PopupPreview* q;
    VtkOpenGLWidget* gl = nullptr;
    QSlider* slider = nullptr;
    QDoubleSpinBox* spin = nullptr;
    QPushButton* play = nullptr;
    QTimer playTimer, wiggleTimer;
    QElapsedTimer playClock;

    std::shared_ptr<const CardResult> card = std::make_shared<const CardResult>();  // shared, not copied
    std::shared_ptr<const PreviewPicture> picture = std::make_shared<const PreviewPicture>();  // of card's layout
    const SheetLayout& layout() const { return card->layout; }
    const LinkageResult& linkage() const { return card->stability.linkage; }
    bool hasCard() const { return layout().patches.size() >= 2; }
    double angleDeg = 90;
    double playDirection = 1;
    std::vector<PatchActors> actors;
    CardPose pose;

    std::vector<int> moving;
    int highlighted = 0;               // card layer shown highlighted, 0 none
    std::vector<int> own, holding;     // its patches, and the horizontal ones hinged to them
    std::vector<Mat4> wiggleRate; // per moving patch: displacement per unit of the wiggle, as a matrix − I
    double wigglePhase = 0;

    vtkNew<OrbitStyle> style;

    explicit Private(PopupPreview* owner) : q(owner) {}

    vtkRenderer* renderer() const { return gl->renderer(); }

    void buildScene()
    {
        vtkRenderer* r = renderer();
        r->GradientBackgroundOn();
        // Neutral greys: no lit shade of the warm paper or of the blue layers is a grey.
        r->SetBackground(0.34, 0.34, 0.34);  // bottom
        r->SetBackground2(0.72, 0.72, 0.72); // top
        // A headlight and a light from above the card, half each: panels facing either are lit,
        // and ambient + diffuse never exceeds the base colour.
        vtkNew<vtkLight> head, above;
        head->SetLightTypeToHeadlight();
        head->SetIntensity(0.5);
        above->SetLightTypeToSceneLight();
        above->SetPositional(false);
        above->SetPosition(0.3, 1.0, 0.6);
        above->SetFocalPoint(0, 0, 0);
        above->SetIntensity(0.5);
        r->AddLight(head);
        r->AddLight(above);
        // Lines lie on their panels: push the polygons back so folds and cuts stay visible.
        vtkMapper::SetResolveCoincidentTopologyToPolygonOffset();
        style->orbit = [this](int dx, int dy) {
            vtkCamera* cam = renderer()->GetActiveCamera();
            cam->Azimuth(-dx * kDegPerPixel);
            cam->Elevation(-dy * kDegPerPixel);
            cam->OrthogonalizeViewUp();
            renderer()->ResetCameraClippingRange();
            gl->requestRender();
        };
        style->zoom = [this](double f) {
            renderer()->GetActiveCamera()->Dolly(f);
            renderer()->ResetCameraClippingRange();
            gl->requestRender();
        };
        gl->interactor()->SetInteractorStyle(style);
    }

    // The picture's panels as actors: only mappers, actors and colours are made here, on the GUI thread,
    // and only for the patches the last card did not have; the others take the new panels' arrays.
    void buildPatches()
    {
        const auto n = picture->patches.size();
        for (std::size_t i = n; i < actors.size(); ++i)
            for (vtkActor* a : {actors[i].panel.Get(), actors[i].edges.Get(), actors[i].folds.Get()}) renderer()->RemoveActor(a);
        const std::size_t kept = std::min(n, actors.size());
        actors.resize(n);
        auto makeActor = [&] {
            vtkNew<vtkPolyDataMapper> mapper;
            mapper->SetInputData(vtkSmartPointer<vtkPolyData>::New());
            auto actor = vtkSmartPointer<vtkActor>::New();
            actor->SetMapper(mapper);
            renderer()->AddActor(actor);
            return actor;
        };
        for (std::size_t i = kept; i < n; ++i) {
            PatchActors& a = actors[i];
            a.panel = makeActor();
            a.panel->GetMapper()->ScalarVisibilityOff();
            vtkProperty* p = a.panel->GetProperty();
            // Matte paper: ambient + diffuse ≤ 1 keeps the lit colour a multiple of the base colour.
            p->SetAmbient(0.45);
            p->SetDiffuse(0.55);
            p->SetSpecular(0.0);
            a.edges = makeActor();
            a.edges->GetMapper()->ScalarVisibilityOff();
            a.edges->GetProperty()->SetColor(0.18, 0.18, 0.2);
            a.edges->GetProperty()->SetLineWidth(1.2f);
            a.edges->GetProperty()->LightingOff();
            a.folds = makeActor();
            a.folds->GetMapper()->SetScalarModeToUseCellData();
            a.folds->GetProperty()->SetLineWidth(2.0f);
            a.folds->GetProperty()->LightingOff();
        }
        const auto show = [](vtkActor* actor, vtkPolyData* data) {
            vtkPolyData::SafeDownCast(actor->GetMapper()->GetInputDataObject(0, 0))->ShallowCopy(data);
        };
        for (std::size_t i = 0; i < n; ++i) {
            const PreviewPicture::Panel& panel = picture->patches[i];
            PatchActors& a = actors[i];
            a.colour = panel.colour;
            show(a.panel, panel.panel);
            show(a.edges, panel.edges);
            show(a.folds, panel.folds);
            applyColour(i);
        }
    }

    bool isMoving(std::size_t patch) const
    {
        return std::find(moving.begin(), moving.end(), static_cast<int>(patch)) != moving.end();
    }

    void applyColour(std::size_t i)
    {
        const QColor c = q->patchColour(static_cast<int>(i));
        actors[i].panel->GetProperty()->SetColor(c.redF(), c.greenF(), c.blueF());
    }

    void fitCamera()
    {
        const double w = layout().card.widthMm, h = layout().card.heightMm / 2;
        vtkCamera* cam = renderer()->GetActiveCamera();
        cam->ParallelProjectionOff();
        cam->SetViewAngle(30);
        cam->SetFocalPoint(0, h * 0.25, h * 0.3);
        cam->SetPosition(0.55 * h, h * 0.25 + 0.75 * h, h * 0.3 + 1.6 * h); // front, right, above
        cam->SetViewUp(0, 1, 0);
        // The ground sweeps from the backdrop (0°) to below the fold (180°): frame all of it.
        double bounds[6] = {-w / 2, w / 2, -0.5 * h, h, 0, h};
        renderer()->ResetCamera(bounds);
        cam->Zoom(1.12);
        renderer()->ResetCameraClippingRange(bounds);
    }

    void applyPose()
    {
        if (!hasCard()) return;
        pose = poseAt(layout(), angleDeg);
        const double wiggle = std::sin(wigglePhase);
        // Near 0° every patch lies in z = 0: stack them as the paper does (backdrop, pop-ups,
        // ground on top), a hair apart, so the picture shows the closed card and not depth fighting.
        const double gap = kSheetGapMm * std::max(0.0, std::cos(angleDeg * std::numbers::pi / 180));
        for (std::size_t i = 0; i < actors.size(); ++i) {
            Mat4 m = pose.patches[i].sheetToCard;
            const PatchKind kind = layout().patches[i].kind;
            m(2, 3) += kind == PatchKind::Backdrop ? 0.0 : kind == PatchKind::Ground ? 2 * gap : gap;
            const auto it = std::find(moving.begin(), moving.end(), static_cast<int>(i));
            if (it != moving.end()) {
                const Mat4& rate = wiggleRate[static_cast<std::size_t>(it - moving.begin())];
                Mat4 shift = Mat4::identity();
                for (std::size_t k = 0; k < 16; ++k)
                    shift.m[k] += wiggle * rate.m[k];
                m = shift * m;
            }
            vtkNew<vtkMatrix4x4> vm;
            setMatrix(vm, m);
            for (vtkActor* a : {actors[i].panel.Get(), actors[i].edges.Get(), actors[i].folds.Get()})
                a->SetUserMatrix(vm);
        }
        gl->requestRender();
    }

    // First-order motion of patch i in a linkage mode, as a matrix − I acting on card points:
    // a point (y, z) moves by (dy + dθ·z, dz − dθ·y), scaled so the patch moves kWiggleMm at most.
    Mat4 wiggleOf(int patch)
    {
        Mat4 rate;
        rate.m.fill(0);
        const auto i = static_cast<std::size_t>(patch);
        const std::array<double, 3>* motion = nullptr;
        for (const auto& mode : linkage().modes)
            if (i < mode.size() && std::abs(mode[i][0]) + std::abs(mode[i][1]) + std::abs(mode[i][2]) > 1e-9) {
                motion = &mode[i];
                break;
            }
        const CardPose working = poseAt(layout(), 90);
        double dz = 0, dy = 0, dtheta = 0;
        if (motion) {
            dz = (*motion)[0];
            dy = (*motion)[1];
            dtheta = (*motion)[2];
        } else {
            const Vec3 nrm = working.patches[i].normal();
            dy = nrm.y;
            dz = nrm.z;
        }
        rate(1, 2) = dtheta;
        rate(1, 3) = dy;
        rate(2, 1) = -dtheta;
        rate(2, 3) = dz;
        // Largest displacement over the patch's corners, at the working pose.
        double largest = 0;
        for (const ex::PixelRect& r : ex::patchRects(layout().sheet)) {
            if (r.patch != patch) continue;
            for (int corner = 0; corner < 4; ++corner) {
                const double x = layout().xOfColumnLeft(corner % 2 ? r.c1 : r.c0);
                const double v = layout().vOfRowTop(corner / 2 ? r.r1 : r.r0);
                const Vec3 p = working.patches[i].map(x, v);
                largest = std::max(largest, std::hypot(dy + dtheta * p.z, dz - dtheta * p.y));
            }
        }
        const double scale = largest > 0 ? kWiggleMm / largest : 0;
        for (double& e : rate.m)
            e *= scale;
        return rate;
    }

    void syncControls()
    {
        const QSignalBlocker b1(slider), b2(spin);
        slider->setValue(static_cast<int>(std::lround(angleDeg * kSliderSteps)));
        spin->setValue(angleDeg);
    }
};

PopupPreview::PopupPreview(QWidget* parent) : QWidget(parent), d(std::make_unique<Private>(this))
{
    d->gl = new VtkOpenGLWidget(this);
    d->gl->setMinimumSize(320, 240);
    d->gl->setToolTip(tr("Drag to orbit, scroll to zoom."));

    d->slider = new QSlider(Qt::Horizontal, this);
    d->slider->setObjectName(QStringLiteral("openingSlider"));
    d->slider->setRange(0, 180 * kSliderSteps);
    d->slider->setPageStep(15 * kSliderSteps);
    d->slider->setToolTip(tr("0\u00b0: closed flat; 90\u00b0: the working pose; 180\u00b0: flat open"));
    d->spin = new QDoubleSpinBox(this);
    d->spin->setObjectName(QStringLiteral("openingAngle"));
    d->spin->setRange(0, 180);
    d->spin->setDecimals(1);
    d->spin->setSingleStep(5);
    d->spin->setSuffix(tr("\u00b0"));
    d->spin->setKeyboardTracking(false);
    d->play = new QPushButton(tr("Play"), this);
    d->play->setObjectName(QStringLiteral("playButton"));
    d->play->setCheckable(true);
    d->play->setToolTip(tr("Open and close the card"));

    auto* controls = new QHBoxLayout;
    controls->addWidget(new QLabel(tr("Opening:"), this));
    controls->addWidget(d->slider, 1);
    controls->addWidget(d->spin);
    controls->addWidget(d->play);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(d->gl, 1);
    layout->addLayout(controls);

    connect(d->slider, &QSlider::valueChanged, this, [this](int v) { setAngle(double(v) / kSliderSteps); });
    connect(d->spin, &QDoubleSpinBox::valueChanged, this, &PopupPreview::setAngle);
    connect(d->play, &QPushButton::toggled, this, &PopupPreview::setPlaying);

    d->playTimer.setInterval(kFrameMs);
    connect(&d->playTimer, &QTimer::timeout, this, [this] {
        const double step = std::min(double(d->playClock.restart()) * kPlayDegPerMs, kPlayMaxStepDeg);
        double next = d->angleDeg + d->playDirection * step;
        if (next >= 180 || next <= 0) {
            next = std::clamp(next, 0.0, 180.0);
            d->playDirection = -d->playDirection;
        }
        setAngle(next);
    });
    d->wiggleTimer.setInterval(kFrameMs);
    connect(&d->wiggleTimer, &QTimer::timeout, this, [this] {
        d->wigglePhase = std::fmod(d->wigglePhase + kWiggleRadPerFrame, 2 * std::numbers::pi);
        d->applyPose();
    });

    d->buildScene();
    d->syncControls();
}

PopupPreview::~PopupPreview() = default;

void PopupPreview::setCard(const CardResult& card)
{
    setCard(std::make_shared<const CardResult>(card));
}

void PopupPreview::setCard(std::shared_ptr<const CardResult> card)
{
    setCard(std::move(card), nullptr);
}

void PopupPreview::setCard(std::shared_ptr<const CardResult> card, std::shared_ptr<const PreviewPicture> picture)
{
    d->card = card ? std::move(card) : std::make_shared<const CardResult>();
    d->picture = picture ? std::move(picture) : previewPictureOf(d->card->layout);
    d->moving.clear();
    d->wiggleRate.clear();
    d->wiggleTimer.stop();
    d->highlighted = 0;
    d->own.clear();
    d->holding.clear();
    d->buildPatches();
    d->fitCamera();
    d->applyPose();
}

double PopupPreview::angle() const
{
    return d->angleDeg;
}
bool PopupPreview::playing() const
{
    return d->playTimer.isActive();
}
std::vector<int> PopupPreview::motionPatches() const
{
    return d->moving;
}
VtkOpenGLWidget* PopupPreview::vtkWidget() const
{
    return d->gl;
}

QColor PopupPreview::paperColour()
{
    return {247, 244, 236};
} // warm white card stock
QColor PopupPreview::motionColour()
{
    return {226, 58, 40};
}

QColor PopupPreview::selectionColour()
{
    return {255, 170, 60};
}
QColor PopupPreview::holdColour()
{
    return {70, 200, 110};
}

QColor PopupPreview::patchColour(int patch) const
{
    if (patch < 0 || static_cast<std::size_t>(patch) >= d->actors.size()) return paperColour();
    if (d->isMoving(static_cast<std::size_t>(patch))) return motionColour();
    const auto in = [patch](const std::vector<int>& v) { return std::find(v.begin(), v.end(), patch) != v.end(); };
    if (in(d->own)) return selectionColour();
    if (in(d->holding)) return holdColour();
    return d->actors[static_cast<std::size_t>(patch)].colour;
}

void PopupPreview::highlightLayer(int layer)
{
    std::vector<int> before = d->own;
    before.insert(before.end(), d->holding.begin(), d->holding.end());
    d->highlighted = 0;
    d->own.clear();
    d->holding.clear();
    if (layer > 0 && d->hasCard()) {
        for (const Patch& p : d->layout().patches)
            if (p.kind == PatchKind::Layer && p.layer == layer) d->own.push_back(p.id);
        if (!d->own.empty()) d->highlighted = layer;
        for (const Fold& f : d->layout().folds)
            if (std::find(d->own.begin(), d->own.end(), f.verticalPatch) != d->own.end()
                && std::find(d->holding.begin(), d->holding.end(), f.horizontalPatch) == d->holding.end())
                d->holding.push_back(f.horizontalPatch);
    }
    for (int id : before)
        if (id >= 0 && static_cast<std::size_t>(id) < d->actors.size()) d->applyColour(static_cast<std::size_t>(id));
    for (const std::vector<int>* v : {&d->own, &d->holding})
        for (int id : *v)
            if (static_cast<std::size_t>(id) < d->actors.size()) d->applyColour(static_cast<std::size_t>(id));
    d->applyPose();
}

int PopupPreview::highlightedLayer() const
{
    return d->highlighted;
}
std::vector<int> PopupPreview::highlightedPatches() const
{
    return d->own;
}
std::vector<int> PopupPreview::holdingPatches() const
{
    return d->holding;
}

void PopupPreview::setAngle(double degrees)
{
    if (!std::isfinite(degrees)) return;
    degrees = std::clamp(degrees, 0.0, 180.0);
    if (degrees == d->angleDeg) return;
    d->angleDeg = degrees;
    d->syncControls();
    d->applyPose();
    emit angleChanged(degrees);
}

void PopupPreview::setPlaying(bool on)
{
    if (on == playing()) return;
    if (on) {
        if (d->angleDeg >= 180) d->playDirection = -1;
        if (d->angleDeg <= 0) d->playDirection = 1;
        d->playClock.start();
        d->playTimer.start();
    } else {
        d->playTimer.stop();
    }
    {
        const QSignalBlocker b(d->play);
        d->play->setChecked(on);
        d->play->setText(on ? tr("Pause") : tr("Play"));
    }
    emit playingChanged(on);
}

void PopupPreview::showMotion(const std::vector<int>& patchIds)
{
    const std::vector<int> before = d->moving;
    d->moving.clear();
    d->wiggleRate.clear();
    for (int id : patchIds)
        if (id >= 0 && static_cast<std::size_t>(id) < d->actors.size() && !d->isMoving(static_cast<std::size_t>(id)))
            d->moving.push_back(id);
    for (int id : d->moving)
        d->wiggleRate.push_back(d->wiggleOf(id));
    for (int id : before)
        d->applyColour(static_cast<std::size_t>(id));
    for (int id : d->moving)
        d->applyColour(static_cast<std::size_t>(id));
    d->wigglePhase = 0;
    if (d->moving.empty()) {
        d->wiggleTimer.stop();
    } else {
        setPlaying(false);
        setAngle(90); // linkage modes are motions of the working pose
        d->wiggleTimer.start();
    }
    d->applyPose();
}

} // namespace origamic::ui
