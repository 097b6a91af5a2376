#pragma once
// Origamic Studio's main window: the layout view in the middle; model & light, segments, parameters
// and history in docks whose arrangement is remembered. Every edit is an undo command on the
// document; every change reruns the pipeline in the worker thread from the first stage it affects.

#include "document/PipelineRunner.h"
#include "document/ProjectFile.h"
#include "document/StudioDocument.h"
#include "locale/Lengths.h"

#include <QElapsedTimer>
#include <QMainWindow>
#include <QMessageBox>

#include <functional>
#include <optional>
#include <utility>

class QAction;
class QDockWidget;
class QLabel;
class QLockFile;
class QMenu;
class QMimeData;
class QProgressBar;
class QTimer;
class QUndoView;
class QComboBox;
class QDoubleSpinBox;

namespace origamic::ui {

class FileLoad;
class LayerGraphView;
class LayoutView;
class TeachingPanel;
class SuggestionsPanel;
class ModelLightView;
class ParametersPanel;
class PopupPreview;
class SegmentCanvas;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    MainWindow(StudioDocument* document, PipelineRunner* runner, QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Asks the user a question; tests replace it. Returns the button chosen.
    using Prompt = std::function<QMessageBox::StandardButton(const QString& title, const QString& text,
                                                             QMessageBox::StandardButtons buttons)>;
    void setPrompt(Prompt prompt) { prompt_ = std::move(prompt); }
    /// Chooses a file to open or save; tests replace it. Returns "" for cancel.
    using FileChooser = std::function<QString(bool save, const QString& title, const QString& filter)>;
    void setFileChooser(FileChooser chooser) { chooseFile_ = std::move(chooser); }

    StudioDocument* document() const { return doc_; }
    PipelineRunner* runner() const { return runner_; }
    ModelLightView* modelLightView() const { return modelView_; }
    SegmentCanvas* segmentCanvas() const { return segments_; }
    LayoutView* layoutView() const { return layout_; }
    ParametersPanel* parametersPanel() const { return params_; }
    LayerGraphView* layerGraphView() const { return graph_; }
    TeachingPanel* teachingPanel() const { return teaching_; }
    SuggestionsPanel* suggestionsPanel() const { return suggestions_; }
    PopupPreview* popupPreview() const { return preview_; }
    /// The newest result shown (null before the first run).
    CardResultPtr shownResult() const { return shown_; }
    /// Number of segments the canvas shows.
    int segmentCount() const;
    /// The status bar's timing text ("projection 38 ms · shape 55 ms · ..."): the stages the shown card's
    /// run made, then which it kept from an earlier run.
    QString timingText() const;
    /// Help's tour: shows the teaching panel at its first step and steps on every `stepMs`.
    void startTeachingTour(int stepMs = 7000);
    bool teachingTourRunning() const;
    /// Shows lengths in `unit` (the model offsets and the parameters); the document keeps mm.
    void setLengthUnit(LengthUnit unit);
    LengthUnit lengthUnit() const { return lengthUnit_; }

    // File operations; each reports failures to the user and returns false.
    /// A model (new scene) or a .oaproj project. Opening and importing read the file on a worker thread
    /// behind a progress dialog with Cancel, and return once it is loaded, failed or cancelled; a cancelled
    /// or failed load leaves the document as it was. One load at a time: another meanwhile is refused.
    bool openFile(const QString& path);
    bool importModel(const QString& path);  ///< Adds a model to the scene: one undo step.
    /// A file is being read for openFile or importModel.
    bool isLoading() const { return load_ != nullptr; }
    bool saveProjectAs(const QString& path);
    bool exportCard(const QString& path);  ///< By extension: .svg, .pdf, .dxf, .png.
    /// Writes the recovery copy now (autosave does this on a timer). Returns the file written.
    QString autosaveNow();
    /// Opens a recovery copy as unsaved work under the project path it was autosaved from.
    bool restoreRecovery(const QString& recoveryFile);
    /// Recovery files left by a studio that did not exit cleanly.
    static QStringList orphanedRecoveryFiles();
    /// The one local model or project file a drag carries, or "" when it carries anything else.
    static QString droppedFile(const QMimeData* data);

signals:
    /// The language changed in Preferences; the application rebuilds the window.
    void languageChangeRequested(const QString& code);

protected:
    void showEvent(QShowEvent* event) override;
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    /// The first-run card above the layout view: what to try first; put away for good with its button.
    QWidget* buildWelcome(QWidget* parent);
    void buildActions();
    void buildMenus();
    void buildDocks();
    void buildStatusBar();
    void connectDocument();
    void restoreArrangement();

    void rerun();
    void showStage(quint64 generation, PipelineStage stage, const CardResultPtr& result, const CardPicturesPtr& pictures);
    void runFinished(quint64 generation, const CardResultPtr& result, const CardPicturesPtr& pictures);
    void showVerdict();
    void syncModelView();
    /// One undo step (merged by `gesture`) that changes the edited model's placement.
    void editPlacement(const std::function<void(Placement&)>& change, quint64 gesture);
    void syncModelFields();
    void updateTitle();
    void updateRecentMenu();
    void addRecent(const QString& path);
    bool maybeSave();
    bool save();
    void newProject();
    void openDialog();
    void importDialog();
    void exportDialog(const QString& extension);
    void preferences();
    void about();
    QString recoveryPath() const;
    /// Selects graph node `node` (initial layer id; 0 clears) in every view but `from`.
    /// The card layer of the one layer selected in the graph (the 3D preview highlights it), else 0.
    int selectedCardLayer() const;
    void selectLayerEverywhere(int node, QObject* from);
    /// The graph node of `card` that is the layer the user selected (selectionWanted_), else 0.
    int wantedNode(const CardResult& card) const;

    /// Reads `path` on a worker thread (as a project if `projects` allows and it is one) while the window
    /// keeps running behind a progress dialog titled `title`. Reports a failure under `failTitle`; nullopt
    /// when it failed or was cancelled.
    std::optional<ProjectContents> loadInBackground(const QString& path, bool projects, const QString& title,
                                                    const QString& failTitle);

    QMessageBox::StandardButton ask(const QString& title, const QString& text, QMessageBox::StandardButtons buttons);
    void report(const QString& title, const QString& text);  ///< An error the user must see.

    StudioDocument* doc_;
    PipelineRunner* runner_;
    Prompt prompt_;
    FileChooser chooseFile_;

    LayoutView* layout_ = nullptr;
    ModelLightView* modelView_ = nullptr;
    SegmentCanvas* segments_ = nullptr;
    ParametersPanel* params_ = nullptr;
    QUndoView* history_ = nullptr;
    LayerGraphView* graph_ = nullptr;
    TeachingPanel* teaching_ = nullptr;
    SuggestionsPanel* suggestions_ = nullptr;
    PopupPreview* preview_ = nullptr;
    QDockWidget* previewDock_ = nullptr;
    QDockWidget* teachingDock_ = nullptr;
    bool teachingStale_ = false;  ///< Hidden views skip reruns and catch up when shown.
    bool previewStale_ = false;
    bool selecting_ = false;  ///< Selection sync in progress: views' echoes are ignored.
    /// The layer the user selected last, as it was in its card: each card shown selects the layer of
    /// the same segments under its anchor (a search's other cuts in between unselect it for a while);
    /// a finished run without it lets it go.
    std::optional<Layer> selectionWanted_;
    QComboBox* modelChoice_ = nullptr;
    QDoubleSpinBox* offset_[3] = {};
    LengthUnit lengthUnit_ = LengthUnit::Millimetres;
    QList<QDockWidget*> docks_;

    QMenu* recentMenu_ = nullptr;
    QMenu* viewMenu_ = nullptr;
    QAction* saveAction_ = nullptr;
    QList<QAction*> exportActions_;
    QProgressBar* progress_ = nullptr;
    QLabel* timing_ = nullptr;
    QLabel* cardState_ = nullptr;
    QString verdict_;  ///< What the last finished run gave; cardState_ adds that a newer one is coming.
    bool noModelVerdict_ = false;  ///< verdict_ says there is no model: a run with one makes it stale at once.
    QTimer* autosave_ = nullptr;
    QTimer* tour_ = nullptr;
    bool touring_ = false;  ///< The tour itself is changing the step.
    QLockFile* recoveryLock_ = nullptr;
    FileLoad* load_ = nullptr;  ///< The file being read, while loadInBackground waits for it.

    CardResultPtr shown_;
    CardPicturesPtr shownPictures_;  ///< The pictures of shown_ the runner made (null parts: the views make them).
    std::pair<quint64, PipelineStage> lastStart_{0, PipelineStage::Projection};  ///< The newest run started, and from where.
    PipelineStage shownFrom_ = PipelineStage::Projection;  ///< shown_'s run: the stages before it were kept.
    quint64 gesture_ = 0;   ///< Non-zero while a mouse drag in the model view lasts.
    quint64 wheelGesture_ = 0;  ///< The wheel's current burst in the model view.
    QElapsedTimer wheelClock_;  ///< Since the last wheel notch.
    bool syncing_ = false;  ///< Document → widgets: widget signals are echoes, not edits.
    bool shownOnce_ = false;
    int currentModel_ = 0;
};

} // namespace origamic::ui
