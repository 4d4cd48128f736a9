// SPDX-License-Identifier: GPL-3.0-or-later
// The results view and parameter rows for a one-sensor scalar fit: the plot and histogram hold
// | |B| - F | per sample (not an empty C_T plot), the table names it in nT with the F used,
// the selector offers only what the result has, structural zeros and the unobservable
// rotation are said as such.
#include <qwt_plot_curve.h>
#include <qwt_plot_histogram.h>
#include <qwt_text.h>
#include <QComboBox>
#include <QLabel>
#include <QStandardItemModel>
#include <QtTest>

#include "calibrate/param_rows.h"
#include "calibrate/results_view.h"
#include "tensorcal/calibration.h"
#include "tensorcal/simulation.h"
#include "widgets/histogram_plot.h"

using namespace tensorcal;
using namespace tensorcal::ui;

namespace {

std::shared_ptr<const CalibrationResult> scalarResult(CalibrationData* data_out = nullptr) {
    SimulationOptions so = paperScenario();
    so.geometry = singleGeometry();
    so.truth.clear();
    so.errors = randomErrors(1, RandomErrorRanges{}, 5);
    so.schedule = AttitudeSchedule::Random;
    so.orientations = 300;
    so.noise_nT = 0.5;
    const CalibrationData d = calibrationData(simulate(so).log);
    CalibrationOptions o;
    o.model = ModelKind::Scalar;
    if (data_out) *data_out = d;
    return std::make_shared<const CalibrationResult>(calibrate(d, o));
}

std::vector<QwtPlotCurve*> curves(QwtPlot* plot) {
    std::vector<QwtPlotCurve*> out;
    for (QwtPlotItem* item : plot->itemList(QwtPlotItem::Rtti_PlotCurve))
        out.push_back(static_cast<QwtPlotCurve*>(item));
    return out;
}

// The selector's entries a user can pick (enabled), by their text.
QStringList offered(QComboBox* box) {
    QStringList out;
    auto* model = qobject_cast<QStandardItemModel*>(box->model());
    for (int i = 0; i < box->count(); ++i)
        if (model->item(i)->isEnabled()) out << box->itemText(i);
    return out;
}

}  // namespace

class TestResultsScalar : public QObject {
    Q_OBJECT
  private slots:
    void plotAndTableShowTheFieldError() {
        CalibrationData d;
        const auto r = scalarResult(&d);
        QVERIFY2(r->status.ok(), r->status.message.c_str());
        QVERIFY(r->before.empty());  // no tensor for one sensor
        ResultsView view;
        view.setResult(r);
        const int n = int(d.measured_nT.size());
        const auto lines = curves(view.invariantPlot());
        QCOMPARE(int(lines.size()), 2);
        for (QwtPlotCurve* c : lines) QCOMPARE(int(c->dataSize()), n);
        // The before curve's points are | |b| - F | of the readings, worked out here.
        const double F = r->field->F_nT;
        for (int i : {0, n / 2, n - 1})
            QVERIFY(qAbs(lines[0]->sample(i).y() -
                         std::max(std::abs(d.measured_nT[i][0].norm() - F), 1e-300)) < 1e-6 * F);
        QVERIFY(
            view.invariantPlot()->axisTitle(QwtPlot::yLeft).text().contains("| |B| - F | (nT)"));
        QVERIFY(view.histogramPlot()->title().text().contains("| |B| - F |"));
        int counted = 0;
        for (QwtPlotItem* item : view.histogramPlot()->itemList(QwtPlotItem::Rtti_PlotHistogram))
            for (std::size_t k = 0; k < static_cast<QwtPlotHistogram*>(item)->dataSize(); ++k)
                counted += int(static_cast<QwtPlotHistogram*>(item)->sample(int(k)).value);
        QCOMPARE(counted, 2 * n);  // before and after, every sample
        const QString stats = view.statsLabel()->text();
        QVERIFY2(stats.contains("| |B| - F |") && stats.contains("(nT)"), qPrintable(stats));
        QVERIFY2(stats.contains(QString("%L1 samples").arg(n)), qPrintable(stats));
        QVERIFY2(stats.contains(QString("F = %1 nT").arg(F, 0, 'f', 1)), qPrintable(stats));
        QVERIFY2(stats.contains("ellipsoid"), qPrintable(stats));
        QVERIFY(!stats.contains("C_T"));
    }

    void selectorOffersOnlyWhatExists() {
        ResultsView view;
        auto* box = view.findChild<QComboBox*>("invariantKind");
        QVERIFY(box);
        view.setResult(scalarResult());
        QCOMPARE(offered(box).size(), 1);
        QVERIFY(offered(box).front().contains("| |B| - F |"));
        QVERIFY(box->currentText().contains("| |B| - F |"));
        // A paper result: the invariants, not the field error.
        SimulationOptions so = paperScenario();
        so.noise_nT = 0.2;
        auto paper = std::make_shared<const CalibrationResult>(
            calibrate(calibrationData(simulate(so).log), CalibrationOptions{}));
        view.setResult(paper);
        QCOMPARE(offered(box).size(), 3);
        QVERIFY(box->currentText().startsWith("C_T"));
        QVERIFY(view.invariantPlot()->axisTitle(QwtPlot::yLeft).text().contains("C_T"));
    }

    void structuralZerosAndRotationAreSaid() {
        const auto r = scalarResult();
        const std::vector<ParamRow> rows = correctionRows(*r);
        QCOMPARE(int(rows.size()), 4);  // P rows 1-3 and Q
        const QString fixed = "0 (fixed: upper-triangular P)";
        QCOMPARE(rows[1].cells[0], fixed);                             // P(2,1)
        QCOMPARE(rows[2].cells[0], fixed);                             // P(3,1)
        QCOMPARE(rows[2].cells[1], fixed);                             // P(3,2)
        QVERIFY(rows[0].cells[1].contains(QString::fromUtf8(" ± ")));  // estimated: value ± sd
        QVERIFY(!rows[1].cells[1].contains("fixed"));                  // the diagonal
        bool misalignment = false;
        for (const ParamRow& row : physicalRows(*r))
            if (row.term.startsWith("misalignment")) {
                misalignment = true;
                for (const QString& cell : row.cells)
                    QCOMPARE(cell, QString("not observable from |B|"));
            } else {
                QVERIFY(!row.cells[0].contains("not observable"));
            }
        QVERIFY(misalignment);
    }
};

QTEST_MAIN(TestResultsScalar)
#include "test_results_scalar.moc"
