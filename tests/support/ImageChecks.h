#pragma once
// Checks on grabbed pictures shared by the GUI tests: how many colours, how many pixels near a
// colour, how many differ between two frames; and where screenshots go.

#include <QColor>
#include <QCoreApplication>
#include <QDir>
#include <QImage>
#include <QSet>
#include <QTest>

#include <cstdlib>

namespace origamic::test {

inline QImage rgb(const QImage& image) { return image.convertToFormat(QImage::Format_RGB32); }

inline bool near(QRgb p, const QColor& c, int tol)
{
    return std::abs(qRed(p) - c.red()) <= tol && std::abs(qGreen(p) - c.green()) <= tol
        && std::abs(qBlue(p) - c.blue()) <= tol;
}

inline int distinctColours(const QImage& image)
{
    const QImage img = rgb(image);
    QSet<QRgb> seen;
    for (int y = 0; y < img.height(); ++y) {
        const auto* row = reinterpret_cast<const QRgb*>(img.constScanLine(y));
        for (int x = 0; x < img.width(); ++x) seen.insert(row[x] & 0xffffff);
    }
    return int(seen.size());
}

inline int countNear(const QImage& image, const QColor& c, int tol)
{
    const QImage img = rgb(image);
    int n = 0;
    for (int y = 0; y < img.height(); ++y) {
        const auto* row = reinterpret_cast<const QRgb*>(img.constScanLine(y));
        for (int x = 0; x < img.width(); ++x) n += near(row[x], c, tol);
    }
    return n;
}

inline int differingPixels(const QImage& a, const QImage& b)
{
    const QImage x = rgb(a), y = rgb(b);
    if (x.size() != y.size()) return x.width() * x.height();
    int n = 0;
    for (int r = 0; r < x.height(); ++r) {
        const auto* p = reinterpret_cast<const QRgb*>(x.constScanLine(r));
        const auto* q = reinterpret_cast<const QRgb*>(y.constScanLine(r));
        for (int c = 0; c < x.width(); ++c) n += (p[c] & 0xffffff) != (q[c] & 0xffffff);
    }
    return n;
}

/// Saves to $ORIGAMIC_UI_SCREENSHOT_DIR (CTest points it into the build tree), else to `fallbackDir`
/// when given (the docs' pictures), else nowhere.
inline void saveShot(const QImage& img, const QString& name, const QString& fallbackDir = {})
{
    QString dir = qEnvironmentVariable("ORIGAMIC_UI_SCREENSHOT_DIR");
    if (dir.isEmpty()) dir = fallbackDir;
    if (dir.isEmpty()) return;
    QDir().mkpath(dir);
    QVERIFY2(img.save(dir + "/" + name), qPrintable("cannot write " + dir + "/" + name));
}

/// Lets queued repaints run so the screen shows the latest frame.
inline void settle(int rounds = 5)
{
    for (int i = 0; i < rounds; ++i) {
        QCoreApplication::processEvents();
        QTest::qWait(30);
    }
}

} // namespace origamic::test
