#pragma once
// The 3D pop-up preview: the generated card as paper, every patch a thin panel in its layer's
// colour with its cut-outs open and its folds drawn, posed by core's kinematics (core/popup) at an
// opening angle from 0° (closed flat) to 180° (flat open). A slider and a spin box set the angle,
// Play opens and closes the card, a left drag orbits and the wheel zooms. For teaching, the
// patches a linkage mode moves can be wiggled and highlighted.

#include "pipeline/Pipeline.h"
#include "views/CardPictures.h"

#include <QColor>
#include <QWidget>

#include <memory>
#include <vector>

namespace origamic::ui {

class VtkOpenGLWidget;

class PopupPreview : public QWidget {
    Q_OBJECT

public:
    explicit PopupPreview(QWidget* parent = nullptr);
    ~PopupPreview() override;

    /// Shows `card.layout`; `card.stability` supplies the motions showMotion animates.
    void setCard(const CardResult& card);
    /// The same without copying the card: the studio's finished runs are shared (null clears).
    void setCard(std::shared_ptr<const CardResult> card);
    /// The same from its panels made beforehand (previewPictureOf(card->layout), on any thread): only
    /// the actors are made here (null makes the panels too).
    void setCard(std::shared_ptr<const CardResult> card, std::shared_ptr<const PreviewPicture> picture);

    double angle() const; ///< Opening angle in degrees, [0, 180].
    bool playing() const;

    /// Wiggles and highlights these patches (ids of card.layout.patches) at the working pose: each
    /// follows the first linkage mode that moves it, or its own normal when no mode does. An empty
    /// list stops the motion. Ids the card does not have are ignored.
    void showMotion(const std::vector<int>& patchIds);
    std::vector<int> motionPatches() const;

    /// Highlights card layer `layer` (ids of card.layout's layers; 0 clears): its own panels in the
    /// selection colour and the panels that hold it (every horizontal patch hinged to it by a fold:
    /// its connections, a shelf it stands on, the ground under it) in the hold colour. Kept until
    /// the next setCard, which clears it.
    void highlightLayer(int layer);
    int highlightedLayer() const;
    /// The patches highlightLayer lit: the layer's own, then those holding it.
    std::vector<int> highlightedPatches() const;
    std::vector<int> holdingPatches() const;

    VtkOpenGLWidget* vtkWidget() const;

    /// Panel colour of a patch before lighting: its layer's depth colour (as in the layout view),
    /// the paper colour for the backdrop and the ground, the motion colour while it is wiggled.
    QColor patchColour(int patch) const;
    static QColor paperColour();
    static QColor motionColour();
    static QColor selectionColour();  ///< The highlighted layer's panels.
    static QColor holdColour();       ///< The panels that hold it.

public slots:
    /// Clamped to [0, 180]; non-finite values are ignored.
    void setAngle(double degrees);
    /// Starts or stops the open-and-close animation (timer driven, never blocks).
    void setPlaying(bool on);

signals:
    void angleChanged(double degrees);
    void playingChanged(bool on);

private:
    struct Private;
    std::unique_ptr<Private> d;
};

} // namespace origamic::ui
