#include "views/LinkageDiagram.h"


#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

namespace origamic::ui {

namespace {

constexpr int kBackdrop = 0, kGround = 1;

bool inRange(const SheetLayout& lay, int p) { return p >= 0 && static_cast<std::size_t>(p) < lay.patches.size(); }

// Velocity of the side-view point (z, y) on a bar moving by (dz, dy, dθ) (Linkage.cpp's rows).
QPointF velocity(const std::array<double, 3>& m, double z, double y) { return {m[0] - m[2] * y, m[1] + m[2] * z}; }

// A first-order motion of the `free` bars that keeps every pin together (fixed bars still): a
// null vector of the pin rows, by Gauss–Jordan elimination; the one that moves the layer most.
SideView::Motion motionOf(const SideView& view, const std::vector<SideView::Pin>& pins, const std::vector<char>& free,
                          std::size_t patchCount)
{
    std::vector<int> column(patchCount, -1), patchOfBody;
    for (const SideView::Bar& b : view.bars)
        if (free[static_cast<std::size_t>(b.patch)] && column[static_cast<std::size_t>(b.patch)] < 0) {
            column[static_cast<std::size_t>(b.patch)] = 3 * static_cast<int>(patchOfBody.size());
            patchOfBody.push_back(b.patch);
        }
    const std::size_t cols = 3 * patchOfBody.size();
    if (cols == 0) return {};
    std::vector<std::vector<double>> a;
    double largest = 1;
    for (const SideView::Pin& p : pins) {
        std::vector<double> rz(cols, 0), ry(cols, 0);
        bool any = false;
        for (const auto& [patch, sign] : {std::pair{p.a, 1.0}, std::pair{p.b, -1.0}}) {
            const int c = column[static_cast<std::size_t>(patch)];
            if (c < 0) continue;
            any = true;
            rz[std::size_t(c)] += sign, rz[std::size_t(c + 2)] -= sign * p.y;
            ry[std::size_t(c + 1)] += sign, ry[std::size_t(c + 2)] += sign * p.z;
            largest = std::max({largest, std::abs(p.y), std::abs(p.z)});
        }
        if (any) a.push_back(std::move(rz)), a.push_back(std::move(ry));
    }
    // Reduced row echelon form; columns without a pivot are the motion's freedoms.
    std::vector<int> pivotOfColumn(cols, -1);
    std::size_t row = 0;
    const double tol = 1e-9 * largest;
    for (std::size_t c = 0; c < cols && row < a.size(); ++c) {
        std::size_t best = row;
        for (std::size_t r = row; r < a.size(); ++r)
            if (std::abs(a[r][c]) > std::abs(a[best][c])) best = r;
        if (std::abs(a[best][c]) <= tol) continue;
        std::swap(a[row], a[best]);
        const double pv = a[row][c];
        for (double& x : a[row]) x /= pv;
        for (std::size_t r = 0; r < a.size(); ++r)
            if (r != row && a[r][c] != 0) {
                const double f = a[r][c];
                for (std::size_t k = 0; k < cols; ++k) a[r][k] -= f * a[row][k];
            }
        pivotOfColumn[c] = static_cast<int>(row++);
    }
    SideView::Motion best;
    double bestSpeed = 1e-9;
    for (std::size_t f = 0; f < cols; ++f) {
        if (pivotOfColumn[f] >= 0) continue;
        std::vector<double> x(cols, 0);
        x[f] = 1;
        for (std::size_t c = 0; c < cols; ++c)
            if (pivotOfColumn[c] >= 0) x[c] = -a[std::size_t(pivotOfColumn[c])][f];
        SideView::Motion m(patchCount, {0.0, 0.0, 0.0});
        for (std::size_t i = 0; i < patchOfBody.size(); ++i)
            m[std::size_t(patchOfBody[i])] = {x[3 * i], x[3 * i + 1], x[3 * i + 2]};
        double speed = 0;
        for (const SideView::Bar& b : view.bars)
            if (b.role == SideView::Role::Layer)
                for (const QPointF v : {velocity(m[std::size_t(b.patch)], b.z0, b.y0), velocity(m[std::size_t(b.patch)], b.z1, b.y1)})
                    speed = std::max(speed, std::hypot(v.x(), v.y()));
        if (speed > bestSpeed) bestSpeed = speed, best = std::move(m);
    }
    return best;
}

} // namespace

std::vector<PatchSpan> patchSpans(const SheetLayout& layout)
{
    std::vector<PatchSpan> spans(layout.patches.size());
    std::vector<int> rowMin(layout.patches.size(), -1), rowMax(layout.patches.size(), -1);
    const LabelMap& s = layout.sheet;
    for (int r = 0; r < s.height; ++r)
        for (int c = 0; c < s.width; ++c) {
            const int p = s.at(c, r);
            if (p < 0 || static_cast<std::size_t>(p) >= spans.size()) continue;
            auto& lo = rowMin[static_cast<std::size_t>(p)];
            auto& hi = rowMax[static_cast<std::size_t>(p)];
            if (lo < 0 || r < lo) lo = r;
            hi = std::max(hi, r);
        }
    for (const Patch& p : layout.patches) {
        const auto i = static_cast<std::size_t>(p.id);
        if (i >= spans.size() || rowMin[i] < 0) continue;
        const double vTop = layout.vOfRowTop(rowMin[i]), vBottom = layout.vOfRowTop(rowMax[i] + 1);
        // v = y − d on a vertical patch, v = h − z on a horizontal one (GEOMETRY.md).
        if (p.vertical())
            spans[i] = {std::max(0.0, vBottom + p.distanceMm), std::max(0.0, vTop + p.distanceMm), true};
        else
            spans[i] = {std::max(0.0, p.heightMm - vTop), std::max(0.0, p.heightMm - vBottom), true};
    }
    return spans;
}

SideView sideViewOf(const SheetLayout& layout, const std::vector<PatchSpan>& spans, const LayerHold& hold,
                    const StabilityReport& stability)
{
    SideView view;
    view.layer = hold.layer;
    const std::size_t n = layout.patches.size();
    if (spans.size() != n) return view;
    const auto patch = [&](int p) -> const Patch& { return layout.patches[static_cast<std::size_t>(p)]; };
    const auto connectionOf = [&](int p) -> const Connection* {
        const Patch& q = patch(p);
        if (q.kind != PatchKind::Connection || q.connection < 0 ||
            static_cast<std::size_t>(q.connection) >= layout.connections.size())
            return nullptr;
        return &layout.connections[static_cast<std::size_t>(q.connection)];
    };
    std::vector<char> mine(n, 0), drawn(n, 0), moving(n, 0);
    for (const Patch& p : layout.patches)
        if (p.kind == PatchKind::Layer && p.layer == hold.layer) mine[static_cast<std::size_t>(p.id)] = 1;
    for (int p : stability.linkage.moving)
        if (inRange(layout, p)) moving[static_cast<std::size_t>(p)] = 1;
    std::vector<const Fold*> folds;
    for (const Fold& f : layout.folds)
        if (inRange(layout, f.verticalPatch) && inRange(layout, f.horizontalPatch)) folds.push_back(&f);

    // The layer's bars, the horizontal patches hinged to them, and the verticals at their far ends.
    std::set<int> horizontals;
    for (const Fold* f : folds)
        if (mine[static_cast<std::size_t>(f->verticalPatch)] && patch(f->horizontalPatch).kind == PatchKind::Connection)
            horizontals.insert(f->horizontalPatch);
    std::set<int> supports;
    for (const Fold* f : folds)
        if (horizontals.count(f->horizontalPatch) && !mine[static_cast<std::size_t>(f->verticalPatch)] &&
            patch(f->verticalPatch).kind == PatchKind::Layer)
            supports.insert(f->verticalPatch);
    const auto addBar = [&](int p, SideView::Role role) {
        const PatchSpan& s = spans[static_cast<std::size_t>(p)];
        if (!s.onSheet) return;
        drawn[static_cast<std::size_t>(p)] = 1;
        SideView::Bar b;
        b.patch = p;
        b.role = role;
        b.vertical = patch(p).vertical();
        if (b.vertical)
            b.z0 = b.z1 = patch(p).distanceMm, b.y0 = s.lo, b.y1 = s.hi;
        else
            b.y0 = b.y1 = patch(p).heightMm, b.z0 = s.lo, b.z1 = s.hi;
        view.bars.push_back(b);
    };
    for (std::size_t p = 0; p < n; ++p)
        if (mine[p]) addBar(static_cast<int>(p), SideView::Role::Layer);
    for (int p : horizontals) addBar(p, SideView::Role::Connection);
    for (int p : supports) addBar(p, SideView::Role::Support);
    if (view.bars.empty()) return view;

    const auto shown = [&](int p) { return p == kBackdrop || p == kGround || drawn[static_cast<std::size_t>(p)]; };
    std::set<std::tuple<int, int, long, long>> seen;
    for (const Fold* f : folds) {
        const int a = f->verticalPatch, b = f->horizontalPatch;
        if (!shown(a) || !shown(b) || (a == kBackdrop && b == kGround)) continue;
        const double z = patch(a).distanceMm, y = patch(b).heightMm;
        if (seen.insert({a, b, std::lround(z * 1e6), std::lround(y * 1e6)}).second) view.pins.push_back({a, b, z, y});
    }

    // The holding chain: a bar of the layer pinned at its foot to something rigid and horizontal,
    // and a connection from it pinned at its far end to something rigid and vertical (a triangle).
    const auto rigid = [&](int p) { return p == kBackdrop || p == kGround || !moving[static_cast<std::size_t>(p)]; };
    const auto own = [&](int p) {
        const Connection* c = connectionOf(p);
        return c && (c->source == hold.layer || c->target == hold.layer);
    };
    const auto footRank = [&](int p) { return p == kGround ? 0 : own(p) ? 2 : 1; }; // ground, then shelves
    std::vector<SideView::Pin> byFoot = view.pins;
    std::stable_sort(byFoot.begin(), byFoot.end(),
                     [&](const SideView::Pin& x, const SideView::Pin& y) { return footRank(x.b) < footRank(y.b); });
    for (const SideView::Pin& foot : byFoot) {
        if (view.chainFound) break;
        if (!mine[static_cast<std::size_t>(foot.a)] || !rigid(foot.b)) continue;
        for (int pass = 0; pass < 2 && !view.chainFound; ++pass) // the layer's own connections first
            for (const SideView::Pin& top : view.pins) {
                if (top.a != foot.a || top.b == foot.b || top.b == kGround || own(top.b) != (pass == 0) ||
                    std::abs(top.y - foot.y) < 1e-9)
                    continue;
                const auto far = std::find_if(view.pins.begin(), view.pins.end(), [&](const SideView::Pin& q) {
                    return q.b == top.b && q.a != foot.a && !mine[static_cast<std::size_t>(q.a)] && rigid(q.a) &&
                           std::abs(q.z - top.z) > 1e-9;
                });
                if (far == view.pins.end()) continue;
                view.chainFound = true;
                view.chainBar = foot.a;
                view.standsOn = foot.b;
                view.chainConnection = top.b;
                view.reaches = far->a;
                view.reachesLayer = patch(far->a).kind == PatchKind::Backdrop ? 0 : patch(far->a).layer;
                view.reachesDistanceMm = far->z;
                view.footMm = foot.y;
                view.topMm = top.y;
                break;
            }
    }
    for (SideView::Bar& b : view.bars)
        b.chain = view.chainFound && (b.patch == view.chainBar || b.patch == view.chainConnection);
    for (const SideView::Bar& b : view.bars)
        if (b.role == SideView::Role::Layer) view.distanceMm = b.z0;

    // The repair: a strip's foot on the ground, the shelf's fold it stands on, connections the refinement added.
    std::set<std::pair<int, int>> repairHinges;
    std::set<int> repair, reinforcements;
    int shelfPatch = -1;
    for (const SideView::Pin& p : view.pins) {
        if (!mine[static_cast<std::size_t>(p.a)]) continue;
        const Connection* c = p.b == kGround ? nullptr : connectionOf(p.b);
        const bool strip = p.b == kGround && (hold.kind == HoldKind::GroundStrip || hold.kind == HoldKind::SupportStrip);
        const bool shelf = hold.kind == HoldKind::Shelf && c && c->source == hold.onLayer && c->source != hold.layer;
        if (!strip && !shelf) continue;
        repairHinges.insert({p.a, p.b});
        repair.insert(strip ? p.a : p.b);
        if (shelf && (shelfPatch < 0 || p.b == view.standsOn)) shelfPatch = p.b;
    }
    if (shelfPatch >= 0) {
        view.shelfHeightMm = patch(shelfPatch).heightMm;
        for (const SideView::Pin& q : view.pins) {
            if (q.b != shelfPatch || mine[static_cast<std::size_t>(q.a)]) continue;
            const Patch& v = patch(q.a);
            if (v.kind == PatchKind::Layer && v.layer == hold.onLayer)
                view.shelfDistanceMm = q.z;
            else if (view.shoulderDistanceMm < 0) {
                view.shoulderDistanceMm = q.z;
                view.shoulderLayer = v.kind == PatchKind::Backdrop ? 0 : v.layer;
            }
        }
    }
    for (int p : horizontals)
        if (const Connection* c = connectionOf(p); c && c->reinforcement && own(p)) reinforcements.insert(p);
    repair.insert(reinforcements.begin(), reinforcements.end());
    view.removedPatches.assign(reinforcements.begin(), reinforcements.end());
    view.repairPatches.assign(repair.begin(), repair.end());

    // After: the final linkage's verdict. Before: the same pins without the repair's, since the card
    // keeps no first layout (CardResult::initialStability has its verdict, not its geometry). The
    // motion is solved on the drawn bars alone: the layer's bars and its own connections move, every
    // other patch is held (rigid in the final card), which keeps it to a tiny matrix per selection.
    std::vector<char> free(n, 0);
    for (const SideView::Bar& b : view.bars)
        if ((b.role == SideView::Role::Layer || own(b.patch)) && !reinforcements.count(b.patch))
            free[static_cast<std::size_t>(b.patch)] = 1;
    const auto layerMoves = [&] {
        return std::any_of(view.bars.begin(), view.bars.end(), [&](const SideView::Bar& b) {
            return b.role == SideView::Role::Layer && moving[static_cast<std::size_t>(b.patch)];
        });
    };
    std::vector<SideView::Pin> kept;
    for (const SideView::Pin& p : view.pins)
        if (!repairHinges.count({p.a, p.b}) && !reinforcements.count(p.b)) kept.push_back(p);
    if (layerMoves()) view.after = motionOf(view, view.pins, free, n);
    view.before = repair.empty() ? (layerMoves() ? view.after : SideView::Motion{}) : motionOf(view, kept, free, n);
    return view;
}

LinkageDiagram::LinkageDiagram(QWidget* parent) : QWidget(parent)
{
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
    timer_.setInterval(40);
    connect(&timer_, &QTimer::timeout, this, [this] {
        phase_ += 0.15;
        update();
    });
}

QColor LinkageDiagram::chainColour() { return {205, 40, 190}; } // The teaching panel's layer colour.

void LinkageDiagram::setView(SideView view)
{
    view_ = std::move(view);
    zMax_ = yMax_ = 1;
    for (const SideView::Bar& b : view_.bars) {
        zMax_ = std::max({zMax_, b.z0, b.z1});
        yMax_ = std::max({yMax_, b.y0, b.y1});
    }
    play(Playing::None);
}

void LinkageDiagram::clear() { setView({}); }

void LinkageDiagram::setLengthUnit(LengthUnit unit)
{
    unit_ = unit;
    update();
}

const SideView::Motion* LinkageDiagram::motion() const
{
    const SideView::Motion* m = playing_ == Playing::Before ? &view_.before
                                : playing_ == Playing::After ? &view_.after
                                                             : nullptr;
    return m && !m->empty() ? m : nullptr;
}

void LinkageDiagram::play(Playing what)
{
    playing_ = what;
    phase_ = 0;
    amplitudeMm_ = 0;
    if (const SideView::Motion* m = motion()) {
        // Scaled so the fastest drawn point moves 8 % of the picture: first order, made visible.
        double fastest = 0;
        for (const SideView::Bar& b : view_.bars) {
            if (removed(b.patch)) continue;
            const auto& v = (*m)[static_cast<std::size_t>(b.patch)];
            for (const QPointF p : {velocity(v, b.z0, b.y0), velocity(v, b.z1, b.y1)})
                fastest = std::max(fastest, std::hypot(p.x(), p.y()));
        }
        amplitudeMm_ = fastest > 0 ? 0.08 * std::max(zMax_, yMax_) / fastest : 0;
        phase_ = 0.6; // start away from the rest pose, so a still frame already shows the motion
        timer_.start();
    } else {
        timer_.stop();
    }
    update();
}

std::vector<int> LinkageDiagram::movingPatches() const
{
    std::vector<int> out;
    if (const SideView::Motion* m = motion())
        for (const SideView::Bar& b : view_.bars) {
            if (removed(b.patch)) continue;
            const auto& v = (*m)[static_cast<std::size_t>(b.patch)];
            if (std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2]) * std::max(zMax_, yMax_)}) > 1e-7)
                out.push_back(b.patch);
        }
    return out;
}

bool LinkageDiagram::removed(int patch) const
{
    return playing_ == Playing::Before &&
           std::find(view_.removedPatches.begin(), view_.removedPatches.end(), patch) != view_.removedPatches.end();
}

QPointF LinkageDiagram::moved(int patch, double z, double y) const
{
    const SideView::Motion* m = motion();
    if (!m || removed(patch) || patch < 0 || static_cast<std::size_t>(patch) >= m->size()) return {z, y};
    return QPointF(z, y) + velocity((*m)[static_cast<std::size_t>(patch)], z, y) * (amplitudeMm_ * std::sin(phase_));
}

double LinkageDiagram::displacementMm() const
{
    double most = 0;
    for (const SideView::Bar& b : view_.bars)
        for (const QPointF p : {QPointF(b.z0, b.y0), QPointF(b.z1, b.y1)}) {
            const QPointF d = moved(b.patch, p.x(), p.y()) - p;
            most = std::max(most, std::hypot(d.x(), d.y()));
        }
    return most;
}

void LinkageDiagram::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing, true);
    p.fillRect(rect(), QColor(250, 250, 252));
    p.setPen(QColor(200, 204, 210));
    p.drawRect(rect().adjusted(0, 0, -1, -1));
    QFont small = font();
    small.setPointSizeF(small.pointSizeF() * 0.9);
    p.setFont(small);
    const QFontMetrics fm(small);
    if (view_.bars.empty()) {
        p.setPen(QColor(107, 114, 128));
        p.drawText(rect().adjusted(8, 8, -8, -8), Qt::AlignCenter | Qt::TextWordWrap,
                   view_.layer > 0 ? tr("This layer has no patch on the sheet: there is no linkage to draw.")
                                   : tr("Select a layer to see its side view."));
        return;
    }

    // Side view: the backdrop on the left, z towards the viewer to the right, y up; each axis may
    // stretch up to 6 times the other: layers stand a few mm apart on cards many cm tall.
    const int left = fm.horizontalAdvance(tr("h = %1").arg(lengthText(888.8, unit_))) + 14;
    const int top = 2 * fm.height() + 14, bottom = 2 * fm.height() + 12, right = 16;
    const double zSpan = zMax_ * 1.12, ySpan = yMax_ * 1.08;
    double kz = (width() - left - right) / zSpan, ky = (height() - top - bottom) / ySpan;
    kz = std::min(kz, 6 * ky);
    ky = std::min(ky, 6 * kz);
    const double x0 = left, y0 = height() - bottom;
    const auto at = [&](QPointF zy) { return QPointF(x0 + zy.x() * kz, y0 - zy.y() * ky); };

    // The fixed ground and backdrop, hatched.
    const QColor fixedInk(70, 74, 82);
    p.setPen(QPen(fixedInk, 2));
    const QPointF corner = at({0, 0}), groundEnd = at({zSpan, 0}), backdropTop = at({0, ySpan});
    p.drawLine(corner, groundEnd);
    p.drawLine(corner, backdropTop);
    p.setPen(QPen(fixedInk, 1));
    for (double x = corner.x() + 4; x <= groundEnd.x(); x += 8) p.drawLine(QPointF(x, y0), QPointF(x - 6, y0 + 6));
    for (double y = corner.y() - 4; y >= backdropTop.y(); y -= 8) p.drawLine(QPointF(x0, y), QPointF(x0 - 6, y + 6));
    p.setPen(fixedInk);
    p.drawText(QRectF(groundEnd.x() - 120, y0 - fm.height() - 2, 118, fm.height()), Qt::AlignRight, tr("ground"));
    p.drawText(QRectF(x0 - 80, backdropTop.y() - fm.height() - 3, 160, fm.height()), Qt::AlignCenter, tr("backdrop"));

    // Bars: at rest faint and dashed when they move, then where the motion has taken them.
    const bool anim = motion() != nullptr;
    const QColor grey(150, 153, 160), darkGrey(105, 110, 118), faint(200, 203, 208);
    for (const SideView::Bar& b : view_.bars) {
        const QColor c = b.chain ? chainColour() : b.role == SideView::Role::Layer ? darkGrey : grey;
        const QPointF a0 = at({b.z0, b.y0}), a1 = at({b.z1, b.y1});
        const QPointF m0 = at(moved(b.patch, b.z0, b.y0)), m1 = at(moved(b.patch, b.z1, b.y1));
        if (removed(b.patch)) { // added by the repair: not there before it
            p.setPen(QPen(b.chain ? chainColour().lighter(150) : faint, 2.5, Qt::DashLine));
            p.drawLine(a0, a1);
            continue;
        }
        if (anim && (m0 != a0 || m1 != a1)) {
            p.setPen(QPen(faint, 2, Qt::DashLine));
            p.drawLine(a0, a1);
        }
        p.setPen(QPen(c, b.chain ? 5 : b.role == SideView::Role::Support ? 2.5 : 3.5, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(m0, m1);
    }
    // Hinges: a small circle at each fold's (d, h), carried by whichever bar moves.
    p.setPen(QPen(QColor(30, 32, 36), 1.5));
    p.setBrush(Qt::white);
    for (const SideView::Pin& pin : view_.pins) {
        if (removed(pin.b)) continue;
        QPointF zy = moved(pin.a, pin.z, pin.y);
        if (zy == QPointF(pin.z, pin.y)) zy = moved(pin.b, pin.z, pin.y);
        p.drawEllipse(at(zy), 3.5, 3.5);
    }
    p.setBrush(Qt::NoBrush);

    // d under the ground and h left of the backdrop for each distinct distance and height; the
    // chain's and the shelf's first, so a crowded picture drops the others' labels.
    std::vector<double> ds{view_.distanceMm}, hs;
    if (view_.chainFound) {
        hs = {view_.topMm, view_.footMm};
        ds.push_back(view_.reachesDistanceMm);
    }
    if (view_.shelfHeightMm > 0) {
        hs.push_back(view_.shelfHeightMm);
        ds.push_back(view_.shelfDistanceMm);
    }
    for (const SideView::Bar& b : view_.bars) (b.vertical ? ds : hs).push_back(b.vertical ? b.z0 : b.y0);
    const auto labelled = [](std::vector<QRectF>& taken, const QRectF& r) {
        if (std::any_of(taken.begin(), taken.end(), [&](const QRectF& t) { return t.adjusted(-3, 0, 3, 0).intersects(r); }))
            return false;
        taken.push_back(r);
        return true;
    };
    std::vector<QRectF> taken;
    std::vector<double> done;
    const auto once = [&](double v) {
        if (std::any_of(done.begin(), done.end(), [&](double x) { return std::abs(x - v) < 0.05; })) return false;
        done.push_back(v);
        return true;
    };
    const QColor ink(55, 60, 68);
    for (double d : ds) {
        if (d <= 1e-9 || !once(d)) continue; // the backdrop's d = 0 needs no label
        const QString t = tr("d = %1").arg(lengthText(d, unit_));
        const double w = fm.horizontalAdvance(t) + 2, cx = at({d, 0}).x();
        for (int row = 0; row < 2; ++row) {
            const QRectF r(cx - w / 2, y0 + 6 + row * fm.height(), w, fm.height());
            if (!labelled(taken, r)) continue;
            p.setPen(QPen(faint, 1, Qt::DotLine));
            p.drawLine(QPointF(cx, y0 + 2), QPointF(cx, r.top()));
            p.setPen(ink);
            p.drawText(r, Qt::AlignCenter, t);
            break;
        }
    }
    done.clear();
    for (double h : hs) {
        if (h <= 1e-9 || !once(h)) continue; // the ground's h = 0 needs no label
        const double cy = at({0, h}).y();
        const QRectF r(2, cy - fm.height() / 2.0, left - 12, fm.height());
        if (!labelled(taken, r)) continue;
        p.setPen(QPen(faint, 1, Qt::DotLine));
        p.drawLine(QPointF(x0 - 2, cy), QPointF(at({zSpan, 0}).x(), cy));
        p.setPen(ink);
        p.drawText(r, Qt::AlignRight | Qt::AlignVCenter, tr("h = %1").arg(lengthText(h, unit_)));
    }

    // Legend along the top.
    double x = left;
    const double ly = 6 + fm.height() / 2.0;
    const auto key = [&](const QColor& c, const QString& text, bool hinge) {
        if (hinge) {
            p.setPen(QPen(QColor(30, 32, 36), 1.5));
            p.setBrush(Qt::white);
            p.drawEllipse(QPointF(x + 6, ly), 3.5, 3.5);
            p.setBrush(Qt::NoBrush);
        } else {
            p.setPen(QPen(c, 4, Qt::SolidLine, Qt::RoundCap));
            p.drawLine(QPointF(x, ly), QPointF(x + 14, ly));
        }
        p.setPen(QColor(55, 60, 68));
        p.drawText(QPointF(x + 18, ly + fm.ascent() / 2.0 - 1), text);
        x += 18 + fm.horizontalAdvance(text) + 14;
    };
    if (view_.chainFound) key(chainColour(), tr("the chain that holds it"), false);
    key(grey, tr("other patches"), false);
    if (!view_.removedPatches.empty() && playing_ == Playing::Before) {
        p.setPen(QPen(faint, 2.5, Qt::DashLine));
        p.drawLine(QPointF(x, ly), QPointF(x + 14, ly));
        p.setPen(QColor(55, 60, 68));
        const QString t = tr("added by the repair");
        p.drawText(QPointF(x + 18, ly + fm.ascent() / 2.0 - 1), t);
        x += 18 + fm.horizontalAdvance(t) + 14;
    }
    key(Qt::black, tr("hinge (fold)"), true);
}

} // namespace origamic::ui
