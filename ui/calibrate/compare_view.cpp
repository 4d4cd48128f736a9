// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrate/compare_view.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

#include "calibrate/calib_runner.h"
#include "calibrate/param_rows.h"
#include "calibrate/results_plots.h"
#include "calibrate/results_text.h"

namespace tensorcal::ui {
namespace {
enum Column {
    kCase,
    kPipeline,
    kObjective,
    kResidual,
    kOutcome,
    kCtMax,
    kCtRms,
    kSdP,
    kSdQ,
    kTime,
    kSite,
    kColumns
};

bool hasSiteTerms(const SiteFitOptions& s) {
    return s.site_gradient || s.temperature != TemperatureModel::None;
}

// "gradient (attitudes: columns), temperature: offset", or "none".
QString siteTermsText(const SiteFitOptions& s, AttitudeSource used) {
    QStringList parts;
    if (s.site_gradient)
        parts << QObject::tr("gradient (attitudes: %1)").arg(QString::fromLatin1(toString(used)));
    if (s.temperature != TemperatureModel::None)
        parts << QObject::tr("temperature: %1").arg(QString::fromLatin1(toString(s.temperature)));
    return parts.isEmpty() ? QObject::tr("none") : parts.join(", ");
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
    cases.push_back({QObject::tr("DA-LM, per-sample C_T (the paper)"), paper, {}, {}});
    // The paper's other invariant.
    CalibrationOptions i1 = paper;
    i1.objective = Objective::I1;
    cases.push_back({QObject::tr("DA-LM, I1 (the paper's alternative)"), i1, {}, {}});
    // Same search and cost, our residual: what the entries form buys in time alone.
    CalibrationOptions entries = paper;
    entries.ct_residual = CtResidual::Entries;
    cases.push_back({QObject::tr("DA-LM, C_T entries (ours)"), entries, {}, {}});
    CalibrationOptions def = base;
    def.pipeline = Pipeline::Default;
    def.objective.reset();
    def.ct_residual = CtResidual::Entries;
    cases.push_back({QObject::tr("Default (ours)"), def, {}, {}});
    if (!hasSiteTerms(site)) return cases;
    // The site terms live on the tensor components: the invariant cases cannot carry them.
    for (std::size_t i = 0; i + 1 < cases.size(); ++i)
        cases[i].site_note = QObject::tr(
            "The invariant objectives cannot carry the site terms "
            "(a constant gradient has a constant C_T): this case "
            "runs without them.");
    CompareCase plain = cases.back();
    plain.name = QObject::tr("Default, no site terms");
    plain.site_note = QObject::tr(
        "The default pipeline without Calibrate's site terms, for "
        "what they buy.");
    cases.back().name = QObject::tr("Default with the site terms (as Calibrate)");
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
    run_ = new QPushButton(tr("Run comparison"), this);
    run_->setObjectName("runComparison");
    run_->setToolTip(
        tr("Calibrate the same data with the paper's DA-LM (per-sample C_T, then I1), DA-LM "
           "on our C_T entries residual, and the default pipeline, one after another. "
           "The Dragonfly and LM settings are the Calibrate tab's."));
    cancel_ = new QPushButton(tr("Cancel"), this);
    cancel_->setEnabled(false);
    status_ = new QLabel(tr("Compare what each pipeline buys on the current data."), this);
    status_->setWordWrap(true);
    row->addWidget(run_);
    row->addWidget(cancel_);
    row->addWidget(status_, 1);
    layout->addLayout(row);

    auto* split = new QSplitter(Qt::Vertical, this);
    table_ = new QTableWidget(0, kColumns, split);
    table_->setObjectName("compareTable");
    // Two-line headers keep all ten columns on screen at 1280 px.
    table_->setHorizontalHeaderLabels(
        {tr("Case"), tr("Pipeline\nused"), tr("Objective"), tr("C_T\nresidual"), tr("Outcome"),
         tr("C_T max\nafter (nT/m)"), tr("C_T RMS\nafter (nT/m)"), tr("Largest sd\nof P"),
         tr("Largest sd\nof Q (nT)"), tr("Time (ms)"), tr("Site\nterms")});
    table_->horizontalHeaderItem(kSite)->setToolTip(
        tr("The site gradient and temperature terms the case ran with. The cases take "
           "Calibrate's site settings where their objective can carry them."));
    table_->horizontalHeaderItem(kSdP)->setToolTip(
        tr("Largest standard deviation of an estimated P entry (dimensionless)."));
    table_->horizontalHeaderItem(kSdQ)->setToolTip(
        tr("Largest standard deviation of an estimated offset Q, in nT."));
    table_->verticalHeader()->setVisible(false);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    // Numbers fit their text; the case names wrap in what is left, so Time stays on screen.
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(kCase, QHeaderView::Stretch);
    table_->horizontalHeader()->setStretchLastSection(false);
    table_->setWordWrap(true);
    table_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    table_->setVerticalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    split->addWidget(table_);
    plot_ = new OverlayPlot(split);
    split->addWidget(plot_);
    split->setStretchFactor(1, 2);
    layout->addWidget(split, 1);

    runner_ = new CalibRunner(this);
    connect(runner_, &CalibRunner::finished, this, &CompareView::onFinished);
    connect(run_, &QPushButton::clicked, this, [this] { start(); });
    connect(cancel_, &QPushButton::clicked, this, &CompareView::cancel);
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
        status_->setText(
            QString("<span style='color:#b3261e'>%1</span>").arg(in.error.toHtmlEscaped()));
        return false;
    }
    data_ = std::move(in.data);
    site_ = in.site;
    const CalibrationData& base = data_.base;
    if (base.measured_nT.empty()) {
        status_->setText(
            tr("<span style='color:#b3261e'>No complete samples: acquire or open a "
               "log first.</span>"));
        return false;
    }
    cases_ = defaultCompareCases(options_source_(), site_);
    results_.clear();
    next_ = 0;
    cancelled_ = false;
    table_->setRowCount(0);
    plot_->clearCurves();
    const ArrayCorrection identity = ArrayCorrection::identity(base.geometry.sensorCount());
    plot_->addCurve(tr("before"),
                    invariantColumn(invariantSeries(base.geometry, identity, base.measured_nT),
                                    InvariantKind::CT),
                    beforeColour());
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
        QString text = cancelled_ ? tr("Comparison cancelled.")
                                  : tr("Done: %1 pipelines on %2 samples.")
                                        .arg(results_.size())
                                        .arg(data_.base.measured_nT.size());
        if (hasSiteTerms(site_) && !cancelled_)
            text += ' ' + tr("Site terms as in Calibrate: %1; the invariant-objective cases "
                             "ran without them (see the Site terms column).")
                              .arg(siteTermsText(site_, data_.attitude_used));
        // Identical after-curves draw on top of each other: say so rather than hide one.
        bool same = false;
        auto close = [](double a, double b) { return std::abs(a - b) <= 1e-6 * std::abs(b); };
        for (std::size_t i = 0; i < results_.size(); ++i)
            for (std::size_t k = i + 1; k < results_.size(); ++k)
                same = same || (close(results_[i]->ct_after.max, results_[k]->ct_after.max) &&
                                close(results_[i]->ct_after.rms, results_[k]->ct_after.rms));
        if (same)
            text += ' ' + tr("Cases with the same C_T statistics reached the same minimum; "
                             "their curves coincide (dashed and dotted on top).");
        status_->setText(text);
        emit allFinished();
        return;
    }
    status_->setText(
        tr("Running %1 of %2: %3 ...").arg(next_ + 1).arg(cases_.size()).arg(cases_[next_].name));
    runner_->start(data_, cases_[next_].options, cases_[next_].site);
}

void CompareView::onFinished(std::shared_ptr<const CalibrationResult> result) {
    runner_->takeProgress();
    if (result->status.code != StatusCode::Cancelled) {
        addRow(cases_[next_], *result);
        // Cases on the same minimum coincide: later ones dashed and dotted so each shows.
        static const Qt::PenStyle styles[] = {Qt::SolidLine, Qt::SolidLine, Qt::DashLine,
                                              Qt::DotLine, Qt::DashDotLine};
        plot_->addCurve(cases_[next_].name, invariantColumn(result->after, InvariantKind::CT),
                        caseColour(next_), styles[next_ % 5]);
        results_.push_back(result);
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
    const QStringList cells = {
        c.name, pipelineName(r.pipeline_used), objectiveName(r), residual,
        outcomeTitle(outcomeOf(r)).section(':', 0, 0), usable ? num(r.ct_after.max) : "-",
        usable ? num(r.ct_after.rms) : "-", sd(sd_p), sd(sd_q),
        // ms to 3 digits: the closed form takes well under 10 ms.
        QString::number(r.wall_seconds * 1e3, 'g', 3), siteTermsText(c.site, data_.attitude_used)};
    for (int k = 0; k < cells.size(); ++k) {
        auto* item = new QTableWidgetItem(cells[k]);
        if (k >= kCtMax) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        if (k == kOutcome) item->setForeground(QColor(outcomeColour(outcomeOf(r))));
        // A fit that is not a calibration is a red row, whatever its numbers look like.
        const Outcome outcome = outcomeOf(r);
        if (outcome != Outcome::Success && outcome != Outcome::Cancelled)
            item->setBackground(QColor(249, 222, 220));
        // The final cost is in the objective's own units, so it is a tooltip, not a column.
        QString tip = tr("Final cost %1 (%2)").arg(num(r.final_cost), objectiveName(r));
        if (!r.status.ok() || !r.warnings.empty()) tip += '\n' + verdictText(r);
        for (const QString& w : warningLines(r)) tip += '\n' + w;
        if (!c.site_note.isEmpty()) tip += '\n' + c.site_note;
        item->setToolTip(tip);
        table_->setItem(i, k, item);
    }
}

}  // namespace tensorcal::ui
