#include "window/MainWindow.h"

#include "commands/DocumentCommands.h"
#include "commands/GraphEditCommand.h"
#include "document/FileLoad.h"
#include "graph/LayerGraphModel.h"
#include "document/ProjectFile.h"
#include "output/CardOutline.h"
#include "output/Export.h"
#include "views/LayerGraphView.h"
#include "views/LayoutView.h"
#include "views/ModelLightView.h"
#include "views/ParametersPanel.h"
#include "views/PopupPreview.h"
#include "views/SegmentCanvas.h"
#include "views/SuggestionsPanel.h"
#include "views/TeachingPanel.h"
#include "vtk/VtkOpenGLWidget.h"
#include "locale/Language.h"
#include "locale/Lengths.h"
#include "locale/PrintTexts.h"
#include "locale/Plurals.h"
#include "window/SettingsKeys.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QCoreApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QEventLoop>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QFrame>
#include <QHBoxLayout>
#include <QKeySequence>
#include <QLabel>
#include <QLockFile>
#include <QMenu>
#include <QMenuBar>
#include <QMimeData>
#include <QPalette>
#include <QProgressBar>
#include <QProgressDialog>
#include <QPushButton>
#include <QScopedValueRollback>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QShowEvent>
#include <QSpinBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>
#include <QUndoView>
#include <QVBoxLayout>

#include <algorithm>
#include <map>
#include <optional>

namespace origamic::ui {

namespace {

QString projectFilter() { return MainWindow::tr("Origamic projects (*.oaproj)"); }

QString modelFilter()
{
    QStringList globs;
    for (const std::string& ext : supportedMeshExtensions()) globs << QStringLiteral("*") + QString::fromStdString(ext);
    return MainWindow::tr("3D models (%1)").arg(globs.join(QLatin1Char(' ')));
}

bool isProjectPath(const QString& path) { return path.endsWith(QLatin1String(".oaproj"), Qt::CaseInsensitive); }

} // namespace

MainWindow::MainWindow(StudioDocument* document, PipelineRunner* runner, QWidget* parent)
    : QMainWindow(parent), doc_(document), runner_(runner)
{
    setObjectName(QStringLiteral("OrigamicStudioMainWindow"));
    setDockNestingEnabled(true);
    setAcceptDrops(true);  // a model or project dropped anywhere on the window opens as File › Open does
    layout_ = new LayoutView(this);
    layout_->setObjectName(QStringLiteral("layoutView"));
    auto* centre = new QWidget(this);
    auto* centreColumn = new QVBoxLayout(centre);
    centreColumn->setContentsMargins(0, 0, 0, 0);
    centreColumn->setSpacing(0);
    if (!QSettings().value(settings::welcomeDismissed, false).toBool()) centreColumn->addWidget(buildWelcome(centre));
    centreColumn->addWidget(layout_, 1);
    setCentralWidget(centre);
    buildActions();
    buildDocks();
    buildMenus();
    buildStatusBar();
    connectDocument();
    restoreArrangement();

    autosave_ = new QTimer(this);
    const int seconds = QSettings().value(settings::autosaveSeconds, settings::autosaveDefaultSeconds).toInt();
    autosave_->setInterval(std::max(5, seconds) * 1000);
    connect(autosave_, &QTimer::timeout, this, [this] {
        if (doc_->isModified()) autosaveNow();
    });
    if (seconds > 0) autosave_->start();

    setLengthUnit(displayLengthUnit());
    syncModelView();
    params_->setParams(doc_->params());
    updateTitle();
    updateRecentMenu();
    if (runner_->latest()) {
        // A rebuilt window (language switch) shows the last result at once.
        const CardResultPtr last = runner_->latest();
        showStage(runner_->lastFinished(), PipelineStage::Layout, last, runner_->latestPictures());
        runFinished(runner_->lastFinished(), last, runner_->latestPictures());  // the verdict, the export actions and the times too
    } else {
        rerun();
    }
}

MainWindow::~MainWindow()
{
    runner_->setDragging(false);  // a window rebuilt mid-drag (a language switch) leaves no drag behind
    if (recoveryLock_) {
        recoveryLock_->unlock();
        delete recoveryLock_;
    }
}

// --- construction -------------------------------------------------------------------------------

QWidget* MainWindow::buildWelcome(QWidget* parent)
{
    auto* card = new QFrame(parent);
    card->setObjectName(QStringLiteral("welcomeCard"));
    card->setFrameShape(QFrame::StyledPanel);
    card->setAutoFillBackground(true);
    QPalette tint = card->palette();
    tint.setColor(QPalette::Window, QColor(255, 248, 225));
    tint.setColor(QPalette::WindowText, QColor(40, 36, 28));
    card->setPalette(tint);
    auto* row = new QHBoxLayout(card);
    auto* text = new QLabel(tr("<b>Welcome to Origamic Studio.</b> The card made from the model is in the middle. "
                               "Change a parameter on the right, or drag in the model view, and the card follows. "
                               "Open your own model with File › Open, or drop it on the window. Once the status bar "
                               "says the card is rigid, File › Export writes it for printing, cutting and folding."),
                            card);
    text->setObjectName(QStringLiteral("welcomeText"));
    text->setWordWrap(true);
    row->addWidget(text, 1);
    auto* done = new QPushButton(tr("Got it"), card);
    done->setObjectName(QStringLiteral("welcomeDismiss"));
    done->setToolTip(tr("Put this card away; it does not come back."));
    connect(done, &QPushButton::clicked, card, [card] {
        QSettings().setValue(settings::welcomeDismissed, true);
        card->hide();
    });
    row->addWidget(done, 0, Qt::AlignTop);
    return card;
}

void MainWindow::buildActions()
{
    QUndoStack* undo = doc_->undoStack();
    QAction* undoAction = undo->createUndoAction(this, tr("&Undo"));
    undoAction->setShortcut(QKeySequence::Undo);
    undoAction->setObjectName(QStringLiteral("actionUndo"));
    QAction* redoAction = undo->createRedoAction(this, tr("&Redo"));
    redoAction->setShortcut(QKeySequence::Redo);
    redoAction->setObjectName(QStringLiteral("actionRedo"));
    addAction(undoAction);
    addAction(redoAction);
}

void MainWindow::buildDocks()
{
    auto dock = [this](QWidget* content, const QString& title, const char* name, Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(QLatin1String(name));  // saveState() keys the arrangement by these names
        d->setWidget(content);
        d->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable
                       | QDockWidget::DockWidgetClosable);
        addDockWidget(area, d);
        docks_ << d;
        return d;
    };

    // Model & light: a model chooser and its offset above the VTK view (the view has rotation fields).
    auto* modelPanel = new QWidget(this);
    auto* modelColumn = new QVBoxLayout(modelPanel);
    modelColumn->setContentsMargins(2, 2, 2, 2);
    auto* modelRow = new QHBoxLayout;
    modelRow->addWidget(new QLabel(tr("Model"), modelPanel));
    modelChoice_ = new QComboBox(modelPanel);
    modelChoice_->setObjectName(QStringLiteral("modelChoice"));
    modelChoice_->setToolTip(tr("The model whose placement the view and the fields edit."));
    modelRow->addWidget(modelChoice_, 1);
    modelRow->addWidget(new QLabel(tr("Offset"), modelPanel));
    const char* axes[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
        offset_[i] = new QDoubleSpinBox(modelPanel);
        offset_[i]->setRange(-1000, 1000);
        offset_[i]->setDecimals(1);
        offset_[i]->setSingleStep(1);
        offset_[i]->setKeyboardTracking(false);
        offset_[i]->setPrefix(QLatin1String(axes[i]) + QStringLiteral(" "));
        offset_[i]->setToolTip(tr("Moves the model after it is centred, stood on the ground and put against the "
                                  "backdrop: x to the right, y up, z towards the viewer."));
        offset_[i]->setObjectName(QStringLiteral("offset-%1").arg(QLatin1String(axes[i])));
        modelRow->addWidget(offset_[i]);
        connect(offset_[i], &QDoubleSpinBox::valueChanged, this, [this, i](double v) {
            if (syncing_ || currentModel_ >= static_cast<int>(doc_->models().size())) return;
            const Placement before = doc_->models()[static_cast<std::size_t>(currentModel_)].placement;
            Placement after = before;
            (i == 0 ? after.offsetMm.x : i == 1 ? after.offsetMm.y : after.offsetMm.z) = toMm(v, lengthUnit_);
            doc_->undoStack()->push(new SetPlacementCommand(doc_, currentModel_, before, after, 0));
        });
    }
    modelColumn->addLayout(modelRow);
    modelView_ = new ModelLightView(modelPanel);
    modelView_->setObjectName(QStringLiteral("modelLightView"));
    modelColumn->addWidget(modelView_, 1);
    modelView_->vtkWidget()->installEventFilter(this);  // mouse press/release bracket one undo step
    connect(modelChoice_, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (syncing_ || index < 0) return;
        currentModel_ = index;
        syncModelView();
    });
    QDockWidget* modelDock = dock(modelPanel, tr("Model & light"), "dockModelLight", Qt::LeftDockWidgetArea);

    segments_ = new SegmentCanvas(this);
    segments_->setObjectName(QStringLiteral("segmentCanvas"));
    segments_->setMinimumSize(280, 160);
    QDockWidget* segmentDock = dock(segments_, tr("Segments"), "dockSegments", Qt::LeftDockWidgetArea);
    splitDockWidget(modelDock, segmentDock, Qt::Vertical);
    preview_ = new PopupPreview(this);
    preview_->setObjectName(QStringLiteral("popupPreview"));
    previewDock_ = dock(preview_, tr("3D preview"), "dockPopupPreview", Qt::LeftDockWidgetArea);
    tabifyDockWidget(segmentDock, previewDock_);
    segmentDock->raise();

    params_ = new ParametersPanel(this);
    params_->setObjectName(QStringLiteral("parametersPanel"));
    QDockWidget* paramDock = dock(params_, tr("Parameters"), "dockParameters", Qt::RightDockWidgetArea);

    history_ = new QUndoView(doc_->undoStack(), this);
    history_->setEmptyLabel(tr("<opened>"));
    history_->setObjectName(QStringLiteral("historyView"));
    QDockWidget* historyDock = dock(history_, tr("History"), "dockHistory", Qt::RightDockWidgetArea);
    tabifyDockWidget(paramDock, historyDock);
    paramDock->raise();
    suggestions_ = new SuggestionsPanel(doc_, this);
    suggestions_->setObjectName(QStringLiteral("suggestionsPanel"));
    QDockWidget* suggestionsDock = dock(suggestions_, tr("Suggestions"), "dockSuggestions", Qt::RightDockWidgetArea);
    tabifyDockWidget(paramDock, suggestionsDock);
    paramDock->raise();

    graph_ = new LayerGraphView(this);
    graph_->setObjectName(QStringLiteral("layerGraphView"));
    graph_->setMinimumHeight(150);
    QDockWidget* graphDock = dock(graph_, tr("Layer graph"), "dockLayerGraph", Qt::BottomDockWidgetArea);
    teaching_ = new TeachingPanel(this);
    teaching_->setObjectName(QStringLiteral("teachingPanel"));
    // Its explanations are taller than the graph's dock on a laptop screen: they scroll instead.
    auto* teachingScroll = new QScrollArea(this);
    teachingScroll->setWidget(teaching_);
    teachingScroll->setWidgetResizable(true);
    teachingScroll->setFrameShape(QFrame::NoFrame);
    QDockWidget* teachingDock = dock(teachingScroll, tr("Teaching"), "dockTeaching", Qt::BottomDockWidgetArea);
    tabifyDockWidget(graphDock, teachingDock);
    graphDock->raise();
    // The teaching panel and the 3D preview are the costliest views to refresh (bench_views): a hidden
    // one only notes that it is stale and catches up when it is shown; while the teaching panel is
    // shown, the worker makes its pictures with the others.
    const std::pair<QDockWidget*, int> lazy[] = {{teachingDock, 0}, {previewDock_, 1}};
    for (const auto& [d, which] : lazy) {
        connect(d, &QDockWidget::visibilityChanged, this, [this, which](bool visible) {
            if (which == 0) runner_->setTeachingShown(visible);
            if (!visible || !shown_ || shown_->layout.patches.empty()) return;
            if (which == 0 && teachingStale_) {
                teaching_->setCard(*shown_, shownPictures_ ? shownPictures_->teaching : nullptr);
                const std::vector<int>& nodes = graph_->selectedNodes();
                teaching_->selectLayer(nodes.size() == 1 ? nodes.front() : 0);
                teachingStale_ = false;
            }
            if (which == 1 && previewStale_) {
                preview_->setCard(shown_, shownPictures_ ? shownPictures_->preview : nullptr);
                previewStale_ = false;
            }
            if (which == 1) preview_->highlightLayer(selectedCardLayer());
        });
    }
    teachingDock_ = teachingDock;
    // The tour steps on by itself until its last step, or until the user steps back or on.
    tour_ = new QTimer(this);
    connect(tour_, &QTimer::timeout, this, [this] {
        const QScopedValueRollback<bool> guard(touring_, true);
        teaching_->next();
        if (teaching_->currentStep() >= teaching_->stepCount() - 1) tour_->stop();
    });
    connect(teaching_, &TeachingPanel::stepChanged, this, [this] {
        if (!touring_) tour_->stop();
    });
    // The side docks run the full height; the graph sits under the layout only, so the model view keeps room.
    setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
    resizeDocks({graphDock}, {260}, Qt::Vertical);
    resizeDocks({modelDock, paramDock}, {520, 340}, Qt::Horizontal);
}

void MainWindow::buildMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* a = file->addAction(tr("&New Project"), this, [this] { newProject(); });
    a->setShortcut(QKeySequence::New);
    a = file->addAction(tr("&Open…"), this, [this] { openDialog(); });
    a->setShortcut(QKeySequence::Open);
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    file->addSeparator();
    saveAction_ = file->addAction(tr("&Save"), this, [this] { save(); });
    saveAction_->setShortcut(QKeySequence::Save);
    a = file->addAction(tr("Save &As…"), this, [this] {
        const QString path = chooseFile_ ? chooseFile_(true, tr("Save project"), projectFilter())
                                         : QFileDialog::getSaveFileName(this, tr("Save project"), {}, projectFilter());
        if (!path.isEmpty()) saveProjectAs(path.endsWith(QLatin1String(".oaproj")) ? path : path + QStringLiteral(".oaproj"));
    });
    a->setShortcut(QKeySequence::SaveAs);
    file->addSeparator();
    a = file->addAction(tr("&Import Model…"), this, [this] { importDialog(); });
    a->setShortcut(QKeySequence(tr("Ctrl+I")));
    QMenu* exportMenu = file->addMenu(tr("&Export"));
    const std::pair<const char*, QString> kinds[] = {{"svg", tr("&SVG (cutting plotters, Inkscape)…")},
                                                     {"pdf", tr("&PDF (print at 1:1)…")},
                                                     {"dxf", tr("&DXF (cutting machines)…")},
                                                     {"png", tr("P&NG preview…")}};
    for (const auto& [ext, label] : kinds) {
        QAction* e = exportMenu->addAction(label, this, [this, ext = QString::fromLatin1(ext)] { exportDialog(ext); });
        e->setObjectName(QStringLiteral("export-") + QString::fromLatin1(ext));
        e->setEnabled(false);
        exportActions_ << e;
    }
    file->addSeparator();
    a = file->addAction(tr("&Preferences…"), this, [this] { preferences(); });
    a->setShortcut(QKeySequence::Preferences);
    a->setObjectName(QStringLiteral("actionPreferences"));
    a = file->addAction(tr("&Quit"), this, [this] { close(); });
    a->setShortcut(QKeySequence::Quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    for (QAction* action : actions()) edit->addAction(action);  // undo, redo
    edit->addSeparator();
    a = edit->addAction(tr("&Merge Selected Segments"), segments_, &SegmentCanvas::mergeSelected);
    a->setShortcut(QKeySequence(Qt::Key_M));
    a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    segments_->addAction(a);
    edit->addAction(tr("Clear Segment &Selection"), segments_, &SegmentCanvas::clearSelection);
    edit->addSeparator();
    edit->addAction(tr("Reset All &Parameters"), params_, &ParametersPanel::resetAll);

    viewMenu_ = menuBar()->addMenu(tr("&View"));
    for (QDockWidget* d : docks_) viewMenu_->addAction(d->toggleViewAction());
    viewMenu_->addSeparator();
    a = viewMenu_->addAction(tr("&Fit Layout"), layout_, &LayoutView::fitToSheet);
    a->setShortcut(QKeySequence(tr("Ctrl+0")));
    viewMenu_->addAction(tr("Fit &Segments"), segments_, &SegmentCanvas::fit);
    a = viewMenu_->addAction(tr("Light Drag &Mode"));
    a->setCheckable(true);
    a->setToolTip(tr("When on, dragging in the model view moves the light instead of turning the model."));
    connect(a, &QAction::toggled, modelView_, &ModelLightView::setLightDragMode);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    a = help->addAction(tr("&Teaching Tour"), this,
                        [this] { startTeachingTour(); });
    a->setObjectName(QStringLiteral("actionTeachingTour"));
    help->addAction(tr("&About Origamic Studio"), this, [this] { about(); });
}

void MainWindow::startTeachingTour(int stepMs)
{
    teachingDock_->show();
    teachingDock_->raise();
    {
        const QScopedValueRollback<bool> guard(touring_, true);
        teaching_->setStep(0);
    }
    tour_->setInterval(stepMs);
    tour_->start();
}

bool MainWindow::teachingTourRunning() const { return tour_->isActive(); }

void MainWindow::buildStatusBar()
{
    cardState_ = new QLabel(this);
    cardState_->setObjectName(QStringLiteral("cardState"));
    timing_ = new QLabel(this);
    timing_->setObjectName(QStringLiteral("stageTimes"));
    progress_ = new QProgressBar(this);
    progress_->setRange(0, 0);  // busy: the pipeline does not report fractions of a stage
    progress_->setMaximumWidth(120);
    progress_->setTextVisible(false);
    progress_->setVisible(false);
    statusBar()->addPermanentWidget(cardState_);
    statusBar()->addPermanentWidget(timing_);
    statusBar()->addPermanentWidget(progress_);
}

void MainWindow::connectDocument()
{
    connect(doc_, &StudioDocument::changed, this, [this](PipelineStage stage) {
        if (stage == PipelineStage::Projection || stage == PipelineStage::Shape) syncModelFields();
        {
            const QScopedValueRollback<bool> guard(syncing_, true);
            params_->setParams(doc_->params());
        }
        if (stage == PipelineStage::Projection) syncModelView();
        rerun();
    });
    connect(doc_, &StudioDocument::modelsChanged, this, [this] {
        currentModel_ = std::clamp(currentModel_, 0, std::max(0, static_cast<int>(doc_->models().size()) - 1));
        syncModelView();
    });
    connect(doc_, &StudioDocument::modifiedChanged, this, [this] { updateTitle(); });
    connect(doc_, &StudioDocument::filePathChanged, this, [this] { updateTitle(); });

    connect(runner_, &PipelineRunner::started, this, [this](quint64 g, PipelineStage from) {
        lastStart_ = {g, from};
        progress_->setVisible(true);
    });
    connect(runner_, &PipelineRunner::stageReady, this,
            [this](quint64 g, PipelineStage s, const CardResultPtr& r, const CardPicturesPtr& p) { showStage(g, s, r, p); });
    connect(runner_, &PipelineRunner::finished, this,
            [this](quint64 g, const CardResultPtr& r, const CardPicturesPtr& p) { runFinished(g, r, p); });
    connect(runner_, &PipelineRunner::failed, this, [this](quint64, const QString& message) {
        progress_->setVisible(false);
        verdict_ = tr("Stopped: %1").arg(message);
        cardState_->setStyleSheet(QStringLiteral("color: #b3261e"));
        showVerdict();
        statusBar()->showMessage(message, 10000);
    });

    connect(params_, &ParametersPanel::sliderDragging, runner_, &PipelineRunner::setDragging);
    connect(params_, &ParametersPanel::parameterEdited, this,
            [this](const ParameterInfo* info, double value, quint64 gesture) {
                if (syncing_) return;
                doc_->undoStack()->push(new SetParameterCommand(doc_, *info, info->get(doc_->params()), value, gesture));
            });
    connect(modelView_, &ModelLightView::rotationChanged, this, [this](double x, double y, double z) {
        editPlacement([&](Placement& p) { p.rotationDeg = {x, y, z}; }, gesture_);
    });
    connect(modelView_, &ModelLightView::moveDragged, this, [this](double dx, double dy) {
        editPlacement([&](Placement& p) {
            p.offsetMm.x += dx;
            p.offsetMm.y += dy;
        }, gesture_);
    });
    connect(modelView_, &ModelLightView::depthMoved, this, [this](double dz) {
        // Notches less than a second apart are one undo step, like one drag.
        if (wheelGesture_ == 0 || wheelClock_.elapsed() > 1000) wheelGesture_ = nextGestureId();
        wheelClock_.restart();
        editPlacement([&](Placement& p) { p.offsetMm.z += dz; }, wheelGesture_);
    });
    connect(modelView_, &ModelLightView::lightChanged, this, [this](double x, double y, double z) {
        if (syncing_) return;
        doc_->undoStack()->push(new SetLightCommand(doc_, doc_->params().shape.light, {x, y, z}, gesture_));
    });
    connect(modelView_, &ModelLightView::thresholdChanged, this, [this](double k) {
        if (syncing_) return;
        const ParameterInfo* info = findParameter(QStringLiteral("k"));
        doc_->undoStack()->push(new SetParameterCommand(doc_, *info, doc_->params().shape.k, k, gesture_));
    });
    connect(segments_, &SegmentCanvas::mergeRequested, this, [this](const MergeGroup& group) {
        doc_->undoStack()->push(new MergeSegmentsCommand(doc_, group));
    });
    connect(graph_, &LayerGraphView::editRequested, this, [this](const GraphEdit& edit) {
        // The command outlives this window (a language switch rebuilds it): it holds the document, never the window.
        StudioDocument* doc = doc_;
        doc->undoStack()->push(new GraphEditCommand(doc->edits(), edit, [doc] { doc->editsChanged(PipelineStage::Layout); }));
    });
    connect(graph_, &LayerGraphView::statusMessage, this, [this](const QString& text) {
        statusBar()->showMessage(text, 8000);
    });
    connect(graph_, &LayerGraphView::layerSelected, this, [this](int node) { selectLayerEverywhere(node, graph_); });
    connect(layout_, &LayoutView::layerSelected, this, [this](int cardLayer) {
        selectLayerEverywhere(cardLayer ? graph_->model()->nodeOfCardLayer(cardLayer) : 0, layout_);
    });
    connect(segments_, &SegmentCanvas::selectionChanged, this, [this] {
        if (selecting_ || !shown_) return;
        const QList<int> labels = segments_->selectedLabels();
        if (labels.size() != 1) return;  // several segments: a merge in the making, not a layer choice
        for (const Layer& layer : shown_->initialLayers.layers)
            if (std::find(layer.segments.begin(), layer.segments.end(), labels.first()) != layer.segments.end())
                selectLayerEverywhere(layer.id, segments_);
    });
    connect(teaching_, &TeachingPanel::showMotionRequested, this, [this](const std::vector<int>& patches) {
        previewDock_->show();
        previewDock_->raise();
        if (previewStale_ && shown_) {
            preview_->setCard(shown_, shownPictures_ ? shownPictures_->preview : nullptr);
            previewStale_ = false;
        }
        preview_->showMotion(patches);
    });
    connect(segments_, &SegmentCanvas::statusMessage, this, [this](const QString& text) {
        statusBar()->showMessage(text, 5000);
    });
}

void MainWindow::restoreArrangement()
{
    QSettings s;
    // The default size, no larger than the screen: a 1366 x 768 laptop shows the whole window.
    const QRect screenArea = screen() ? screen()->availableGeometry() : QRect(0, 0, 1400, 900);
    resize(std::min(1400, screenArea.width()), std::min(900, screenArea.height()));
    restoreGeometry(s.value(settings::windowGeometry).toByteArray());
    restoreState(s.value(settings::windowState).toByteArray());
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == modelView_->vtkWidget()) {
        if (event->type() == QEvent::MouseButtonPress) {
            gesture_ = nextGestureId();
            runner_->setDragging(true);
        }
        if (event->type() == QEvent::MouseButtonRelease) {
            gesture_ = 0;
            runner_->setDragging(false);
        }
    }
    return QMainWindow::eventFilter(watched, event);
}

// --- pipeline -----------------------------------------------------------------------------------

void MainWindow::editPlacement(const std::function<void(Placement&)>& change, quint64 gesture)
{
    if (syncing_ || currentModel_ >= static_cast<int>(doc_->models().size())) return;
    const Placement before = doc_->models()[static_cast<std::size_t>(currentModel_)].placement;
    Placement after = before;
    change(after);
    doc_->undoStack()->push(new SetPlacementCommand(doc_, currentModel_, before, after, gesture));
}

void MainWindow::rerun()
{
    if (doc_->models().empty()) {
        verdict_ = tr("No model: use File › Import Model");
        noModelVerdict_ = true;
        cardState_->setStyleSheet({});
        showVerdict();
        return;
    }
    if (std::exchange(noModelVerdict_, false)) verdict_.clear();  // "Making the card…" until a run with the model ends
    runner_->request(doc_->input());
    showVerdict();
}

void MainWindow::showVerdict()
{
    // A card finished while newer edits wait (a drag) is not yet the document's: export waits for it.
    if (!runner_->isBusy()) cardState_->setText(verdict_);
    else if (verdict_.isEmpty()) cardState_->setText(tr("Making the card…"));
    else cardState_->setText(tr("%1 (updating…)").arg(verdict_));
}

void MainWindow::showStage(quint64, PipelineStage stage, const CardResultPtr& result, const CardPicturesPtr& pictures)
{
    // The runner's worker made the pictures: the views only swap them in (a missing one they make themselves).
    const CardPictures none;
    const CardPictures& made = pictures ? *pictures : none;
    if (stage == PipelineStage::Shape || (stage == PipelineStage::Layout && !shown_)) {
        if (made.segments) segments_->setPicture(made.segments);
        else segments_->setResult(result->shape, result->projection.card);
    }
    if (stage == PipelineStage::Layout) {
        layout_->setCard(*result, made.layout);
        graph_->setLayoutParams(doc_->params().layout);  // for the menu's forecasts of repairs
        graph_->setCard(result, made.graph);
        if (made.current) suggestions_->setCurrentCard(*made.current);
        else suggestions_->setCurrentCard(*result);
        teachingStale_ = previewStale_ = true;
        teaching_->setEpsilon(doc_->params().layout.epsilon);
        if (teaching_->isVisible()) {
            teaching_->setCard(*result, made.teaching);
            teachingStale_ = false;
        }
        if (preview_->isVisible()) {
            preview_->setCard(result, made.preview);
            preview_->highlightLayer(selectedCardLayer());
            previewStale_ = false;
        }
    }
    shown_ = result;
    shownPictures_ = pictures;
    timing_->setText(timingText());
    if (stage == PipelineStage::Layout) {
        // The selection follows its layer through a rerun; the layout view does not keep a layer id that may name another layer now.
        const int node = wantedNode(*result);
        if (node || layout_->selectedLayer() || !graph_->selectedNodes().empty()) selectLayerEverywhere(node, nullptr);
    }
}

int MainWindow::wantedNode(const CardResult& card) const
{
    if (!selectionWanted_) return 0;
    const LayerSet& now = card.initialLayers;
    const int at = layerAt(now, selectionWanted_->anchorMm, 0);
    const auto sorted = [](std::vector<int> v) {
        std::sort(v.begin(), v.end());
        return v;
    };
    return at > 0 && sorted(now.layers[static_cast<std::size_t>(at - 1)].segments) == sorted(selectionWanted_->segments) ? at : 0;
}

void MainWindow::runFinished(quint64 generation, const CardResultPtr& result, const CardPicturesPtr& pictures)
{
    progress_->setVisible(runner_->isBusy());  // a drag's newest value may run next
    if (!wantedNode(*result)) selectionWanted_.reset();  // the finished card has no such layer
    shown_ = result;
    shownPictures_ = pictures;
    // The worker runs one request at a time, so a run finishes before the next starts. One that found
    // nothing to redo started nothing: the card and its figures are the last run's.
    if (lastStart_.first == generation) shownFrom_ = lastStart_.second;
    const bool rigid = result->rigid();
    for (QAction* a : exportActions_) {
        a->setEnabled(rigid);
        a->setStatusTip(rigid ? QString() : tr("The card is not rigid yet, so it cannot be exported."));
    }
    if (rigid) {
        const int layers = static_cast<int>(result->layout.layers.layers.size());
        verdict_ = tr("Rigid card: %n layer(s)", nullptr, layers);
        cardState_->setStyleSheet(QStringLiteral("color: #1e7b34"));
    } else {
        verdict_ = tr("Not rigid: %1").arg(QString::fromStdString(result->failure));
        cardState_->setStyleSheet(QStringLiteral("color: #b3261e"));
    }
    showVerdict();
    timing_->setText(timingText());
}

int MainWindow::segmentCount() const { return shown_ ? static_cast<int>(shown_->shape.segmentInfo.size()) : 0; }

QString MainWindow::timingText() const
{
    if (!shown_) return {};
    // Shape sub-stages add up to one figure; the others are shown as the core names them.
    std::vector<std::pair<QString, double>> parts;
    auto add = [&parts](const QString& name, double ms) {
        for (auto& p : parts)
            if (p.first == name) {
                p.second += ms;
                return;
            }
        parts.push_back({name, ms});
    };
    for (const StageTime& t : shown_->times) {
        // A rerun keeps the earlier stages' figures in the card: showing them would be an old run's time.
        if (stageOfTime(t.stage) < shownFrom_) continue;
        const QString stage = QString::fromStdString(t.stage);
        if (stage == QLatin1String("project")) add(tr("projection"), t.milliseconds);
        else if (stage == QLatin1String("shape.band-search")) add(tr("all cuts tried"), t.milliseconds);
        else if (stage.startsWith(QLatin1String("shape."))) add(tr("shape"), t.milliseconds);
        else if (stage == QLatin1String("layers")) add(tr("layers"), t.milliseconds);
        else if (stage == QLatin1String("outline")) add(tr("cut curves"), t.milliseconds);
        else add(tr("layout"), t.milliseconds);
    }
    QStringList text;
    for (const auto& [name, ms] : parts) text << tr("%1 %2 ms").arg(name).arg(ms, 0, 'f', 0);
    if (shownFrom_ == PipelineStage::Shape) text << tr("projection kept");
    if (shownFrom_ == PipelineStage::Layout) text << tr("projection and shape kept");
    return text.join(QStringLiteral(" · "));
}

int MainWindow::selectedCardLayer() const
{
    const std::vector<int>& nodes = graph_->selectedNodes();
    const LayerGraphModel::Node* n = nodes.size() == 1 ? graph_->model()->node(nodes.front()) : nullptr;
    return n && n->kind == LayerGraphModel::NodeKind::Layer ? n->cardLayer : 0;
}

void MainWindow::selectLayerEverywhere(int node, QObject* from)
{
    if (selecting_) return;
    const QScopedValueRollback<bool> guard(selecting_, true);
    const LayerGraphModel::Node* n = graph_->model()->node(node);
    if (!n || n->kind != LayerGraphModel::NodeKind::Layer) node = 0;
    if (from && shown_) {  // the user's choice, not a rerun's
        selectionWanted_.reset();
        if (node && node <= static_cast<int>(shown_->initialLayers.layers.size()))
            selectionWanted_ = shown_->initialLayers.layers[static_cast<std::size_t>(node - 1)];
    }
    if (from != graph_) graph_->selectLayer(node);
    if (from != layout_) layout_->selectLayer(node ? n->cardLayer : 0);
    teaching_->selectLayer(node);
    if (preview_->isVisible()) preview_->highlightLayer(node ? n->cardLayer : 0);
    if (from != segments_ && shown_) {
        QList<int> labels;
        if (node && node <= static_cast<int>(shown_->initialLayers.layers.size()))
            for (int label : shown_->initialLayers.layers[static_cast<std::size_t>(node - 1)].segments) labels << label;
        segments_->selectSegments(labels);
    }
}

// --- model view sync ----------------------------------------------------------------------------

void MainWindow::syncModelView()
{
    const QScopedValueRollback<bool> guard(syncing_, true);
    {
        const QSignalBlocker b(modelChoice_);
        modelChoice_->clear();
        for (std::size_t i = 0; i < doc_->models().size(); ++i)
            modelChoice_->addItem(QStringLiteral("%1  %2").arg(i + 1).arg(QFileInfo(doc_->models()[i].path).fileName()));
        modelChoice_->setCurrentIndex(currentModel_);
    }
    if (doc_->models().empty()) return;
    const ModelEntry& m = doc_->models()[static_cast<std::size_t>(currentModel_)];
    ModelLightScene scene;
    scene.mesh = m.mesh;
    scene.drawn = m.preview;
    scene.dragged = m.dragged;
    scene.card = doc_->params().card;
    scene.placement = m.placement;
    for (std::size_t i = 0; i < doc_->models().size(); ++i) {
        if (static_cast<int>(i) == currentModel_) continue;
        const ModelEntry& other = doc_->models()[i];
        try {
            scene.context.push_back({other.preview ? other.preview : other.mesh,
                                     modelToCard(*other.mesh, other.placement, scene.card), other.dragged});
        } catch (const std::exception&) {
            // An invalid placement is reported by the pipeline run; the view just leaves the model out.
        }
    }
    modelView_->setScene(scene);
    syncModelFields();
}

void MainWindow::syncModelFields()
{
    const QScopedValueRollback<bool> guard(syncing_, true);
    const ShapeParams& shape = doc_->params().shape;
    modelView_->setLight(shape.light.x, shape.light.y, shape.light.z);
    modelView_->setThreshold(shape.k);
    if (doc_->models().empty()) return;
    const Placement& p = doc_->models()[static_cast<std::size_t>(currentModel_)].placement;
    modelView_->setRotation(p.rotationDeg.x, p.rotationDeg.y, p.rotationDeg.z);
    const double o[3] = {p.offsetMm.x, p.offsetMm.y, p.offsetMm.z};
    for (int i = 0; i < 3; ++i) {
        const QSignalBlocker b(offset_[i]);
        offset_[i]->setValue(fromMm(o[i], lengthUnit_));
    }
}

void MainWindow::setLengthUnit(LengthUnit unit)
{
    lengthUnit_ = unit;
    for (QDoubleSpinBox* offset : offset_) {
        const QSignalBlocker b(offset);
        // A tenth of a millimetre, or a hundredth of an inch.
        offset->setDecimals(unit == LengthUnit::Inches ? 2 : 1);
        offset->setSingleStep(unit == LengthUnit::Inches ? 0.05 : 1);
        offset->setRange(fromMm(-1000, unit), fromMm(1000, unit));
        offset->setSuffix(QStringLiteral(" ") + unitSymbol(unit));
    }
    params_->setLengthUnit(unit);
    graph_->setLengthUnit(unit);
    if (teaching_) teaching_->setLengthUnit(unit);
    segments_->setLengthUnit(unit);
    layout_->setLengthUnit(unit);
    // Its tooltips are made with the card: the picture is kept, the words made again.
    if (shown_ && !shown_->layout.patches.empty()) layout_->setCard(*shown_, shownPictures_ ? shownPictures_->layout : nullptr);
    syncModelFields();
}

// --- files --------------------------------------------------------------------------------------

void MainWindow::updateTitle()
{
    const QString name = doc_->filePath().isEmpty() ? tr("Untitled") : QFileInfo(doc_->filePath()).fileName();
    setWindowTitle(tr("%1[*] — Origamic Studio").arg(name));
    setWindowModified(doc_->isModified());
}

void MainWindow::addRecent(const QString& path)
{
    QSettings s;
    QStringList recent = s.value(settings::recentFiles).toStringList();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    recent.removeAll(absolute);
    recent.prepend(absolute);
    while (recent.size() > settings::recentFilesMax) recent.removeLast();
    s.setValue(settings::recentFiles, recent);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu()
{
    recentMenu_->clear();
    const QStringList recent = QSettings().value(settings::recentFiles).toStringList();
    for (const QString& path : recent) {
        QAction* a = recentMenu_->addAction(QFileInfo(path).fileName(), this, [this, path] {
            if (maybeSave()) openFile(path);
        });
        a->setToolTip(path);
        a->setStatusTip(path);
    }
    if (!recent.isEmpty()) {
        recentMenu_->addSeparator();
        recentMenu_->addAction(tr("Clear Recent Files"), this, [this] {
            QSettings().remove(settings::recentFiles);
            updateRecentMenu();
        });
    }
    recentMenu_->setEnabled(!recent.isEmpty());
}

QMessageBox::StandardButton MainWindow::ask(const QString& title, const QString& text,
                                            QMessageBox::StandardButtons buttons)
{
    if (prompt_) return prompt_(title, text, buttons);
    return QMessageBox::question(this, title, text, buttons);
}

void MainWindow::report(const QString& title, const QString& text)
{
    statusBar()->showMessage(text, 15000);
    if (prompt_) prompt_(title, text, QMessageBox::Ok);
    else QMessageBox::warning(this, title, text);
}

bool MainWindow::maybeSave()
{
    if (!doc_->isModified()) return true;
    const auto answer = ask(tr("Unsaved changes"),
                            tr("The project has changes that are not saved. Save them first?"),
                            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Save) return save();
    return answer == QMessageBox::Discard;
}

bool MainWindow::save()
{
    if (doc_->filePath().isEmpty()) {
        const QString path = chooseFile_ ? chooseFile_(true, tr("Save project"), projectFilter())
                                         : QFileDialog::getSaveFileName(this, tr("Save project"), {}, projectFilter());
        if (path.isEmpty()) return false;
        return saveProjectAs(path.endsWith(QLatin1String(".oaproj")) ? path : path + QStringLiteral(".oaproj"));
    }
    return saveProjectAs(doc_->filePath());
}

bool MainWindow::saveProjectAs(const QString& path)
{
    try {
        saveDocument(*doc_, path);
    } catch (const std::exception& e) {
        report(tr("Could not save"), QString::fromStdString(e.what()));
        return false;
    }
    doc_->setFilePath(path);
    doc_->markSaved();
    addRecent(path);
    statusBar()->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(path)), 5000);
    return true;
}

std::optional<ProjectContents> MainWindow::loadInBackground(const QString& path, bool projects, const QString& title,
                                                            const QString& failTitle)
{
    const QString name = QFileInfo(path).fileName();
    if (load_) {
        //: %1 is the file being loaded, %2 the one asked for meanwhile.
        report(failTitle, tr("%1 is still loading. Wait for it or cancel it, then try %2 again.")
                              .arg(QFileInfo(load_->path()).fileName(), name));
        return std::nullopt;
    }
    FileLoad load(path, projects);
    const QScopedValueRollback<FileLoad*> running(load_, &load);
    // Window-modal: the window paints and the pipeline shows its stages, but nothing can edit the
    // document the result will replace or add to. Busy until the reader reports how far it is.
    //: %1 is the model or project file, by name in the progress dialog and by path in the status bar.
    QProgressDialog dialog(tr("Loading %1…").arg(name), tr("Cancel"), 0, 0, this);
    dialog.setObjectName(QStringLiteral("loadProgress"));
    dialog.setWindowTitle(title);
    dialog.setWindowModality(Qt::WindowModal);
    dialog.setAutoClose(false);
    dialog.setAutoReset(false);
    dialog.setMinimumDuration(400);  // a small model comes and goes without a dialog flashing
    dialog.setValue(0);              // starts the minimum-duration clock
    connect(&load, &FileLoad::progress, &dialog, [&dialog](double done) {
        dialog.setMaximum(1000);
        dialog.setValue(static_cast<int>(done * 1000));
    });
    connect(&dialog, &QProgressDialog::canceled, &load, &FileLoad::cancel);
    statusBar()->showMessage(tr("Loading %1…").arg(QDir::toNativeSeparators(path)));
    QEventLoop loop;
    connect(&load, &FileLoad::finished, &loop, &QEventLoop::quit);
    if (!load.isFinished()) loop.exec();
    dialog.hide();
    statusBar()->clearMessage();

    LoadOutcome outcome = load.takeOutcome();
    switch (outcome.status) {
    case LoadOutcome::Status::Loaded: return std::move(outcome.contents);
    case LoadOutcome::Status::Cancelled:
        //: %1 is the file name; the document is as it was before the load.
        statusBar()->showMessage(tr("Cancelled loading %1; nothing changed").arg(name), 5000);
        break;
    case LoadOutcome::Status::OutOfMemory:
        //: %1 is the file's path.
        report(failTitle, tr("%1: not enough memory to load this model; simplify the mesh or close other programs")
                              .arg(QDir::toNativeSeparators(path)));
        break;
    case LoadOutcome::Status::Failed: report(failTitle, outcome.error); break;
    }
    return std::nullopt;
}

bool MainWindow::openFile(const QString& path)
{
    std::optional<ProjectContents> loaded = loadInBackground(path, true, tr("Open"), tr("Could not open"));
    if (!loaded) return false;
    if (isProjectPath(path)) {
        applyProject(*doc_, std::move(*loaded), path);
    } else {
        // Parameters carry over to the new model; merges and graph edits are points on the old one.
        PipelineParams params = doc_->params();
        params.merges.clear();
        params.edits.clear();
        doc_->reset(std::move(loaded->models), params, QString());
    }
    currentModel_ = 0;
    shown_.reset();
    shownPictures_.reset();
    syncModelView();
    addRecent(path);
    statusBar()->showMessage(tr("Opened %1").arg(QDir::toNativeSeparators(path)), 5000);
    return true;
}

bool MainWindow::importModel(const QString& path)
{
    std::optional<ProjectContents> loaded = loadInBackground(path, false, tr("Import model"), tr("Could not import"));
    if (!loaded) return false;
    // The new model is the one shown from the start: the view builds its picture of it once.
    currentModel_ = static_cast<int>(doc_->models().size());
    doc_->undoStack()->push(new ImportModelCommand(doc_, std::move(loaded->models.front())));
    syncModelView();
    return true;
}

void MainWindow::newProject()
{
    if (!maybeSave()) return;
    doc_->reset({}, PipelineParams{}, QString());
    shown_.reset();
    shownPictures_.reset();
    rerun();
}

void MainWindow::openDialog()
{
    if (!maybeSave()) return;
    const QString filter = tr("Projects and models (*.oaproj %1);;%2;;%3")
                               .arg(modelFilter().section(QLatin1Char('('), 1).chopped(1), projectFilter(), modelFilter());
    const QString path = chooseFile_ ? chooseFile_(false, tr("Open"), filter)
                                     : QFileDialog::getOpenFileName(this, tr("Open"),
                                                                    QSettings().value(settings::lastDirectory).toString(),
                                                                    filter);
    if (path.isEmpty()) return;
    QSettings().setValue(settings::lastDirectory, QFileInfo(path).absolutePath());
    openFile(path);
}

void MainWindow::importDialog()
{
    const QString path = chooseFile_ ? chooseFile_(false, tr("Import model"), modelFilter())
                                     : QFileDialog::getOpenFileName(this, tr("Import model"),
                                                                    QSettings().value(settings::lastDirectory).toString(),
                                                                    modelFilter());
    if (path.isEmpty()) return;
    QSettings().setValue(settings::lastDirectory, QFileInfo(path).absolutePath());
    importModel(path);
}

void MainWindow::exportDialog(const QString& extension)
{
    const QString filter = tr("%1 files (*.%2)").arg(extension.toUpper(), extension);
    const QString title = tr("Export %1").arg(extension.toUpper());
    const QString path = chooseFile_ ? chooseFile_(true, title, filter)
                                     : QFileDialog::getSaveFileName(this, title, {}, filter);
    if (path.isEmpty()) return;
    exportCard(path.endsWith(QLatin1Char('.') + extension, Qt::CaseInsensitive) ? path
                                                                                 : path + QLatin1Char('.') + extension);
}

bool MainWindow::exportCard(const QString& path)
{
    // The newest finished card: a rerun in progress may have shown only its first stages so far.
    const CardResultPtr card = runner_->latest();
    if (runner_->isBusy()) {
        report(tr("Could not export"), tr("The card is still being made; export it once the status bar no longer says it is updating."));
        return false;
    }
    if (!card || !card->rigid()) {
        report(tr("Could not export"), tr("The card is not rigid yet, so it cannot be exported."));
        return false;
    }
    ExportOptions options;
    options.paper = paperSizeNamed(QSettings().value(settings::paperSize).toString().toStdString()).value_or(PaperSize::A4);
    options.texts = printTexts();
    const std::filesystem::path file(path.toStdString());
    const QString ext = QFileInfo(path).suffix().toLower();
    try {
        const CardOutline outline = card->outline ? *card->outline : outlineOf(card->layout);
        if (ext == QLatin1String("svg")) writeSvg(card->layout, outline, file, options);
        else if (ext == QLatin1String("pdf")) writePdf(card->layout, outline, file, options);
        else if (ext == QLatin1String("dxf")) writeDxf(outline, file);
        else if (ext == QLatin1String("png")) writePng(card->layout, outline, file, options);
        else {
            report(tr("Could not export"), tr("%1: unknown export type; use .svg, .pdf, .dxf or .png").arg(path));
            return false;
        }
    } catch (const std::exception& e) {
        report(tr("Could not export"), QString::fromStdString(e.what()));
        return false;
    }
    statusBar()->showMessage(tr("Exported %1").arg(QDir::toNativeSeparators(path)), 5000);
    return true;
}

// --- autosave and recovery ----------------------------------------------------------------------

QString MainWindow::recoveryPath() const
{
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation)
        + QStringLiteral("/recovery");
    return dir + QStringLiteral("/autosave-%1.oaproj").arg(QCoreApplication::applicationPid());
}

QString MainWindow::autosaveNow()
{
    const QString path = recoveryPath();
    QDir().mkpath(QFileInfo(path).absolutePath());
    if (!recoveryLock_) {
        // The lock says "a running studio owns this copy"; a crashed studio leaves it stale.
        recoveryLock_ = new QLockFile(path + QStringLiteral(".lock"));
        recoveryLock_->tryLock(0);
    }
    doc_->uiState()["recovery.originalPath"] = doc_->filePath().toStdString();
    try {
        saveDocument(*doc_, path);
    } catch (const std::exception& e) {
        statusBar()->showMessage(tr("Autosave failed: %1").arg(QString::fromStdString(e.what())), 10000);
        return {};
    }
    statusBar()->showMessage(tr("Autosaved"), 2000);
    return path;
}

bool MainWindow::restoreRecovery(const QString& recoveryFile)
{
    if (!openFile(recoveryFile)) return false;
    const auto& state = doc_->uiState();
    const auto it = state.find("recovery.originalPath");
    doc_->setFilePath(it == state.end() ? QString() : QString::fromStdString(it->second));
    doc_->undoStack()->resetClean();  // recovered work is not saved anywhere yet
    QSettings settingsStore;  // the recovery copy is not a file the user opened
    QStringList recent = settingsStore.value(settings::recentFiles).toStringList();
    recent.removeAll(QFileInfo(recoveryFile).absoluteFilePath());
    settingsStore.setValue(settings::recentFiles, recent);
    updateRecentMenu();
    updateTitle();
    statusBar()->showMessage(tr("Restored unsaved work from %1").arg(QDir::toNativeSeparators(recoveryFile)), 10000);
    return true;
}

QStringList MainWindow::orphanedRecoveryFiles()
{
    const QDir dir(QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + QStringLiteral("/recovery"));
    QStringList orphans;
    for (const QFileInfo& f : dir.entryInfoList({QStringLiteral("autosave-*.oaproj")}, QDir::Files, QDir::Time)) {
        QLockFile lock(f.absoluteFilePath() + QStringLiteral(".lock"));
        if (lock.tryLock(0)) {  // no live owner
            lock.unlock();
            orphans << f.absoluteFilePath();
        }
    }
    return orphans;
}

void MainWindow::showEvent(QShowEvent* event)
{
    QMainWindow::showEvent(event);
    if (shownOnce_ || !screen()) return;
    shownOnce_ = true;
    // Laying out the docks can grow the window past the size asked for (wrapped texts measured narrow
    // first); on the screen it is shown on, it is cut back to what that screen holds.
    const QRect screenArea = screen()->availableGeometry();
    if (width() > screenArea.width() || height() > screenArea.height())
        resize(std::min(width(), screenArea.width()), std::min(height(), screenArea.height()));
}

QString MainWindow::droppedFile(const QMimeData* data)
{
    if (!data || data->urls().size() != 1 || !data->urls().first().isLocalFile()) return {};
    const QString path = data->urls().first().toLocalFile();
    if (isProjectPath(path)) return path;
    const std::string suffix = QStringLiteral(".%1").arg(QFileInfo(path).suffix().toLower()).toStdString();
    const auto& models = supportedMeshExtensions();
    return std::find(models.begin(), models.end(), suffix) != models.end() ? path : QString();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    if (droppedFile(event->mimeData()).isEmpty()) return event->ignore();
    event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event)
{
    const QString path = droppedFile(event->mimeData());
    if (path.isEmpty()) return event->ignore();
    event->acceptProposedAction();
    // After the drop returns: a question asked inside it would keep the dragging program waiting.
    QMetaObject::invokeMethod(this, [this, path] {
        if (maybeSave()) openFile(path);
    }, Qt::QueuedConnection);
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    if (load_) load_->cancel();  // what it would have opened is not the user's work yet
    QSettings s;
    s.setValue(settings::windowGeometry, saveGeometry());
    s.setValue(settings::windowState, saveState());
    if (recoveryLock_) {  // a clean exit: the recovery copy is not needed
        QFile::remove(recoveryPath());
        recoveryLock_->unlock();
        delete recoveryLock_;
        recoveryLock_ = nullptr;
    }
    event->accept();
}

// --- dialogs ------------------------------------------------------------------------------------

void MainWindow::preferences()
{
    QDialog dialog(this);
    dialog.setWindowTitle(tr("Preferences"));
    auto* form = new QFormLayout(&dialog);
    auto* language = new QComboBox(&dialog);
    language->addItem(tr("System language"), QStringLiteral("system"));
    for (const QString& code : availableLanguages()) language->addItem(languageName(code), code);
    const QString stored = QSettings().value(settings::language, QStringLiteral("system")).toString();
    language->setCurrentIndex(std::max(0, language->findData(stored)));
    form->addRow(tr("Language"), language);
    auto* paper = new QComboBox(&dialog);
    paper->addItem(tr("A4"), QStringLiteral("A4"));
    paper->addItem(tr("US Letter"), QStringLiteral("Letter"));
    paper->addItem(tr("A5"), QStringLiteral("A5"));
    paper->setObjectName(QStringLiteral("preferencesPaper"));
    paper->setCurrentIndex(std::max(0, paper->findData(QSettings().value(settings::paperSize, QStringLiteral("A4")))));
    form->addRow(tr("PDF paper"), paper);
    auto* lengths = new QComboBox(&dialog);
    lengths->setObjectName(QStringLiteral("preferencesLengthUnit"));
    //: %1 is the unit the system's region measures in, "mm" or "in".
    lengths->addItem(tr("As the system's region (%1)").arg(unitSymbol(lengthUnitOf(QLocale()))), QStringLiteral("system"));
    lengths->addItem(tr("Millimetres"), QStringLiteral("mm"));
    lengths->addItem(tr("Inches"), QStringLiteral("in"));
    lengths->setCurrentIndex(std::max(0, lengths->findData(QSettings().value(settings::lengthUnit, QStringLiteral("system")))));
    form->addRow(tr("Lengths in"), lengths);
    auto* autosave = new QSpinBox(&dialog);
    autosave->setRange(0, 3600);
    autosave->setSuffix(tr(" s"));
    autosave->setSpecialValueText(tr("Off"));
    autosave->setValue(QSettings().value(settings::autosaveSeconds, settings::autosaveDefaultSeconds).toInt());
    form->addRow(tr("Autosave every"), autosave);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    form->addRow(buttons);
    if (dialog.exec() != QDialog::Accepted) return;
    QSettings s;
    s.setValue(settings::paperSize, paper->currentData());
    s.setValue(settings::lengthUnit, lengths->currentData());
    setLengthUnit(lengthUnitFor(lengths->currentData().toString()));
    s.setValue(settings::autosaveSeconds, autosave->value());
    autosave_->setInterval(std::max(5, autosave->value()) * 1000);
    if (autosave->value() > 0) autosave_->start();
    else autosave_->stop();
    const QString chosen = language->currentData().toString();
    if (chosen != stored) {
        s.setValue(settings::language, chosen);
        emit languageChangeRequested(chosen == QLatin1String("system") ? systemLanguage() : chosen);
    }
}

void MainWindow::about()
{
    QMessageBox::about(this, tr("About Origamic Studio"),
                       tr("<b>Origamic Studio %1</b><p>Turns a 3D model into an origamic-architecture pop-up card: "
                          "one sheet, cut and folded, that stands up as a layered relief when opened at 90°.</p>")
                           .arg(QCoreApplication::applicationVersion()));
}

} // namespace origamic::ui
