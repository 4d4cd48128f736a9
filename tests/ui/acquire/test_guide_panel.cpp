// SPDX-License-Identifier: GPL-3.0-or-later
// The guide on real widgets, offscreen: a loaded log shows its coverage (the paper's log,
// no hold in it), an emulator's short steps count, and a custom plan file is followed or
// refused with its file and line, the rotation is repeated at another temperature, and a
// one-sensor log gets the one-sensor plan.
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "acquire/acquisition_panel.h"
#include "acquire/guide_panel.h"
#include "session/session_store.h"
#include "shell/main_window.h"
#include "tensorcal/procedure.h"
#include "tensorcal/simulation.h"
#include "ui/calib_test_support.h"

using namespace tensorcal;
using namespace tensorcal::ui;

namespace {

// The same turntable positions, in the same order.
bool sameSteps(const ProcedurePlan& a, const ProcedurePlan& b) {
    if (a.steps.size() != b.steps.size()) return false;
    for (std::size_t k = 0; k < a.steps.size(); ++k)
        if (a.steps[k].tilt_axis != b.steps[k].tilt_axis ||
            a.steps[k].tilt_deg != b.steps[k].tilt_deg ||
            a.steps[k].heading_deg != b.steps[k].heading_deg)
            return false;
    return true;
}

QString labelText(const GuidePanel& guide, const char* contains) {
    for (const QLabel* l : guide.findChildren<QLabel*>())
        if (l->text().contains(QString::fromUtf8(contains))) return l->text();
    return {};
}

// Streams the simulated operator through the store at rate_Hz, as the Acquire tab does; the
// operator turns the table through `plan` (the guide may follow another).
void follow(SessionStore& store, GuidePanel& guide, const ProcedurePlan& plan, double rate_Hz) {
    SimulationOptions o = paperScenario();
    o.noise_nT = 0.3;
    ProcedureSimulator sim(o, plan);
    std::vector<Sample> chunk;
    for (std::size_t i = 0; static_cast<double>(i) / rate_Hz <= sim.duration_s(); ++i) {
        chunk.push_back(sim.sampleAt(static_cast<double>(i) / rate_Hz));
        if (chunk.size() == 7) {
            store.append(chunk);
            chunk.clear();
            guide.poll();
        }
    }
    store.append(chunk);
    guide.refresh();
}

// One rotation of the plan at temp_C through the store (offsets drifting about 25 degC).
void rotateAt(SessionStore& store, GuidePanel& guide, ProcedureSimulator& sim, double temp_C,
              double t0_s) {
    sim.setTemperature(temp_C, 25.0);
    std::vector<Sample> chunk;
    for (std::size_t i = 0; static_cast<double>(i) / 10.0 <= sim.duration_s(); ++i) {
        chunk.push_back(sim.sampleAt(static_cast<double>(i) / 10.0));
        chunk.back().t_s += t0_s;
        if (chunk.size() == 7) {
            store.append(chunk);
            chunk.clear();
            guide.poll();
        }
    }
    store.append(chunk);
    guide.refresh();
}

}  // namespace

class TestGuidePanel : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { useTestSettings("test_guide_panel"); }

    // The paper's log: 360 orientations turned through, never held. Its calibration reaches
    // rank 24 of 24; the guide says enough, with the orientations it swept.
    void loadedLogShowsItsCoverage() {
        SessionStore store;
        GuidePanel guide(&store);
        guide.resize(420, 700);
        guide.show();
        store.replace(simulate(paperScenario()).log, "paper.csv");
        guide.refresh();
        const ProcedureAssessment& a = guide.assessment();
        QCOMPARE(a.held, 0);
        QVERIFY2(a.swept > 280 && a.swept <= 300, qPrintable(QString::number(a.swept)));
        QVERIFY(a.enough);
        QVERIFY2(guide.verdictText().startsWith(
                     QString("Enough data: %1 orientations").arg(a.orientations)),
                 qPrintable(guide.verdictText()));
        const QString counts = labelText(guide, "held still");
        QCOMPARE(counts.left(counts.indexOf(" Reached")),
                 QString("%1 orientations: 0 held still, %1 swept while turning.").arg(a.swept));
        QVERIFY2(labelText(guide, "equal-area cells")
                     .contains(QString("%1 of 72 equal-area cells").arg(a.coverage.covered())),
                 qPrintable(labelText(guide, "equal-area cells")));
        QVERIFY(a.coverage.covered() > 14);  // the 20 % the verdict asks for
        // No hold: said so, and no "noise" that is the turning itself.
        QVERIFY2(labelText(guide, "No hold yet").contains("counted as the array turns"),
                 qPrintable(labelText(guide, "Array")));
        QVERIFY(labelText(guide, "Still means").isEmpty());
    }

    // A one-sensor log: the one-sensor plan (one pass, the mode not offered), and its steps
    // put the field over the whole sphere of the sensor frame, which the four-sensor plan does
    // not: the field in the array frame is stepAttitude^-1 B (procedure.h), counted on the
    // guide's own equal-area map. Then a simulated sensor following it is "enough".
    void oneSensorGetsTheOneSensorPlan() {
        SessionStore store;
        GuidePanel guide(&store);
        guide.resize(420, 700);
        guide.show();
        Dataset one;
        one.geometry = singleGeometry();
        store.replace(one, "one sensor");
        QVERIFY(sameSteps(guide.plan(), oneSensorPlan()));
        QVERIFY(!guide.twoPass());
        QVERIFY2(guide.planText().contains("one-sensor plan, the field over the whole sphere"),
                 qPrintable(guide.planText()));
        auto* mode = guide.findChild<QComboBox*>("guideMode");
        QVERIFY(mode && !mode->isEnabled());
        QVERIFY2(mode->currentText().startsWith("One sensor"), qPrintable(mode->currentText()));

        // Every elevation row (z = sin(elevation) in sixths, row 0 at z = -1) holds directions,
        // at the equator, at mid latitudes north and south; the four-sensor plan leaves a row
        // empty.
        struct Reach {
            std::array<int, 6> rows{};
            double fraction = 0.0;
        };
        auto reach = [](const ProcedurePlan& plan, double inclination_deg) {
            const Eigen::Vector3d b = earthField_nT(50000.0, inclination_deg, 0.0).normalized();
            std::vector<Eigen::Vector3d> dirs;
            for (const TurntableStep& s : plan.steps) dirs.push_back(stepAttitude(s).inverse() * b);
            const CoverageMap map = coverageMap(dirs);
            Reach out;
            for (int r = 0; r < map.rows; ++r)
                for (int c = 0; c < map.columns; ++c)
                    out.rows[std::size_t(r)] += map.counts[std::size_t(r * map.columns + c)] > 0;
            out.fraction = map.fraction();
            return out;
        };
        for (double inclination : {0.0, 55.0, -30.0}) {
            const Reach single = reach(oneSensorPlan(), inclination);
            const Reach four = reach(turntablePlan(), inclination);
            const QString what = QString("I %1: one-sensor plan %2 of the cells, four-sensor %3")
                                     .arg(inclination)
                                     .arg(single.fraction)
                                     .arg(four.fraction);
            for (int r = 0; r < 6; ++r)
                QVERIFY2(single.rows[std::size_t(r)] > 0,
                         qPrintable(what + QString(", row %1 empty").arg(r)));
            QVERIFY2(std::count(four.rows.begin(), four.rows.end(), 0) > 0, qPrintable(what));
        }
        QCOMPARE(oneSensorPlan().totalSteps(), 72);

        // Back to four sensors: the turntable plan again, the mode offered.
        store.replace(simulate(paperScenario()).log, "paper.csv");
        QVERIFY(sameSteps(guide.plan(), turntablePlan()));
        QVERIFY(mode->isEnabled());
        QVERIFY2(guide.planText().contains("default turntable plan"), qPrintable(guide.planText()));
    }

    void oneSensorFollowingItsPlanIsEnough() {
        SessionStore store;
        GuidePanel guide(&store);
        guide.resize(420, 700);
        guide.show();
        Dataset one;
        one.geometry = singleGeometry();
        store.replace(one, "one sensor");
        ProcedurePlan plan = guide.plan();
        plan.hold_s = 1.0;
        plan.move_s = 0.5;
        SimulationOptions o = paperScenario();
        o.geometry = singleGeometry();
        o.errors = randomErrors(1, {}, 7);
        o.noise_nT = 0.3;
        o.inclination_deg = 50.0;
        ProcedureSimulator sim(o, plan);
        std::vector<Sample> chunk;
        for (std::size_t i = 0; static_cast<double>(i) / 10.0 <= sim.duration_s(); ++i) {
            chunk.push_back(sim.sampleAt(static_cast<double>(i) / 10.0));
            if (chunk.size() == 7) {
                store.append(chunk);
                chunk.clear();
                guide.poll();
            }
        }
        store.append(chunk);
        guide.refresh();
        QVERIFY2(guide.assessment().enough, qPrintable(guide.verdictText()));
        QVERIFY2(guide.verdictText().contains("One sensor: no gradient tensor"),
                 qPrintable(guide.verdictText()));
        // Every elevation row of the map holds a direction the sensor saw.
        const CoverageMap& map = guide.assessment().coverage;
        for (int r = 0; r < map.rows; ++r) {
            int cells = 0;
            for (int c = 0; c < map.columns; ++c)
                cells += map.counts[std::size_t(r * map.columns + c)] > 0;
            QVERIFY2(cells > 0, qPrintable(QString("row %1 empty").arg(r)));
        }
    }

    // An emulator's 0.5 s steps at 10 Hz: each step is a hold of 5-6 samples.
    void shortStepsCount() {
        SessionStore store;
        GuidePanel guide(&store);
        PlanOptions po;
        po.hold_s = 0.5;
        po.move_s = 0.5;
        const ProcedurePlan plan = turntablePlan(po);
        guide.setPlan(plan);
        follow(store, guide, plan, 10.0);
        // The 10 Hz rate, its 4-sample window and the simulator's 0.3 nT noise are said.
        QVERIFY2(labelText(guide, "Still means").contains("for 4 samples (0.4 s at 10 Hz)"),
                 qPrintable(labelText(guide, "Still means")));
        const double noise_nT =
            labelText(guide, "Still means").section("noise (", 1).section(" nT", 0, 0).toDouble();
        QVERIFY2(std::abs(noise_nT - 0.3) <= 0.03, qPrintable(labelText(guide, "Still means")));
        QCOMPARE(guide.state().step, 72);
        QVERIFY(guide.state().finished);
        QCOMPARE(guide.assessment().held, 72);
        QVERIFY(guide.assessment().enough);
        QVERIFY2(guide.instructionText().contains("All 72 steps recorded"),
                 qPrintable(guide.instructionText()));
    }

    // An operator who only turns about x (holds every 30 deg of a full turn) while the guide
    // shows the default plan: only the plan's x tilts at heading 0 are those attitudes, so
    // only steps 1, 13, 25 and 37 are ticked, the bar says 4 of 72, the eight other holds
    // are extra orientations, and nothing says all steps were recorded.
    void turnsAboutXOnlyTickOnlyTheXSteps() {
        SessionStore store;
        GuidePanel guide(&store);
        guide.resize(420, 700);
        guide.show();
        ProcedurePlan x_only;
        for (int k = 0; k < 12; ++k) x_only.steps.push_back({0, 30.0 * k, 0.0});
        follow(store, guide, x_only, 50.0);
        const QStringList steps = guide.stepTexts();
        QCOMPARE(steps.size(), 72);
        QList<int> ticked;
        for (int k = 0; k < steps.size(); ++k)
            if (steps[k].startsWith(QStringLiteral("\u2713"))) ticked << k;
        QCOMPARE(ticked, (QList<int>{0, 12, 24, 36}));
        auto* bar = guide.findChild<QProgressBar*>();
        QVERIFY(bar);
        QCOMPARE(bar->value(), 4);
        QCOMPARE(bar->maximum(), 72);
        QVERIFY2(labelText(guide, "matching no step").contains("matching no step of the plan: 8."),
                 qPrintable(labelText(guide, "held still")));
        QVERIFY(!guide.state().finished);
        QVERIFY2(!guide.instructionText().contains("recorded"),
                 qPrintable(guide.instructionText()));
        QVERIFY(!guide.assessment().enough);
        QVERIFY2(guide.verdictText().startsWith("Not enough data"),
                 qPrintable(guide.verdictText()));
        QVERIFY2(guide.planText().contains(QStringLiteral("within 3\u00b0")),
                 qPrintable(guide.planText()));
    }

    // Every step matched yet the verdict not enough (a coverage minimum the plan cannot
    // reach): the instruction does not send the operator to Calibrate.
    void allStepsButNotEnoughSaysSo() {
        SessionStore store;
        GuidePanel guide(&store);
        ProcedurePlan plan;
        for (int k = 0; k < 6; ++k) plan.steps.push_back({0, 0.0, 60.0 * k});
        plan.hold_s = 0.5;
        plan.move_s = 0.5;
        guide.setPlan(plan);
        follow(store, guide, plan, 20.0);
        QVERIFY(guide.state().finished);
        QVERIFY(!guide.assessment().enough);  // one tilt: 6 orientations, under the 12 needed
        QVERIFY2(guide.instructionText().contains("recorded, but the data are not enough yet"),
                 qPrintable(guide.instructionText()));
        QVERIFY(!guide.instructionText().contains("open the Calibrate tab"));
    }

    // After the first rotation the guide offers a second at another temperature,
    // says the span is too small for the temperature term, and once the operator repeats the
    // plan at 30 degC counts its steps afresh and says the 10 degC span is enough.
    void repeatsTheRotationAtAnotherTemperature() {
        SessionStore store;
        GuidePanel guide(&store);
        PlanOptions po;
        po.tilts_x_deg = {0.0, 45.0, 90.0};
        po.tilts_y_deg = {45.0};
        po.heading_step_deg = 60.0;
        po.hold_s = 0.5;
        po.move_s = 0.5;
        const ProcedurePlan plan = turntablePlan(po);
        guide.setPlan(plan);
        SimulationOptions o = paperScenario();
        o.noise_nT = 0.3;
        o.temp_drift_nT_per_C = {
            Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), {1.3, -2.1, 2.8}, {-1.7, 2.4, -1.1}};
        ProcedureSimulator sim(o, plan);
        QVERIFY(guide.repeatButton()->isHidden());  // nothing recorded yet
        QVERIFY(guide.temperatureText().isEmpty());
        rotateAt(store, guide, sim, 20.0, 0.0);
        QVERIFY(guide.state().finished);
        QCOMPARE(guide.rotation(), 1);
        QVERIFY(!guide.repeatButton()->isHidden());
        QCOMPARE(guide.repeatButton()->text(),
                 QString("Repeat the rotation at another temperature"));
        QVERIFY2(guide.temperatureText().contains("the temperature term needs at least 2 degC"),
                 qPrintable(guide.temperatureText()));

        QTest::mouseClick(guide.repeatButton(), Qt::LeftButton);
        QCOMPARE(guide.rotation(), 2);
        QCOMPARE(guide.state().step, 0);
        QVERIFY(guide.repeatButton()->isHidden());
        QVERIFY2(guide.instructionText().startsWith(
                     "Rotation 2, at another temperature: Next: Step 1 of 24"),
                 qPrintable(guide.instructionText()));
        QVERIFY(!guide.stepTexts().front().startsWith(QStringLiteral("\u2713")));

        rotateAt(store, guide, sim, 30.0, sim.duration_s() + 30.0);
        QCOMPARE(guide.state().step, plan.totalSteps());
        QVERIFY(guide.state().finished);
        QVERIFY(guide.repeatButton()->isHidden());  // one repeat is offered, not a third
        QCOMPARE(guide.state().temp_span_C, 10.0);
        QVERIFY2(guide.temperatureText().startsWith(
                     "Temperature span so far 10 degC (20 to 30 degC): enough"),
                 qPrintable(guide.temperatureText()));
        QVERIFY2(guide.instructionText().contains("All 24 steps recorded"),
                 qPrintable(guide.instructionText()));
    }

    // Not a check: with TENSORCAL_SCREENSHOT_DIR set, the main window showing the guide on a
    // log that turns about x, then y, then z in 30 deg holds, at 1024x700 and 1920x1080.
    void screenshots() {
        const QString out = qEnvironmentVariable("TENSORCAL_SCREENSHOT_DIR");
        if (out.isEmpty()) QSKIP("set TENSORCAL_SCREENSHOT_DIR to take screenshots");
        SimulationOptions o = paperScenario();
        o.orientations = 36;
        o.samples_per_orientation = 40;
        o.noise_nT = 0.3;
        const Dataset log = simulate(o).log;
        for (const QSize size : {QSize(1024, 700), QSize(1920, 1080)}) {
            MainWindow window;
            window.resize(size);
            window.show();
            QVERIFY(QTest::qWaitForWindowExposed(&window));
            window.session()->replace(log, "xyz-holds.csv");
            window.showPanel(window.acquisition());
            window.acquisition()->guide()->refresh();
            QTest::qWait(300);
            QVERIFY(window.grab().save(QDir(out).filePath(
                QString("guide-%1x%2.png").arg(size.width()).arg(size.height()))));
        }
    }

    void customPlanFromAFile() {
        QTemporaryDir dir;
        const QString path = dir.filePath("three.plan");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(
            "# three tilts, four headings\nhold_s 0.5\nmove_s 0.5\ntolerance_deg 4\n"
            "step x 0 0\nstep x 0 90\nstep x 0 180\nstep x 0 270\n"
            "step x 60 0\nstep x 60 90\nstep x 60 180\nstep x 60 270\n"
            "step y 45 0\nstep y 45 90\nstep y 45 180\nstep y 45 270\n");
        f.close();
        SessionStore store;
        GuidePanel guide(&store);
        QVERIFY(guide.findChild<QPushButton*>("guideLoadPlan"));
        QVERIFY2(guide.planText().contains("the default turntable plan, 72 steps"),
                 qPrintable(guide.planText()));
        QString error;
        QVERIFY2(guide.loadPlan(path, &error), qPrintable(error));
        QCOMPARE(guide.planText(),
                 QString("Plan: three.plan, 12 steps. A hold records a step within 4\u00b0 of "
                         "its attitude."));
        const QStringList steps = guide.stepTexts();
        QCOMPARE(steps.size(), 12);
        QCOMPARE(steps[9],
                 QString::fromUtf8("Step 10 of 12: turn the table to 90\u00b0, hold 0.5 s."));
        follow(store, guide, guide.plan(), 25.0);
        QCOMPARE(guide.state().step, 12);
        QVERIFY2(guide.instructionText().contains("All 12 steps recorded"),
                 qPrintable(guide.instructionText()));

        // A bad file: refused with its name and line, the plan kept.
        const QString bad = dir.filePath("bad.plan");
        QFile b(bad);
        QVERIFY(b.open(QIODevice::WriteOnly));
        b.write("step x 0 0\nstep x 0 ninety\n");
        b.close();
        QVERIFY(!guide.loadPlan(bad, &error));
        QVERIFY2(error.startsWith(bad + ", line 2: a step is 'step x|y TILT HEADING'"),
                 qPrintable(error));
        QCOMPARE(guide.plan().steps.size(), std::size_t(12));
        QCOMPARE(guide.planText(),
                 QString("Plan: three.plan, 12 steps. A hold records a step within 4\u00b0 of "
                         "its attitude."));
        // Back to the built-in plan.
        guide.findChild<QPushButton*>("guideDefaultPlan")->click();
        QCOMPARE(guide.stepTexts().size(), 72);
        QVERIFY(guide.planText().contains("default"));
    }
};

QTEST_MAIN(TestGuidePanel)
#include "test_guide_panel.moc"
