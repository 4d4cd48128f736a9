// SPDX-License-Identifier: GPL-3.0-or-later
// Core's warnings (calibration, LM, positioning) as the GUI words them: produced by core for
// real, in English exactly core's text, under zh_CN Chinese that keeps core's numbers and
// names; a warning of another wording stays as core (or a file) wrote it.
#include <QLabel>
#include <QtTest>

#include "calibrate/results_text.h"
#include "calibrate/results_view.h"
#include "tensorcal/positioning.h"
#include "tensorcal/simulation.h"
#include "text/warning_text.h"
#include "ui/calib_test_support.h"
#include "ui/chinese_text.h"

using namespace tensorcal;
using namespace tensorcal::ui;

namespace {

CalibrationData paperData(int orientations) {
    SimulationOptions so = paperScenario();
    so.orientations = orientations;
    so.noise_nT = 0.1;
    return calibrationData(simulate(so).log);
}

// Calibrations that each make core warn.
std::vector<CalibrationResult> calibrations() {
    const CalibrationData good = paperData(120);
    std::vector<CalibrationResult> out;
    CalibrationOptions i1;  // i1's spurious minima, the components sd, the iteration limit
    i1.objective = Objective::I1;
    i1.pipeline = Pipeline::LM;
    i1.lm.max_iterations = 2;
    out.push_back(calibrate(good, i1));
    CalibrationOptions box;  // a DA box far too small for the paper's errors
    box.pipeline = Pipeline::DALM;
    box.da.p_bound = 1e-5;
    box.da.q_bound_nT = 1e-3;
    box.da.population = 8;
    box.da.iterations = 5;
    box.lm.max_iterations = 20;
    out.push_back(calibrate(good, box));
    CalibrationOptions tr;  // the exact trust-region LM at its iteration limit
    tr.objective = Objective::CT;
    tr.ct_residual = CtResidual::PerSample;
    tr.pipeline = Pipeline::LM;
    tr.lm.max_iterations = 1;
    out.push_back(calibrate(good, tr));
    SimulationOptions random = paperScenario();
    random.schedule = AttitudeSchedule::Random;
    random.orientations = 300;
    random.noise_nT = 0.1;
    CalibrationOptions scalar;  // a pipeline the scalar model ignores, no total field
    scalar.model = ModelKind::Scalar;
    scalar.pipeline = Pipeline::Linear;
    out.push_back(calibrate(calibrationData(simulate(random).log), scalar));
    return out;
}

LocateInput table2(int samples, double noise_nT, std::uint64_t seed, ArrayCorrection* truth) {
    const SimulationResult sim = simulatePaperTable2(samples, noise_nT, seed);
    if (truth) *truth = sim.truth;
    LocateInput in;
    if (!makeLocateInput(sim.log, nullptr, &in).ok()) qFatal("no locate input");
    return in;
}

LocateInput fromSimulation(const SimulationOptions& o, ArrayCorrection* truth) {
    SimulationOptions bg = o;
    bg.target.reset();
    const SimulationResult with = simulate(o), without = simulate(bg);
    *truth = with.truth;
    LocateInput in;
    in.target_nT = completeReadings(with.log);
    in.background_nT = completeReadings(without.log);
    return in;
}

// Positioning runs that each make core warn (as tests/core/test_positioning.cpp does).
std::vector<LocateResult> positionings() {
    std::vector<LocateResult> out;
    ArrayCorrection truth;
    LocateOptions o;
    LocateInput no_bg = table2(8, 0.05, 500, &truth);
    no_bg.background_nT.clear();
    out.push_back(locate(no_bg, o));  // uncorrected, no background: residual far over noise
    o.correction = truth;
    out.push_back(locate(no_bg, o));  // the mirror position fits as well
    LocateInput one = table2(1, 0.05, 3, &truth);
    one.background_nT.clear();
    out.push_back(locate(one, o));  // one sample: noise from the residual
    LocateOptions closed = o;
    closed.method = LocateMethod::Euler;
    out.push_back(locate(table2(3, 0.0, 1, &truth), closed));  // truncation error
    closed.method = LocateMethod::Star;
    out.push_back(locate(table2(3, 0.0, 1, &truth), closed));  // STAR: a range only
    SimulationOptions dead = paperTable2Simulation(3, 0.0, 1);
    const Eigen::Vector3d r = dead.target->position_m;
    dead.target->moment_Am2 = 2.0 * r.cross(Eigen::Vector3d::UnitZ()).normalized();
    LocateInput in = fromSimulation(dead, &closed.correction);
    closed.method = LocateMethod::Euler;
    out.push_back(locate(in, closed));  // dead zone
    SimulationOptions near = paperTable2Simulation(3, 0.0, 1);
    near.target->position_m = Eigen::Vector3d(0.3, 0.25, -0.2);
    in = fromSimulation(near, &closed.correction);
    out.push_back(locate(in, closed));  // within a few baselines
    SimulationOptions far = paperTable2Simulation(3, 0.5, 1);
    far.target->position_m = Eigen::Vector3d(6.0, 6.0, -4.0);
    LocateOptions fit;
    in = fromSimulation(far, &fit.correction);
    out.push_back(locate(in, fit));  // too far: signal under the noise, position poorly known
    return out;
}

// The numbers in a text (core's printf output, parameter indices).
QStringList numbersIn(const QString& text) {
    static const QRegularExpression number(
        QStringLiteral(R"([-+]?[0-9]+\.?[0-9]*(e[-+]?[0-9]+)?)"));
    QStringList out;
    for (auto it = number.globalMatch(text); it.hasNext();) out << it.next().captured();
    return out;
}

}  // namespace

class TestWarningText : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        useTestSettings("test_warning_text");
        calibrations_ = calibrations();
        for (const CalibrationResult& r : calibrations_)
            for (const std::string& w : r.warnings) warnings_.push_back(w);
        for (const LocateResult& r : positionings())
            for (const std::string& w : r.warnings) warnings_.push_back(w);
    }

    // Every warning core can be made to give here was given (so the checks below see them).
    void coreGaveEachWarning() {
        const char* const expected[] = {
            "objective i1: ",
            "dragonfly result at the bound of P3[0][0] (box [",
            "dragonfly result at the bound of Q4[2] (box [",
            "standard deviations from the components residual",
            "no total field given (--field)",
            "pipeline 'linear' does not apply to the scalar model",
            "LM stopped at the iteration limit (2)",
            "LM stopped at the iteration limit (1)",
            "gradient signal over one baseline (",
            "no calibration and no background log",
            "tensor ill-conditioned (condition ",
            "target within ",
            "STAR (4 C_T",
            "closed-form truncation error expected ~",
            "one sample: noise estimated",
            "position poorly determined: sd ",
            "z sign ambiguous: the mirror position (z = ",
            "fit residual ",
        };
        for (const char* start : expected) {
            bool found = false;
            for (const std::string& w : warnings_) found = found || w.rfind(start, 0) == 0;
            QVERIFY2(found, start);
        }
    }

    void englishIsCoresText() {
        for (const std::string& w : warnings_) QCOMPARE(warningText(w), QString::fromStdString(w));
        for (const CalibrationResult& r : calibrations_) {
            QStringList core;
            for (const std::string& w : r.warnings) core << QString::fromStdString(w);
            QCOMPARE(warningLines(r), core);
        }
    }

    void chineseKeepsTheNumbers() {
        ZhTranslation zh;
        for (const std::string& w : warnings_) {
            const QString core = QString::fromStdString(w);
            const QString text = warningText(w);
            QVERIFY2(text != core, qPrintable("untranslated: " + core));
            CHECK_CHINESE(text);
            for (const QString& n : numbersIn(core))
                QVERIFY2(text.contains(n), qPrintable(n + " missing in " + text));
        }
        const QString bound = warningText(
            "dragonfly result at the bound of Q4[2] (box [-0.500000, 0.500000] in scaled units): "
            "consider wider DA bounds");
        QVERIFY2(bound.contains("Q4[2]") && bound.contains("[-0.500000, 0.500000]"),
                 qPrintable(bound));
        // The results view shows them so.
        ResultsView view;
        view.setResult(std::make_shared<const CalibrationResult>(calibrations_[0]));
        const QString shown = view.findChild<QLabel*>("warningsLabel")->text();
        QVERIFY2(shown.contains(QString::fromUtf8("I1")) && hasChinese(shown), qPrintable(shown));
        QVERIFY2(!shown.contains("objective i1"), qPrintable(shown));
    }

    // Ceres' own reason stays as Ceres wrote it; the sentence around it is translated.
    void lmFailureKeepsCeresReason() {
        ZhTranslation zh;
        const std::string w = "LM failed: Residual and Jacobian evaluation failed.";
        const QString text = warningText(w);
        QVERIFY2(text.contains("Residual and Jacobian evaluation failed.") && hasChinese(text),
                 qPrintable(text));
    }

    // Not core's wording (a calibration file, a newer core): shown as it is.
    void otherWordingStaysAsIs() {
        ZhTranslation zh;
        for (const char* w : {"LM stopped at the iteration limit (200) twice",
                              "position poorly determined: sd 0.2 m at far",
                              "dragonfly result at the bound of X9 (box [0, 1] in scaled units): "
                              "consider wider DA bounds",
                              "objective i1: something else", ""})
            QCOMPARE(warningText(w), QString::fromUtf8(w));
    }

  private:
    std::vector<CalibrationResult> calibrations_;
    std::vector<std::string> warnings_;
};

QTEST_MAIN(TestWarningText)
#include "test_warning_text.moc"
