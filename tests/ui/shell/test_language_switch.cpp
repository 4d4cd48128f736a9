// SPDX-License-Identifier: GPL-3.0-or-later
// Live language switching with real widgets: View > Language > 中文 re-renders the menus, the
// tabs, the buttons, a banner made from core's Messages (a recovered journal) and the solver
// summary at once, and English comes back word for word; the choice is remembered. The
// panels made of results follow too: Prepare data, Compare pipelines (its rows and status),
// the positioning legend, numbers and message, the Site box of the settings and the site rows
// of the results. Screenshots at 1024x700 go to $TENSORCAL_LAYOUT_DIR (default
// /tmp/tensorcal-layout).
#include <qwt_plot.h>
#include <qwt_text.h>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSettings>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "acquire/acq_banner.h"
#include "acquire/acquisition_panel.h"
#include "acquire/guide_panel.h"
#include "calibrate/calib_apply_view.h"
#include "calibrate/calib_settings.h"
#include "calibrate/calibration_panel.h"
#include "calibrate/compare_view.h"
#include "calibrate/param_table.h"
#include "calibrate/results_plots.h"
#include "calibrate/results_view.h"
#include "calibrate/site_settings.h"
#include "positioning/positioning_panel.h"
#include "positioning/positioning_view.h"
#include "prepare/prepare_panel.h"
#include "session/session_store.h"
#include "shell/main_window.h"
#include "tensorcal/journal.h"
#include "tensorcal/simulation.h"
#include "tensorcal/site_model.h"
#include "text/retranslate.h"
#include "ui/calib_test_support.h"
#include "ui/chinese_text.h"
#include "widgets/live_plot.h"

using namespace tensorcal;
using namespace tensorcal::ui;

namespace {

QString shotDir() {
    return qEnvironmentVariable("TENSORCAL_LAYOUT_DIR", "/tmp/tensorcal-layout");
}

// What an operator reads, collected from the window.
struct Texts {
    QString file_menu, view_menu, tab_calibrate, calibrate_button, start_button, banner, summary,
        stage, c_t_axis, guide_mode, language_menu, locate_button, apply_title;
    bool operator==(const Texts&) const = default;
};

QMenu* languageMenu(MainWindow& w) {
    return w.findChild<QMenu*>("languageMenu");
}

Texts read(MainWindow& w) {
    Texts t;
    t.file_menu = w.fileMenu()->title();
    t.view_menu = w.viewMenu()->title();
    t.tab_calibrate = w.tabs()->tabText(1);
    t.calibrate_button = w.calibration()->calibrateButton()->text();
    t.start_button = w.acquisition()->findChild<QPushButton*>("sourceStart")->text();
    t.banner = w.acquisition()->bannerText();
    t.summary = w.calibration()->results()->summary()->toPlainText();
    t.stage = w.calibration()->stageLabel()->text();
    t.c_t_axis = w.acquisition()->livePlot()->plot(2)->axisTitle(QwtPlot::yLeft).text();
    t.guide_mode = w.acquisition()->guide()->findChild<QComboBox*>("guideMode")->currentText();
    t.language_menu = languageMenu(w)->title();
    // The positioning buttons are the panel's only ones; Locate is the second.
    const auto buttons = w.positioning()->findChildren<QPushButton*>();
    t.locate_button = buttons.size() >= 2 ? buttons.at(1)->text() : QString();
    t.apply_title = w.calibration()->applyView()->findChild<InvariantPlot*>()->title().text();
    return t;
}

// The words of the panels made from results, by name.
std::vector<std::pair<QString, QString>> panelTexts(MainWindow& w) {
    std::vector<std::pair<QString, QString>> t;
    auto add = [&t](const char* name, const QString& text) { t.emplace_back(name, text); };
    PreparePanel* prep = w.calibration()->preparePanel();
    add("Prepare drag mode", prep->findChild<QComboBox*>("dragMode")->currentText());
    add("Prepare moving box", prep->excludeMovingBox()->text());
    add("Prepare summary", prep->summaryLabel()->text());
    add("Prepare outliers", prep->outlierLabel()->text());
    add("Prepare table header", prep->table()->horizontalHeaderItem(3)->text());
    add("Prepare axis", prep->plot()->axisTitle(QwtPlot::xBottom).text());
    CompareView* cmp = w.calibration()->compare();
    add("Compare run button", cmp->findChild<QPushButton*>("runComparison")->text());
    add("Compare status", cmp->findChild<QLabel*>("compareStatus")->text());
    add("Compare header", cmp->table()->horizontalHeaderItem(0)->text());
    for (int r = 0; r < cmp->table()->rowCount(); ++r) {
        add("Compare case", cmp->table()->item(r, 0)->text());
        add("Compare outcome", cmp->table()->item(r, 2)->text());
    }
    for (QAction* a : w.toolsMenu()->actions())  // the panels' own menu entries
        if (!a->isSeparator()) add("Tools menu", a->text());
    PositioningPanel* pos = w.positioning();
    for (const auto& [label, colour] : pos->view()->legend()) add("positioning legend", label);
    add("positioning message", pos->messageLabel()->text());
    add("positioning number", pos->numbers()->item(0, 0)->text());
    auto* site = w.calibration()->settings()->findChild<SiteSettingsBox*>();
    add("Site box title", site->title());
    add("Site gradient box", site->siteGradient()->text());
    add("Site temperature item", site->temperature()->itemText(1));
    ParamTable* params = w.calibration()->parameters();
    for (int r = 0; r < std::min(3, params->siteTable()->rowCount()); ++r)  // G_lab rows x, y, z
        add("site row", params->siteTable()->item(r, 1)->text());
    add("site note", params->siteNote()->text());
    return t;
}

// The menu's own action, as the operator picks it.
void choose(MainWindow& w, const QString& code) {
    QAction* a = w.findChild<QAction*>("language_" + code);
    QVERIFY(a);
    a->trigger();
    QCoreApplication::processEvents();  // the LanguageChange events
}

}  // namespace

class TestLanguageSwitch : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        useTestSettings("test_language_switch");
        QVERIFY(setLanguage("en"));
    }

    void switchesAtOnceAndBack() {
        // A journal left by a crash: its recovery banner is rendered from core's Messages.
        QTemporaryDir dir;
        const Dataset sim = simulate(paperScenario()).log;
        {
            JournalWriter j;
            QVERIFY(
                j.open(dir.filePath("session-20260101-120000-000.journal.csv").toStdString(), sim)
                    .ok());
            j.append(sim.samples);
            QVERIFY(j.close().ok());
        }
        MainWindow window;
        window.acquisition()->setJournalDirectory(dir.path());
        window.resize(1024, 700);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.acquisition()->checkForRecovery();
        window.acquisition()->banner()->button(0)->click();  // Recover
        QVERIFY2(window.acquisition()->bannerText().startsWith("Recovered 360 samples from "),
                 qPrintable(window.acquisition()->bannerText()));
        QCOMPARE(window.session()->size(), std::size_t(360));

        // A calibration, for the solver summary and the stage line.
        QVERIFY(window.calibration()->startCalibration());
        QTRY_VERIFY_WITH_TIMEOUT(!window.calibration()->isRunning(), 60000);
        QVERIFY2(window.calibration()->stageLabel()->text().startsWith("Finished in "),
                 qPrintable(window.calibration()->stageLabel()->text()));

        const Texts en = read(window);
        QCOMPARE(en.file_menu, QString("&File"));
        QCOMPARE(en.calibrate_button, QString("Calibrate"));
        QCOMPARE(en.tab_calibrate, QString("2  Calibrate"));
        QVERIFY2(en.summary.contains("wall time: "), qPrintable(en.summary));
        QVERIFY2(en.c_t_axis.startsWith("C_T (nT/m), raw"), qPrintable(en.c_t_axis));
        QCOMPARE(en.locate_button, QString("Locate in session data"));
        QCOMPARE(en.apply_title, QString("C_T of the stream: raw and corrected"));
        window.tabs()->setCurrentIndex(0);
        QDir().mkpath(shotDir());
        QVERIFY(window.grab().save(shotDir() + "/language-en-1024x700.png"));

        choose(window, "zh_CN");
        QCOMPARE(currentLanguage(), QString("zh_CN"));
        QCOMPARE(QSettings().value("ui/language").toString(), QString("zh_CN"));
        const Texts zh = read(window);
        // Each text changed, and into Chinese (no English sentence left in it).
        for (const auto& [name, before, after] :
             {std::tuple{"File menu", en.file_menu, zh.file_menu},
              std::tuple{"View menu", en.view_menu, zh.view_menu},
              std::tuple{"Calibrate tab", en.tab_calibrate, zh.tab_calibrate},
              std::tuple{"Calibrate button", en.calibrate_button, zh.calibrate_button},
              std::tuple{"Start button", en.start_button, zh.start_button},
              std::tuple{"recovery banner", en.banner, zh.banner},
              std::tuple{"solver summary", en.summary, zh.summary},
              std::tuple{"stage line", en.stage, zh.stage},
              std::tuple{"C_T axis", en.c_t_axis, zh.c_t_axis},
              std::tuple{"guide mode", en.guide_mode, zh.guide_mode},
              std::tuple{"Language menu", en.language_menu, zh.language_menu},
              std::tuple{"Locate button", en.locate_button, zh.locate_button},
              std::tuple{"Apply plot title", en.apply_title, zh.apply_title}}) {
            QVERIFY2(before != after,
                     qPrintable(QString("%1 did not change: %2").arg(name, after)));
            QVERIFY2(hasChinese(after) && !hasEnglishSentence(after),
                     qPrintable(QString("%1 is not Chinese: %2").arg(name, after)));
        }
        // The banner is the same Message in other words: its numbers and file stay.
        QVERIFY2(zh.banner.contains("360") && zh.banner.contains("session-20260101"),
                 qPrintable(zh.banner));
        QVERIFY(window.grab().save(shotDir() + "/language-zh_CN-1024x700.png"));

        choose(window, "en");
        QCOMPARE(QSettings().value("ui/language").toString(), QString("en"));
        const Texts back = read(window);
        QCOMPARE(back.file_menu, en.file_menu);
        QCOMPARE(back.calibrate_button, en.calibrate_button);
        QCOMPARE(back.banner, en.banner);
        QCOMPARE(back.summary, en.summary);
        QCOMPARE(back.stage, en.stage);
        QCOMPARE(back.c_t_axis, en.c_t_axis);
        QVERIFY(back == en);
    }

    // The panels made of results: each word changes into Chinese and comes back.
    void panelsFollowTheSwitch() {
        MainWindow window;
        window.resize(1024, 700);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.session()->replace(simulate(paperScenario()).log, "simulation");
        // A quick comparison: a small Dragonfly search keeps the four cases to seconds.
        CalibrationOptions quick = window.calibration()->settings()->options();
        quick.da.population = 10;
        quick.da.iterations = 20;
        window.calibration()->settings()->setOptions(quick);
        QVERIFY(window.calibration()->startCalibration());
        QTRY_VERIFY_WITH_TIMEOUT(!window.calibration()->isRunning(), 60000);
        // The site rows: the result as if fitted with a site gradient and temperature terms.
        CalibrationResult site = *window.session()->calibration();
        site.site_gradient =
            SiteGradient{Eigen::Matrix3d::Identity() * 10.0, Eigen::Matrix3d::Constant(0.1), 17.3};
        TemperatureTerms t;
        t.ref_C = 25.0;
        t.span_C = 1.0;
        t.identifiable = false;
        t.estimated.assign(4, false);
        t.Q_temp_nT_per_C.assign(4, Eigen::Vector3d::Zero());
        t.Q_temp_sd_nT_per_C.assign(4, Eigen::Vector3d::Zero());
        site.temperature = t;
        window.session()->setCalibration(std::make_shared<const CalibrationResult>(site));
        QCoreApplication::processEvents();
        QVERIFY(window.calibration()->parameters()->siteTable()->rowCount() >= 3);

        CompareView* compare = window.calibration()->compare();
        QSignalSpy compared(compare, &CompareView::allFinished);
        QVERIFY(compare->start());
        QTRY_VERIFY_WITH_TIMEOUT(compared.count() == 1, 120000);
        QCOMPARE(compare->table()->rowCount(), 4);
        QVERIFY(window.positioning()->simulateTable2());
        QTRY_VERIFY_WITH_TIMEOUT(!window.positioning()->isRunning(), 30000);
        QTRY_VERIFY(window.positioning()->lastSummary().has_value());

        const auto en = panelTexts(window);
        // English first, in the operator's words: no developer names, the case says what runs.
        QCOMPARE(compare->table()->item(0, 0)->text(),
                 QString("Paper, Table 1 settings:\nDA-LM on per-sample C_T"));
        QCOMPARE(compare->table()->item(3, 0)->text(),
                 QString("Recommended (most robust for the data)"));
        for (const auto& [name, text] : en)
            QVERIFY2(!text.contains("(ours)") && !text.contains("the paper)"),
                     qPrintable(name + ": " + text));
        window.tabs()->setCurrentIndex(1);
        window.calibration()->resultTabs()->setCurrentWidget(compare);
        QCoreApplication::processEvents();
        QVERIFY(window.grab().save(shotDir() + "/language-compare-en-1024x700.png"));

        choose(window, "zh_CN");
        const auto zh = panelTexts(window);
        QCOMPARE(zh.size(), en.size());
        for (std::size_t k = 0; k < en.size(); ++k) {
            const auto& [name, before] = en[k];
            const QString& after = zh[k].second;
            QVERIFY2(before != after,
                     qPrintable(QString("%1 did not change: %2").arg(name, after)));
            QVERIFY2(hasChinese(after) && !hasEnglishSentence(after),
                     qPrintable(QString("%1 is not Chinese: %2").arg(name, after)));
        }
        QVERIFY(window.grab().save(shotDir() + "/language-compare-zh_CN-1024x700.png"));
        // In Chinese too the table fits across at 1024 px (its outcome cut at the colon).
        QVERIFY2(
            compare->table()->horizontalHeader()->length() <= compare->table()->viewport()->width(),
            qPrintable(QString("%1 px in %2")
                           .arg(compare->table()->horizontalHeader()->length())
                           .arg(compare->table()->viewport()->width())));
        for (int r = 0; r < compare->table()->rowCount(); ++r)
            QVERIFY2(!compare->table()->item(r, 2)->text().contains(QChar(0xff1a)),
                     qPrintable(compare->table()->item(r, 2)->text()));

        choose(window, "en");
        const auto back = panelTexts(window);
        for (std::size_t k = 0; k < en.size(); ++k) QCOMPARE(back[k].second, en[k].second);

        // The demo, started in English: Calibrate's data label names it in each language
        // chosen after (the session's source, which files record, keeps the English name).
        QTemporaryDir journal;
        window.acquisition()->setJournalDirectory(journal.path());
        window.acquisition()->setReplaceGuard([](const QString&) { return true; });
        window.acquisition()->startDemo();
        auto* data = window.calibration()->findChild<QLabel*>("dataLabel");
        QVERIFY(data);
        const QString demo_en = "from Demo: simulated array, paper Table 1 errors";
        QTRY_VERIFY2(data->text().contains(demo_en), qPrintable(data->text()));
        choose(window, "zh_CN");
        QTRY_VERIFY2(data->text().contains(QString::fromUtf8("演示：模拟阵列，论文表 1 误差")),
                     qPrintable(data->text()));
        QVERIFY2(!data->text().contains("Demo") && !data->text().contains("from"),
                 qPrintable(data->text()));
        QVERIFY(window.session()->source().startsWith("Demo: simulated array"));
        choose(window, "en");
        QTRY_VERIFY2(data->text().contains(demo_en), qPrintable(data->text()));
        window.acquisition()->stopSource();
    }
};

QTEST_MAIN(TestLanguageSwitch)
#include "test_language_switch.moc"
