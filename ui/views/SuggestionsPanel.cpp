#include "views/SuggestionsPanel.h"

#include "commands/DocumentCommands.h"
#include "document/StudioDocument.h"
#include "output/CardOutline.h"
#include "output/Export.h"

#include <QHBoxLayout>
#include <QImage>
#include <QLabel>
#include <QListWidget>
#include <QPixmap>
#include <QProgressBar>
#include <QPushButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace origamic::ui {

namespace {

/// The card's front view, one colour per layer, `width` pixels wide: the thumbnail of a suggestion.
QImage thumbnail(const CardResult& card, int width)
{
    const LabelMap& f = card.layout.front;
    if (f.empty()) return {};
    QImage image(f.width, f.height, QImage::Format_RGB888);
    for (int y = 0; y < f.height; ++y) {
        uchar* row = image.scanLine(y);
        for (int x = 0; x < f.width; ++x) {
            const int id = f.at(x, y);
            const auto c = id > 0 ? labelColour(id) : std::array<std::uint8_t, 3>{255, 255, 255};
            row[3 * x] = c[0];
            row[3 * x + 1] = c[1];
            row[3 * x + 2] = c[2];
        }
    }
    return image.scaledToWidth(width, Qt::SmoothTransformation);
}

/// The layout's thumbnail beside the card popped up at 90° (core's pose, drawn by cairo: no GL
/// needed), `height` pixels high. QImage only, so a worker thread can make it.
QImage pictureOf(const CardResult& card, int height)
{
    const LabelMap& f = card.layout.front;
    if (f.empty()) return {};
    const int layoutW = std::max(1, height * f.width / std::max(1, f.height));
    const int poseW = height * 4 / 3;
    const CardOutline outline = card.outline ? *card.outline : outlineOf(card.layout);
    const std::vector<std::uint32_t> pose = renderPose(card.layout, outline, 90, poseW, height);
    QImage out(layoutW + 4 + poseW, height, QImage::Format_RGB32);
    out.fill(Qt::white);
    const QImage left = thumbnail(card, layoutW);
    for (int y = 0; y < std::min(height, left.height()); ++y)
        for (int x = 0; x < left.width(); ++x) out.setPixel(x, y, left.pixel(x, y));
    for (int y = 0; pose.size() == std::size_t(poseW) * std::size_t(height) && y < height; ++y)
        for (int x = 0; x < poseW; ++x)
            out.setPixel(layoutW + 4 + x, y, 0xFF000000u | pose[std::size_t(y) * std::size_t(poseW) + std::size_t(x)]);
    return out;
}

QString number(double v) { return QString::number(v, 'g', 3); }

} // namespace

SuggestionsPanel::SuggestionsPanel(StudioDocument* doc, QWidget* parent)
    : QWidget(parent), doc_(doc), suggest_(new QPushButton(tr("Suggest"), this)),
      cancel_(new QPushButton(tr("Cancel"), this)), progress_(new QProgressBar(this)), status_(new QLabel(this)),
      currentPicture_(new QLabel(this)), currentText_(new QLabel(this)), list_(new QListWidget(this))
{
    currentPicture_->setObjectName(QStringLiteral("currentCardPicture"));
    currentText_->setObjectName(QStringLiteral("currentCardText"));
    currentText_->setWordWrap(true);
    suggest_->setObjectName(QStringLiteral("suggestButton"));
    suggest_->setToolTip(tr("Search the light, k, a turn of the model, the depth mode and κ for the best rigid cards."));
    cancel_->setObjectName(QStringLiteral("cancelSuggestButton"));
    cancel_->setEnabled(false);
    progress_->setObjectName(QStringLiteral("suggestProgress"));
    progress_->setValue(0);
    list_->setObjectName(QStringLiteral("suggestionList"));
    list_->setViewMode(QListView::IconMode);
    list_->setIconSize(QSize(2 * kPictureHeight + 60, kPictureHeight));  // the layout and the popped-up card
    list_->setResizeMode(QListView::Adjust);
    list_->setWordWrap(true);
    list_->setToolTip(tr("Click a suggestion to apply its parameters (one undo step)."));
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(suggest_);
    buttons->addWidget(cancel_);
    buttons->addWidget(progress_, 1);
    auto* column = new QVBoxLayout(this);
    column->setContentsMargins(2, 2, 2, 2);
    column->addLayout(buttons);
    auto* current = new QHBoxLayout;
    current->addWidget(currentPicture_);
    current->addWidget(currentText_, 1);
    column->addLayout(current);
    column->addWidget(status_);
    column->addWidget(list_, 1);
    connect(suggest_, &QPushButton::clicked, this, &SuggestionsPanel::startSearch);
    connect(cancel_, &QPushButton::clicked, this, &SuggestionsPanel::cancelSearch);
    connect(list_, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) { applySuggestion(list_->row(item)); });
}

SuggestionsPanel::~SuggestionsPanel() = default;  // worker_ requests stop and joins

void SuggestionsPanel::setSearch(int candidates, int fullResolution, int count)
{
    search_.candidates = candidates;
    search_.fullResolution = fullResolution;
    search_.count = count;
}

void SuggestionsPanel::startSearch()
{
    if (searching_ || doc_->models().empty()) return;
    const PipelineInput input = doc_->input();
    searching_ = true;
    suggestions_.clear();
    list_->clear();
    progress_->setValue(0);
    status_->setText(tr("Searching…"));
    suggest_->setEnabled(false);
    cancel_->setEnabled(true);
    SuggestionSearch search = search_;
    worker_ = std::jthread([this, input, search](std::stop_token stop) mutable {
        search.stop = stop;
        // Posted to the GUI thread; the events die with this widget if it goes first.
        search.progress = [this](int done, int total) {
            QMetaObject::invokeMethod(this, [this, done, total] {
                progress_->setMaximum(total);
                progress_->setValue(done);
            }, Qt::QueuedConnection);
        };
        search.found = [this](const Suggestion& s) {
            auto copy = std::make_shared<const Suggestion>(s);
            QImage picture = pictureOf(copy->card, kPictureHeight);  // here, off the GUI thread
            QMetaObject::invokeMethod(this, [this, copy, picture] { addFound(copy, picture); }, Qt::QueuedConnection);
        };
        std::vector<std::shared_ptr<const Suggestion>> ranked;
        std::vector<QImage> pictures;
        bool cancelled = true;
        try {
            SuggestionSet set = suggest(*input.scene, input.params, search);
            cancelled = set.cancelled;
            for (Suggestion& s : set.suggestions) {
                ranked.push_back(std::make_shared<const Suggestion>(std::move(s)));
                pictures.push_back(pictureOf(ranked.back()->card, kPictureHeight));
            }
        } catch (const std::exception&) {
            cancelled = true;  // bad parameters: the document's own run reports them
        }
        QMetaObject::invokeMethod(this, [this, ranked, pictures, cancelled] { showRanked(ranked, pictures, cancelled); },
                                  Qt::QueuedConnection);
    });
}

void SuggestionsPanel::cancelSearch()
{
    if (searching_) worker_.request_stop();
}

void SuggestionsPanel::addFound(std::shared_ptr<const Suggestion> s, const QImage& picture)
{
    if (searching_) appendItem(std::move(s), picture);  // a late event of a search already shown ranked is dropped
}

void SuggestionsPanel::appendItem(std::shared_ptr<const Suggestion> s, const QImage& picture)
{
    suggestions_.push_back(s);
    pictures_.push_back(picture);
    auto* item = new QListWidgetItem(QIcon(QPixmap::fromImage(picture)), tr("score %1").arg(s->score.total, 0, 'f', 2), list_);
    item->setToolTip(tr("light %1,%2,%3, k %4, turn %5°").arg(number(s->candidate.light.x), number(s->candidate.light.y),
                                                             number(s->candidate.light.z), number(s->candidate.k),
                                                             number(s->candidate.turnDeg)));
}

void SuggestionsPanel::showRanked(std::vector<std::shared_ptr<const Suggestion>> ranked, std::vector<QImage> pictures,
                                  bool cancelled)
{
    if (worker_.joinable()) worker_.join();  // it has posted its last event
    searching_ = false;
    suggest_->setEnabled(true);
    cancel_->setEnabled(false);
    if (!cancelled) {
        // The cards as they came, replaced by the ranked, diverse set.
        suggestions_.clear();
        pictures_.clear();
        list_->clear();
        for (std::size_t i = 0; i < ranked.size(); ++i) appendItem(ranked[i], i < pictures.size() ? pictures[i] : QImage());
        progress_->setValue(progress_->maximum());
    }
    status_->setText(cancelled ? tr("Cancelled: %n card(s) found.", nullptr, suggestionCount())
                               : tr("%n suggestion(s), best first.", nullptr, suggestionCount()));
    emit searchFinished(cancelled);
}

struct CurrentCardPicture {
    QImage picture;
    SuggestionScore score;
};

std::shared_ptr<const CurrentCardPicture> currentCardPictureOf(const CardResult& card)
{
    auto out = std::make_shared<CurrentCardPicture>();
    out->picture = pictureOf(card, SuggestionsPanel::kPictureHeight * 2 / 3);
    out->score = scoreCard(card);
    return out;
}

void SuggestionsPanel::setCurrentCard(const CardResult& card)
{
    setCurrentCard(*currentCardPictureOf(card));
}

void SuggestionsPanel::setCurrentCard(const CurrentCardPicture& picture)
{
    currentPicture_->setPixmap(QPixmap::fromImage(picture.picture));
    const SuggestionScore& score = picture.score;
    currentText_->setText(std::isfinite(score.total)
                              ? tr("Current card: score %1, %n layer(s)", nullptr, score.layers).arg(score.total, 0, 'f', 2)
                              : tr("Current card: not rigid"));
}

void SuggestionsPanel::applySuggestion(int row)
{
    if (row < 0 || row >= suggestionCount() || doc_->models().empty()) return;
    const Suggestion& s = suggestion(row);
    QUndoStack* undo = doc_->undoStack();
    const PipelineParams& now = doc_->params();
    undo->beginMacro(tr("Apply suggestion %1").arg(row + 1));
    undo->push(new SetLightCommand(doc_, now.shape.light, s.candidate.light, 0));
    for (const auto& [key, value] : {std::pair{"k", s.candidate.k},
                                     std::pair{"depth-mode", s.candidate.mode == DepthMode::Rank          ? 0.0
                                                             : s.candidate.mode == DepthMode::LongestPath ? 1.0
                                                                                                          : 2.0},
                                     std::pair{"kappa", s.candidate.kappaMm},
                                     std::pair{"depth-band", s.candidate.depthBandMm}}) {
        const ParameterInfo* info = findParameter(QLatin1String(key));
        undo->push(new SetParameterCommand(doc_, *info, info->get(doc_->params()), value, 0));
    }
    // The first model as the search turned it (its placement then, plus the turn).
    undo->push(new SetPlacementCommand(doc_, 0, doc_->models().front().placement, s.placement, 0));
    undo->endMacro();
}

} // namespace origamic::ui
