#include "views/CardPictures.h"

namespace origamic::ui {

CardPicturesPtr picturesOf(const CardResult& card, const LayoutParams* forecastParams,
                           std::shared_ptr<const SegmentPicture> segments, bool teaching)
{
    auto out = std::make_shared<CardPictures>();
    out->madeOn = std::this_thread::get_id();
    out->segments = segments ? std::move(segments) : segmentPictureOf(card.shape, card.projection.card);
    if (!card.layout.patches.empty()) {
        out->layout = layoutPictureOf(card);
        out->graph = graphPictureOf(card, forecastParams);
        out->preview = previewPictureOf(card.layout);
        out->current = currentCardPictureOf(card);
        if (teaching) out->teaching = teachingPictureOf(card);
    }
    return out;
}

} // namespace origamic::ui
