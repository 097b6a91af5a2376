#pragma once
// What the GUI tests measure in grabbed frames, and where they leave their screenshots.

#include <QCoreApplication>
#include <QDir>
#include <QImage>
#include <QSet>
#include <QTest>

namespace origamic::test {

inline int distinctColours(const QImage& image)
{
    const QImage img = image.convertToFormat(QImage::Format_RGB32);
    QSet<QRgb> seen;
    for (int y = 0; y < img.height(); ++y) {
        const auto* row = reinterpret_cast<const QRgb*>(img.constScanLine(y));
        for (int x = 0; x < img.width(); ++x)
            seen.insert(row[x] & 0xffffff);
    }
    return int(seen.size());
}

inline int differingPixels(const QImage& a, const QImage& b)
{
    const QImage x = a.convertToFormat(QImage::Format_RGB32), y = b.convertToFormat(QImage::Format_RGB32);
    if (x.size() != y.size()) return x.width() * x.height();
    int n = 0;
    for (int r = 0; r < x.height(); ++r) {
        const auto* p = reinterpret_cast<const QRgb*>(x.constScanLine(r));
        const auto* q = reinterpret_cast<const QRgb*>(y.constScanLine(r));
        for (int c = 0; c < x.width(); ++c)
            n += (p[c] & 0xffffff) != (q[c] & 0xffffff) ? 1 : 0;
    }
    return n;
}

/// Saves into ORIGAMIC_UI_SCREENSHOT_DIR when it is set; fails the test when it cannot.
inline void saveShotIfAsked(const QImage& img, const QString& name)
{
    const QString dir = qEnvironmentVariable("ORIGAMIC_UI_SCREENSHOT_DIR");
    if (dir.isEmpty()) return;
    QDir().mkpath(dir);
    QVERIFY2(img.save(dir + "/" + name), qPrintable("cannot write " + dir + "/" + name));
}

/// Lets queued repaints run so the screen shows the latest frame.
inline void settle()
{
    for (int i = 0; i < 5; ++i) {
        QCoreApplication::processEvents();
        QTest::qWait(30);
    }
}

} // namespace origamic::test
