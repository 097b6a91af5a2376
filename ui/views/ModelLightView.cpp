#include "views/ModelLightView.h"

#include "views/VerticalScrollArea.h"
#include "vtk/VtkOpenGLWidget.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkIdTypeArray.h>
#include <vtkInteractorStyle.h>
#include <vtkLookupTable.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

namespace origamic::ui {

namespace {

constexpr double kDegPerPixel = 0.4;      // model rotation speed of a left drag
constexpr double kViewMargin = 0.02;      // keeps the backdrop outline inside the viewport
constexpr double kSunPickRadiusPx = 14;   // a press this close to the sun drags the light
constexpr double kDepthStepMm = 1.0;      // a wheel notch moves the model this far along z
constexpr double kFineDepthStepMm = 0.1;  // with shift

// Forwards the left button and motion to the view; everything else is swallowed, since the default
// keys would reset or spin the camera away from the card's front view ('r', 'e' quits, ...).
class CardStyle : public vtkInteractorStyle {
public:
    static CardStyle* New();
    vtkTypeMacro(CardStyle, vtkInteractorStyle)

    std::function<void(int, int, bool)> press;  // display x, y (VTK: y up), shift held
    std::function<void(int, int)> pressMove;    // right button: move the model
    std::function<void(int, int)> drag;
    std::function<void()> release;
    std::function<void(int, bool)> wheel;     // +1 a notch forward (towards the viewer), −1 back; shift held

    void OnLeftButtonDown() override
    {
        const int* p = Interactor->GetEventPosition();
        if (press) press(p[0], p[1], Interactor->GetShiftKey() != 0);
    }
    void OnLeftButtonUp() override
    {
        if (release) release();
    }
    void OnMouseMove() override
    {
        const int* p = Interactor->GetEventPosition();
        if (drag) drag(p[0], p[1]);
    }
    void OnMiddleButtonDown() override {}
    void OnRightButtonDown() override
    {
        const int* p = Interactor->GetEventPosition();
        if (pressMove) pressMove(p[0], p[1]);
    }
    void OnRightButtonUp() override
    {
        if (release) release();
    }
    void OnMouseWheelForward() override
    {
        if (wheel) wheel(1, Interactor->GetShiftKey() != 0);
    }
    void OnMouseWheelBackward() override
    {
        if (wheel) wheel(-1, Interactor->GetShiftKey() != 0);
    }
    void OnChar() override {}
    void OnKeyPress() override {}
};
vtkStandardNewMacro(CardStyle)

Mat4 rotationAbout(int axis, double degrees)
{
    const double a = degrees * std::numbers::pi / 180.0;
    const double c = std::cos(a), s = std::sin(a);
    Mat4 r;
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;  // right-handed: x turns y to z, y turns z to x
    r(i, i) = c;
    r(i, j) = -s;
    r(j, i) = s;
    r(j, j) = c;
    return r;
}

Mat4 translation(const Vec3& t)
{
    Mat4 m;
    m(0, 3) = t.x;
    m(1, 3) = t.y;
    m(2, 3) = t.z;
    return m;
}

// Angles shown in the fields stay in (-180, 180] however far the user drags.
double wrapDegrees(double a)
{
    a = std::fmod(a, 360.0);
    if (a > 180) a -= 360;
    if (a <= -180) a += 360;
    return a;
}

void setColor(vtkProperty* p, const QColor& c) { p->SetColor(c.redF(), c.greenF(), c.blueF()); }

QDoubleSpinBox* makeSpin(double lo, double hi, double step, int decimals, bool wraps, const QString& suffix)
{
    auto* s = new QDoubleSpinBox;
    s->setRange(lo, hi);
    s->setSingleStep(step);
    s->setDecimals(decimals);
    s->setWrapping(wraps);
    s->setSuffix(suffix);
    s->setKeyboardTracking(false);  // react on Enter / arrows, not on every typed digit
    s->setAccelerated(true);
    s->setMinimumWidth(s->sizeHint().width());  // a narrow dock must not cut the numbers short
    return s;
}

} // namespace

struct ModelLightView::Private {
    ModelLightView* q;
    VtkOpenGLWidget* gl = nullptr;

    ModelLightScene scene;
    std::shared_ptr<const Mesh> drawn;  ///< scene.drawn or else scene.mesh, given normals where it had none.
    std::shared_ptr<const Mesh> dragged;  ///< scene.dragged, given normals where it had none.
    bool coarse = false;  ///< a drag is drawing the coarser copies
    Vec3 rotationDeg;
    Vec3 lightDir = normalized(Vec3{-0.45, 0.75, 0.5});  // the shape stage's default light
    double k = 0.5;
    bool lightDragMode = false;
    bool hasModel = false;
    Mat4 modelToCard;
    Vec3 centre{0, 50, 10};  // card-space centre of the placed model, where the light arrow starts
    double handleLength = 30;

    enum class Drag { None, Rotate, Light, Move } dragging = Drag::None;
    int pressX = 0, pressY = 0;
    Vec3 pressRotation;

    vtkNew<vtkPolyData> model;
    vtkNew<vtkPolyDataMapper> modelMapper;
    vtkNew<vtkActor> modelActor;
    vtkNew<vtkLookupTable> shadeTable;
    vtkNew<vtkPolyData> context;  // the scene's other models
    vtkNew<vtkActor> contextActor;
    vtkNew<vtkPlaneSource> backdrop;
    vtkNew<vtkActor> backdropActor;
    vtkNew<vtkPlaneSource> ground;
    vtkNew<vtkActor> groundActor;
    vtkNew<vtkArrowSource> arrow;
    vtkNew<vtkActor> arrowActor;
    vtkNew<vtkSphereSource> sun;
    vtkNew<vtkActor> sunActor;
    vtkNew<vtkRenderer> handleLayer;  // drawn over the model, so the handle is never hidden inside it
    vtkNew<CardStyle> style;

    QDoubleSpinBox* rot[3] = {};
    QDoubleSpinBox* lightSpin[3] = {};
    QDoubleSpinBox* kSpin = nullptr;
    QCheckBox* lightModeBox = nullptr;
    QLabel* simplified = nullptr;  ///< Says when the drawn mesh is a lighter copy of the card's.

    explicit Private(ModelLightView* owner) : q(owner) {}

    vtkRenderer* renderer() const { return gl->renderer(); }

    const Mesh& meshDrawn() const { return coarse && dragged ? *dragged : *drawn; }
    static const Mesh& otherDrawn(const ModelLightScene::Other& o, bool coarse) { return coarse && o.dragged ? *o.dragged : *o.mesh; }

    static std::shared_ptr<const Mesh> withNormals(std::shared_ptr<const Mesh> mesh)
    {
        if (!mesh || mesh->normals.size() == mesh->positions.size()) return mesh;
        auto copy = std::make_shared<Mesh>(*mesh);
        copy->computeNormals();
        return copy;
    }

    // A drag draws the coarser copies (a frame of a 100,000-triangle copy takes 49 ms under software
    // GL), the release the finer ones again.
    void setCoarse(bool on)
    {
        const bool anyCopy = (hasModel && dragged)
            || std::any_of(scene.context.begin(), scene.context.end(), [](const auto& o) { return o.dragged != nullptr; });
        if (on == coarse || (on && !anyCopy)) return;
        coarse = on;
        model->SetPolys(nullptr);  // the other copy's triangles
        rebuildModel();
        rebuildContext();
        gl->requestRender();
    }

    void buildPipeline()
    {
        // Two table entries split at k: scalars are n.l and the table spans [k-1, k+1].
        shadeTable->SetNumberOfTableValues(2);
        const QColor dark = darkColor(), lit = litColor();
        shadeTable->SetTableValue(0, dark.redF(), dark.greenF(), dark.blueF(), 1.0);
        shadeTable->SetTableValue(1, lit.redF(), lit.greenF(), lit.blueF(), 1.0);
        shadeTable->SetTableRange(k - 1, k + 1);

        modelMapper->SetInputData(model);
        modelMapper->SetLookupTable(shadeTable);
        modelMapper->UseLookupTableScalarRangeOn();
        modelMapper->SetScalarModeToUsePointData();
        modelMapper->SetColorModeToMapScalars();
        modelMapper->ScalarVisibilityOn();
        // Interpolate n.l, then look it up: the lit/dark border runs through triangles, not along edges.
        modelMapper->InterpolateScalarsBeforeMappingOn();
        modelActor->SetMapper(modelMapper);
        // Unlit flat colours: the preview shows the two-level mask itself, as the pipeline computes it.
        modelActor->GetProperty()->SetAmbient(1.0);
        modelActor->GetProperty()->SetDiffuse(0.0);
        modelActor->GetProperty()->SetSpecular(0.0);
        modelActor->SetVisibility(false);

        auto faint = [](vtkActor* actor, vtkPlaneSource* plane) {
            vtkNew<vtkPolyDataMapper> m;
            m->SetInputConnection(plane->GetOutputPort());
            actor->SetMapper(m);
            vtkProperty* p = actor->GetProperty();
            setColor(p, QColor(243, 243, 241));
            p->SetAmbient(1.0);
            p->SetDiffuse(0.0);
            p->EdgeVisibilityOn();
            p->SetEdgeColor(0.62, 0.64, 0.68);
            p->SetLineWidth(1.0);
            actor->PickableOff();
        };
        faint(backdropActor, backdrop);
        faint(groundActor, ground);

        vtkNew<vtkPolyDataMapper> arrowMapper;
        arrow->SetShaftResolution(24);
        arrow->SetTipResolution(32);
        arrowMapper->SetInputConnection(arrow->GetOutputPort());
        arrowActor->SetMapper(arrowMapper);
        setColor(arrowActor->GetProperty(), QColor(232, 150, 40));
        arrowActor->GetProperty()->SetSpecular(0.3);

        vtkNew<vtkPolyDataMapper> sunMapper;
        sun->SetThetaResolution(32);
        sun->SetPhiResolution(24);
        sunMapper->SetInputConnection(sun->GetOutputPort());
        sunActor->SetMapper(sunMapper);
        setColor(sunActor->GetProperty(), QColor(255, 204, 51));
        sunActor->GetProperty()->SetAmbient(0.45);
        sunActor->GetProperty()->SetDiffuse(0.7);

        vtkRenderer* r = renderer();
        r->GradientBackgroundOn();
        r->SetBackground(0.78, 0.81, 0.85);   // bottom
        r->SetBackground2(0.93, 0.94, 0.96);  // top
        r->AddActor(backdropActor);
        r->AddActor(groundActor);
        r->AddActor(modelActor);
        vtkNew<vtkPolyDataMapper> contextMapper;
        contextMapper->SetInputData(context);
        contextMapper->SetLookupTable(shadeTable);
        contextMapper->UseLookupTableScalarRangeOn();
        contextMapper->SetScalarModeToUsePointData();
        contextMapper->SetColorModeToMapScalars();
        contextMapper->ScalarVisibilityOn();
        contextMapper->InterpolateScalarsBeforeMappingOn();
        contextActor->SetMapper(contextMapper);
        contextActor->GetProperty()->SetAmbient(1.0);
        contextActor->GetProperty()->SetDiffuse(0.0);
        contextActor->GetProperty()->SetSpecular(0.0);
        contextActor->PickableOff();
        r->AddActor(contextActor);
        gl->renderWindow()->SetNumberOfLayers(2);
        handleLayer->SetLayer(1);
        handleLayer->SetActiveCamera(r->GetActiveCamera());
        handleLayer->InteractiveOff();
        handleLayer->AddActor(arrowActor);
        handleLayer->AddActor(sunActor);
        gl->renderWindow()->AddRenderer(handleLayer);

        vtkCamera* cam = r->GetActiveCamera();
        cam->ParallelProjectionOn();
        cam->SetViewUp(0, 1, 0);
        // The camera is re-fitted before every frame, so resizes keep the backdrop filling the view.
        r->AddObserver(vtkCommand::StartEvent, this, &Private::fitCamera);

        style->press = [this](int x, int y, bool shift) { onPress(x, y, shift); };
        style->pressMove = [this](int x, int y) {
            pressX = x;
            pressY = y;
            dragging = Drag::Move;
        };
        style->drag = [this](int x, int y) { onDrag(x, y); };
        style->release = [this] {
            dragging = Drag::None;
            setCoarse(false);
        };
        // Depth is invisible in the front view, so the wheel moves the model along z: 1 mm a notch, 0.1 with shift.
        style->wheel = [this](int notches, bool fine) { emit q->depthMoved(notches * (fine ? kFineDepthStepMm : kDepthStepMm)); };
        gl->interactor()->SetInteractorStyle(style);
    }

    void fitCamera(vtkObject*, unsigned long, void*)
    {
        vtkRenderer* r = renderer();
        const int* px = r->GetSize();
        const double aspect = px[1] > 0 ? double(px[0]) / px[1] : 1.0;
        const double w = scene.card.widthMm, h = scene.card.backdropHeightMm();
        const double halfHeight = std::max(h / 2, w / 2 / aspect) * (1 + kViewMargin);
        vtkCamera* cam = r->GetActiveCamera();
        const double distance = 4 * std::max(w, h) + 100;
        cam->SetFocalPoint(0, h / 2, 0);
        cam->SetPosition(0, h / 2, distance);  // looking along -z at the backdrop
        cam->SetViewUp(0, 1, 0);
        cam->SetParallelScale(halfHeight);
        cam->SetClippingRange(1, distance + 2 * std::max(w, h) + 100);
    }

    void layoutCard()
    {
        const double w = scene.card.widthMm, h = scene.card.backdropHeightMm();
        // A hair behind z = 0 so the model's back, which touches the backdrop, wins the depth test.
        const double behind = -0.002 * std::max(w, h);
        backdrop->SetOrigin(-w / 2, 0, behind);
        backdrop->SetPoint1(w / 2, 0, behind);
        backdrop->SetPoint2(-w / 2, h, behind);
        // The ground reaches as far forward as the backdrop is high; from the front it is a line.
        ground->SetOrigin(-w / 2, 0, 0);
        ground->SetPoint1(w / 2, 0, 0);
        ground->SetPoint2(-w / 2, 0, h);
    }

    Mat4 rotationMatrix() const
    {
        return rotationAbout(2, rotationDeg.z) * rotationAbout(1, rotationDeg.y) * rotationAbout(0, rotationDeg.x);
    }

    Mat4 computeModelToCard() const
    {
        if (!scene.modelToCard) {
            Placement p = scene.placement;
            p.rotationDeg = rotationDeg;
            return origamic::modelToCard(*scene.mesh, p, scene.card);
        }
        const Mat4& base = *scene.modelToCard;
        Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                std::numeric_limits<double>::infinity()};
        Vec3 hi = -lo;
        for (const Vec3& v : scene.mesh->positions) {
            const Vec3 c = base.transformPoint(v);
            lo = {std::min(lo.x, c.x), std::min(lo.y, c.y), std::min(lo.z, c.z)};
            hi = {std::max(hi.x, c.x), std::max(hi.y, c.y), std::max(hi.z, c.z)};
        }
        if (scene.mesh->positions.empty()) return base;
        const Vec3 mid = (lo + hi) * 0.5;
        return translation(mid) * rotationMatrix() * translation(-mid) * base;
    }

    // The scene's other models on the card, with card-space normals: they are shaded like the edited
    // one, because the pipeline shades the whole scene with the one light.
    void rebuildContext()
    {
        std::size_t n = 0, triangles = 0;
        for (const ModelLightScene::Other& o : scene.context) {
            n += otherDrawn(o, coarse).positions.size();
            triangles += otherDrawn(o, coarse).triangles.size();
        }
        vtkNew<vtkFloatArray> xyz, normals;
        sized(xyz, n);
        sized(normals, n);
        normals->SetName("Normals");
        vtkNew<vtkIdTypeArray> corners;
        corners->SetNumberOfValues(static_cast<vtkIdType>(3 * triangles));
        vtkIdType* out = corners->GetPointer(0);
        std::size_t base = 0;
        for (const ModelLightScene::Other& o : scene.context) {
            const Mesh& mesh = otherDrawn(o, coarse);
            toCardArrays(mesh, o.toCard, xyz->GetPointer(static_cast<vtkIdType>(3 * base)),
                         normals->GetPointer(static_cast<vtkIdType>(3 * base)));
            out = writeCorners(mesh, static_cast<vtkIdType>(base), out);
            base += mesh.positions.size();
        }
        vtkNew<vtkPoints> points;
        points->SetData(xyz);
        vtkNew<vtkCellArray> cells;
        cells->SetData(3, corners);
        context->SetPoints(points);
        context->SetPolys(cells);
        context->GetPointData()->SetNormals(normals);
        contextActor->SetVisibility(!scene.context.empty());
        updateShading();
    }

    // The triangles' corners, numbered from `base`, as one connectivity array of fixed-size cells.
    static vtkIdType* writeCorners(const Mesh& mesh, vtkIdType base, vtkIdType* out)
    {
        for (const auto& t : mesh.triangles)
            for (std::uint32_t corner : t) *out++ = base + corner;
        return out;
    }

    static void sized(vtkFloatArray* a, std::size_t tuples)
    {
        a->SetNumberOfComponents(3);
        a->SetNumberOfTuples(static_cast<vtkIdType>(tuples));
    }

    // Card-space positions and unit normals as floats, in place: per-point VTK calls take a second
    // on a mesh of millions. Returns the bounds {lo, hi}. Meshes without normals get zero ones.
    static std::array<Vec3, 2> toCardArrays(const Mesh& mesh, const Mat4& toCard, float* xyz, float* normal)
    {
        Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                std::numeric_limits<double>::infinity()};
        Vec3 hi = -lo;
        const bool hasNormals = mesh.normals.size() == mesh.positions.size();
        for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
            const Vec3 c = toCard.transformPoint(mesh.positions[i]);
            xyz[3 * i] = float(c.x);
            xyz[3 * i + 1] = float(c.y);
            xyz[3 * i + 2] = float(c.z);
            lo = {std::min(lo.x, c.x), std::min(lo.y, c.y), std::min(lo.z, c.z)};
            hi = {std::max(hi.x, c.x), std::max(hi.y, c.y), std::max(hi.z, c.z)};
            // The placement is a rotation times a uniform scale, so normals just rotate.
            const Vec3 n = hasNormals ? normalized(toCard.transformVector(mesh.normals[i])) : Vec3{};
            normal[3 * i] = float(n.x);
            normal[3 * i + 1] = float(n.y);
            normal[3 * i + 2] = float(n.z);
        }
        return {lo, hi};
    }

    void rebuildModel()
    {
        if (!hasModel) return;
        modelToCard = computeModelToCard();
        const Mesh& mesh = meshDrawn();
        vtkNew<vtkFloatArray> xyz, normals;
        sized(xyz, mesh.positions.size());
        sized(normals, mesh.positions.size());
        normals->SetName("Normals");
        const auto [lo, hi] = toCardArrays(mesh, modelToCard, xyz->GetPointer(0), normals->GetPointer(0));
        vtkNew<vtkPoints> points;
        points->SetData(xyz);
        model->SetPoints(points);
        model->GetPointData()->SetNormals(normals);
        if (!model->GetPolys() || model->GetPolys()->GetNumberOfCells() != vtkIdType(mesh.triangles.size())) {
            vtkNew<vtkIdTypeArray> corners;
            corners->SetNumberOfValues(static_cast<vtkIdType>(3 * mesh.triangles.size()));
            writeCorners(mesh, 0, corners->GetPointer(0));
            vtkNew<vtkCellArray> cells;
            cells->SetData(3, corners);
            model->SetPolys(cells);
        }
        centre = (lo + hi) * 0.5;
        const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
        handleLength = std::clamp(0.6 * extent, 0.12 * scene.card.backdropHeightMm(),
                                  0.45 * scene.card.backdropHeightMm());
        modelActor->SetVisibility(true);
        updateShading();
        updateHandle();
    }

    // n.l per point (eq. 4.1's left side) as the scalars the two-entry table colours.
    void shade(vtkPolyData* poly) const
    {
        auto* normals = vtkFloatArray::SafeDownCast(poly->GetPointData()->GetNormals());
        if (!normals) return;
        vtkNew<vtkFloatArray> ndotl;
        ndotl->SetName("NdotL");
        ndotl->SetNumberOfTuples(normals->GetNumberOfTuples());
        for (vtkIdType i = 0; i < normals->GetNumberOfTuples(); ++i) {
            float n[3];
            normals->GetTypedTuple(i, n);
            ndotl->SetValue(i, static_cast<float>(n[0] * lightDir.x + n[1] * lightDir.y + n[2] * lightDir.z));
        }
        poly->GetPointData()->SetScalars(ndotl);
        poly->Modified();
    }

    void updateShading()
    {
        if (hasModel) shade(model);
        shade(context);
    }

    void updateThreshold()
    {
        shadeTable->SetTableRange(k - 1, k + 1);
        shadeTable->Modified();
    }

    // The arrow starts at the model's centre and points towards the light; the sun sits at its tip.
    void updateHandle()
    {
        const Vec3 l = lightDir;
        vtkNew<vtkMatrix4x4> m;
        // Rotate the source arrow's +x onto l: columns are l and two unit vectors perpendicular to it.
        const Vec3 helper = std::abs(l.y) < 0.9 ? Vec3{0, 1, 0} : Vec3{1, 0, 0};
        const Vec3 b = normalized(cross(l, helper));
        const Vec3 c = cross(l, b);
        const Vec3 cols[3] = {l, b, c};
        for (int col = 0; col < 3; ++col) {
            const double v[3] = {cols[col].x, cols[col].y, cols[col].z};
            for (int row = 0; row < 3; ++row) m->SetElement(row, col, v[row] * handleLength);
        }
        m->SetElement(0, 3, centre.x);
        m->SetElement(1, 3, centre.y);
        m->SetElement(2, 3, centre.z);
        arrowActor->SetUserMatrix(m);
        const Vec3 tip = sunPosition();
        sun->SetCenter(tip.x, tip.y, tip.z);
        sun->SetRadius(0.09 * handleLength);
    }

    Vec3 sunPosition() const { return centre + lightDir * (handleLength * 1.1); }

    // Display coordinates (device pixels, y up) of a card point; orthographic, so no GL needed.
    std::array<double, 2> toDisplay(const Vec3& p) const
    {
        vtkRenderer* r = renderer();
        fitCameraNow();
        r->SetWorldPoint(p.x, p.y, p.z, 1.0);
        r->WorldToDisplay();
        const double* d = r->GetDisplayPoint();
        return {d[0], d[1]};
    }
    double pixelsPerMm() const
    {
        const int* px = renderer()->GetSize();
        const double scale = renderer()->GetActiveCamera()->GetParallelScale();
        return scale > 0 && px[1] > 0 ? px[1] / (2 * scale) : 1.0;
    }
    void fitCameraNow() const { const_cast<Private*>(this)->fitCamera(nullptr, 0, nullptr); }

    void onPress(int x, int y, bool shift)
    {
        pressX = x;
        pressY = y;
        pressRotation = rotationDeg;
        const auto sunPx = toDisplay(sunPosition());
        const bool onSun = std::hypot(sunPx[0] - x, sunPx[1] - y) <= kSunPickRadiusPx * gl->devicePixelRatioF();
        dragging = (shift || lightDragMode || onSun) ? Drag::Light : Drag::Rotate;
        if (dragging == Drag::Light && !onSun) lightFromPointer(x, y);
    }

    void onDrag(int x, int y)
    {
        if (dragging != Drag::None) setCoarse(true);  // not on the press: a click alone keeps the finer picture
        if (dragging == Drag::Rotate) {
            q->setRotation(wrapDegrees(pressRotation.x - (y - pressY) * kDegPerPixel),
                           wrapDegrees(pressRotation.y + (x - pressX) * kDegPerPixel), pressRotation.z);
        } else if (dragging == Drag::Light) {
            lightFromPointer(x, y);
        } else if (dragging == Drag::Move) {
            // Orthographic view of the card's front: display pixels map to card mm by one scale.
            const double mmPerPixel = 1.0 / std::max(1e-9, pixelsPerMm());
            const double dx = (x - pressX) * mmPerPixel, dy = (y - pressY) * mmPerPixel;  // VTK y is up, as card y
            pressX = x;
            pressY = y;
            if (dx != 0 || dy != 0) emit q->moveDragged(dx, dy);
        }
    }

    // The pointer on a virtual hemisphere around the model centre, as big as the sun's orbit:
    // inside it the light comes from the front, on its rim it grazes, beyond it stays on the rim.
    void lightFromPointer(int x, int y)
    {
        const auto c = toDisplay(centre);
        const double radius = std::max(1.0, handleLength * 1.1 * pixelsPerMm());
        double dx = (x - c[0]) / radius, dy = (y - c[1]) / radius;
        const double r2 = dx * dx + dy * dy;
        double dz = 0;
        if (r2 <= 1) {
            dz = std::sqrt(1 - r2);
        } else {
            const double r = std::sqrt(r2);
            dx /= r;
            dy /= r;
        }
        q->setLight(dx, dy, dz);
    }

    void syncFields()
    {
        const double rv[3] = {rotationDeg.x, rotationDeg.y, rotationDeg.z};
        const double lv[3] = {lightDir.x, lightDir.y, lightDir.z};
        for (int i = 0; i < 3; ++i) {
            const QSignalBlocker b1(rot[i]), b2(lightSpin[i]);
            rot[i]->setValue(rv[i]);
            lightSpin[i]->setValue(lv[i]);
        }
        const QSignalBlocker b3(kSpin);
        kSpin->setValue(k);
    }
};

ModelLightView::ModelLightView(QWidget* parent) : QWidget(parent), d(std::make_unique<Private>(this))
{
    d->gl = new VtkOpenGLWidget(this);
    d->gl->setMinimumSize(320, 240);
    d->gl->setToolTip(tr("Drag to rotate the model. Shift+drag, or drag the sun, to move the light."));

    // The fields scroll on a short screen rather than squeeze the view or each other.
    auto* panelScroll = new VerticalScrollArea(this);
    auto* panel = new QWidget(panelScroll);
    auto* panelLayout = new QVBoxLayout(panel);
    panelLayout->setContentsMargins(0, 0, 0, 0);

    auto* rotBox = new QGroupBox(tr("Model rotation"), panel);
    auto* rotForm = new QFormLayout(rotBox);
    const QString axisLabel[3] = {tr("About X:"), tr("About Y:"), tr("About Z:")};
    for (int i = 0; i < 3; ++i) {
        d->rot[i] = makeSpin(-180, 180, 5, 1, true, tr("\u00b0"));
        d->rot[i]->setObjectName(QStringLiteral("rotation%1").arg(QChar(u'X' + i)));
        rotForm->addRow(axisLabel[i], d->rot[i]);
        connect(d->rot[i], &QDoubleSpinBox::valueChanged, this,
                [this] { setRotation(d->rot[0]->value(), d->rot[1]->value(), d->rot[2]->value()); });
    }

    auto* lightBox = new QGroupBox(tr("Light direction"), panel);
    auto* lightForm = new QFormLayout(lightBox);
    const QString compLabel[3] = {tr("X:"), tr("Y:"), tr("Z:")};
    for (int i = 0; i < 3; ++i) {
        d->lightSpin[i] = makeSpin(-1, 1, 0.05, 3, false, QString());
        d->lightSpin[i]->setObjectName(QStringLiteral("light%1").arg(QChar(u'X' + i)));
        lightForm->addRow(compLabel[i], d->lightSpin[i]);
        connect(d->lightSpin[i], &QDoubleSpinBox::valueChanged, this, [this] {
            setLight(d->lightSpin[0]->value(), d->lightSpin[1]->value(), d->lightSpin[2]->value());
        });
    }
    d->lightModeBox = new QCheckBox(tr("Drag moves the light"), lightBox);
    d->lightModeBox->setObjectName(QStringLiteral("lightDragMode"));
    lightForm->addRow(d->lightModeBox);
    connect(d->lightModeBox, &QCheckBox::toggled, this, &ModelLightView::setLightDragMode);

    auto* shadeBox = new QGroupBox(tr("Shading"), panel);
    auto* shadeForm = new QFormLayout(shadeBox);
    d->kSpin = makeSpin(0, 1, 0.05, 2, false, QString());
    d->kSpin->setObjectName(QStringLiteral("threshold"));
    d->kSpin->setToolTip(tr("A surface is lit where n\u00b7l \u2265 k."));
    shadeForm->addRow(tr("Threshold k:"), d->kSpin);
    connect(d->kSpin, &QDoubleSpinBox::valueChanged, this, &ModelLightView::setThreshold);

    auto* hint = new QLabel(tr("Drag: rotate the model\nRight-drag: move the model\nWheel: move it nearer or farther (Shift: finer)\nShift+drag or drag the sun: move the light"), panel);
    hint->setWordWrap(true);
    hint->setEnabled(false);  // greyed: help text, not a control

    panelLayout->addWidget(rotBox);
    panelLayout->addWidget(lightBox);
    panelLayout->addWidget(shadeBox);
    panelLayout->addWidget(hint);
    panelLayout->addStretch(1);

    panelScroll->setWidget(panel);
    d->simplified = new QLabel(this);
    d->simplified->setObjectName(QStringLiteral("drawnSimplified"));
    d->simplified->setWordWrap(true);
    d->simplified->setEnabled(false);  // greyed, like the hint: it explains, it is not a control
    d->simplified->hide();
    auto* layout = new QHBoxLayout(this);
    auto* viewColumn = new QVBoxLayout;
    viewColumn->addWidget(d->gl, 1);
    viewColumn->addWidget(d->simplified, 0);  // under the picture it speaks of
    layout->addLayout(viewColumn, 1);
    layout->addWidget(panelScroll, 0);

    d->buildPipeline();
    d->layoutCard();
    d->updateThreshold();
    d->updateHandle();
    d->syncFields();
}

ModelLightView::~ModelLightView() = default;

void ModelLightView::setScene(const ModelLightScene& scene)
{
    const Vec3 r = scene.modelToCard ? Vec3{} : scene.placement.rotationDeg;
    // Every placement and card edit sets the scene again: what did not change is not rebuilt.
    if (scene == d->scene && r == d->rotationDeg) return;
    const bool newMesh = scene.mesh != d->scene.mesh || scene.drawn != d->scene.drawn;
    const bool newContext = scene.context != d->scene.context;
    const bool newDragged = scene.dragged != d->scene.dragged;
    d->scene = scene;
    if (newMesh) {
        d->drawn = Private::withNormals(scene.drawn ? scene.drawn : scene.mesh);
        d->model->SetPolys(nullptr);  // triangles of a previous mesh must not survive
    }
    if (newMesh || newDragged) {
        d->dragged = Private::withNormals(scene.dragged);
        d->model->SetPolys(nullptr);
    }
    d->hasModel = scene.mesh && d->drawn && !d->drawn->positions.empty() && !d->drawn->triangles.empty();
    const bool lighter = d->hasModel && scene.drawn && scene.drawn != scene.mesh;
    if (lighter)
        d->simplified->setText(tr("Drawn simplified: %1 of its %2 triangles. The card is made from all of them.")
                                   .arg(QLocale().toString(qulonglong(scene.drawn->triangles.size())),
                                        QLocale().toString(qulonglong(scene.mesh->triangles.size()))));
    d->simplified->setVisible(lighter);
    const bool rotated = !(r == d->rotationDeg);
    d->rotationDeg = r;
    d->layoutCard();
    d->rebuildModel();
    if (newContext) d->rebuildContext();
    d->syncFields();
    d->gl->requestRender();
    if (rotated) emit rotationChanged(r.x, r.y, r.z);
}

Vec3 ModelLightView::rotation() const { return d->rotationDeg; }
Vec3 ModelLightView::light() const { return d->lightDir; }
double ModelLightView::threshold() const { return d->k; }
Mat4 ModelLightView::currentModelToCard() const { return d->modelToCard; }

std::size_t ModelLightView::drawnTriangles() const
{
    std::size_t n = d->hasModel ? d->meshDrawn().triangles.size() : 0;
    for (const ModelLightScene::Other& o : d->scene.context) n += Private::otherDrawn(o, d->coarse).triangles.size();
    return n;
}
VtkOpenGLWidget* ModelLightView::vtkWidget() const { return d->gl; }

QColor ModelLightView::litColor() { return QColor(250, 240, 218); }   // warm white
QColor ModelLightView::darkColor() { return QColor(70, 86, 104); }    // slate

void ModelLightView::setRotation(double xDeg, double yDeg, double zDeg)
{
    if (!std::isfinite(xDeg) || !std::isfinite(yDeg) || !std::isfinite(zDeg)) return;
    const Vec3 r{xDeg, yDeg, zDeg};
    if (r == d->rotationDeg) return;
    d->rotationDeg = r;
    d->rebuildModel();
    d->syncFields();
    d->gl->requestRender();
    emit rotationChanged(r.x, r.y, r.z);
}

void ModelLightView::setLight(double x, double y, double z)
{
    const Vec3 l = normalized(Vec3{x, y, z});
    if (!std::isfinite(l.x) || !std::isfinite(l.y) || !std::isfinite(l.z) || length(l) == 0) {
        d->syncFields();  // show the last valid direction again
        return;
    }
    if (l == d->lightDir) return;
    d->lightDir = l;
    d->updateShading();
    d->updateHandle();
    d->syncFields();
    d->gl->requestRender();
    emit lightChanged(l.x, l.y, l.z);
}

void ModelLightView::setThreshold(double k)
{
    if (!std::isfinite(k)) return;
    k = std::clamp(k, 0.0, 1.0);
    if (k == d->k) return;
    d->k = k;
    d->updateThreshold();
    d->syncFields();
    d->gl->requestRender();
    emit thresholdChanged(k);
}

void ModelLightView::setLightDragMode(bool on)
{
    d->lightDragMode = on;
    const QSignalBlocker b(d->lightModeBox);
    d->lightModeBox->setChecked(on);
}

} // namespace origamic::ui
