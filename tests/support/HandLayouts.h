#pragma once
// Hand-built layouts whose answers are known (GEOMETRY.md): a box on the ground, a two-step
// staircase, a layer held only by connections to the backdrop. Built through rebuildSheet, so the
// sheet, patches and folds are the ones the pipeline would derive.

#include "layout/Layout.h"

#include <cmath>

namespace origamic::test {

/// Paints layers as front-view rectangles (card mm) and adds connections, then derives the sheet.
class LayoutBuilder {
public:
    explicit LayoutBuilder(CardSpec card)
    {
        layout_.card = card;
        layout_.layers.card = card;
        layout_.front = LabelMap(card.viewWidthPx(), card.viewHeightPx(), 0);
        layout_.layers.labels = layout_.front;
    }

    /// A layer at `distanceMm` covering x ∈ [x0, x1], y ∈ [y0, y1] (mm); returns its id.
    int layer(double distanceMm, double x0, double x1, double y0, double y1)
    {
        Layer l;
        l.id = static_cast<int>(layout_.layers.layers.size()) + 1;
        l.distanceMm = distanceMm;
        l.touchesGround = y0 <= 0;
        layout_.layers.layers.push_back(l);
        paint(l.id, x0, x1, y0, y1);
        return l.id;
    }
    /// Adds more area to layer `id`.
    void paint(int id, double x0, double x1, double y0, double y1)
    {
        const CardSpec& c = layout_.card;
        for (int r = 0; r < layout_.front.height; ++r)
            for (int col = 0; col < layout_.front.width; ++col) {
                const Vec2 p = c.pixelToCard(col, r);
                if (p.x > x0 && p.x < x1 && p.y > y0 && p.y < y1) layout_.front.at(col, r) = id;
            }
    }
    void connect(int source, int target, double heightMm, double x0, double x1,
                 ConnectionKind kind = ConnectionKind::Horizontal)
    {
        Connection con;
        con.source = source;
        con.target = target;
        con.kind = kind;
        con.heightMm = heightMm;
        con.x0Mm = x0;
        con.x1Mm = x1;
        con.widthMm = x1 - x0;
        layout_.connections.push_back(con);
    }
    SheetLayout build()
    {
        layout_.layers.labels = layout_.front;
        for (Layer& l : layout_.layers.layers) {
            l.pixelCount = 0;
            for (int v : layout_.front.pixels) l.pixelCount += v == l.id ? 1 : 0;
        }
        layout_.layers.rankCount = static_cast<int>(layout_.layers.layers.size());
        rebuildSheet(layout_);
        return layout_;
    }

private:
    SheetLayout layout_;
};

/// 100 x 100 mm sheet at 2 px/mm: backdrop and ground 100 x 50 mm each.
inline CardSpec smallCard() { return CardSpec{100, 100, 2}; }

/// One layer standing on the ground (d = 10, 40 x 30 mm) with a connection from its top to the backdrop.
inline SheetLayout boxCard()
{
    LayoutBuilder b(smallCard());
    const int a = b.layer(10, -20, 20, 0, 30);
    b.connect(a, 0, 30, -20, 20);
    return b.build();
}

/// Ground → A → connection → B → connection → backdrop, nothing else: two degrees of freedom.
inline SheetLayout staircaseCard()
{
    LayoutBuilder b(smallCard());
    const int a = b.layer(20, -20, 20, 0, 15);
    const int bb = b.layer(10, -20, 20, 15, 30);
    b.connect(a, bb, 15, -20, 20);
    b.connect(bb, 0, 30, -20, 20);
    return b.build();
}

/// The staircase made rigid: A is wider and its top strip reaches the backdrop beside B, so the
/// strip at h = 15 is one connection pinned to A, B and the backdrop.
inline SheetLayout supportedStaircaseCard()
{
    LayoutBuilder b(smallCard());
    const int a = b.layer(20, -35, 35, 0, 15);
    const int bb = b.layer(10, -20, 20, 15, 30);
    b.connect(a, bb, 15, -35, 35);
    b.connect(bb, 0, 30, -20, 20);
    return b.build();
}

/// The supported staircase at 10 px/mm with B from y = 15 to `bTopMm`: B rests on A's strip at h = 15
/// and its own strip leaves at bTopMm, so on the sheet B lies between a valley and a mountain fold
/// bTopMm − 15 apart (a pixel at 15.1: the cow's layer at 150 x 200 mm, 10.24 px/mm).
inline SheetLayout thinFaceCard(double bTopMm)
{
    LayoutBuilder b(CardSpec{100, 100, 10});
    const int a = b.layer(20, -35, 35, 0, 15);
    const int bb = b.layer(10, -20, 20, 15, bTopMm);
    b.connect(a, bb, 15, -35, 35);
    b.connect(bb, 0, bTopMm, -20, 20);
    return b.build();
}

/// A layer that does not reach the ground, held by two connections to the backdrop: it slides.
inline SheetLayout slidingCard()
{
    LayoutBuilder b(smallCard());
    const int a = b.layer(10, -20, 20, 10, 30);
    b.paint(a, -20, -5, 30, 40);
    b.paint(a, 5, 20, 30, 40);
    b.connect(a, 0, 40, -20, -5);
    b.connect(a, 0, 30, -5, 5);
    return b.build();
}

} // namespace origamic::test
