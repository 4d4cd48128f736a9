// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrate/compare_view.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QSplitter>
#include <QStyle>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

#include "calibrate/calib_runner.h"
#include "calibrate/param_rows.h"
#include "calibrate/results_plots.h"
#include "calibrate/results_text.h"
#include "text/retranslate.h"

namespace tensorcal::ui {
namespace {
// Seven columns, the numbers two to a cell: eleven side by side need ~1100 px, and at
// 1024x700 the table has ~520 (its case names wrap in what the others leave).
enum Column { kCase, kPipeline, kOutcome, kCt, kSd, kTime, kSite, kColumns };

bool hasSiteTerms(const SiteFitOptions& s) {
    return s.site_gradient || s.temperature != TemperatureModel::None;
}

// "gradient (attitudes: columns), temperature: offset", or "none"; in a cell, one to a line.
QString siteTermsText(const SiteFitOptions& s, AttitudeSource used, bool cell = false) {
    QStringList parts;
    if (s.site_gradient)
        parts << QObject::tr("gradient (attitudes: %1)").arg(QString::fromLatin1(toString(used)));
    if (s.temperature != TemperatureModel::None)
        parts << QObject::tr("temperature: %1").arg(QString::fromLatin1(toString(s.temperature)));
    return parts.isEmpty() ? QObject::tr("none") : parts.join(cell ? ",\n" : ", ");
}

QColor caseColour(std::size_t i) {
    static const QColor colours[] = {QColor(20, 140, 90), QColor(220, 120, 20), QColor(30, 90, 200),
                                     QColor(120, 60, 170), QColor(110, 110, 110)};
    return colours[i % 5];
}

QString num(double v) {
    return QString::number(v, 'g', 4);
}
}  // namespace

std::vector<CompareCase> defaultCompareCases(const CalibrationOptions& base,
                                             const SiteFitOptions& site) {
    std::vector<CompareCase> cases;
    // The paper as written: DA-LM with eq. 8 on C_T, one residual per sample.
    CalibrationOptions paper = base;
    paper.pipeline = Pipeline::DALM;
    paper.objective = Objective::CT;
    paper.ct_residual = CtResidual::PerSample;
    cases.push_back(
        {[] { return CompareView::tr("Paper, Table 1 settings: DA-LM on per-sample C_T"); },
         paper,
         {},
         {}});
    // The paper's other invariant, named by its objective.
    CalibrationOptions i1 = paper;
    i1.objective = Objective::I1;
    cases.push_back({[] { return CompareView::tr("DA-LM on I1 (second invariant)"); }, i1, {}, {}});
    // Same search and cost, the entries residual: what that form buys in time alone.
    CalibrationOptions entries = paper;
    entries.ct_residual = CtResidual::Entries;
    cases.push_back(
        {[] { return CompareView::tr("DA-LM on C_T tensor entries (same cost, faster)"); },
         entries,
         {},
         {}});
    CalibrationOptions def = base;
    def.pipeline = Pipeline::Default;
    def.objective.reset();
    def.ct_residual = CtResidual::Entries;
    cases.push_back(
        {[] { return CompareView::tr("Recommended (most robust for the data)"); }, def, {}, {}});
    if (!hasSiteTerms(site)) return cases;
    // The site terms live on the tensor components: the invariant cases cannot carry them.
    for (std::size_t i = 0; i + 1 < cases.size(); ++i)
        cases[i].site_note = [] {
            return CompareView::tr(
                "The invariant objectives cannot carry the site terms "
                "(a constant gradient has a constant C_T): this case "
                "runs without them.");
        };
    CompareCase plain = cases.back();
    plain.name = [] { return CompareView::tr("Recommended, without the site terms"); };
    plain.site_note = [] {
        return CompareView::tr(
            "The recommended pipeline without Calibrate's site terms, for "
            "what they buy.");
    };
    cases.back().name = [] {
        return CompareView::tr("Recommended, with the site terms (as Calibrate)");
    };
    cases.back().site = site;
    cases.push_back(plain);
    return cases;
}

namespace {
// NaN when an estimated entry's sd is not determined.
double largestSd(const CalibrationResult& r, bool offsets) {
    double out = 0.0;
    for (int s : estimatedSensors(r)) {
        if (s >= int(r.correction_sd.sensors.size())) continue;
        const SensorCorrection& sd = r.correction_sd.sensors[std::size_t(s)];
        if (offsets ? sd.Q_nT.hasNaN() : sd.P.hasNaN()) return std::nan("");
        out = std::max(out, offsets ? sd.Q_nT.cwiseAbs().maxCoeff() : sd.P.cwiseAbs().maxCoeff());
    }
    return out;
}
}  // namespace

CompareView::CompareView(QWidget* parent) : QWidget(parent) {
    setObjectName("CompareView");
    auto* layout = new QVBoxLayout(this);
    auto* row = new QHBoxLayout;
    run_ = new QPushButton(this);
    run_->setObjectName("runComparison");
    cancel_ = new QPushButton(this);
    cancel_->setEnabled(false);
    status_ = new QLabel(this);
    status_->setObjectName("compareStatus");
    status_->setWordWrap(true);
    status_text_ = [] { return tr("Compare what each pipeline buys on the current data."); };
    row->addWidget(run_);
    row->addWidget(cancel_);
    row->addWidget(status_, 1);
    layout->addLayout(row);

    auto* split = split_ = new QSplitter(Qt::Vertical, this);
    table_ = new QTableWidget(0, kColumns, split);
    table_->setObjectName("compareTable");
    table_->verticalHeader()->setVisible(false);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    // Every column but the case as wide as its longest word (fitColumns), the words wrapped;
    // the case takes the rest and wraps in it.
    QHeaderView* header = table_->horizontalHeader();
    header->setSectionResizeMode(QHeaderView::Interactive);
    header->setSectionResizeMode(kCase, QHeaderView::Stretch);
    header->setStretchLastSection(false);
    header->setMinimumSectionSize(40);
    table_->setWordWrap(true);
    table_->setTextElideMode(Qt::ElideNone);
    table_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    table_->setVerticalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    split->addWidget(table_);
    plot_ = new OverlayPlot(split);
    split->addWidget(plot_);
    // The rows wrap to three or four lines: the table gets as much height as the plot.
    split->setStretchFactor(0, 1);
    split->setStretchFactor(1, 1);
    layout->addWidget(split, 1);

    runner_ = new CalibRunner(this);
    connect(runner_, &CalibRunner::finished, this, &CompareView::onFinished);
    connect(run_, &QPushButton::clicked, this, [this] { start(); });
    connect(cancel_, &QPushButton::clicked, this, &CompareView::cancel);
    onLanguageChange(this, [this] { retranslateUi(); });
}

// The fixed words, then the status, the rows and the curves from what they were made of.
void CompareView::retranslateUi() {
    run_->setText(tr("Run comparison"));
    run_->setToolTip(
        tr("Calibrate the same data four ways, one after another: the paper's Table 1 "
           "settings (DA-LM on per-sample C_T), DA-LM on I1, DA-LM on the C_T tensor entries, "
           "and the recommended pipeline. The Dragonfly and LM settings are the Calibrate "
           "tab's."));
    cancel_->setText(tr("Cancel"));
    // Short headers; what each column holds, its tooltip says.
    table_->setHorizontalHeaderLabels({tr("Case"), tr("Pipeline"), tr("Outcome"),
                                       tr("C_T max,\nRMS (nT/m)"), tr("Largest sd\nP, Q (nT)"),
                                       tr("Time"), tr("Site")});
    table_->horizontalHeaderItem(kCase)->setToolTip(
        tr("What the case runs; the cost it reached is in each row's tooltip."));
    table_->horizontalHeaderItem(kPipeline)->setToolTip(
        tr("The pipeline used, over the objective and the C_T residual (per sample, or the "
           "tensor's entries)."));
    table_->horizontalHeaderItem(kOutcome)->setToolTip(
        tr("Whether the fit is a calibration: a red row is not, whatever its numbers."));
    table_->horizontalHeaderItem(kCt)->setToolTip(
        tr("C_T after the case's calibration, nT/m: the largest over the samples, and the RMS."));
    table_->horizontalHeaderItem(kSd)->setToolTip(
        tr("Largest standard deviation of an estimated P entry (dimensionless), and of an "
           "offset Q (nT)."));
    table_->horizontalHeaderItem(kTime)->setToolTip(tr("Wall time of the case, in ms."));
    table_->horizontalHeaderItem(kSite)->setToolTip(
        tr("The site gradient and temperature terms the case ran with. The cases take "
           "Calibrate's site settings where their objective can carry them."));
    status_->setText(status_text_ ? status_text_() : QString());
    redraw();
}

void CompareView::redraw() {
    table_->setRowCount(0);
    plot_->clearCurves();
    if (cases_.empty()) return;
    const CalibrationData& base = data_.base;
    const ArrayCorrection identity = ArrayCorrection::identity(base.geometry.sensorCount());
    plot_->addCurve(tr("before"),
                    invariantColumn(invariantSeries(base.geometry, identity, base.measured_nT),
                                    InvariantKind::CT),
                    beforeColour());
    // Cases on the same minimum coincide: later ones dashed and dotted so each shows.
    static const Qt::PenStyle styles[] = {Qt::SolidLine, Qt::SolidLine, Qt::DashLine, Qt::DotLine,
                                          Qt::DashDotLine};
    for (std::size_t k = 0; k < results_.size(); ++k) {
        const std::size_t c = result_cases_[k];
        addRow(cases_[c], *results_[k]);
        plot_->addCurve(cases_[c].name(), invariantColumn(results_[k]->after, InvariantKind::CT),
                        caseColour(c), styles[c % 5]);
    }
    fitColumns();
    fitSplit();
}

void CompareView::fitColumns() {
    const QFontMetrics fm(table_->font());
    const int pad =
        2 * table_->style()->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, table_) + 8;
    const int cap = std::max(table_->viewport()->width() / 6, 10 * fm.averageCharWidth());
    std::vector<int> lines(kColumns, 0), words(kColumns, 0);
    int sum_lines = 0, sum_words = 0;
    for (int c = 0; c < kColumns; ++c) {
        if (c == kCase) continue;
        lines[c] = words[c] = table_->horizontalHeader()->sectionSizeHint(c);
        for (int r = 0; r < table_->rowCount(); ++r) {
            const QTableWidgetItem* item = table_->item(r, c);
            if (!item) continue;
            for (const QString& line : item->text().split('\n'))
                lines[c] = std::max(lines[c], fm.horizontalAdvance(line) + pad);
            for (const QString& word :
                 item->text().split(QRegularExpression(QStringLiteral("\\s+")), Qt::SkipEmptyParts))
                // Chinese has no spaces: a "word" is the line, which wraps anywhere.
                words[c] = std::max(words[c], std::min(fm.horizontalAdvance(word) + pad, cap));
        }
        sum_lines += lines[c];
        sum_words += words[c];
    }
    // The case keeps room for about 24 characters before the others' lines wrap.
    const bool roomy = sum_lines + 24 * fm.averageCharWidth() <= table_->viewport()->width() ||
                       sum_lines == sum_words;
    for (int c = 0; c < kColumns; ++c)
        if (c != kCase) table_->horizontalHeader()->resizeSection(c, roomy ? lines[c] : words[c]);
    table_->resizeRowsToContents();
}

// The rows' height, up to half the page: the plot (and its legend) would take more. Again
// when shown: a comparison run on another tab had no height to share.
void CompareView::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    fitColumns();
}

void CompareView::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    fitColumns();
    fitSplit();
}

void CompareView::fitSplit() {
    table_->resizeRowsToContents();
    int rows_px = table_->horizontalHeader()->height() + 2 * table_->frameWidth();
    for (int r = 0; r < table_->rowCount(); ++r) rows_px += table_->rowHeight(r);
    const QList<int> sizes = split_->sizes();
    const int total = sizes.value(0) + sizes.value(1);
    if (total > 0 && sizes.value(0) < std::min(rows_px, total / 2)) {
        const int table_px = std::min(rows_px, total / 2);
        split_->setSizes({table_px, total - table_px});
    }
}

void CompareView::setSources(std::function<CalibrationData()> data,
                             std::function<CalibrationOptions()> options) {
    setSources(
        [data = std::move(data)] {
            CompareInput in;
            in.data.base = data();
            return in;
        },
        std::move(options));
}

void CompareView::setSources(std::function<CompareInput()> input,
                             std::function<CalibrationOptions()> options) {
    input_source_ = std::move(input);
    options_source_ = std::move(options);
}

bool CompareView::running() const {
    return runner_->running();
}

bool CompareView::start() {
    if (runner_->running() || !input_source_ || !options_source_) return false;
    CompareInput in = input_source_();
    if (!in.error.isEmpty()) {
        status_text_ = [error = in.error] {
            return QString("<span style='color:#b3261e'>%1</span>").arg(error.toHtmlEscaped());
        };
        status_->setText(status_text_());
        return false;
    }
    data_ = std::move(in.data);
    site_ = in.site;
    const CalibrationData& base = data_.base;
    if (base.measured_nT.empty()) {
        status_text_ = [] {
            return tr(
                "<span style='color:#b3261e'>No complete samples: acquire or open a "
                "log first.</span>");
        };
        status_->setText(status_text_());
        return false;
    }
    cases_ = defaultCompareCases(options_source_(), site_);
    results_.clear();
    result_cases_.clear();
    next_ = 0;
    cancelled_ = false;
    redraw();
    run_->setEnabled(false);
    cancel_->setEnabled(true);
    runNext();
    return true;
}

void CompareView::cancel() {
    cancelled_ = true;
    runner_->cancel();
}

void CompareView::runNext() {
    if (next_ >= cases_.size() || cancelled_) {
        run_->setEnabled(true);
        cancel_->setEnabled(false);
        // Identical after-curves draw on top of each other: say so rather than hide one.
        bool same = false;
        auto close = [](double a, double b) { return std::abs(a - b) <= 1e-6 * std::abs(b); };
        for (std::size_t i = 0; i < results_.size(); ++i)
            for (std::size_t k = i + 1; k < results_.size(); ++k)
                same = same || (close(results_[i]->ct_after.max, results_[k]->ct_after.max) &&
                                close(results_[i]->ct_after.rms, results_[k]->ct_after.rms));
        status_text_ = [this, cancelled = cancelled_, same, pipelines = int(results_.size()),
                        samples = int(data_.base.measured_nT.size())] {
            if (cancelled) return tr("Comparison cancelled.");
            QString text = tr("Done: %n pipeline(s)", nullptr, pipelines) + ' ' +
                           tr("on %n sample(s).", nullptr, samples);
            if (hasSiteTerms(site_))
                text += ' ' + tr("Site terms as in Calibrate: %1; the invariant-objective cases "
                                 "ran without them (see the Site column).")
                                  .arg(siteTermsText(site_, data_.attitude_used));
            if (same)
                text += ' ' + tr("Cases with the same C_T statistics reached the same minimum; "
                                 "their curves coincide (dashed and dotted on top).");
            return text;
        };
        status_->setText(status_text_());
        emit allFinished();
        return;
    }
    status_text_ = [this, k = next_] {
        return tr("Running %1 of %2: %3 ...").arg(k + 1).arg(cases_.size()).arg(cases_[k].name());
    };
    status_->setText(status_text_());
    runner_->start(data_, cases_[next_].options, cases_[next_].site);
}

void CompareView::onFinished(std::shared_ptr<const CalibrationResult> result) {
    runner_->takeProgress();
    if (result->status.code != StatusCode::Cancelled) {
        results_.push_back(result);
        result_cases_.push_back(next_);
        redraw();
    }
    ++next_;
    runNext();
}

void CompareView::addRow(const CompareCase& c, const CalibrationResult& r) {
    const int i = table_->rowCount();
    table_->insertRow(i);
    const bool usable = r.status.code != StatusCode::BadInput;
    const QString residual = !r.ct_residual                            ? QString("-")
                             : *r.ct_residual == CtResidual::PerSample ? tr("per sample")
                                                                       : tr("entries");
    const double sd_p = largestSd(r, false), sd_q = largestSd(r, true);
    auto sd = [usable](double v) {
        return !usable ? QString("-") : std::isnan(v) ? tr("n/d") : num(v);
    };
    // The name breaks after its colon ("Paper, Table 1 settings:" over what it runs), and
    // wraps further where the column is narrower than a half.
    QString name = c.name();
    for (const QString& colon : {QStringLiteral(": "), QString::fromUtf8("\uff1a")})
        if (const int at = name.indexOf(colon); at > 0)
            name = name.left(at + 1).trimmed() + '\n' + name.mid(at + colon.size()).trimmed();
    const QString how = residual == "-" ? objectiveName(r) : objectiveName(r) + ",\n" + residual;
    const QStringList cells = {
        name, pipelineName(r.pipeline_used) + '\n' + how, outcomeShortTitle(outcomeOf(r)),
        usable ? num(r.ct_after.max) + '\n' + num(r.ct_after.rms) : "-", sd(sd_p) + '\n' + sd(sd_q),
        // As people read a duration: "37 ms", "2.35 s" (not "2.35e+03 ms").
        durationText(r.wall_seconds), siteTermsText(c.site, data_.attitude_used, true)};
    for (int k = 0; k < cells.size(); ++k) {
        auto* item = new QTableWidgetItem(cells[k]);
        if (k == kCt || k == kSd || k == kTime)
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        if (k == kOutcome) item->setForeground(QColor(outcomeColour(outcomeOf(r))));
        // A fit that is not a calibration is a red row, whatever its numbers look like.
        const Outcome outcome = outcomeOf(r);
        if (outcome != Outcome::Success && outcome != Outcome::Cancelled)
            item->setBackground(QColor(249, 222, 220));
        // The final cost is in the objective's own units, so it is a tooltip, not a column.
        QString tip = tr("Final cost %1 (%2)").arg(num(r.final_cost), objectiveName(r));
        if (!r.status.ok() || !r.warnings.empty()) tip += '\n' + verdictText(r);
        for (const QString& w : warningLines(r)) tip += '\n' + w;
        if (c.site_note) tip += '\n' + c.site_note();
        item->setToolTip(tip);
        table_->setItem(i, k, item);
    }
}

}  // namespace tensorcal::ui
