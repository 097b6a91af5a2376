#pragma once
// A scroll area for a column of fields: it scrolls up and down only, and asks for the width its fields
// need (plus the scroll bar), so a narrow dock cannot cut them off on the right.

#include <QScrollArea>
#include <QScrollBar>

namespace origamic::ui {

class VerticalScrollArea : public QScrollArea {
public:
    explicit VerticalScrollArea(QWidget* parent = nullptr) : QScrollArea(parent)
    {
        setWidgetResizable(true);
        setFrameShape(QFrame::NoFrame);
        setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    }

    QSize minimumSizeHint() const override { return withFieldsWidth(QScrollArea::minimumSizeHint(), false); }
    QSize sizeHint() const override { return withFieldsWidth(QScrollArea::sizeHint(), true); }

private:
    QSize withFieldsWidth(QSize size, bool preferred) const
    {
        if (!widget()) return size;
        const int fields = preferred ? widget()->sizeHint().width() : widget()->minimumSizeHint().width();
        size.setWidth(fields + verticalScrollBar()->sizeHint().width() + 2 * frameWidth());
        return size;
    }
};

} // namespace origamic::ui
