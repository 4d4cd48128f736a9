// SPDX-License-Identifier: GPL-3.0-or-later
// The Positioning tab's results table in the interface language: core's summary rows from a
// real positioning on the simulated Table 2 case, labelled by id. In English the table is
// exactly core's text; under zh_CN every row label is Chinese and the values keep core's
// numbers; a row of unknown id or wording keeps core's label.
#include <QComboBox>
#include <QTableWidget>
#include <QtTest>
#include <set>

#include "positioning/positioning_panel.h"
#include "positioning/positioning_text.h"
#include "session/session_store.h"
#include "tensorcal/positioning.h"
#include "text/message_text.h"
#include "ui/chinese_text.h"

using namespace tensorcal;
using namespace tensorcal::ui;

namespace {

// Runs the panel's Table 2 simulation (a calibration applied: before / after rows, truth
// known); `fit_background` picks the method suffix core adds.
bool runPanel(PositioningPanel& panel, bool fit_background) {
    panel.backgroundBox()->setCurrentIndex(fit_background ? 1 : 0);
    if (!panel.simulateTable2(5, 0.05, 1)) return false;
    return QTest::qWaitFor([&] { return !panel.isRunning() && panel.lastSummary(); }, 60000);
}

// The same input without a calibration (the "Uncorrected" rows) and one that fails (a status
// row: no target samples, the closed form without a background), straight from core.
std::vector<PositioningSummary> coreSummaries(const PositioningPanel& panel) {
    LocateOptions raw = panel.lastOptions();
    raw.correction = {};
    LocateInput empty = panel.lastInput();
    empty.target_nT.clear();
    LocateInput no_background = panel.lastInput();  // the closed form then has no anomaly
    no_background.background_nT.clear();
    LocateOptions euler = panel.lastOptions();
    euler.method = LocateMethod::Euler;
    return {summarizePositioning(panel.lastInput(), raw, paperTable2Target()),
            summarizePositioning(empty, panel.lastOptions(), paperTable2Target()),
            summarizePositioning(no_background, euler, paperTable2Target())};
}

}  // namespace

class TestPositioningText : public QObject {
    Q_OBJECT
  private slots:
    void englishIsCore() {
        SessionStore store;
        PositioningPanel panel(&store);
        for (bool fit : {false, true}) {
            QVERIFY(runPanel(panel, fit));
            const PositioningSummary& s = *panel.lastSummary();
            QVERIFY(s.has_correction && s.truth && s.corrected.status.ok());
            const auto rows = summaryRows(s);
            QCOMPARE(panel.numbers()->rowCount(), int(rows.size()));
            for (int k = 0; k < int(rows.size()); ++k) {
                QCOMPARE(panel.numbers()->item(k, 0)->text().toStdString(), rows[k].label);
                QCOMPARE(panel.numbers()->item(k, 1)->text().toStdString(), rows[k].value);
            }
        }
        for (const PositioningSummary& s : coreSummaries(panel))
            for (const SummaryRow& row : summaryRows(s)) {
                QCOMPARE(positioningRowLabel(row).toStdString(), row.label);
                QCOMPARE(positioningRowValue(row, s).toStdString(), row.value);
            }
        panel.shutdown();
    }

    void chineseLabelsEveryRow() {
        ZhTranslation zh;
        SessionStore store;
        PositioningPanel panel(&store);
        int rows_seen = 0;
        for (bool fit : {false, true}) {
            QVERIFY(runPanel(panel, fit));
            const auto rows = summaryRows(*panel.lastSummary());
            QCOMPARE(panel.numbers()->rowCount(), int(rows.size()));
            for (int k = 0; k < int(rows.size()); ++k) {
                CHECK_CHINESE(panel.numbers()->item(k, 0)->text());
                const QString value = panel.numbers()->item(k, 1)->text();
                if (rows[k].id == "method")
                    CHECK_CHINESE(value);
                else  // numbers stay core's
                    QCOMPARE(value.toStdString(), rows[k].value);
                ++rows_seen;
            }
        }
        QVERIFY(rows_seen > 20);
        // For a look at what else of core's English the tab still shows.
        panel.resize(1200, 560);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QVERIFY(panel.grab().toImage().save("/tmp/positioning_panel_zh_CN.png"));
        const std::vector<PositioningSummary> failing = coreSummaries(panel);
        QVERIFY(!failing[1].corrected.status.ok() && !failing[2].corrected.status.ok());
        std::set<std::string> ids;
        for (const PositioningSummary& s : failing)
            for (const SummaryRow& row : summaryRows(s)) {
                CHECK_CHINESE(positioningRowLabel(row));
                if (row.id.ends_with(".status")) CHECK_CHINESE(positioningRowValue(row, s));
                ids.insert(row.id);
            }
        QVERIFY(ids.count("uncorrected.position") && ids.count("after.status"));
        panel.shutdown();
    }

    // Why a log gives no positioning input (shown on the tab's message line), from core.
    void inputMessagesInChinese() {
        Dataset no_target = simulatePaperTable2(2).log;
        for (std::string& name : no_target.segment_names)
            if (name == "target") name = "other";
        Dataset empty = simulatePaperTable2(2).log;
        empty.samples.clear();
        for (const Dataset* log : {&no_target, &empty}) {
            LocateInput in;
            const Status st = makeLocateInput(*log, nullptr, &in);
            QVERIFY(!st.ok());
            QVERIFY(st.detail);
            QCOMPARE(statusText(st).toStdString(), st.message);  // English: core's
            ZhTranslation zh;
            CHECK_CHINESE(statusText(st));
        }
    }

    // An id the GUI does not know shows core's label; a known id is translated by its id.
    void unknownRowsKeepCoreLabel() {
        ZhTranslation zh;
        QCOMPARE(positioningRowLabel({"after.new_quantity", "After correction: new", "1"}),
                 QString("After correction: new"));
        QCOMPARE(positioningRowLabel({"no_such_row", "Something new (m)", "1"}),
                 QString("Something new (m)"));
        CHECK_CHINESE(positioningRowLabel({"true_position", "True position (m)", "1"}));
    }
};

QTEST_MAIN(TestPositioningText)
#include "test_positioning_text.moc"
