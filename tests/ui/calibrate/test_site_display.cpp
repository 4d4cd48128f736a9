// SPDX-License-Identifier: GPL-3.0-or-later
// The site terms in the GUI, against the simulator's truth and the calibration file: a warm-up
// log (15 -> 35 degC, offset drifts of 1-3 nT/degC) in a 100 nT/m site gradient with logged
// attitudes, calibrated from the panel with "Site gradient: estimate" and the offset term. The
// parameter table and the results show the file's numbers; the corrected CSV the panel exports
// equals `tensorcal-cli apply` of the exported file, and its C_T is at the noise floor; the
// live plot and the apply view correct each sample at its temperature; the report has the
// section and the plot.
#include <qwt_scale_div.h>
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QProcess>
#include <QSettings>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "calibrate/calib_apply_view.h"
#include "calibrate/calib_settings.h"
#include "calibrate/calibration_panel.h"
#include "calibrate/compare_view.h"
#include "calibrate/param_table.h"
#include "calibrate/results_view.h"
#include "calibrate/site_settings.h"
#include "report/report_writer.h"
#include "session/ring_buffer.h"
#include "session/session_store.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/log_io.h"
#include "tensorcal/simulation.h"
#include "tensorcal/tensor.h"
#include "ui/calib_test_support.h"

using namespace tensorcal;
using namespace tensorcal::ui;

namespace {

// A generic symmetric traceless gradient of |G| = 100 nT/m.
Eigen::Matrix3d siteGradient() {
    Eigen::Matrix3d G;
    G << 40, -25, 18, -25, -10, 31, 18, 31, -30;
    return G * (100.0 / G.norm());
}

SimulationResult warmUp(bool gradient) {
    SimulationOptions o = paperScenario();
    o.noise_nT = 0.1;
    o.seed = 11;
    o.temp_start_C = 15.0;
    o.temp_end_C = 35.0;
    o.temp_drift_nT_per_C = {
        Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), {1.3, -2.1, 2.8}, {-1.7, 2.4, -1.1}};
    if (gradient) {
        o.gradient_nT_m = siteGradient();
        o.log_attitude = true;
    }
    return simulate(o);
}

// "40.123 ± 0.012" -> 40.123 and 0.012.
bool parseCell(const QString& cell, double* value, double* sd) {
    const QStringList parts = cell.split(QString::fromUtf8(" ± "));
    if (parts.size() != 2) return false;
    bool ok_v = false, ok_s = false;
    *value = parts[0].toDouble(&ok_v);
    *sd = parts[1].toDouble(&ok_s);
    return ok_v && ok_s;
}

double rms(const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x * x;
    return v.empty() ? 0.0 : std::sqrt(s / double(v.size()));
}

// C_T of every complete sample of a log, as logged (no correction).
std::vector<double> loggedCt(const Dataset& log) {
    std::vector<double> out;
    for (const Sample& s : log.samples)
        if (log.allMeasured(s))
            out.push_back(invariants(gradientTensor(log.geometry, s.b_nT)).CT_nT_m);
    return out;
}

struct PanelOnLog {
    explicit PanelOnLog(const Dataset& log) : panel(&session) {
        panel.show();
        session.replace(log, "warm-up.csv");
    }
    bool calibrate() {
        const auto before = done.count();
        return panel.startCalibration() &&
               QTest::qWaitFor([&] { return done.count() > before; }, 60000);
    }
    SessionStore session;
    CalibrationPanel panel;
    QSignalSpy done{&panel, &CalibrationPanel::calibrationFinished};
};

void setSite(CalibrationPanel& panel, bool gradient, TemperatureModel model) {
    SiteFitOptions o;
    o.site_gradient = gradient;
    o.temperature = model;
    panel.settings()->site()->setOptions(o);
}

}  // namespace

class TestSiteDisplay : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        useTestSettings("test_site_display");
        QSettings().clear();
    }

    void settingsExistAndPersist() {
        CalibSettingsWidget form;
        SiteSettingsBox* box = form.site();
        QVERIFY(box);
        QCOMPARE(box->siteGradient()->text(), QString("Site gradient: estimate"));
        QVERIFY(!form.siteOptions().site_gradient);  // off by default: no attitudes needed
        box->siteGradient()->setChecked(true);
        box->temperature()->setCurrentIndex(
            box->temperature()->findData(int(TemperatureModel::OffsetScale)));
        box->attitude()->setCurrentIndex(box->attitude()->findData(int(AttitudeSource::Plan)));
        {
            QSettings s;
            form.save(s);
        }
        CalibSettingsWidget again;
        QSettings s;
        again.load(s);
        QVERIFY(again.siteOptions().site_gradient);
        QCOMPARE(again.siteOptions().temperature, TemperatureModel::OffsetScale);
        QCOMPARE(again.siteOptions().attitude, AttitudeSource::Plan);
        again.restoreDefaults();
        QVERIFY(!again.siteOptions().site_gradient);
        QCOMPARE(again.siteOptions().temperature, TemperatureModel::None);
        QSettings().clear();
    }

    void siteGradientWithoutAttitudesIsRefused() {
        PanelOnLog f(warmUp(false).log);  // no qw,qx,qy,qz columns
        setSite(f.panel, true, TemperatureModel::None);
        QVERIFY(!f.panel.startCalibration());
        QVERIFY2(f.panel.messageLabel()->text().contains("needs the array's attitude"),
                 qPrintable(f.panel.messageLabel()->text()));
        QVERIFY(!f.panel.isRunning());
    }

    // Compare pipelines runs with Calibrate's site terms: the default case carries
    // them and reaches Calibrate's own C_T (the noise floor, ~2.2 nT/m), the invariant cases
    // and the default without them are marked "none" and keep the gradient's C_T, and the
    // table's Site terms column says which is which.
    void compareRunsWithCalibratesSiteTerms() {
        const SimulationResult sim = warmUp(true);
        PanelOnLog f(sim.log);
        setSite(f.panel, true, TemperatureModel::Offset);
        CalibrationOptions o = f.panel.settings()->options();
        o.da.population = 12;  // the DA-LM cases: short searches, the point is the site terms
        o.da.iterations = 60;
        f.panel.settings()->setOptions(o);
        QVERIFY(f.calibrate());
        const auto calibrated = f.panel.lastResult();
        QVERIFY(calibrated && calibrated->site_gradient);

        CompareView* compare = f.panel.compare();
        QSignalSpy compared(compare, &CompareView::allFinished);
        QVERIFY(compare->start());
        QTRY_VERIFY_WITH_TIMEOUT(compared.count() == 1, 180000);
        QTableWidget* table = compare->table();
        QCOMPARE(table->rowCount(), 5);
        int site_col = -1, rms_col = -1;
        for (int c = 0; c < table->columnCount(); ++c) {
            const QString h = table->horizontalHeaderItem(c)->text();
            if (h.startsWith("Site")) site_col = c;
            if (h.startsWith("C_T max")) rms_col = c;
        }
        QVERIFY(site_col >= 0 && rms_col >= 0);
        // The recommended pipeline with the site terms: the same fit as Calibrate's.
        QCOMPARE(table->item(3, 0)->text(),
                 QString("Recommended, with the site terms (as Calibrate)"));
        QCOMPARE(table->item(3, site_col)->text(),
                 QString("gradient (attitudes: columns),\ntemperature: offset"));
        const auto& results = compare->results();
        QCOMPARE(int(results.size()), 5);
        QVERIFY(results[3]->site_gradient && results[3]->temperature);
        QVERIFY((results[3]->site_gradient->G_lab_nT_m - calibrated->site_gradient->G_lab_nT_m)
                    .cwiseAbs()
                    .maxCoeff() < 1e-9);
        QVERIFY(std::abs(results[3]->ct_after.rms - calibrated->ct_after.rms) <=
                1e-9 * calibrated->ct_after.rms);
        QVERIFY2(results[3]->ct_after.rms < 3.0, qPrintable(table->item(3, rms_col)->text()));
        // The rows without: "none", the reason in the tooltip, and the gradient left in C_T
        // (100 nT/m plus the drift: tens of nT/m after).
        for (int row : {0, 1, 2, 4}) {
            QCOMPARE(table->item(row, site_col)->text(), QString("none"));
            QVERIFY(!results[std::size_t(row)]->site_gradient);
        }
        QVERIFY2(table->item(0, 0)->toolTip().contains("cannot carry the site terms"),
                 qPrintable(table->item(0, 0)->toolTip()));
        QCOMPARE(table->item(4, 0)->text(), QString("Recommended, without the site terms"));
        QVERIFY2(results[4]->ct_after.rms > 10.0 * results[3]->ct_after.rms,
                 qPrintable(table->item(4, rms_col)->text()));
        QVERIFY2(compare->findChild<QLabel*>() != nullptr, "no status line");
        bool says = false;
        for (QLabel* l : compare->findChildren<QLabel*>())
            says = says || l->text().contains("Site terms as in Calibrate: gradient");
        QVERIFY(says);
    }

    void tablesShowTheFilesNumbers() {
        const SimulationResult sim = warmUp(true);
        PanelOnLog f(sim.log);
        setSite(f.panel, true, TemperatureModel::Offset);
        QVERIFY(f.calibrate());
        const auto result = f.panel.lastResult();
        QVERIFY(result);
        QCOMPARE(result->outcome, CalibrationOutcome::Calibrated);
        QVERIFY(result->site_gradient && result->temperature);
        // Against the simulator: the gradient within 0.5 nT/m, the offset drift within
        // 0.05 nT/degC (the figures).
        QVERIFY((result->site_gradient->G_lab_nT_m - sim.site_gradient_nT_m).cwiseAbs().maxCoeff() <
                0.5);
        for (int s = 2; s < 4; ++s)
            QVERIFY((result->temperature->Q_temp_nT_per_C[s] - sim.temperature->Q_temp_nT_per_C[s])
                        .cwiseAbs()
                        .maxCoeff() < 0.05);

        QTemporaryDir dir;
        const QString json = dir.filePath("cal.json");
        QVERIFY(f.panel.exportCalibration(json).ok());
        const CalibrationFileResult file = readCalibrationFile(json.toStdString());
        QVERIFY2(file.status.ok(), file.status.message.c_str());
        QVERIFY(file.file.site_gradient && file.file.temperature);

        QTableWidget* table = f.panel.parameters()->siteTable();
        QVERIFY(table->isVisibleTo(f.panel.parameters()));
        QCOMPARE(table->rowCount(), 3 + 2);  // G_lab rows x, y, z; dQ/dT of sensors 3 and 4
        QCOMPARE(table->item(0, 0)->text(), QString("Site"));  // the gradient rows' owner
        const SiteGradient& g = *file.file.site_gradient;
        for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 3; ++j) {
                double v = 0.0, sd = 0.0;
                QVERIFY(parseCell(table->item(k, 2 + j)->text(), &v, &sd));
                QVERIFY2(std::abs(v - g.G_lab_nT_m(k, j)) <= 5e-4,
                         qPrintable(table->item(k, 2 + j)->text()));
                QVERIFY(std::abs(sd - g.sd_nT_m(k, j)) <= 0.05 * g.sd_nT_m(k, j));
            }
        const TemperatureTerms& t = *file.file.temperature;
        for (int row = 0; row < 2; ++row) {
            const int sensor = 2 + row;
            QCOMPARE(table->item(3 + row, 0)->text(), QString("Sensor %1").arg(sensor + 1));
            for (int k = 0; k < 3; ++k) {
                double v = 0.0, sd = 0.0;
                QVERIFY(parseCell(table->item(3 + row, 2 + k)->text(), &v, &sd));
                QVERIFY(std::abs(v - t.Q_temp_nT_per_C[sensor](k)) <= 5e-5);
                QVERIFY(std::abs(sd - t.Q_temp_sd_nT_per_C[sensor](k)) <=
                        0.05 * t.Q_temp_sd_nT_per_C[sensor](k));
            }
        }
        // The note: T_ref as the file has it, and what C_T after is of.
        const QString note = f.panel.parameters()->siteNote()->text();
        QVERIFY2(note.contains(QString("T_ref = %1").arg(QString::number(t.ref_C, 'f', 2))),
                 qPrintable(note));
        QVERIFY(note.contains("minus the modelled site gradient"));

        // Results: the site's own C_T beside the residual C_T after, both the file's.
        const QString stats = f.panel.results()->statsLabel()->text();
        QVERIFY2(stats.contains(QString("C_T %1 nT/m").arg(QString::number(g.ct_nT_m, 'g', 4))),
                 qPrintable(stats));
        QVERIFY(stats.contains(
            QString("%1 nT/m RMS").arg(QString::number(file.file.ct_after.rms, 'g', 4))));
        QVERIFY(stats.contains("minus the modelled site gradient"));
        // The residual against temperature: one point per sample, over the ramp.
        ResultsView* view = f.panel.results();
        QVERIFY(view->lowerTabs()->isTabEnabled(1));
        QCOMPARE(view->temperaturePlot()->points(), int(sim.log.samples.size()));
        QVERIFY(view->temperaturePlot()->axisScaleDiv(QwtPlot::xBottom).lowerBound() < 15.0);
        QVERIFY(view->temperaturePlot()->axisScaleDiv(QwtPlot::xBottom).upperBound() > 35.0);

        // The report of the file on the log: the section, the file's numbers, the plot.
        ReportInput in;
        in.log = sim.log;
        in.log_name = "warm-up.csv";
        in.log_sha256 = std::string(64, 'a');
        in.result = resultFromFile(file.file, sim.log);
        // Rebuilt from the file: C_T after with Q(T) and the site gradient removed, as fitted.
        QVERIFY2(std::abs(in.result.ct_after.rms - file.file.ct_after.rms) <
                     1e-3 * file.file.ct_after.rms,
                 qPrintable(
                     QString("%1 vs %2").arg(in.result.ct_after.rms).arg(file.file.ct_after.rms)));
        const QString pdf = dir.filePath("report.pdf");
        QVERIFY(writeReportPdf(pdf, in).ok());
        if (qEnvironmentVariableIsSet("KEEP_PDF")) QFile::copy(pdf, "/tmp/site-report.pdf");
        const QString text = toolOutput("pdftotext", {pdf, "-"}).simplified();
        QVERIFY2(text.contains("Site gradient and temperature terms"), qPrintable(text));
        QVERIFY(
            text.contains("C_T after is of the measured tensor minus the modelled site gradient"));
        QVERIFY(text.contains(QString::number(g.G_lab_nT_m(0, 1), 'f', 3)));
        QVERIFY(text.contains(QString::number(t.Q_temp_nT_per_C[2](0), 'f', 4)));
        QVERIFY(text.contains("C_T against temperature"));
    }

    void correctedExportEqualsCliApply() {
        // Temperature only: the corrected log itself is then at the noise floor.
        const SimulationResult sim = warmUp(false);
        QTemporaryDir dir;
        const QString log_path = dir.filePath("warm-up.csv");
        QVERIFY(writeLog(log_path.toStdString(), sim.log).ok());
        PanelOnLog f(sim.log);
        setSite(f.panel, false, TemperatureModel::Offset);
        QVERIFY(f.calibrate());
        QCOMPARE(f.panel.lastResult()->outcome, CalibrationOutcome::Calibrated);
        const QString json = dir.filePath("cal.json"), gui = dir.filePath("gui.csv"),
                      cli = dir.filePath("cli.csv");
        QVERIFY(f.panel.exportCalibration(json).ok());
        QVERIFY(f.panel.exportCorrectedLog(gui).ok());
        QProcess p;
        p.start(QString(TENSORCAL_BIN_DIR) + "/tensorcal-cli",
                {"apply", json, log_path, "-o", cli});
        QVERIFY(p.waitForFinished(30000));
        QCOMPARE(p.exitCode(), 0);
        const LogReadResult a = readLog(gui.toStdString()), b = readLog(cli.toStdString());
        QVERIFY2(a.status.ok() && b.status.ok(), (a.status.message + b.status.message).c_str());
        QCOMPARE(a.log.samples.size(), sim.log.samples.size());
        QCOMPARE(b.log.samples.size(), sim.log.samples.size());
        double worst = 0.0;
        for (std::size_t i = 0; i < a.log.samples.size(); ++i)
            for (int s = 0; s < 4; ++s)
                worst =
                    std::max(worst, (a.log.samples[i].b_nT[s] - b.log.samples[i].b_nT[s]).norm());
        QVERIFY2(worst <= 1e-9, qPrintable(QString::number(worst)));
        // C_T of the corrected samples: at the noise floor (0.1 nT on 0.2 m: ~2.2 nT/m), where
        // the raw log has the drift's 100+ nT/m.
        const double corrected = rms(loggedCt(a.log)), raw = rms(loggedCt(sim.log));
        QVERIFY2(corrected < 3.0, qPrintable(QString::number(corrected)));
        QVERIFY(raw > 50.0);

        // The apply view corrects each sample at its temperature too.
        CalibApplyView* apply = f.panel.applyView();
        QVERIFY(apply->temperature());
        apply->refresh();
        QVERIFY2(apply->lastCorrectedCt() < 8.0,
                 qPrintable(QString::number(apply->lastCorrectedCt())));
    }

    void liveRingAppliesTheTemperatureTerm() {
        const SimulationResult sim = warmUp(false);
        LiveRing ring(4096);
        const TemperatureTerms& truth = *sim.temperature;
        ring.push(sim.log.samples, sim.log.geometry, sim.truth, &truth);
        QVector<QPointF> with;
        ring.visible(channel::kCT, -1e9, 1e9, 100000, with);
        ring.clear();
        ring.push(sim.log.samples, sim.log.geometry, sim.truth);
        QVector<QPointF> without;
        ring.visible(channel::kCT, -1e9, 1e9, 100000, without);
        QCOMPARE(with.size(), qsizetype(sim.log.samples.size()));
        auto rmsOf = [](const QVector<QPointF>& v) {
            double s = 0.0;
            for (const QPointF& p : v) s += p.y() * p.y();
            return std::sqrt(s / double(v.size()));
        };
        // The true correction with the true drift terms: noise only; without them the drift.
        QVERIFY2(rmsOf(with) < 3.0, qPrintable(QString::number(rmsOf(with))));
        QVERIFY(rmsOf(without) > 50.0);
    }
};

QTEST_MAIN(TestSiteDisplay)
#include "test_site_display.moc"
