#include "views/TeachingPanel.h"

#include "locale/HoldTexts.h"
#include "locale/Plurals.h"
#include "output/ExportCommon.h"
#include "views/LayoutView.h"

#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPainter>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>

namespace origamic::ui {

namespace {

const QRgb kOutside = qRgb(236, 238, 241);
const QRgb kCutAway = qRgb(205, 208, 213);

QRgb fromLabel(int label)
{
    const auto c = labelColour(label);
    return qRgb(c[0], c[1], c[2]);
}

QImage blank(int w, int h)
{
    QImage img(std::max(1, w), std::max(1, h), QImage::Format_RGB32);
    img.fill(kOutside);
    return img;
}

/// Row y of an RGB32 image as pixels: the pictures are written a row at a time (QImage::setPixel
/// checks and detaches on every call, which made these pictures most of a card's update).
QRgb* pixelsOf(QImage& img, int y) { return reinterpret_cast<QRgb*>(img.scanLine(y)); }

QImage shadingImage(const ShapeResult& s)
{
    QImage img = blank(s.segments.width, s.segments.height);
    if (s.shading.empty() || s.segments.empty()) return img;
    for (int y = 0; y < s.segments.height; ++y) {
        QRgb* out = pixelsOf(img, y);
        for (int x = 0; x < s.segments.width; ++x)
            if (s.segments.at(x, y) > 0) out[x] = s.shading.at(x, y) ? qRgb(250, 226, 170) : qRgb(70, 62, 88);
    }
    return img;
}

QImage edgesImage(const ShapeResult& s)
{
    QImage img = blank(s.segments.width, s.segments.height);
    if (s.segments.empty()) return img;
    for (int y = 0; y < s.segments.height; ++y) {
        QRgb* out = pixelsOf(img, y);
        for (int x = 0; x < s.segments.width; ++x) {
            if (s.segments.at(x, y) == 0) continue;
            const bool sh = !s.shadingEdges.empty() && s.shadingEdges.at(x, y);
            const bool de = !s.depthEdges.empty() && s.depthEdges.at(x, y);
            // Shading edges orange, depth edges blue, both dark violet, silhouette light grey.
            out[x] = sh && de ? qRgb(90, 30, 120)
                     : sh     ? qRgb(225, 110, 20)
                     : de     ? qRgb(20, 90, 210)
                              : qRgb(214, 217, 222);
        }
    }
    return img;
}

QImage labelImage(const LabelMap& labels)
{
    QImage img = blank(labels.width, labels.height);
    std::vector<QRgb> colour;  // by label, made once each (labelColour hashes the label)
    for (int y = 0; y < labels.height; ++y) {
        QRgb* out = pixelsOf(img, y);
        for (int x = 0; x < labels.width; ++x) {
            const int l = labels.at(x, y);
            if (l <= 0) continue;
            if (static_cast<std::size_t>(l) >= colour.size()) {
                const std::size_t from = colour.size();
                colour.resize(static_cast<std::size_t>(l) + 1);
                for (std::size_t k = from; k < colour.size(); ++k) colour[k] = fromLabel(static_cast<int>(k));
            }
            out[x] = colour[static_cast<std::size_t>(l)];
        }
    }
    return img;
}

QImage layersImage(const LayerSet& set)
{
    const LabelMap& L = set.labels;
    QImage img = blank(L.width, L.height);
    std::vector<QRgb> colour(set.layers.size() + 1, kOutside);
    for (const Layer& l : set.layers)
        colour[static_cast<std::size_t>(l.id)] = LayerGraphModel::depthColour(l.rank, set.rankCount).rgb();
    std::vector<QRgb> dark(colour.size());
    for (std::size_t i = 0; i < colour.size(); ++i) dark[i] = QColor(colour[i]).darker(160).rgb();
    for (int y = 0; y < L.height; ++y) {
        QRgb* out = pixelsOf(img, y);
        for (int x = 0; x < L.width; ++x) {
            const int l = L.at(x, y);
            if (l <= 0 || static_cast<std::size_t>(l) >= colour.size()) continue;
            // Borders between layers darkened, so neighbours of close colour still part.
            const bool border = (x + 1 < L.width && L.at(x + 1, y) != l) || (y + 1 < L.height && L.at(x, y + 1) != l);
            out[x] = border ? dark[static_cast<std::size_t>(l)] : colour[static_cast<std::size_t>(l)];
        }
    }
    return img;
}

enum class SheetTint { Shades, Scores, Stability };

// The sheet raster with patch fills, patch borders and the folds in their export colours.
QImage sheetImage(const CardResult& card, SheetTint tint, QRect& crop)
{
    const SheetLayout& lay = card.layout;
    const LabelMap& S = lay.sheet;
    QImage img = blank(S.width, S.height);
    crop = img.rect();
    if (S.empty()) return img;
    const auto shades = exportdetail::patchShades(lay);
    double sMin = 0, sMax = 0;
    for (std::size_t i = 0; i < lay.connections.size(); ++i) {
        sMin = i ? std::min(sMin, lay.connections[i].score) : lay.connections[i].score;
        sMax = i ? std::max(sMax, lay.connections[i].score) : lay.connections[i].score;
    }
    std::map<int, bool> rigid;
    for (const LayerStability& s : card.stability.layers) rigid[s.layer] = s.rigid;
    std::vector<QRgb> fill(lay.patches.size(), qRgb(255, 255, 255));
    for (const Patch& p : lay.patches) {
        const auto i = static_cast<std::size_t>(p.id);
        if (i >= fill.size()) continue;
        QColor c(Qt::white);
        if (i < shades.size() && shades[i])
            c = QColor::fromRgbF(float(shades[i]->r), float(shades[i]->g), float(shades[i]->b));
        if (tint == SheetTint::Scores) {
            if (p.kind == PatchKind::Connection && p.connection >= 0 &&
                static_cast<std::size_t>(p.connection) < lay.connections.size()) {
                const double sc = lay.connections[static_cast<std::size_t>(p.connection)].score;
                c = LayoutView::scoreColour(sMax > sMin ? (sc - sMin) / (sMax - sMin) : 1.0);
            } else if (p.kind == PatchKind::Layer) {
                const int g = qGray(c.rgb());
                c = QColor(g, g, g).lighter(115);
            }
        } else if (tint == SheetTint::Stability && p.kind == PatchKind::Layer) {
            const auto it = rigid.find(p.layer);
            const bool ok = it != rigid.end() && it->second;
            c = ok ? QColor(120, 200, 130) : QColor(235, 95, 85);
        } else if (tint == SheetTint::Stability && p.kind == PatchKind::Connection) {
            c = QColor(205, 230, 208);
        }
        fill[i] = c.rgb();
    }
    for (int y = 0; y < S.height; ++y) {
        QRgb* out = pixelsOf(img, y);
        const std::int32_t* row = S.data() + S.index(0, y);
        const std::int32_t* below = y + 1 < S.height ? row + S.width : nullptr;
        for (int x = 0; x < S.width; ++x) {
            const int p = row[x];
            if (p < 0) {
                out[x] = kCutAway;
                continue;
            }
            const bool border = (x + 1 < S.width && row[x + 1] != p) || (below && below[x] != p);
            const QRgb f =
                static_cast<std::size_t>(p) < fill.size() ? fill[static_cast<std::size_t>(p)] : qRgb(255, 255, 255);
            out[x] = border ? qRgb(40, 40, 44) : f;
        }
    }
    QPainter painter(&img);
    painter.setRenderHint(QPainter::Antialiasing, true);
    const double ppm = lay.card.pxPerMm;
    for (const Fold& f : lay.folds) {
        const double row = (lay.card.heightMm / 2 - f.vMm) * ppm;
        const double c0 = (f.x0Mm + lay.card.widthMm / 2) * ppm, c1 = (f.x1Mm + lay.card.widthMm / 2) * ppm;
        QPen pen(f.kind == FoldKind::Mountain ? LayoutView::mountainColour() : LayoutView::valleyColour(), 2.0);
        pen.setDashPattern(f.kind == FoldKind::Mountain ? QList<qreal>{5, 2, 1, 2} : QList<qreal>{4, 2});
        painter.setPen(pen);
        painter.drawLine(QPointF(c0, row), QPointF(c1, row));
    }
    painter.end();
    // Crop to the pop-up and the central fold: the rest of the sheet is plain paper.
    int x0 = S.width, y0 = S.height / 2, x1 = -1, y1 = S.height / 2;
    for (int y = 0; y < S.height; ++y)
        for (int x = 0; x < S.width; ++x)
            if (S.at(x, y) >= 2 || S.at(x, y) < 0) {
                x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
            }
    if (x1 < 0) return img;
    const int m = std::max(8, S.height / 16);
    crop = QRect(QPoint(x0 - m, y0 - m), QPoint(x1 + m, y1 + m)).intersected(img.rect());
    return img.copy(crop);
}

QString ruleSentence(int rule)
{
    switch (rule) {
    case 1: return TeachingPanel::tr("Rule 1: connected with both the ground and the backdrop.");
    case 2: return TeachingPanel::tr("Rule 2: connected with the ground or the backdrop, and with a stable layer.");
    case 3: return TeachingPanel::tr("Rule 3: connected with at least two different stable layers.");
    default: break;
    }
    return {};
}

// The two-bar chain in words: what its foot and its connection's far end are pinned to.
QString chainSentence(const SideView& v, LengthUnit unit)
{
    const QString foot = v.standsOn == 1 ? TeachingPanel::tr("the fixed ground") : TeachingPanel::tr("the rigid shelf");
    const QString far = v.reachesLayer == 0 ? TeachingPanel::tr("the fixed backdrop")
                                            : TeachingPanel::tr("layer %1, which is rigid").arg(v.reachesLayer);
    return TeachingPanel::tr("Pinned at its foot to %1 and, through its connection at h = %2, to %3, the layer and "
                             "that connection form a triangle: it is rigid.")
        .arg(foot, lengthText(v.topMm, unit), far);
}

// Which repair holds the card layer and why that is rigid (GEOMETRY.md, "What holds a layer").
QString holdParagraphOf(const LayerHold& h, const SideView& v, LengthUnit unit)
{
    QStringList out;
    const QString d = lengthText(v.distanceMm, unit);
    switch (h.kind) {
    case HoldKind::Ground: out << TeachingPanel::tr("Layer %1 stands on the ground where the model does.").arg(h.layer); break;
    case HoldKind::GroundStrip:
        out << TeachingPanel::tr("Layer %1 does not reach the ground in the model, so it was given a strip of its own "
                                 "at its distance d = %2, down to the ground through empty front view: the strip "
                                 "hides nothing.")
                   .arg(h.layer)
                   .arg(d);
        break;
    case HoldKind::SupportStrip:
        out << TeachingPanel::tr("Layer %1 does not reach the ground in the model, so a support strip at its own "
                                 "distance d = %2 runs down to the ground in front of a deeper layer, hiding %3 of it.")
                   .arg(h.layer)
                   .arg(d, areaText(h.hiddenMm2, unit));
        break;
    case HoldKind::Shelf: {
        // Every shelf sentence starts with the layer, the shelf's layer and the shelf's height.
        const auto shelf = [&](const QString& pattern) {
            return pattern.arg(h.layer).arg(h.onLayer).arg(lengthText(v.shelfHeightMm, unit));
        };
        if (!h.shoulder)
            out << shelf(TeachingPanel::tr("Layer %1 stands on the shelf of layer %2 at h = %3, but that shelf has no "
                                           "shoulder: pinned only to layer %2, it swings, and the stack is a two-step "
                                           "staircase with two degrees of freedom."));
        else if (v.shoulderDistanceMm >= 0)
            out << shelf(TeachingPanel::tr("Layer %1 stands on the shelf of layer %2: the top connection of layer %2 "
                                           "at h = %3, which beside layer %1 also folds into %4, the shoulder. Pinned "
                                           "to two rigid verticals at different distances (d = %5 and d = %6), the "
                                           "shelf is rigid, and layer %1 stands on its fold."))
                       .arg(v.shoulderLayer == 0 ? TeachingPanel::tr("the backdrop")
                                                 : TeachingPanel::tr("layer %1").arg(v.shoulderLayer),
                            lengthText(v.shelfDistanceMm, unit), lengthText(v.shoulderDistanceMm, unit));
        else
            out << shelf(TeachingPanel::tr("Layer %1 stands on the shelf of layer %2 at h = %3, which beside it also "
                                           "folds into the backdrop or another layer, the shoulder: pinned to two "
                                           "rigid verticals at different distances, the shelf is rigid, and layer %1 "
                                           "stands on its fold."));
        break;
    }
    case HoldKind::Connections:
        out << TeachingPanel::tr("Layer %1 reaches neither the ground nor a shelf: only its connections to rigid "
                                 "patches hold it, and the linkage test finds no motion.")
                   .arg(h.layer);
        break;
    case HoldKind::Unheld:
        out << TeachingPanel::tr("Nothing holds layer %1: it does not reach the ground, stands on no shelf with a "
                                 "shoulder, and its connections, all horizontal at 90°, let it slide up and down. "
                                 "The card is not rigid.")
                   .arg(h.layer);
        break;
    case HoldKind::Hidden:
        out << TeachingPanel::tr("Layer %1 has no patch on the sheet: layers in front took all of its area, so there "
                                 "is nothing to hold.")
                   .arg(h.layer);
        break;
    }
    const bool stands = h.kind == HoldKind::Ground || h.kind == HoldKind::GroundStrip ||
                        h.kind == HoldKind::SupportStrip || (h.kind == HoldKind::Shelf && h.shoulder);
    if (stands && h.rigid && v.chainFound)
        out << chainSentence(v, unit);
    else if (stands && h.rigid)
        out << TeachingPanel::tr("The linkage test finds no motion: it is rigid.");
    else if (stands || (h.kind == HoldKind::Shelf && h.rigid))
        out << (h.rigid ? TeachingPanel::tr("The linkage test finds no motion: it is rigid.")
                        : TeachingPanel::tr("Yet the linkage test finds that it still moves."));
    if (h.rank != h.measuredRank)
        out << TeachingPanel::tr("To stand where it does it was re-ranked from %1 to %2, %3 from its measured depth.")
                   .arg(h.measuredRank)
                   .arg(h.rank)
                   .arg(lengthText(h.depthErrorMm, unit));
    if (h.chosen) out << TeachingPanel::tr("You chose this.");
    return out.join(QLatin1Char(' '));
}

/// What a connection joins on its other side.
QString joinedName(int other) { return other == 0 ? TeachingPanel::tr("the backdrop") : TeachingPanel::tr("layer %1").arg(other); }

/// Δ and ε of eq. 5.5 as the panel shows them.
QString erosionText(double value) { return QString::number(value, 'f', 2); }

/// Why the layout refused a candidate, in the thesis' terms and the user's language and unit.
QString refusalText(const Refusal& why, LengthUnit unit)
{
    using R = Refusal::Reason;
    switch (why.reason) {
    case R::NotStraightened: return TeachingPanel::tr("its top cannot be made straight at any height of B (§5.2)");
    case R::ErosionEverywhere:
        return TeachingPanel::tr("it would erode the layer by Δ = %1, more than ε = %2, at every height of B (eq. 5.5)")
            .arg(erosionText(why.a), erosionText(why.b));
    case R::EmptySegment: return TeachingPanel::tr("its border has no rows");
    case R::TooShort:
        return TeachingPanel::tr("the border is %1 high, and the ensuring, connecting and eroding parts need %2 (§5.3)")
            .arg(lengthText(why.a, unit), lengthText(why.b, unit));
    case R::NoRoomAtEdge: return TeachingPanel::tr("its strip would leave the card");
    case R::SourceTooNarrow:
        return TeachingPanel::tr("the layer is not W_C = %1 wide under its strip (eq. 5.6)").arg(lengthText(why.a, unit));
    case R::TargetTooLow: return TeachingPanel::tr("the deeper layer does not reach above its strip");
    case R::TooNarrow:
        return TeachingPanel::tr("it is %1 wide, narrower than the narrowest connection, %2 (§5.4)")
            .arg(lengthText(why.a, unit), lengthText(why.b, unit));
    case R::SheetTaken: return TeachingPanel::tr("its place on the sheet belongs to another layer or connection (rule 1, §5.2)");
    case R::BreaksLayer: return TeachingPanel::tr("it would cut layer %1 into pieces (rule 2, §5.2)").arg(why.layer);
    case R::ErosionAfterNarrowing:
        return TeachingPanel::tr("narrowed to fit, it would erode Δ = %1, more than ε = %2 (eq. 5.5)")
            .arg(erosionText(why.a), erosionText(why.b));
    case R::None: break;
    }
    return QString::fromStdString(why.text);
}

QString patchList(const std::vector<int>& ids)
{
    QStringList out;
    for (int id : ids) out << QString::number(id);
    return out.join(QStringLiteral(", "));
}

} // namespace

TeachingPanel::TeachingPanel(QWidget* parent) : QWidget(parent), model_(new LayerGraphModel(this))
{
    auto* root = new QVBoxLayout(this);

    auto* layerBox = new QGroupBox(tr("Why this layer stands"), this);
    auto* lb = new QVBoxLayout(layerBox);
    layerTitle_ = new QLabel(layerBox);
    layerTitle_->setWordWrap(true);
    QFont bold = layerTitle_->font();
    bold.setBold(true);
    layerTitle_->setFont(bold);
    lb->addWidget(layerTitle_);
    for (int r = 0; r < 3; ++r) {
        rules_[static_cast<std::size_t>(r)] = new QLabel(layerBox);
        rules_[static_cast<std::size_t>(r)]->setWordWrap(true);
        rules_[static_cast<std::size_t>(r)]->setTextFormat(Qt::RichText);
        lb->addWidget(rules_[static_cast<std::size_t>(r)]);
    }
    ruleVerdict_ = new QLabel(layerBox);
    ruleVerdict_->setWordWrap(true);
    lb->addWidget(ruleVerdict_);
    connectionTable_ = new QTreeWidget(layerBox);
    connectionTable_->setRootIsDecorated(false);
    connectionTable_->setAlternatingRowColors(true);
    connectionTable_->setHeaderLabels({tr("Connection"), tr("Kind"), tr("Score"), tr("Width"), tr("Erosion Δ"), tr("Joins")});
    connectionTable_->header()->setStretchLastSection(true);
    connectionTable_->setMinimumHeight(96);
    connectionTable_->setMaximumHeight(120);
    lb->addWidget(connectionTable_);
    noConnections_ = new QLabel(tr("No connection touches it: nothing of it is glued to another layer or "
                                   "the backdrop."),
                                layerBox);
    noConnections_->setWordWrap(true);
    lb->addWidget(noConnections_);
    refusedList_ = new QLabel(layerBox);
    refusedList_->setWordWrap(true);
    refusedList_->setTextFormat(Qt::RichText);
    lb->addWidget(refusedList_);
    auto* rigidRow = new QHBoxLayout();
    rigidityVerdict_ = new QLabel(layerBox);
    rigidityVerdict_->setWordWrap(true);
    rigidityVerdict_->setMinimumHeight(rigidityVerdict_->fontMetrics().lineSpacing() * 2 + 4);
    rigidityVerdict_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    showMotion_ = new QPushButton(tr("Show motion"), layerBox);
    showMotion_->setToolTip(tr("Animate the patches that still move in the 3D preview"));
    rigidRow->addWidget(rigidityVerdict_, 1);
    rigidRow->addWidget(showMotion_, 0, Qt::AlignTop);
    lb->addLayout(rigidRow);
    holdParagraph_ = new QLabel(layerBox);
    holdParagraph_->setWordWrap(true);
    holdParagraph_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    lb->addWidget(holdParagraph_);
    diagram_ = new LinkageDiagram(layerBox);
    diagram_->setToolTip(tr("The layer seen from the side: bars are patches, circles the folds that hinge them"));
    lb->addWidget(diagram_);
    auto* motionRow = new QHBoxLayout();
    motionBefore_ = new QPushButton(tr("Motion before repair"), layerBox);
    motionBefore_->setToolTip(tr("Play in the side view how the layer moves without its repair"));
    motionAfter_ = new QPushButton(tr("Motion after repair"), layerBox);
    motionAfter_->setToolTip(tr("Play in the side view how the layer moves in the finished card"));
    for (QPushButton* b : {motionBefore_, motionAfter_}) {
        b->setCheckable(true);
        motionRow->addWidget(b);
    }
    motionRow->addStretch(1);
    lb->addLayout(motionRow);
    motionCaption_ = new QLabel(layerBox);
    motionCaption_->setWordWrap(true);
    motionCaption_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    motionCaption_->setMinimumHeight(motionCaption_->fontMetrics().lineSpacing() * 2 + 4);
    lb->addWidget(motionCaption_);
    root->addWidget(layerBox);

    auto* stepBox = new QGroupBox(tr("How the card was made"), this);
    auto* sb = new QVBoxLayout(stepBox);
    stepTitle_ = new QLabel(stepBox);
    stepTitle_->setFont(bold);
    sb->addWidget(stepTitle_);
    stepImage_ = new QLabel(stepBox);
    stepImage_->setAlignment(Qt::AlignCenter);
    stepImage_->setMinimumSize(200, 150);
    stepImage_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    stepImage_->setStyleSheet(QStringLiteral("background: #eceef1; border: 1px solid #c8ccd2;"));
    sb->addWidget(stepImage_, 1);
    stepText_ = new QLabel(stepBox);
    stepText_->setWordWrap(true);
    stepText_->setMinimumHeight(stepText_->fontMetrics().height() * 3);
    stepText_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    sb->addWidget(stepText_);
    auto* buttons = new QHBoxLayout();
    back_ = new QPushButton(tr("◀ Back"), stepBox);
    next_ = new QPushButton(tr("Next ▶"), stepBox);
    buttons->addWidget(back_);
    buttons->addStretch(1);
    buttons->addWidget(next_);
    sb->addLayout(buttons);
    root->addWidget(stepBox, 1);

    connect(back_, &QPushButton::clicked, this, &TeachingPanel::back);
    connect(next_, &QPushButton::clicked, this, &TeachingPanel::next);
    const auto stopMotion = [this] {
        diagram_->play(LinkageDiagram::Playing::None);
        motionCaption_->clear();
    };
    connect(motionBefore_, &QPushButton::clicked, this, [this, stopMotion](bool on) {
        if (on) playMotionBefore();
        else stopMotion();
    });
    connect(motionAfter_, &QPushButton::clicked, this, [this, stopMotion](bool on) {
        if (on) playMotionAfter();
        else stopMotion();
    });
    connect(showMotion_, &QPushButton::clicked, this, [this] {
        if (const auto* n = model_->node(layer_); n && model_->isLayer(layer_))
            emit showMotionRequested(n->movingPatches);
    });
    showLayer();
    showStep();
}

struct TeachingPicture {
    LayerGraphModel::Graph graph;
    std::array<QImage, TeachingPanel::StepCount> images;
    QRect sheetCrop;               ///< Part of the sheet the sheet pictures show.
    std::vector<PatchSpan> spans;  ///< Side-view span of each of the layout's patches.
};

std::shared_ptr<const TeachingPicture> teachingPictureOf(const CardResult& card)
{
    using P = TeachingPanel;
    auto out = std::make_shared<TeachingPicture>();
    out->graph = LayerGraphModel::graphOf(card);
    out->images[P::Shading] = shadingImage(card.shape);
    out->images[P::Edges] = edgesImage(card.shape);
    out->images[P::Pieces] = labelImage(card.shape.pieces);
    out->images[P::Segments] = labelImage(card.shape.segments);
    out->images[P::Layers] = layersImage(card.initialLayers);
    out->images[P::Layout] = sheetImage(card, SheetTint::Shades, out->sheetCrop);
    out->images[P::Connections] = sheetImage(card, SheetTint::Scores, out->sheetCrop);
    out->images[P::StableCard] = sheetImage(card, SheetTint::Stability, out->sheetCrop);
    out->spans = patchSpans(card.layout);
    return out;
}

void TeachingPanel::setCard(const CardResult& card) { setCard(card, nullptr); }

void TeachingPanel::setCard(const CardResult& card, std::shared_ptr<const TeachingPicture> picture)
{
    if (!picture) picture = teachingPictureOf(card);
    model_->setGraph(picture->graph, &card.holds);
    connections_ = card.layout.connections;
    refused_ = card.layout.refused;
    cardLayers_ = card.layout.layers.layers;
    holds_ = card.holds;
    stableCardLayers_.clear();
    for (const LayerStability& s : card.stability.layers)
        if (s.paperStable) stableCardLayers_.push_back(s.layer);
    images_ = picture->images;  // implicitly shared: no pixel is copied
    sheetCrop_ = picture->sheetCrop;
    custom_.fill(false);
    frontLayers_ = card.initialLayers.labels;
    sheet_ = card.layout.sheet;
    patchLayer_.assign(card.layout.patches.size(), 0);
    for (const Patch& p : card.layout.patches)
        if (p.kind == PatchKind::Layer && static_cast<std::size_t>(p.id) < patchLayer_.size())
            patchLayer_[static_cast<std::size_t>(p.id)] = p.layer;
    linkage_ = SheetLayout{};
    linkage_.card = card.layout.card;
    linkage_.patches = card.layout.patches;
    linkage_.folds = card.layout.folds;
    linkage_.connections = card.layout.connections;
    spans_ = picture->spans;
    stability_ = card.stability;
    // The first layout has the graph's layers (ids and all) unless slivers or merges came before it.
    initial_.clear();
    if (card.initialStability.layers.size() == card.initialLayers.layers.size()) initial_ = card.initialStability.layers;
    layer_ = 0;
    step_ = 0;
    showLayer();
    showStep();
}

void TeachingPanel::setStepImage(int step, const QImage& image)
{
    if (step < 0 || step >= StepCount) return;
    images_[static_cast<std::size_t>(step)] = image;
    custom_[static_cast<std::size_t>(step)] = true; // Its geometry is the caller's: no highlight on it.
    if (step == step_) showStep();
}

QImage TeachingPanel::stepImage(int step) const
{
    if (step < 0 || step >= StepCount) return {};
    return images_[static_cast<std::size_t>(step)];
}

QImage TeachingPanel::highlightedStepImage(int step) const
{
    QImage img = stepImage(step);
    const LayerGraphModel::Node* n = model_->isLayer(layer_) ? model_->node(layer_) : nullptr;
    if (img.isNull() || !n || custom_[static_cast<std::size_t>(step)]) return img;
    // Which pixels of the picture are the selected layer: front view (its own id) or sheet (its card layer).
    std::function<bool(int, int)> inLayer;
    if (step == Layers && frontLayers_.width == img.width() && frontLayers_.height == img.height()) {
        inLayer = [&](int x, int y) { return frontLayers_.contains(x, y) && frontLayers_.at(x, y) == layer_; };
    } else if ((step == Layout || step == Connections || step == StableCard) && sheetCrop_.size() == img.size()) {
        inLayer = [&](int x, int y) {
            const int sx = x + sheetCrop_.left(), sy = y + sheetCrop_.top();
            if (!sheet_.contains(sx, sy)) return false;
            const int p = sheet_.at(sx, sy);
            return p >= 0 && static_cast<std::size_t>(p) < patchLayer_.size() &&
                   patchLayer_[static_cast<std::size_t>(p)] == n->cardLayer;
        };
    } else {
        return img;
    }
    img = img.convertToFormat(QImage::Format_RGB32);
    const QColor mark = highlightColour();
    for (int y = 0; y < img.height(); ++y) {
        auto* row = reinterpret_cast<QRgb*>(img.scanLine(y));
        for (int x = 0; x < img.width(); ++x) {
            if (!inLayer(x, y)) continue;
            const bool edge = !inLayer(x - 1, y) || !inLayer(x + 1, y) || !inLayer(x, y - 1) || !inLayer(x, y + 1);
            // A tint keeps the step's own colours readable; the rim says exactly where the layer ends.
            row[x] = edge ? mark.rgb()
                          : qRgb((qRed(row[x]) + 2 * mark.red()) / 3, (qGreen(row[x]) + 2 * mark.green()) / 3,
                                 (qBlue(row[x]) + 2 * mark.blue()) / 3);
        }
    }
    return img;
}

QColor TeachingPanel::highlightColour() { return {205, 40, 190}; } // Magenta: no fold, score or depth colour.

QString TeachingPanel::holdParagraph() const { return holdParagraph_->text(); }
QString TeachingPanel::refusedList() const { return refusedList_->text(); }
QString TeachingPanel::motionCaption() const { return motionCaption_->text(); }

void TeachingPanel::setLengthUnit(LengthUnit unit)
{
    unit_ = unit;
    diagram_->setLengthUnit(unit);
    showLayer();
}

bool TeachingPanel::beyondEpsilon(const Connection& c) const
{
    return c.kind == ConnectionKind::Horizontal && c.erosion > epsilon_;
}

void TeachingPanel::setEpsilon(double epsilon)
{
    if (epsilon == epsilon_) return;
    epsilon_ = epsilon;
    showLayer();
}

void TeachingPanel::showHold(const LayerGraphModel::Node& node)
{
    for (QPushButton* b : {motionBefore_, motionAfter_}) b->setChecked(false);
    motionCaption_->clear();
    const auto hold = std::find_if(holds_.begin(), holds_.end(), [&](const LayerHold& h) { return h.layer == node.cardLayer; });
    if (hold == holds_.end()) {
        holdParagraph_->setText(tr("None of its pixels made it into the card, so no layer of the card holds them."));
        diagram_->clear();
        motionBefore_->setEnabled(false);
        motionAfter_->setEnabled(false);
        return;
    }
    // Built once per selection: the side view, the chain and both motions (one linkage analysis).
    diagram_->setView(sideViewOf(linkage_, spans_, *hold, stability_));
    // Physics over the thesis: a strip beyond ε (eq. 5.5) is laid only when none within it holds the layer.
    QStringList beyond;
    for (std::size_t i = 0; i < connections_.size(); ++i) {
        const Connection& c = connections_[i];
        if ((c.source != hold->layer && c.target != hold->layer) || !beyondEpsilon(c)) continue;
        const int other = c.source == hold->layer ? c.target : c.source;
        beyond << tr("Its connection %1, with %2 at h = %3, erodes Δ = %4, beyond the thesis' limit ε = %5 (eq. 5.5): "
                     "the thesis would refuse it, but no connection within ε could hold the layer, and the card must "
                     "stand first.")
                      .arg(i)
                      .arg(joinedName(other), lengthText(c.heightMm, unit_), erosionText(c.erosion),
                           erosionText(epsilon_));
    }
    QString text = holdParagraphOf(*hold, diagram_->view(), unit_);
    if (!beyond.isEmpty()) text += QLatin1Char(' ') + beyond.join(QLatin1Char(' '));
    holdParagraph_->setText(text);
    const bool drawn = !diagram_->view().bars.empty();
    motionBefore_->setEnabled(drawn);
    motionAfter_->setEnabled(drawn);
}

void TeachingPanel::playMotionBefore()
{
    motionAfter_->setChecked(false);
    motionBefore_->setChecked(true);
    // The 3D preview knows only the final layout, and the card keeps no first layout whose patch ids
    // initialStability names, so the motion before the repair plays here, in the side view: the
    // final linkage with the repair's hinges taken away.
    diagram_->play(LinkageDiagram::Playing::Before);
    const SideView& v = diagram_->view();
    const int freeBars = int(diagram_->movingPatches().size());
    QString text;
    if (v.repairPatches.empty())
        text = v.before.empty() ? tr("It needed no repair: nothing moves, before or after.")
                                : tr("Nothing was repaired for it, and it moves as drawn: %n bar(s) of this side "
                                     "view are free.", nullptr, freeBars);
    else
        text = v.before.empty() ? tr("Nothing moves without its repair either: other parts of the card hold it.")
                                : tr("Without its repair it moves as drawn: %n bar(s) of this side view are free.",
                                     nullptr, freeBars);
    if (layer_ > 0 && static_cast<std::size_t>(layer_) <= initial_.size() &&
        initial_[static_cast<std::size_t>(layer_ - 1)].layer == layer_) {
        const LayerStability& s = initial_[static_cast<std::size_t>(layer_ - 1)];
        text += QLatin1Char(' ') + (s.rigid ? tr("In the first layout, before any repair, it was rigid.")
                                            : tr("In the first layout, before any repair, %n of its patch(es) moved.",
                                                 nullptr, int(s.movingPatches.size())));
    }
    motionCaption_->setText(text);
}

void TeachingPanel::playMotionAfter()
{
    motionBefore_->setChecked(false);
    motionAfter_->setChecked(true);
    diagram_->play(LinkageDiagram::Playing::After);
    motionCaption_->setText(diagram_->view().after.empty()
                                ? tr("Rigid: nothing moves.")
                                : tr("In the finished card it still moves, as drawn; Show motion plays it in the 3D "
                                     "preview."));
}

QString TeachingPanel::ruleVerdict() const { return ruleVerdict_->text(); }
QString TeachingPanel::rigidityVerdict() const { return rigidityVerdict_->text(); }
int TeachingPanel::connectionRows() const { return connectionTable_->topLevelItemCount(); }
bool TeachingPanel::motionAvailable() const { return showMotion_->isEnabled() && !showMotion_->isHidden(); }

void TeachingPanel::selectLayer(int layer)
{
    layer_ = model_->isLayer(layer) ? layer : 0;
    showLayer();
    showStep();
}

void TeachingPanel::showLayer()
{
    connectionTable_->clear();
    const LayerGraphModel::Node* n = model_->isLayer(layer_) ? model_->node(layer_) : nullptr;
    if (!n) {
        layerTitle_->setText(tr("Select a layer in the graph to see what holds it up."));
        for (int r = 0; r < 3; ++r)
            rules_[static_cast<std::size_t>(r)]->setText(QStringLiteral("○ ") + ruleSentence(r + 1));
        ruleVerdict_->clear();
        rigidityVerdict_->clear();
        showMotion_->setHidden(true);
        connectionTable_->setVisible(false);
        noConnections_->setVisible(false);
        refusedList_->clear();
        refusedList_->setVisible(false);
        holdParagraph_->clear();
        diagram_->clear();
        motionBefore_->setEnabled(false);
        motionAfter_->setEnabled(false);
        for (QPushButton* b : {motionBefore_, motionAfter_}) b->setChecked(false);
        motionCaption_->clear();
        return;
    }
    showHold(*n);
    layerTitle_->setText(
        tr("Layer %1 — %2 in front of the backdrop, rank %3").arg(n->id).arg(lengthText(n->distanceMm, unit_)).arg(n->rank));
    const int applied = n->paperStable ? static_cast<int>(n->paperRule) : 0;
    for (int r = 1; r <= 3; ++r) {
        QLabel* label = rules_[static_cast<std::size_t>(r - 1)];
        // The rule that made it stable in bold green; rules are tried in order, so later ones are moot.
        if (r == applied)
            label->setText(QStringLiteral("<b style='color:#1f8a3a'>✔ %1</b>").arg(ruleSentence(r).toHtmlEscaped()));
        else
            label->setText(
                QStringLiteral("<span style='color:#6b7280'>○ %1</span>").arg(ruleSentence(r).toHtmlEscaped()));
    }

    // What the rules see: ground contact, the backdrop and stable layers through connections.
    const int card = n->cardLayer;
    bool ground = false, backdrop = false;
    std::set<int> stableNeighbours;
    for (const Layer& l : cardLayers_)
        if (l.id == card) ground = l.touchesGround;
    for (std::size_t i = 0; i < connections_.size(); ++i) {
        const Connection& c = connections_[i];
        if (c.source != card && c.target != card) continue;
        const int other = c.source == card ? c.target : c.source;
        if (other == 0)
            backdrop = true;
        else if (std::find(stableCardLayers_.begin(), stableCardLayers_.end(), other) != stableCardLayers_.end())
            stableNeighbours.insert(other);
        auto* row = new QTreeWidgetItem(connectionTable_);
        row->setText(0, QString::number(i));
        row->setText(1, c.kind == ConnectionKind::Horizontal ? tr("horizontal") : tr("vertical"));
        row->setText(2, QString::number(c.score, 'f', 2));
        row->setText(3, lengthText(c.widthMm, unit_));
        // Eq. 5.5's Δ of a horizontal connection, against ε; a vertical one's erosion is another measure (eq. 5.6).
        if (c.kind == ConnectionKind::Horizontal)
            row->setText(4, beyondEpsilon(c) ? tr("%1 > ε").arg(erosionText(c.erosion)) : erosionText(c.erosion));
        const QString to = joinedName(other);
        row->setText(5, (c.source == card ? tr("to %1") : tr("from %1")).arg(to) +
                            (c.reinforcement ? tr(" (reinforcement)") : QString()));
        for (int col = 2; col <= 4; ++col) row->setTextAlignment(col, Qt::AlignRight | Qt::AlignVCenter);
    }
    for (int col = 0; col < 5; ++col) connectionTable_->resizeColumnToContents(col);
    connectionTable_->setVisible(connectionTable_->topLevelItemCount() > 0);
    noConnections_->setVisible(connectionTable_->topLevelItemCount() == 0);
    showRefused(card);

    if (n->rigidity == LayerGraphModel::Rigidity::Unknown) {
        ruleVerdict_->setText(tr("The card's stability has not been assessed."));
        rigidityVerdict_->clear();
        showMotion_->setHidden(true);
        return;
    }
    if (applied > 0) {
        ruleVerdict_->setText(tr("Stable by rule %1.").arg(applied) + QLatin1Char(' ') +
                              tr("The stability report says: %1.").arg(n->reason));
    } else {
        const QString g = ground ? tr("stands on the ground") : tr("does not reach the ground");
        const QString b = backdrop ? tr("reaches the backdrop") : tr("has no connection to the backdrop");
        const int k = int(stableNeighbours.size());
        const QString held = k == 0   ? tr("is connected with no stable layer")
                             : k == 1 ? tr("is connected with only one stable layer")
                                      : tr("is connected with %n stable layer(s)", nullptr, k);
        ruleVerdict_->setText(tr("None of the three rules applies: it %1, %2, and %3.").arg(g, b, held));
    }
    const bool rigid = n->rigidity == LayerGraphModel::Rigidity::Rigid;
    QString physical;
    if (rigid && applied > 0)
        physical = tr("The physical test agrees: the hinge linkage holds every patch of it.");
    else if (rigid)
        physical = tr("The physical test disagrees: the hinge linkage holds it although no rule applies.");
    else if (applied > 0)
        physical = tr("The physical test disagrees: rule %1 calls it stable, yet patch(es) %2 can move.", nullptr,
                      int(n->movingPatches.size()))
                       .arg(applied)
                       .arg(patchList(n->movingPatches));
    else
        physical = tr("The physical test agrees: patch(es) %1 can move.", nullptr, int(n->movingPatches.size()))
                       .arg(patchList(n->movingPatches));
    // What the refinement made of it: the card layer its pixels went to, and what holds that.
    const auto hold = std::find_if(holds_.begin(), holds_.end(), [&](const LayerHold& h) { return h.layer == n->cardLayer; });
    if (hold != holds_.end())
        physical += QLatin1Char('\n') + tr("In the card it is part of layer %1: %2.").arg(n->cardLayer).arg(holdText(*hold));
    rigidityVerdict_->setText(physical);
    showMotion_->setHidden(rigid || n->movingPatches.empty());
    showMotion_->setEnabled(!n->movingPatches.empty());
}

void TeachingPanel::showRefused(int cardLayer)
{
    constexpr int kShown = 6;  // more would push the verdicts out of a docked panel
    // Those abandoned when placed first: made, then refused by a rule, they teach the rules.
    std::vector<RefusedConnection> own;
    for (const RefusedConnection& r : refused_)
        if (r.source == cardLayer) own.push_back(r);
    std::stable_partition(own.begin(), own.end(), [](const RefusedConnection& r) { return r.generated; });
    QStringList lines;
    int more = 0;
    for (const RefusedConnection& r : own) {
        if (lines.size() == kShown) {
            ++more;
            continue;
        }
        const QString pattern = r.kind == ConnectionKind::Horizontal ? tr("A horizontal connection to %1 at x = %2: %3")
                                                                      : tr("A vertical connection to %1 at x = %2: %3");
        const QString line = pattern.arg(joinedName(r.target), lengthText(r.xMm, unit_), refusalText(r.why, unit_));
        lines << QStringLiteral("<li>%1</li>").arg(line.toHtmlEscaped());
    }
    if (more > 0) lines << QStringLiteral("<li>%1</li>").arg(tr("and %n more", nullptr, more).toHtmlEscaped());
    refusedList_->setText(lines.isEmpty() ? QString()
                                          : QStringLiteral("%1<ul style='margin-left:-24px'>%2</ul>")
                                                .arg(tr("Connections tried from it and not placed:").toHtmlEscaped(), lines.join(QString())));
    refusedList_->setVisible(!lines.isEmpty());
}

QString TeachingPanel::stepTitle(int step)
{
    switch (step) {
    case Shading: return tr("Shading");
    case Edges: return tr("Edges");
    case Pieces: return tr("Pieces");
    case Segments: return tr("Segments");
    case Layers: return tr("Layers");
    case Layout: return tr("Layout");
    case Connections: return tr("Connections");
    case StableCard: return tr("Stable card");
    default: break;
    }
    return {};
}

QString TeachingPanel::stepExplanation(int step)
{
    switch (step) {
    case Shading:
        return tr("Bi-level shading (eq. 4.1) marks a pixel lit when its surface turns towards the light by more "
                  "than k, so lit and dark regions outline the animal's parts.");
    case Edges:
        return tr("Canny runs twice, on the shading (orange) and on the remapped depth of eq. 4.2 (blue), finding "
                  "both creases of form and steps in depth.");
    case Pieces:
        return tr("The edges cut the silhouette into pieces: each colour is one connected region that no edge "
                  "crosses.");
    case Segments:
        return tr("Pieces that vanish under a small erosion are dropped and the rest grow until they fill the "
                  "silhouette, giving the segments the user may merge.");
    case Layers:
        return tr("Each segment becomes a layer at its mean depth (eq. 4.3), quantized into depth ranks: warm "
                  "layers stand in front, cool ones near the backdrop.");
    case Layout:
        return tr("Each layer goes onto the sheet at its distance d in front of the backdrop, so that its folds "
                  "lie on the lines v = h − d.");
    case Connections:
        return tr("Connections scored by eqs. 5.1–5.7 and placed best first join each layer to a deeper one or "
                  "the backdrop; green scores high, orange low.");
    case StableCard:
        return tr("The physical test treats every fold as a hinge: green layers cannot move once the card stands "
                  "at 90°, red ones still can.");
    default: break;
    }
    return {};
}

void TeachingPanel::setStep(int step)
{
    step = std::clamp(step, 0, StepCount - 1);
    if (step == step_) return;
    step_ = step;
    showStep();
    emit stepChanged(step_);
}

void TeachingPanel::next() { setStep(step_ + 1); }
void TeachingPanel::back() { setStep(step_ - 1); }

void TeachingPanel::showStep()
{
    stepTitle_->setText(tr("Step %1 of %2: %3").arg(step_ + 1).arg(StepCount).arg(stepTitle(step_)));
    stepText_->setText(stepExplanation(step_));
    const QImage img = highlightedStepImage(step_);
    if (img.isNull()) {
        stepImage_->setPixmap({});
        stepImage_->setText(tr("No card yet."));
    } else {
        const QSize room = stepImage_->contentsRect().size() - QSize(8, 8);
        stepImage_->setPixmap(QPixmap::fromImage(
            img.scaled(room.expandedTo(QSize(16, 16)), Qt::KeepAspectRatio, Qt::SmoothTransformation)));
    }
    back_->setEnabled(step_ > 0);
    next_->setEnabled(step_ + 1 < StepCount);
}

void TeachingPanel::resizeEvent(QResizeEvent* event)
{
    QWidget::resizeEvent(event);
    showStep();
}

} // namespace origamic::ui
