// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrate/results_view.h"

#include <algorithm>

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListView>
#include <QPlainTextEdit>
#include <QSplitter>
#include <QStandardItemModel>
#include <QTabWidget>
#include <QVBoxLayout>

#include "calibrate/field_text.h"
#include "calibrate/results_text.h"
#include "calibrate/site_rows.h"
#include "text/retranslate.h"
#include "widgets/histogram_plot.h"

namespace tensorcal::ui {
namespace {
// The selector's entry for the total field error (scalar and full models), beside the kinds.
constexpr int kFieldEntry = 100;

// Offers only the quantities the result has: the invariants need a tensor, | |B| - F | a
// scalar or full fit. A hidden entry is also disabled, so the wheel skips it.
void offerAvailable(QComboBox* kind, bool tensor, bool field) {
    auto* model = qobject_cast<QStandardItemModel*>(kind->model());
    auto* view = qobject_cast<QListView*>(kind->view());
    int first = -1;
    for (int i = 0; i < kind->count(); ++i) {
        const bool on = kind->itemData(i).toInt() == kFieldEntry ? field : tensor;
        if (model) model->item(i)->setEnabled(on);
        if (view) view->setRowHidden(i, !on);
        if (on && first < 0) first = i;
    }
    const int current = kind->currentIndex();
    const bool current_on = current >= 0 && model && model->item(current)->isEnabled();
    if (!current_on && first >= 0) {
        const QSignalBlocker block(kind);
        kind->setCurrentIndex(first);
    }
}
}  // namespace

ResultsView::ResultsView(QWidget* parent) : QWidget(parent) {
    setObjectName("ResultsView");
    auto* layout = new QVBoxLayout(this);
    banner_ = new QLabel(this);
    banner_->setObjectName("verdictBanner");
    banner_->setWordWrap(true);
    banner_->setTextFormat(Qt::RichText);
    layout->addWidget(banner_);

    auto* split = new QSplitter(Qt::Horizontal, this);
    auto* plots = new QWidget(split);
    auto* plots_layout = new QVBoxLayout(plots);
    plots_layout->setContentsMargins(0, 0, 0, 0);
    auto* kind_row = new QHBoxLayout;
    kind_label_ = new QLabel(plots);
    kind_row->addWidget(kind_label_);
    kind_ = new QComboBox(plots);
    kind_->setObjectName("invariantKind");
    for (InvariantKind k : {InvariantKind::CT, InvariantKind::I1, InvariantKind::I2})
        kind_->addItem(QString(), int(k));
    kind_->addItem(QString(), kFieldEntry);
    kind_row->addWidget(kind_);
    kind_row->addStretch(1);
    plots_layout->addLayout(kind_row);
    invariant_plot_ = new InvariantPlot(plots);
    plots_layout->addWidget(invariant_plot_, 3);
    // The distribution, and C_T against temperature when the log has temperatures: one slot,
    // so the window needs no more height than before.
    lower_ = new QTabWidget(plots);
    lower_->setObjectName("resultsLowerTabs");
    histogram_ = new HistogramPlot(lower_);
    temperature_ = new TemperaturePlot(lower_);
    lower_->addTab(histogram_, QString());
    lower_->addTab(temperature_, QString());
    lower_->setTabEnabled(1, false);
    plots_layout->addWidget(lower_, 2);
    split->addWidget(plots);

    auto* side = new QWidget(split);
    auto* side_layout = new QVBoxLayout(side);
    side_layout->setContentsMargins(0, 0, 0, 0);
    stats_ = new QLabel(side);
    stats_->setObjectName("statsLabel");
    stats_->setTextFormat(Qt::RichText);
    stats_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    stats_->setWordWrap(true);
    side_layout->addWidget(stats_);
    warnings_ = new QLabel(side);
    warnings_->setObjectName("warningsLabel");
    warnings_->setWordWrap(true);
    warnings_->setTextFormat(Qt::RichText);
    side_layout->addWidget(warnings_);
    summary_title_ = new QLabel(side);
    side_layout->addWidget(summary_title_);
    summary_ = new QPlainTextEdit(side);
    summary_->setObjectName("solverSummary");
    summary_->setReadOnly(true);
    summary_->setLineWrapMode(QPlainTextEdit::WidgetWidth);
    side_layout->addWidget(summary_, 1);
    split->addWidget(side);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    layout->addWidget(split, 1);

    connect(kind_, &QComboBox::currentIndexChanged, this, &ResultsView::refresh);
    onLanguageChange(this, [this] { retranslateUi(); });
}

// The labels, then everything made from the result again (verdict, numbers, warnings and
// the solver summary are rendered from its data, in the new language).
void ResultsView::retranslateUi() {
    kind_label_->setText(tr("Invariant:"));
    kind_->setItemText(0, tr("C_T (tensor norm)"));
    kind_->setItemText(1, tr("|I1| (second invariant)"));
    kind_->setItemText(2, tr("|I2| (determinant)"));
    kind_->setItemText(3, tr("| |B| - F | (total field error, nT)"));
    kind_->setToolTip(
        tr("Which rotation invariant to plot. In a uniform field all are 0 for a "
           "perfectly calibrated array."));
    lower_->setTabText(0, tr("Distribution"));
    lower_->setTabText(1, tr("Against temperature"));
    lower_->setTabToolTip(1, tr("C_T of each sample against its temperature (logs with temp_C "
                                "or temp1_C..temp4_C)."));
    summary_title_->setText(tr("<b>Solver summary</b>"));
    refresh();
}

void ResultsView::setInvariant(InvariantKind kind) {
    kind_->setCurrentIndex(kind_->findData(int(kind)));
}

void ResultsView::setLogTerms(bool attitudes, bool temperatures) {
    log_attitudes_ = attitudes;
    log_temperatures_ = temperatures;
}

QString ResultsView::bannerText() const {
    return banner_->text();
}

void ResultsView::setResult(std::shared_ptr<const CalibrationResult> result) {
    result_ = std::move(result);
    refresh();
}

void ResultsView::refresh() {
    if (!result_) {
        banner_->setText(
            tr("<b>No calibration yet.</b> Acquire or open a log, then press "
               "Calibrate (Ctrl+K)."));
        banner_->setStyleSheet("QLabel { padding: 8px; background: #eef1f5; }");
        invariant_plot_->clearSeries();
        histogram_->setValues({}, {}, QStringLiteral("C_T (nT/m)"));
        temperature_->clearSeries();
        lower_->setCurrentIndex(0);
        lower_->setTabEnabled(1, false);
        stats_->clear();
        warnings_->clear();
        summary_->clear();
        summary_->setToolTip(QString());
        return;
    }
    const CalibrationResult& r = *result_;
    // Green only at the noise floor: above it amber, with the fix the log allows.
    QString text = QString("<b>%1</b><br>%2")
                       .arg(resultTitle(r).toHtmlEscaped(), verdictText(r).toHtmlEscaped());
    if (const QString advice = floorAdviceText(r, log_attitudes_, log_temperatures_);
        !advice.isEmpty())
        text += QStringLiteral("<br><b>%1</b>").arg(advice.toHtmlEscaped());
    banner_->setText(text);
    banner_->setStyleSheet(
        QString("QLabel { padding: 8px; color: white; background: %1; }").arg(resultColour(r)));

    offerAvailable(kind_, !r.before.empty(), hasFieldSeries(r));
    // The scalar model has no tensor: its plots and table are the total field error.
    const bool field_only = kind_->currentData().toInt() == kFieldEntry;
    const auto kind =
        field_only ? InvariantKind::CT : static_cast<InvariantKind>(kind_->currentData().toInt());
    const std::vector<double> before =
        field_only ? fieldErrorColumn(r, false) : invariantColumn(r.before, kind);
    const std::vector<double> after =
        field_only ? fieldErrorColumn(r, true) : invariantColumn(r.after, kind);
    const QString name = field_only ? fieldErrorName() : invariantName(kind);
    const QString unit = field_only ? fieldErrorUnit() : invariantUnit(kind);
    if (field_only)
        invariant_plot_->setValues(before, after, name, unit);
    else
        invariant_plot_->setSeries(r.before, r.after, kind);
    histogram_->setValues(before, after, QString("%1 (%2)").arg(name, unit));
    const bool temps = !r.sample_temp_C.empty() && r.sample_temp_C.size() == r.after.size();
    if (temps)
        temperature_->setSeries(r.sample_temp_C, r.before, r.after);
    else
        temperature_->clearSeries();
    if (!temps) lower_->setCurrentIndex(0);
    lower_->setTabEnabled(1, temps);

    const ResidualStats sb = field_only ? r.field_before : statsOf(before);
    const ResidualStats sa = field_only ? r.field_after : statsOf(after);
    const std::size_t shown = before.size();
    auto row = [](const QString& name, double b, double a) {
        // A narrow column must not break a number in two ("4." over "493"): Qt's rich text
        // ignores the nowrap attribute but honours the CSS property.
        return QString(
                   "<tr><td>%1</td><td align='right' style='white-space:nowrap'>%2</td>"
                   "<td align='right' style='white-space:nowrap'>%3</td></tr>")
            .arg(name, QString::number(b, 'g', 4), QString::number(a, 'g', 4));
    };
    QString html = QString(
                       "<b>%1</b> (%2), %3<table cellspacing='6'>"
                       "<tr><th></th><th>%4</th><th>%5</th></tr>")
                       .arg(name, unit)
                       .arg(tr("%Ln sample(s)", nullptr, int(shown)))
                       .arg(tr("before"), tr("after"));
    html += row(tr("max"), sb.max, sa.max) + row(tr("RMS"), sb.rms, sa.rms) +
            row(tr("median"), sb.p50, sa.p50) + row(tr("95th percentile"), sb.p95, sa.p95) +
            "</table>";
    if (sa.rms > 0.0 && sb.rms > 0.0)
        html += tr("RMS reduced by a factor of %1.").arg(QString::number(sb.rms / sa.rms, 'g', 3));
    if (!field_only && (r.field_before.max > 0.0 || r.field_after.max > 0.0))
        html += "<br>" + tr("Total field error | |B| - F |: before %1, after %2")
                             .arg(statsLine(r.field_before, "nT"), statsLine(r.field_after, "nT"));
    if (r.field) html += "<br>" + fieldUsedText(r).toHtmlEscaped();
    // The site terms: the site's own C_T beside the residual, and what the residual is of.
    const QStringList site = siteSummaryLines(r);
    if (!site.isEmpty()) {
        QStringList lines;
        for (const QString& line : site) lines << line.toHtmlEscaped();
        html += "<p>" + lines.join("<br>") + "</p>";
    }
    stats_->setText(html);

    const QStringList warnings = warningLines(r);
    if (warnings.isEmpty()) {
        warnings_->setText(tr("No warnings."));
    } else {
        QString w = "<b>" + tr("Warnings") + "</b><ul>";
        for (const QString& line : warnings) w += "<li>" + line.toHtmlEscaped() + "</li>";
        warnings_->setText(w + "</ul>");
    }
    summary_->setPlainText(solverSummaryLines(r).join('\n'));
    // The solver library's own words, for whoever wants them: a tooltip, never the summary.
    const QStringList details = solverDetailLines(r);
    summary_->setToolTip(details.isEmpty() ? QString()
                                           : tr("Stage details (solver's own text):") + '\n' +
                                                 details.join('\n'));
}

}  // namespace tensorcal::ui
