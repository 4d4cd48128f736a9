// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrate/param_table.h"

#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>
#include <functional>

#include "calibrate/param_rows.h"
#include "calibrate/results_text.h"
#include "calibrate/site_rows.h"
#include "text/retranslate.h"

namespace tensorcal::ui {
namespace {

QTableWidget* makeTable(QWidget* parent, const QStringList& headers, const QString& name) {
    auto* t = new QTableWidget(0, int(headers.size()), parent);
    t->setObjectName(name);
    t->setHorizontalHeaderLabels(headers);
    t->verticalHeader()->setVisible(false);
    t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    t->setSelectionBehavior(QAbstractItemView::SelectItems);
    t->setAlternatingRowColors(true);
    // Sensor and term fit their text; the three value columns share the rest equally.
    t->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    t->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    t->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    return t;
}

void fill(QTableWidget* table, const std::vector<ParamRow>& rows) {
    table->setRowCount(int(rows.size()));
    int last_sensor = -2;  // -1 is the site rows
    for (int i = 0; i < int(rows.size()); ++i) {
        const ParamRow& r = rows[std::size_t(i)];
        // The sensor name only on its first row keeps the blocks readable.
        auto* sensor = new QTableWidgetItem(r.sensor != last_sensor ? sensorName(r.sensor) : "");
        last_sensor = r.sensor;
        QFont bold = sensor->font();
        bold.setBold(true);
        sensor->setFont(bold);
        table->setItem(i, 0, sensor);
        table->setItem(i, 1, new QTableWidgetItem(r.term));
        for (int k = 0; k < 3; ++k) {
            auto* item = new QTableWidgetItem(r.cells[std::size_t(k)]);
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            table->setItem(i, 2 + k, item);
        }
    }
}
}  // namespace

ParamTable::ParamTable(QWidget* parent) : QWidget(parent) {
    setObjectName("ParamTable");
    auto* layout = new QVBoxLayout(this);
    note_ = new QLabel(tr("No calibration yet."), this);
    note_->setWordWrap(true);
    layout->addWidget(note_);
    // Headings wrap: unwrapped, they set the window's minimum width. Each is set again on a
    // language change.
    auto heading = [this](std::function<QString()> text) {
        auto* label = new QLabel(this);
        label->setWordWrap(true);
        if (text) onLanguageChange(label, [label, text] { label->setText(text()); });
        return label;
    };
    // The tables' headers likewise.
    auto headers = [](QTableWidget* table, std::function<QStringList()> labels) {
        onLanguageChange(table, [table, labels] { table->setHorizontalHeaderLabels(labels()); });
    };
    const auto sensor_term = [] {
        return QStringList{tr("Sensor"), tr("Term"), tr("x / column 1"), tr("y / column 2"),
                           tr("z / column 3")};
    };
    layout->addWidget(
        heading([] { return tr("<b>Correction B = P B_m + Q</b> (value ± standard deviation)"); }));
    correction_ = makeTable(
        this,
        {tr("Sensor"), tr("Term"), tr("x / column 1"), tr("y / column 2"), tr("z / column 3")},
        "correctionTable");
    headers(correction_, sensor_term);
    layout->addWidget(correction_, 1);
    layout->addWidget(heading([] {
        return tr(
            "<b>Physical errors</b> (from P = (T L A)<sup>-1</sup>, "
            "Q = -P B<sub>0</sub>; ± first-order sd, entries taken as independent)");
    }));
    physical_ =
        makeTable(this, {tr("Sensor"), tr("Quantity"), tr("1"), tr("2"), tr("3")}, "physicalTable");
    headers(physical_, [] {
        return QStringList{tr("Sensor"), tr("Quantity"), tr("1"), tr("2"), tr("3")};
    });
    layout->addWidget(physical_, 1);
    site_heading_ = heading([] {
        return tr(
            "<b>Site terms</b>: the site gradient G_lab in the lab frame and the temperature "
            "coefficients about T_ref (value ± standard deviation)");
    });
    layout->addWidget(site_heading_);
    site_note_ = heading({});
    site_note_->setObjectName("siteNote");
    layout->addWidget(site_note_);
    site_ = makeTable(
        this,
        {tr("Sensor"), tr("Term"), tr("x / column 1"), tr("y / column 2"), tr("z / column 3")},
        "siteTable");
    headers(site_, sensor_term);
    layout->addWidget(site_, 1);
    for (QWidget* w : {static_cast<QWidget*>(site_heading_), static_cast<QWidget*>(site_note_),
                       static_cast<QWidget*>(site_)})
        w->setVisible(false);
}

void ParamTable::setResult(const CalibrationResult* result) {
    if (!result || result->status.code == StatusCode::Cancelled ||
        result->status.code == StatusCode::BadInput) {
        correction_->setRowCount(0);
        physical_->setRowCount(0);
        site_->setRowCount(0);
        for (QWidget* w : {static_cast<QWidget*>(site_heading_), static_cast<QWidget*>(site_note_),
                           static_cast<QWidget*>(site_)})
            w->setVisible(false);
        note_->setText(result ? tr("No parameters: %1").arg(outcomeTitle(outcomeOf(*result)))
                              : tr("No calibration yet."));
        return;
    }
    fill(correction_, correctionRows(*result));
    fill(physical_, physicalRows(*result));
    std::vector<ParamRow> site = siteGradientRows(*result);
    for (ParamRow& row : temperatureRows(*result)) site.push_back(std::move(row));
    fill(site_, site);
    site_note_->setText(siteSummaryLines(*result).join(' ').toHtmlEscaped());
    const bool has_site = hasSiteTerms(*result);
    for (QWidget* w : {static_cast<QWidget*>(site_heading_), static_cast<QWidget*>(site_note_),
                       static_cast<QWidget*>(site_)})
        w->setVisible(has_site);
    QStringList refs;
    const std::vector<int> est = estimatedSensors(*result);
    for (int s = 0; s < int(result->correction.sensors.size()); ++s)
        if (std::find(est.begin(), est.end(), s) == est.end()) refs << QString::number(s + 1);
    QString note = outcomeOf(*result) == Outcome::Success
                       ? tr("Estimated parameters.")
                       : tr("<span style='color:#b3261e'><b>%1.</b> The values below are what "
                            "the solver reached, not a calibration.</span>")
                             .arg(outcomeTitle(outcomeOf(*result)));
    if (!refs.isEmpty()) note += ' ' + tr("Reference sensors (identity): %1.").arg(refs.join(", "));
    // Which fit produced these numbers: a per-sample and an entries fit differ in the sds.
    note += "<br>" + fitDescription(*result).toHtmlEscaped() + '.';
    note_->setText(note);
}

}  // namespace tensorcal::ui
