#pragma once
// The pictures of one card for the studio's views, made off the GUI thread (issue 14: a finished run
// holds the GUI thread at most 16 ms): the segment canvas's image, the layout view's patch, mark and
// cut outlines, the layer graph's nodes, thumbnails, drawing and hold forecasts, the 3D preview's
// panel geometry, the Suggestions dock's thumbnail and score of the current card, the teaching panel's
// step pictures. PipelineRunner's
// worker makes them right after the cut curves; the views only swap them in. What may change without
// a rerun stays out of them and is added on the GUI thread when they are swapped in: every translated
// word and every length in the user's unit (tooltips, the graph's hold texts), the selection, the
// preview's pose. A picture is immutable once made; several views may show it.
//
//     const CardPicturesPtr pictures = picturesOf(card, &params.layout);  // any thread
//     layoutView->setCard(card, pictures->layout);                        // the GUI thread
//
// The picture types are opaque here (each is defined beside the view that draws it): VTK stays out of
// the public headers.

#include "pipeline/Pipeline.h"

#include <memory>
#include <thread>

namespace origamic::ui {

struct SegmentPicture;  ///< SegmentCanvas: the segments over the shading, one pixel per front-view pixel.
struct LayoutPicture;   ///< LayoutView: the sheet's patch, layer, hold-mark, cut and fold paths.
struct GraphPicture;    ///< LayerGraphView: the graph's nodes with thumbnails, its drawing, forecasts.
struct PreviewPicture;  ///< PopupPreview: per patch its panel, cut-edge and fold polydata.
struct CurrentCardPicture;  ///< SuggestionsPanel: the current card's thumbnail and score.
struct TeachingPicture;     ///< TeachingPanel: its graph, each step's picture and the side-view spans.

/// Each part is null when not made (e.g. a shape stage's result has only `segments`).
struct CardPictures {
    std::shared_ptr<const SegmentPicture> segments;
    std::shared_ptr<const LayoutPicture> layout;
    std::shared_ptr<const GraphPicture> graph;
    std::shared_ptr<const PreviewPicture> preview;
    std::shared_ptr<const CurrentCardPicture> current;
    std::shared_ptr<const TeachingPicture> teaching;
    std::thread::id madeOn;  ///< The thread that made them (tests: the runner's worker, not the GUI thread).
};
using CardPicturesPtr = std::shared_ptr<const CardPictures>;

// Each maker reads only its arguments and touches no widget: safe on any thread.

/// The canvas's picture of a shape stage's segments (SegmentCanvas::setResult's).
std::shared_ptr<const SegmentPicture> segmentPictureOf(const ShapeResult& shape, const CardSpec& card);
/// The layout view's picture of `card.layout` (its cut curves from card.outline, fitted when absent).
std::shared_ptr<const LayoutPicture> layoutPictureOf(const CardResult& card);
/// The graph's picture of `card`; with `forecastParams` also the hold forecasts its tooltips and menus
/// show for the layers that were not rigid (LayerGraphView::holdForecast under those parameters).
std::shared_ptr<const GraphPicture> graphPictureOf(const CardResult& card, const LayoutParams* forecastParams = nullptr);
/// The 3D preview's panels of `layout`.
std::shared_ptr<const PreviewPicture> previewPictureOf(const SheetLayout& layout);
/// The Suggestions dock's line on the current card (SuggestionsPanel::setCurrentCard's).
std::shared_ptr<const CurrentCardPicture> currentCardPictureOf(const CardResult& card);

/// The teaching panel's picture of `card` (TeachingPanel::setCard's).
std::shared_ptr<const TeachingPicture> teachingPictureOf(const CardResult& card);

/// All of them for a card with a layout (`segments` reused when given: the shape stage did not change;
/// the teaching panel's only with `teaching`: tens of MB at 1024², for a panel mostly hidden); only
/// the segments' when the card has no layout yet.
CardPicturesPtr picturesOf(const CardResult& card, const LayoutParams* forecastParams = nullptr,
                           std::shared_ptr<const SegmentPicture> segments = nullptr, bool teaching = false);

} // namespace origamic::ui
