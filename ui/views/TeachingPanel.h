#pragma once
// The teaching panel: (a) for the selected layer, which of the thesis' three stability rules holds
// it (or why none does), the connections that carry it, and whether the physical rigidity test
// agrees — with a button that asks the 3D preview to show the motion when it does not — and what
// the refinement made of it: a paragraph on the repair that holds it, its side-view linkage
// (LinkageDiagram) and that linkage's motion before and after the repair; (b) the
// pipeline step by step for this card: shading → edges → pieces → segments → layers → layout →
// connections → stable card, one picture and one sentence per step.

#include "graph/LayerGraphModel.h"
#include "locale/Lengths.h"
#include "views/CardPictures.h"
#include "views/LinkageDiagram.h"
#include "pipeline/Pipeline.h"

#include <QColor>
#include <QImage>
#include <QRect>
#include <QString>
#include <QWidget>

#include <array>
#include <vector>

class QLabel;
class QPushButton;
class QTreeWidget;

namespace origamic::ui {

class TeachingPanel : public QWidget {
    Q_OBJECT

public:
    enum Step { Shading, Edges, Pieces, Segments, Layers, Layout, Connections, StableCard, StepCount };

    explicit TeachingPanel(QWidget* parent = nullptr);

    /// Takes what it explains from `card` (stage rasters, layers, layout, stability) and shows step 0.
    void setCard(const CardResult& card);
    /// The same with the pictures made beforehand (teachingPictureOf, any thread); null makes them here.
    void setCard(const CardResult& card, std::shared_ptr<const TeachingPicture> picture);
    /// Replaces a step's picture, e.g. with a grab of the layout view.
    void setStepImage(int step, const QImage& image);

    const LayerGraphModel* model() const { return model_; }
    int selectedLayer() const { return layer_; }
    /// What the layer part shows now: the rule verdict, the physical test's verdict.
    QString ruleVerdict() const;
    QString rigidityVerdict() const;
    int connectionRows() const;
    bool motionAvailable() const;
    /// The paragraph on what holds the selected layer's card layer, and the side view drawn of it.
    QString holdParagraph() const;
    QString refusedList() const;  ///< The selected layer's candidates not placed (rich text), empty when none.
    const LinkageDiagram* linkageDiagram() const { return diagram_; }
    /// What the side view says of the motion it plays (before / after the repair).
    QString motionCaption() const;
    void setLengthUnit(LengthUnit unit);
    /// ε of eq. 5.5 the card was laid out with: connections beyond it are pointed out to the learner.
    void setEpsilon(double epsilon);

    int stepCount() const { return StepCount; }
    int currentStep() const { return step_; }
    static QString stepTitle(int step);
    static QString stepExplanation(int step);
    QImage stepImage(int step) const;
    /// The step's picture as shown: the selected layer tinted and rimmed where the picture shows it.
    QImage highlightedStepImage(int step) const;
    static QColor highlightColour();

public slots:
    /// Explains a layer (graph node id as in LayerGraphView); 0 clears.
    void selectLayer(int layer);
    void setStep(int step);
    void next();
    void back();
    /// Plays in the side view the layer's motion without its repair, or in the finished card.
    void playMotionBefore();
    void playMotionAfter();

signals:
    /// The patches that move with the selected layer, for the 3D preview to animate.
    void showMotionRequested(std::vector<int> patchIds);
    void stepChanged(int step);

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    void showLayer();
    void showStep();
    void showHold(const LayerGraphModel::Node& node);
    /// The card layer's candidate connections the layout refused, each with its reason.
    void showRefused(int cardLayer);
    /// A horizontal connection laid with an erosion beyond ε (eq. 5.5).
    bool beyondEpsilon(const Connection& c) const;

    LayerGraphModel* model_;
    std::vector<Connection> connections_;
    std::vector<RefusedConnection> refused_;  ///< The candidates the final layout did not place (§5.2–5.4).
    std::vector<Layer> cardLayers_;
    std::vector<LayerHold> holds_;      ///< What holds each card layer (core/refinement).
    std::vector<int> stableCardLayers_; ///< Card layers stable by the paper's rules.
    std::array<QImage, StepCount> images_;
    std::array<bool, StepCount> custom_{}; ///< Given by setStepImage.
    LabelMap frontLayers_;                 ///< Graph layer ids per front-view pixel.
    LabelMap sheet_;                       ///< Patch ids of the final sheet.
    std::vector<int> patchLayer_;          ///< Card layer per patch (0 = not a layer).
    QRect sheetCrop_;                      ///< Part of the sheet the sheet pictures show.
    SheetLayout linkage_;               ///< The final layout's patches, folds and connections (no rasters).
    std::vector<PatchSpan> spans_;      ///< Side-view span of each of its patches.
    StabilityReport stability_;         ///< Final, with the linkage's modes.
    std::vector<LayerStability> initial_; ///< First layout's verdict per graph layer id; empty when its ids differ.
    LengthUnit unit_ = LengthUnit::Millimetres;
    double epsilon_ = LayoutParams{}.epsilon;
    int layer_ = 0;
    int step_ = 0;

    QLabel* layerTitle_;
    std::array<QLabel*, 3> rules_{};
    QLabel* ruleVerdict_;
    QTreeWidget* connectionTable_;
    QLabel* noConnections_;
    QLabel* refusedList_;  ///< The selected layer's candidates not placed, and why.
    QLabel* rigidityVerdict_;
    QPushButton* showMotion_;
    QLabel* holdParagraph_;
    LinkageDiagram* diagram_;
    QPushButton* motionBefore_;
    QPushButton* motionAfter_;
    QLabel* motionCaption_;
    QLabel* stepTitle_;
    QLabel* stepImage_;
    QLabel* stepText_;
    QPushButton* back_;
    QPushButton* next_;
};

} // namespace origamic::ui
