// SPDX-License-Identifier: GPL-3.0-or-later
// Core's messages as the GUI words them (text/message_text.h): every code of the catalogue has
// its English and a zh_CN text with the same placeholders; messages produced by core for real
// read in English exactly as core renders them, under zh_CN in Chinese with core's numbers
// and names; free text stays as core (or a file) wrote it.
#include <QLabel>
#include <QTranslator>
#include <QtTest>

#include "calibrate/results_text.h"
#include "calibrate/results_view.h"
#include "tensorcal/positioning.h"
#include "tensorcal/simulation.h"
#include "text/message_text.h"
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

// Every message a result carries: warnings, verdict clauses, reason, status (and their parts).
void collect(const Message& m, std::vector<Message>* out) {
    out->push_back(m);
    for (const MessageArg& a : m.args)
        for (const Message& inner : a.parts) collect(inner, out);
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

class TestMessageText : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        useTestSettings("test_message_text");
        calibrations_ = calibrations();
        for (const CalibrationResult& r : calibrations_) {
            for (const Message& w : r.warnings) collect(w, &messages_);
            for (const Message& v : r.verdict) collect(v, &messages_);
            if (r.pipeline_reason) collect(*r.pipeline_reason, &messages_);
            if (r.status.detail) collect(*r.status.detail, &messages_);
        }
        for (const LocateResult& r : positionings()) {
            for (const Message& w : r.warnings) collect(w, &messages_);
            if (r.status.detail) collect(*r.status.detail, &messages_);
        }
    }

    // The table holds every code of core's catalogue, each with core's English word for word
    // (so English shows core's text), and zh_CN translates each with the same placeholders.
    void everyCodeHasEnglishAndChinese() {
        QTranslator zh;
        QVERIFY(zh.load(":/i18n/tensorcal_zh_CN.qm"));
        QTranslator en;
        QVERIFY(en.load(":/i18n/tensorcal_en.qm"));
        const std::vector<MessageCode> table = translatedCodes();
        int codes = 0;
        for (const MessageSpec& spec : messageCatalogue()) {
            if (spec.code == MessageCode::Generic) continue;
            ++codes;
            const char* source = messageSource(spec.code);
            QVERIFY2(source, spec.id);
            QCOMPARE(QString::fromUtf8(source), QString::fromUtf8(spec.english));
            const QString english = en.translate("Messages", source);
            QVERIFY2(english.isEmpty() || english == QString::fromUtf8(source), spec.id);
            const QString chinese = zh.translate("Messages", source);
            QVERIFY2(!chinese.isEmpty(), qPrintable(QString("no zh_CN text: ") + spec.id));
            QVERIFY2(hasChinese(chinese), qPrintable(chinese));
            QCOMPARE(placeholders(chinese), placeholders(QString::fromUtf8(source)));
        }
        QCOMPARE(int(table.size()), codes);  // and nothing else
        QVERIFY(codes >= 70);
        QCOMPARE(zh.translate("Messages", "; "), QString::fromUtf8("；"));
    }

    // Every warning core can be made to give here was given (so the checks below see them).
    void coreGaveEachWarning() {
        const MessageCode expected[] = {
            MessageCode::CalI1SpuriousMinima,  MessageCode::CalDaAtBound,
            MessageCode::CalSdFromComponents,  MessageCode::CalFieldFromEllipsoid,
            MessageCode::CalPipelineNotScalar, MessageCode::CalLmIterationLimit,
            MessageCode::PosWeakSignal,        MessageCode::PosUncorrected,
            MessageCode::PosDeadZone,          MessageCode::PosNearTarget,
            MessageCode::PosStarOnePosition,   MessageCode::PosTruncation,
            MessageCode::PosOneSample,         MessageCode::PosPoorlyDetermined,
            MessageCode::PosZAmbiguous,        MessageCode::PosResidualLarge,
            MessageCode::CalAllDetermined,     MessageCode::CalScalarRotation,
            MessageCode::CalReasonRequested,   MessageCode::CalReasonScalar,
        };
        for (MessageCode code : expected) {
            bool found = false;
            for (const Message& m : messages_) found = found || m.code == code;
            QVERIFY2(found, codeId(code));
        }
    }

    void englishIsCoresText() {
        for (const Message& m : messages_)
            QCOMPARE(messageText(m), QString::fromStdString(renderEnglish(m)));
        for (const CalibrationResult& r : calibrations_) {
            QStringList core;
            for (const std::string& w : englishWarnings(r)) core << QString::fromStdString(w);
            QCOMPARE(warningLines(r), core);
        }
    }

    void chineseKeepsTheNumbers() {
        ZhTranslation zh;
        for (const Message& m : messages_) {
            if (m.code == MessageCode::Generic) continue;
            const QString core = QString::fromStdString(renderEnglish(m));
            const QString text = messageText(m);
            QVERIFY2(text != core, qPrintable("untranslated: " + core));
            if (m.code == MessageCode::CalNotConverged)  // its {reason} is the solver's own words
                QVERIFY2(hasChinese(text), qPrintable("not Chinese: " + text));
            else
                CHECK_CHINESE(text);
            for (const QString& n : numbersIn(core))
                QVERIFY2(text.contains(n), qPrintable(n + " missing in " + text));
        }
        const Message bound =
            makeMessage(MessageCode::CalDaAtBound,
                        {MessageArg::str("parameter", "Q4[2]"), MessageArg::fixed("lower", -0.5),
                         MessageArg::fixed("upper", 0.5)});
        const QString text = messageText(bound);
        QVERIFY2(text.contains("Q4[2]") && text.contains("[-0.500000, 0.500000]"),
                 qPrintable(text));
        // The results view shows them so.
        ResultsView view;
        view.setResult(std::make_shared<const CalibrationResult>(calibrations_[0]));
        const QString shown = view.findChild<QLabel*>("warningsLabel")->text();
        QVERIFY2(shown.contains(QString::fromUtf8("I1")) && hasChinese(shown), qPrintable(shown));
        QVERIFY2(!shown.contains("objective i1"), qPrintable(shown));
    }

    // Messages inside messages (a verdict in a status) are translated too, and ids name things.
    void innerMessagesAndIdsAreTranslated() {
        ZhTranslation zh;
        const Message status = makeMessage(
            MessageCode::CalNotIdentifiable,
            {MessageArg::nested(
                "verdict",
                {makeMessage(MessageCode::CalNotDetermined, {MessageArg::str("names", "c")}),
                 makeMessage(MessageCode::CalRank,
                             {MessageArg::count("rank", 24), MessageArg::count("p", 25)})})});
        QCOMPARE(QString::fromStdString(renderEnglish(status)),
                 QString("not identifiable: c not determined (rank 24 of 25)"));
        QCOMPARE(messageText(status), QString::fromUtf8("不可辨识：c 未确定（秩 24/25）"));
        const Message reason =
            makeMessage(MessageCode::CalReasonRequested, {MessageArg::str("pipeline", "lm")});
        QCOMPARE(messageText(reason), QString::fromUtf8("按指定：Levenberg-Marquardt"));
        // A stage is an id too: the did-not-converge warning names it in words, not "dragonfly".
        for (const char* stage :
             {"linear", "dragonfly", "levenberg-marquardt", "covariance", "robust-refit"}) {
            const QString text = messageText(
                makeMessage(MessageCode::CalNotConverged,
                            {MessageArg::str("stage", stage), MessageArg::str("reason", "x")}));
            QVERIFY2(!text.contains(stage) || QString(stage) == "levenberg-marquardt",
                     qPrintable(text));
            if (QString(stage) == "dragonfly")
                QVERIFY2(text.contains(QString::fromUtf8("蜻蜓算法")), qPrintable(text));
        }
    }

    // Ceres' own reason stays as Ceres wrote it; the sentence around it is translated.
    void lmFailureKeepsCeresReason() {
        ZhTranslation zh;
        const QString text = messageText(
            makeMessage(MessageCode::CalLmFailed,
                        {MessageArg::str("reason", "Residual and Jacobian evaluation failed.")}));
        QCOMPARE(text, QString::fromUtf8("LM 失败：Residual and Jacobian evaluation failed."));
    }

    // Free text (an older calibration file, a code this GUI does not know): shown as it is.
    void freeTextStaysAsIs() {
        ZhTranslation zh;
        for (const char* w : {"LM stopped at the iteration limit (200)", "objective i1: x", ""})
            QCOMPARE(messageText(genericMessage(w)), QString::fromUtf8(w));
        Message missing = makeMessage(MessageCode::PosPoorlyDetermined);  // no arguments
        QCOMPARE(messageText(missing),
                 QString::fromUtf8("位置确定精度差：距离 {distance} m 处标准差 {sd} m"));
    }

    // A count of one is singular, in core's English and in the GUI's: a one-sample log
    // calibrated with the scalar model (9 parameters, 18 samples needed) says "1 sample",
    // two say "2 samples", and a form may hold the count ("All {n} steps"); the GUI's own
    // counts use tr() with %n and the .ts plural forms.
    void aCountOfOneIsSingular() {
        for (int n : {1, 2}) {
            SimulationOptions o;
            o.geometry = singleGeometry();
            o.orientations = n;
            o.schedule = AttitudeSchedule::Random;
            CalibrationOptions scalar;
            scalar.model = ModelKind::Scalar;
            const CalibrationResult r = calibrate(calibrationData(simulate(o).log), scalar);
            QVERIFY(r.status.detail);
            QCOMPARE(r.status.detail->code, MessageCode::CalTooFewScalarSamples);
            const QString want = QString("%1 %2 for 9 parameters: at least 18 needed")
                                     .arg(n)
                                     .arg(n == 1 ? "sample" : "samples");
            QCOMPARE(QString::fromStdString(renderEnglish(*r.status.detail)), want);
            QCOMPARE(messageText(*r.status.detail), want);
        }
        const Message paper = makeMessage(
            MessageCode::CalTooFewSamples,
            {MessageArg::count("n", 1), MessageArg::count("p", 24), MessageArg::count("min", 24)});
        QCOMPARE(QString::fromStdString(renderEnglish(paper)),
                 QString("1 complete sample for 24 parameters: at least 24 needed"));
        const char* more =
            "New data since the last calibration (%Ln more sample(s)): press "
            "Calibrate to include them.";
        QCOMPARE(QCoreApplication::translate("tensorcal::ui::CalibrationPanel", more, nullptr, 1),
                 QString("New data since the last calibration (1 more sample): press Calibrate "
                         "to include it."));
        QCOMPARE(QCoreApplication::translate("tensorcal::ui::CalibrationPanel", more, nullptr, 3),
                 QString("New data since the last calibration (3 more samples): press Calibrate "
                         "to include them."));
        ZhTranslation zh;
        QCOMPARE(QCoreApplication::translate("tensorcal::ui::CalibrationPanel", more, nullptr, 1),
                 QString::fromUtf8("自上次校正以来有新数据（多 1 个样本）：按“校正”将其纳入。"));
        QCOMPARE(messageText(paper),
                 QString::fromUtf8("完整样本 1 个，待估参数 24 个：至少需要 24 个样本"));
        QCOMPARE(
            messageText(makeMessage(MessageCode::GuideAllRecorded, {MessageArg::count("n", 1)})),
            QString::fromUtf8("1 步已全部记录，请打开“校正”页。"));
    }

  private:
    // The placeholder names of a template, sorted ("{n|sample|samples}" counts as "n").
    static QStringList placeholders(const QString& text) {
        QStringList out;
        for (int i = text.indexOf('{'); i >= 0; i = text.indexOf('{', i + 1)) {
            const int close = text.indexOf('}', i);
            if (close < 0) break;
            out << text.mid(i + 1, close - i - 1).section('|', 0, 0);
        }
        out.sort();
        return out;
    }

    std::vector<CalibrationResult> calibrations_;
    std::vector<Message> messages_;
};

QTEST_MAIN(TestMessageText)
#include "test_message_text.moc"
