// SPDX-License-Identifier: GPL-3.0-or-later
// The window icon comes from the compiled-in resources, which live in a static library: it
// loads (no "qt.svg: Cannot open file" at start) and renders to a non-empty picture.
#include <QFile>
#include <QImage>
#include <QRegularExpression>
#include <QtTest>

#include "shell/app_resources.h"
#include "shell/main_window.h"

namespace {

// Pixels with any opacity in a rendering of the icon.
int opaquePixels(const QIcon& icon, int size) {
    const QImage image = icon.pixmap(QSize(size, size)).toImage();
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) n += qAlpha(image.pixel(x, y)) > 0;
    return n;
}

}  // namespace

class TestAppIcon : public QObject {
    Q_OBJECT
  private slots:
    void init() { QTest::failOnWarning(QRegularExpression("Cannot open file|Cannot read file")); }

    void resourceIsRegistered() {
        tensorcal::ui::initAppResources();
        QFile svg(":/icons/tensorcal.svg");
        QVERIFY2(svg.open(QIODevice::ReadOnly), "the icon is not in the resources");
        QVERIFY(svg.readAll().contains("<svg"));
    }

    void windowShowsTheIcon() {
        tensorcal::ui::MainWindow window;
        const QIcon icon = window.windowIcon();
        QVERIFY(!icon.isNull());
        // An icon whose file is missing is not null but renders nothing: count pixels drawn.
        const int size = 64;
        const int drawn = opaquePixels(icon, size);
        // The SVG's rounded square covers 240 x 240 of 256 x 256, less its corners.
        QVERIFY2(drawn > size * size * 3 / 4,
                 qPrintable(QString("only %1 of %2 pixels drawn").arg(drawn).arg(size * size)));
        // Its centre is the light hub (#e8eef4), its corner outside the square transparent.
        const QImage image = icon.pixmap(QSize(size, size)).toImage();
        const QColor hub = image.pixelColor(size / 2, size / 2);
        QVERIFY2(hub.red() > 200 && hub.green() > 200 && hub.blue() > 200, qPrintable(hub.name()));
        QCOMPARE(qAlpha(image.pixel(0, 0)), 0);
    }
};

QTEST_MAIN(TestAppIcon)
#include "test_app_icon.moc"
