// SPDX-License-Identifier: GPL-3.0-or-later
// Sentences that core builds in English (guide steps and instruction, the procedure's and the
// calibration's verdicts, the pipeline's reason), as the GUI words them: in English exactly
// core's text, under the zh_CN translation Chinese with no English sentence left.
#include <QLabel>
#include <QtTest>

#include "acquire/guide_panel.h"
#include "acquire/guide_text.h"
#include "calibrate/results_text.h"
#include "calibrate/results_view.h"
#include "calibrate/verdict_text.h"
#include "session/session_store.h"
#include "tensorcal/procedure.h"
#include "tensorcal/simulation.h"
#include "ui/calib_test_support.h"
#include "ui/chinese_text.h"

using namespace tensorcal;
using namespace tensorcal::ui;

namespace {

// A guide fed with the simulated operator through a session store, as the Acquire tab runs it.
struct GuideRun {
    SessionStore store;
    GuidePanel guide{&store};
    ProcedurePlan plan;
    ProcedureSimulator sim;
    std::size_t i = 0;

    explicit GuideRun(ProcedurePlan p) : plan(p), sim(simulation(), p) { guide.setPlan(plan); }
    static SimulationOptions simulation() {
        SimulationOptions o = paperScenario();
        o.noise_nT = 0.3;
        return o;
    }
    void feed(double until_s) {
        std::vector<Sample> chunk;
        for (; static_cast<double>(i) / 50.0 <= until_s; ++i)
            chunk.push_back(sim.sampleAt(static_cast<double>(i) / 50.0));
        store.append(chunk);
        guide.poll();
    }
};

CalibrationData dataOf(AttitudeSchedule schedule, int orientations) {
    SimulationOptions so = paperScenario();
    so.schedule = schedule;
    so.orientations = orientations;
    so.noise_nT = 0.1;
    return calibrationData(simulate(so).log);
}

// Results of every kind of verdict and pipeline reason core words.
std::vector<CalibrationResult> results() {
    const CalibrationData good = dataOf(AttitudeSchedule::PaperAxes, 120);
    const CalibrationData z_only = dataOf(AttitudeSchedule::ZOnly, 120);
    const CalibrationData few = dataOf(AttitudeSchedule::PaperAxes, 12);
    const CalibrationData random = dataOf(AttitudeSchedule::Random, 300);
    std::vector<CalibrationResult> out;
    CalibrationOptions o;
    out.push_back(calibrate(good, o));    // identifiable; reason: uniform field default
    out.push_back(calibrate(z_only, o));  // the z columns of P3, P4 with Q
    out.push_back(calibrate(few, o));     // too few samples
    o.pipeline = Pipeline::Linear;
    out.push_back(calibrate(good, o));
    o.pipeline = Pipeline::LM;
    out.push_back(calibrate(good, o));
    CalibrationOptions non_uniform;  // DA-LM, c estimated: the parameter c too
    non_uniform.uniform_field = false;
    non_uniform.da.population = 10;
    non_uniform.da.iterations = 10;
    non_uniform.lm.max_iterations = 20;
    out.push_back(calibrate(good, non_uniform));
    CalibrationOptions scalar;
    scalar.model = ModelKind::Scalar;
    scalar.field_nT = 55000.0;
    out.push_back(calibrate(random, scalar));
    out.push_back(calibrate(z_only, scalar));
    out.push_back(calibrate(few, scalar));
    scalar.model = ModelKind::Full;
    out.push_back(calibrate(random, scalar));
    out.push_back(calibrate(z_only, scalar));
    return out;
}

}  // namespace

class TestCoreTexts : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        useTestSettings("test_core_texts");
        all_ = results();
    }

    // English: the GUI's composition is core's text, word for word.
    void englishGuideIsCoresText() {
        PlanOptions two;
        two.two_pass = true;
        for (const ProcedurePlan& plan : {turntablePlan(), turntablePlan(two), ProcedurePlan{}})
            for (int k = 0; k < std::max(1, plan.totalSteps()); ++k)
                QCOMPARE(guideStepText(plan, k), QString::fromStdString(stepInstruction(plan, k)));
        for (const ProcedurePlan& plan : {turntablePlan(), turntablePlan(two)}) {
            GuideRun run(plan);
            // Waiting, holding, moving, a tilt's end, the pass change, finished.
            for (double t = 0.2; t < run.sim.duration_s() + 1.0; t += 1.3) {
                run.feed(t);
                QCOMPARE(run.guide.instructionText(),
                         QString::fromStdString(renderEnglish(run.guide.state().instruction)));
                QCOMPARE(run.guide.verdictText(),
                         QString::fromStdString(renderEnglish(run.guide.assessment().verdict)));
            }
            QVERIFY(run.guide.state().finished);
            QVERIFY(run.guide.assessment().enough);
        }
        ProcedureAssessment none =
            assessProcedure(std::vector<StaticSegment>{}, ProcedureOptions{});
        QCOMPARE(guideVerdictText(none), QString::fromStdString(renderEnglish(none.verdict)));
    }

    void englishVerdictsAreCoresText() {
        for (const CalibrationResult& r : all_) {
            QCOMPARE(calibrationVerdictText(r), QString::fromStdString(englishVerdict(r)));
            QCOMPARE(statusMessageText(r), QString::fromStdString(r.status.message));
            QCOMPARE(pipelineReasonText(r), QString::fromStdString(englishPipelineReason(r)));
        }
    }

    void chineseGuide() {
        ZhTranslation zh;
        GuideRun run(turntablePlan());
        run.feed(0.2);
        const QString first = run.guide.instructionText();
        QVERIFY2(first.contains(QString::fromUtf8("下一步")) &&
                     first.contains(QString::fromUtf8("第 1 步")),
                 qPrintable(first));
        CHECK_CHINESE(first);
        run.feed(1.6);  // step 1 recorded, still holding
        QVERIFY2(run.guide.instructionText().contains(QString::fromUtf8("保持静止")),
                 qPrintable(run.guide.instructionText()));
        CHECK_CHINESE(run.guide.instructionText());
        CHECK_CHINESE(run.guide.verdictText());  // too few orientations yet
        const QStringList steps = run.guide.stepTexts();
        QCOMPARE(steps.size(), 72);
        for (const QString& s : steps) CHECK_CHINESE(s);
        QVERIFY(steps[12].contains(QString::fromUtf8("倾斜")));   // a new tilt
        QVERIFY(!steps[13].contains(QString::fromUtf8("倾斜")));  // the table turns only
        run.feed(3.0 * 12 - 1.0);  // the first tilt's last hold: turns about z only
        QVERIFY2(run.guide.verdictText().contains(QString::fromUtf8("不可辨识")),
                 qPrintable(run.guide.verdictText()));
        CHECK_CHINESE(run.guide.verdictText());
        run.feed(run.sim.duration_s());
        QVERIFY(run.guide.assessment().enough);
        QVERIFY2(run.guide.verdictText().startsWith(QString::fromUtf8("数据已足够")),
                 qPrintable(run.guide.verdictText()));
        CHECK_CHINESE(run.guide.instructionText());    // all steps recorded
        CHECK_CHINESE(run.guide.stepTexts().front());  // with the done mark

        PlanOptions two;
        two.two_pass = true;
        const ProcedurePlan p2 = turntablePlan(two);
        CHECK_CHINESE(guideStepText(p2, 0));
        CHECK_CHINESE(guideStepText(p2, 72));
        GuideState change;  // what guideState() says between the passes
        change.step = 72;
        change.change_sensors = true;
        change.instruction = makeMessage(
            MessageCode::GuideChangeSensors,
            {MessageArg::nested(
                "next", {makeMessage(MessageCode::GuideNext,
                                     {MessageArg::nested("step", {stepMessage(p2, 72)})})})});
        CHECK_CHINESE(guideInstructionText(p2, change));
        CHECK_CHINESE(
            guideVerdictText(assessProcedure(std::vector<StaticSegment>{}, ProcedureOptions{})));
    }

    void chineseVerdicts() {
        ZhTranslation zh;
        for (const CalibrationResult& r : all_) {
            CHECK_CHINESE(verdictText(r));
            CHECK_CHINESE(pipelineReasonText(r));
            for (const QString& line : solverSummaryLines(r))
                if (line.contains(QString::fromUtf8("原因"))) CHECK_CHINESE(line);
        }
        const QString good = verdictText(all_[0]);
        QVERIFY2(good.contains(QString::fromUtf8("全部 24 个参数均已确定")) &&
                     good.contains(QString::fromUtf8("秩 24/24")),
                 qPrintable(good));
        const QString z_only = verdictText(all_[1]);
        // Said once: the banner's title says "not identifiable", the body gives the verdict.
        QVERIFY2(z_only.count(QString::fromUtf8("P3 的 z 列")) == 1, qPrintable(z_only));
        QVERIFY2(outcomeTitle(outcomeOf(all_[1])).contains(QString::fromUtf8("不可辨识")),
                 qPrintable(outcomeTitle(outcomeOf(all_[1]))));
        // The banner shows it so.
        ResultsView view;
        CalibrationResult shown = all_[1];
        view.setResult(std::make_shared<const CalibrationResult>(shown));
        QVERIFY2(view.banner()->text().contains(QString::fromUtf8("P3 的 z 列")),
                 qPrintable(view.banner()->text()));
        // A verdict core did not word so (e.g. from a calibration file) stays as it is.
        CalibrationResult other = all_[0];
        other.verdict = {genericMessage("all 24 parameters determined (as the file says)")};
        other.validation.reset();  // else the held-out line follows, in Chinese
        QCOMPARE(verdictText(other), QString::fromStdString(englishVerdict(other)));
    }

  private:
    std::vector<CalibrationResult> all_;
};

QTEST_MAIN(TestCoreTexts)
#include "test_core_texts.moc"
