// SPDX-License-Identifier: GPL-3.0-or-later
// What Prepare data leaves out is shaded on the live B, |B| and C_T plots too: one zone per
// exclusion in its time range, and the outside of the time window, following every change.
#include <qwt_interval.h>
#include <qwt_plot.h>
#include <qwt_plot_zoneitem.h>
#include <QtTest>

#include "acquire/acquisition_panel.h"
#include "calibrate/calibration_panel.h"
#include "prepare/prepare_model.h"
#include "shell/main_window.h"
#include "ui/calib_test_support.h"
#include "widgets/exclusion_shading.h"
#include "widgets/live_plot.h"

using namespace tensorcal;
using namespace tensorcal::ui;

namespace {
// The zones attached to a plot, as (t0, t1).
std::vector<std::pair<double, double>> zonesOn(QwtPlot* plot) {
    std::vector<std::pair<double, double>> out;
    for (QwtPlotItem* item : plot->itemList(QwtPlotItem::Rtti_PlotZone)) {
        const QwtInterval i = static_cast<QwtPlotZoneItem*>(item)->interval();
        out.emplace_back(i.minValue(), i.maxValue());
    }
    std::sort(out.begin(), out.end());
    return out;
}
}  // namespace

class TestLiveShading : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { useTestSettings("test_live_shading"); }

    void exclusionsShadeTheLivePlots() {
        MainWindow window;
        PrepareModel* model = window.calibration()->prepareModel();
        LivePlot* live = window.acquisition()->livePlot();
        for (int k = 0; k < 3; ++k) QVERIFY(zonesOn(live->plot(k)).empty());

        model->addExclusion({12.0, 15.5});
        model->addExclusion({40.0, 41.0}, ExclusionReason::Moving);
        for (int k = 0; k < 3; ++k) {
            const auto z = zonesOn(live->plot(k));
            QCOMPARE(z.size(), std::size_t(2));
            QCOMPARE(z[0], std::make_pair(12.0, 15.5));
            QCOMPARE(z[1], std::make_pair(40.0, 41.0));
            QCOMPARE(live->shading(k)->zones().size(), std::size_t(2));
        }
        // The moving one in the Prepare plot's grey, the operator's in red.
        QCOMPARE(live->shading(0)->zones()[1]->brush().color(),
                 exclusionColour(ExclusionReason::Moving));

        // A time window: everything outside it is shaded as well.
        model->setWindow(TimeRange{10.0, 50.0});
        for (int k = 0; k < 3; ++k) {
            const auto z = zonesOn(live->plot(k));
            QCOMPARE(z.size(), std::size_t(4));
            QCOMPARE(z.front().second, 10.0);  // (far before, 10)
            QCOMPARE(z.back().first, 50.0);    // (50, far after)
        }
        model->clearExclusions();
        model->setWindow(std::nullopt);
        for (int k = 0; k < 3; ++k) QVERIFY(zonesOn(live->plot(k)).empty());
    }
};

QTEST_MAIN(TestLiveShading)
#include "test_live_shading.moc"
