// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrate/calib_settings.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>

#include "calibrate/field_settings.h"
#include "calibrate/site_settings.h"
#include "text/retranslate.h"

namespace tensorcal::ui {
namespace {

// Combo item data: -1 means "automatic" (objective unset).
constexpr int kAuto = -1;

int comboIndexOf(QComboBox* box, int value) {
    const int i = box->findData(value);
    return i < 0 ? 0 : i;
}

}  // namespace

CalibSettingsWidget::CalibSettingsWidget(QWidget* parent) : QWidget(parent) {
    setObjectName("CalibSettings");
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);

    auto* model_box = new QGroupBox(tr("Model"), this);
    auto* model_form = new QFormLayout(model_box);
    model_ = new QComboBox(model_box);
    model_->setObjectName("model");
    model_->addItem(tr("Paper (sensors 3, 4 relative to 1, 2)"), int(ModelKind::Paper));
    model_->addItem(tr("Full (every sensor to one orthogonal frame)"), int(ModelKind::Full));
    model_->addItem(tr("Scalar (one sensor against |B| = F)"), int(ModelKind::Scalar));
    model_->setToolTip(
        tr("Paper: estimates P and Q of sensors 3 and 4 only (24 parameters), treating sensors 1 "
           "and 2 as references, as Li & Zhang do.\nFull: calibrates sensor 1 against the total "
           "field (|B| = F) and aligns sensors 2-4 to it, so every sensor ends in one "
           "orthogonal frame."));
    model_form->addRow(tr("Error model"), model_);

    objective_ = new QComboBox(model_box);
    objective_->setObjectName("objective");
    objective_->addItem(tr("Automatic (best for model and data)"), kAuto);
    objective_->addItem(tr("Tensor components (uniform field)"), int(Objective::Components));
    objective_->addItem(tr("C_T - c"), int(Objective::CT));
    objective_->addItem(tr("I1 - c (second invariant)"), int(Objective::I1));
    objective_->addItem(tr("Total field |B| - F"), int(Objective::Scalar));
    objective_->setToolTip(
        tr("What the solver drives to zero for every sample.\nComponents: every tensor entry "
           "(uniform field only; smooth, reaches machine precision).\nC_T - c: the tensor "
           "norm.\nI1 - c: the second invariant, the paper's alternative; it has spurious "
           "minima and often stalls.\n"
           "Total field: the scalar reference sensor against F."));
    model_form->addRow(tr("Objective"), objective_);

    ct_residual_ = new QComboBox(model_box);
    ct_residual_->setObjectName("ct_residual");
    ct_residual_->addItem(tr("Tensor entries (same cost, faster)"), int(CtResidual::Entries));
    ct_residual_->addItem(tr("Per-sample C_T (as in the paper; slower)"),
                          int(CtResidual::PerSample));
    ct_residual_->setToolTip(
        tr("How the C_T objective is posed to Levenberg-Marquardt (C_T or automatic "
           "objective only).\nTensor entries: 7 squared tensor entries per sample; the same "
           "cost 1/2 sum C_T^2 and the same minimum, with a full-rank Gauss-Newton model, "
           "about 10 times faster.\nPer sample C_T: the paper's literal residual, one C_T per "
           "sample, solved by an exact trust-region LM.\nWith the invariant constant c "
           "estimated (field not uniform) the residual is always per sample."));
    model_form->addRow(tr("C_T residual"), ct_residual_);

    uniform_ = new QCheckBox(tr("Uniform field (no gradient at the rotation site)"), model_box);
    uniform_->setObjectName("uniform");
    uniform_->setToolTip(
        tr("Checked: the invariants are 0 at every attitude (rotation far from magnetic "
           "objects).\nUnchecked: the invariant constant c is estimated too, which is much "
           "harder to identify; the verdict will say so."));
    model_form->addRow(uniform_);
    layout->addWidget(model_box);
    field_ = new FieldSettingsBox(this);
    layout->addWidget(field_);
    connect(field_, &FieldSettingsBox::changed, this, &CalibSettingsWidget::changed);
    site_ = new SiteSettingsBox(this);
    layout->addWidget(site_);
    connect(site_, &SiteSettingsBox::changed, this, &CalibSettingsWidget::changed);

    auto* solver_box = new QGroupBox(tr("Solver"), this);
    auto* solver_form = new QFormLayout(solver_box);
    pipeline_ = new QComboBox(solver_box);
    pipeline_->setObjectName("pipeline");
    pipeline_->addItem(tr("Recommended (most robust for the data)"), int(Pipeline::Default));
    pipeline_->addItem(tr("Linear (closed form)"), int(Pipeline::Linear));
    pipeline_->addItem(tr("Levenberg-Marquardt from identity"), int(Pipeline::LM));
    pipeline_->addItem(tr("DA-LM (Dragonfly search, then LM)"), int(Pipeline::DALM));
    pipeline_->setToolTip(
        tr("Recommended picks the most robust pipeline for the data and reports what it "
           "picked.\nLinear: closed-form least squares (uniform field, components objective).\n"
           "LM: local search from the identity.\nDA-LM: a Dragonfly global search seeds LM, as "
           "in the paper (its Table 1 settings: with the per-sample C_T residual); slower."));
    solver_form->addRow(tr("Pipeline"), pipeline_);

    population_ = new QSpinBox(solver_box);
    population_->setObjectName("population");
    population_->setRange(4, 2000);
    population_->setToolTip(
        tr("Dragonflies per iteration (DA-LM only). More explores better "
           "and costs proportionally more time."));
    solver_form->addRow(tr("DA population"), population_);

    iterations_ = new QSpinBox(solver_box);
    iterations_->setObjectName("iterations");
    iterations_->setRange(1, 100000);
    iterations_->setToolTip(tr("Dragonfly iterations (DA-LM only) before LM refines the best."));
    solver_form->addRow(tr("DA iterations"), iterations_);

    p_bound_ = new QDoubleSpinBox(solver_box);
    p_bound_->setObjectName("p_bound");
    p_bound_->setDecimals(4);
    p_bound_->setRange(0.0001, 1.0);
    p_bound_->setSingleStep(0.005);
    p_bound_->setToolTip(
        tr("Dragonfly search box for P: identity +- this value per entry. It "
           "must contain the truth (2 % scale error needs at least 0.02)."));
    solver_form->addRow(tr("DA bound on P (+-)"), p_bound_);

    q_bound_ = new QDoubleSpinBox(solver_box);
    q_bound_->setObjectName("q_bound_nT");
    q_bound_->setDecimals(1);
    q_bound_->setRange(1.0, 100000.0);
    q_bound_->setSingleStep(50.0);
    q_bound_->setSuffix(tr(" nT"));
    q_bound_->setToolTip(
        tr("Dragonfly search box for the offsets Q, in nT. The paper's "
           "offsets of 114 nT need more than 100 nT."));
    solver_form->addRow(tr("DA bound on Q (+-)"), q_bound_);

    seed_ = new QSpinBox(solver_box);
    seed_->setObjectName("seed");
    seed_->setRange(0, 1 << 30);
    seed_->setToolTip(
        tr("Random seed of the Dragonfly search: the same seed and data give "
           "the same result."));
    solver_form->addRow(tr("Seed"), seed_);

    lm_iterations_ = new QSpinBox(solver_box);
    lm_iterations_->setObjectName("lm_iterations");
    lm_iterations_->setRange(1, 10000);
    lm_iterations_->setToolTip(tr("Maximum Levenberg-Marquardt iterations."));
    solver_form->addRow(tr("LM iterations"), lm_iterations_);

    loss_ = new QComboBox(solver_box);
    loss_->setObjectName("loss");
    loss_->addItem(tr("Huber (default)"), int(RobustLoss::Huber));
    loss_->addItem(tr("Cauchy"), int(RobustLoss::Cauchy));
    loss_->addItem(tr("None (least squares)"), int(RobustLoss::None));
    loss_->setToolTip(
        tr("Robust loss of the final fit, scaled by a MAD estimate of the noise: samples far "
           "beyond the noise (spikes, a knock) are down-weighted and counted as outliers.\n"
           "Huber: down-weights gently. Cauchy: more strongly.\nNone: plain least squares, "
           "every sample weighs fully. The I1 objective is always least squares."));
    solver_form->addRow(tr("Robust loss"), loss_);

    balance_ = new QComboBox(solver_box);
    balance_->setObjectName("balance");
    balance_->addItem(tr("None (default)"), int(Balance::None));
    balance_->addItem(tr("Equal attitude cells"), int(Balance::Cells));
    balance_->setToolTip(
        tr("Weigh each sample by 1 / (samples in its ~15 deg attitude cell), so a long dwell "
           "at one attitude (a warm-up) counts as much as one cell of the rotation.\nNone: "
           "every sample weighs the same. Cells applies to the components objective (default "
           "and linear pipelines), the scalar and the full model."));
    solver_form->addRow(tr("Balance attitudes"), balance_);

    folds_ = new QSpinBox(solver_box);
    folds_->setObjectName("validation_folds");
    folds_->setRange(1, 10);
    folds_->setSpecialValueText(tr("Off"));
    folds_->setToolTip(
        tr("Held-out validation: the attitudes are split into this many folds, each refit "
           "without one fold and checked on it, so the report can say whether the fit "
           "generalises (overfitting) and how far it is above the noise floor.\nOff: no "
           "validation (faster on very long logs)."));
    solver_form->addRow(tr("Validation folds"), folds_);
    layout->addWidget(solver_box);

    auto* defaults = new QPushButton(tr("Restore defaults"), this);
    defaults->setToolTip(tr("Set every solver setting back to its default."));
    connect(defaults, &QPushButton::clicked, this, &CalibSettingsWidget::restoreDefaults);
    layout->addWidget(defaults);
    layout->addStretch(1);

    restoreDefaults();
    for (QComboBox* box : {model_, objective_, ct_residual_, pipeline_, loss_, balance_})
        connect(box, &QComboBox::currentIndexChanged, this, [this] {
            updateEnabled();
            emit changed();
        });
    connect(uniform_, &QCheckBox::toggled, this, [this] {
        updateEnabled();
        emit changed();
    });
    for (QSpinBox* box : {population_, iterations_, seed_, lm_iterations_, folds_})
        connect(box, &QSpinBox::valueChanged, this, &CalibSettingsWidget::changed);
    for (QDoubleSpinBox* box : {p_bound_, q_bound_})
        connect(box, &QDoubleSpinBox::valueChanged, this, &CalibSettingsWidget::changed);
    onLanguageChange(this, [this] { retranslateUi(); });
}

CalibrationOptions CalibSettingsWidget::options() const {
    CalibrationOptions o;
    o.model = static_cast<ModelKind>(model_->currentData().toInt());
    const int objective = objective_->currentData().toInt();
    if (objective != kAuto) o.objective = static_cast<Objective>(objective);
    o.ct_residual = static_cast<CtResidual>(ct_residual_->currentData().toInt());
    o.pipeline = static_cast<Pipeline>(pipeline_->currentData().toInt());
    o.uniform_field = uniform_->isChecked();
    o.da.population = population_->value();
    o.da.iterations = iterations_->value();
    o.da.p_bound = p_bound_->value();
    o.da.q_bound_nT = q_bound_->value();
    o.da.seed = static_cast<std::uint64_t>(seed_->value());
    o.lm.max_iterations = lm_iterations_->value();
    o.loss = static_cast<RobustLoss>(loss_->currentData().toInt());
    o.validation_folds = folds_->value() < 2 ? 0 : folds_->value();
    field_->apply(&o);
    o.balance = static_cast<Balance>(balance_->currentData().toInt());
    return o;
}

void CalibSettingsWidget::setOptions(const CalibrationOptions& o) {
    model_->setCurrentIndex(comboIndexOf(model_, int(o.model)));
    objective_->setCurrentIndex(comboIndexOf(objective_, o.objective ? int(*o.objective) : kAuto));
    ct_residual_->setCurrentIndex(comboIndexOf(ct_residual_, int(o.ct_residual)));
    pipeline_->setCurrentIndex(comboIndexOf(pipeline_, int(o.pipeline)));
    uniform_->setChecked(o.uniform_field);
    population_->setValue(o.da.population);
    iterations_->setValue(o.da.iterations);
    p_bound_->setValue(o.da.p_bound);
    q_bound_->setValue(o.da.q_bound_nT);
    seed_->setValue(static_cast<int>(o.da.seed));
    lm_iterations_->setValue(o.lm.max_iterations);
    loss_->setCurrentIndex(comboIndexOf(loss_, int(o.loss)));
    balance_->setCurrentIndex(comboIndexOf(balance_, int(o.balance)));
    folds_->setValue(o.validation_folds < 2 ? 1 : std::min(o.validation_folds, folds_->maximum()));
    if (field_) field_->setOptions(o);
    updateEnabled();
}

void CalibSettingsWidget::restoreDefaults() {
    setOptions(CalibrationOptions{});
    if (site_) site_->setOptions(SiteFitOptions{});
}

SiteFitOptions CalibSettingsWidget::siteOptions() const {
    return site_->options();
}

void CalibSettingsWidget::updateEnabled() {
    // The paper model fits no total field F.
    field_->setEnabled(static_cast<ModelKind>(model_->currentData().toInt()) != ModelKind::Paper);
    const auto pipeline = static_cast<Pipeline>(pipeline_->currentData().toInt());
    // Default may pick DA-LM, so its settings stay editable there.
    const bool da = pipeline == Pipeline::DALM || pipeline == Pipeline::Default;
    for (QWidget* w : {static_cast<QWidget*>(population_), static_cast<QWidget*>(iterations_),
                       static_cast<QWidget*>(p_bound_), static_cast<QWidget*>(q_bound_),
                       static_cast<QWidget*>(seed_)})
        w->setEnabled(da);
    // The residual only poses the ct objective; automatic may pick ct.
    const int objective = objective_->currentData().toInt();
    ct_residual_->setEnabled(objective == kAuto || objective == int(Objective::CT));
    // A uniform field has c = 0: the invariant itself is driven to zero.
    const bool uniform = uniform_->isChecked();
    objective_->setItemText(objective_->findData(int(Objective::CT)),
                            uniform ? tr("C_T") : tr("C_T - c"));
    objective_->setItemText(
        objective_->findData(int(Objective::I1)),
        uniform ? tr("I1 (second invariant)") : tr("I1 - c (second invariant)"));
}

void CalibSettingsWidget::load(QSettings& s) {
    CalibrationOptions o;
    ModelKind model{};
    if (parseModel(s.value("solver/model", toString(o.model)).toString().toStdString(), &model))
        o.model = model;
    Objective objective{};
    const QString obj = s.value("solver/objective", "auto").toString();
    if (obj != "auto" && parseObjective(obj.toStdString(), &objective)) o.objective = objective;
    Pipeline pipeline{};
    if (parsePipeline(s.value("solver/pipeline", toString(o.pipeline)).toString().toStdString(),
                      &pipeline))
        o.pipeline = pipeline;
    CtResidual residual{};
    if (parseCtResidual(
            s.value("solver/ct_residual", toString(o.ct_residual)).toString().toStdString(),
            &residual))
        o.ct_residual = residual;
    o.uniform_field = s.value("solver/uniform_field", o.uniform_field).toBool();
    o.da.population = s.value("solver/da_population", o.da.population).toInt();
    o.da.iterations = s.value("solver/da_iterations", o.da.iterations).toInt();
    o.da.p_bound = s.value("solver/da_p_bound", o.da.p_bound).toDouble();
    o.da.q_bound_nT = s.value("solver/da_q_bound_nT", o.da.q_bound_nT).toDouble();
    o.da.seed = s.value("solver/seed", qulonglong(o.da.seed)).toULongLong();
    o.lm.max_iterations = s.value("solver/lm_iterations", o.lm.max_iterations).toInt();
    RobustLoss loss{};
    if (parseRobustLoss(s.value("solver/loss", toString(o.loss)).toString().toStdString(), &loss))
        o.loss = loss;
    o.validation_folds = s.value("solver/validation_folds", o.validation_folds).toInt();
    Balance balance{};
    if (parseBalance(s.value("solver/balance", toString(o.balance)).toString().toStdString(),
                     &balance))
        o.balance = balance;
    setOptions(o);
    field_->load(s);
    site_->load(s);
}

void CalibSettingsWidget::save(QSettings& s) const {
    const CalibrationOptions o = options();
    s.setValue("solver/model", toString(o.model));
    s.setValue("solver/objective", o.objective ? QString(toString(*o.objective)) : "auto");
    s.setValue("solver/pipeline", toString(o.pipeline));
    s.setValue("solver/ct_residual", toString(o.ct_residual));
    s.setValue("solver/uniform_field", o.uniform_field);
    s.setValue("solver/da_population", o.da.population);
    s.setValue("solver/da_iterations", o.da.iterations);
    s.setValue("solver/da_p_bound", o.da.p_bound);
    s.setValue("solver/da_q_bound_nT", o.da.q_bound_nT);
    s.setValue("solver/seed", qulonglong(o.da.seed));
    s.setValue("solver/lm_iterations", o.lm.max_iterations);
    s.setValue("solver/loss", toString(o.loss));
    s.setValue("solver/validation_folds", o.validation_folds);
    field_->save(s);
    s.setValue("solver/balance", toString(o.balance));
    site_->save(s);
}

}  // namespace tensorcal::ui

namespace tensorcal::ui {

// A language change: every text of the form again (the constructor's words, word for word).
void CalibSettingsWidget::retranslateUi() {
    auto label = [](QWidget* field, const QString& text) {
        auto* form = qobject_cast<QFormLayout*>(field->parentWidget()->layout());
        if (auto* l = form ? qobject_cast<QLabel*>(form->labelForField(field)) : nullptr)
            l->setText(text);
    };
    if (auto* box = qobject_cast<QGroupBox*>(model_->parentWidget())) box->setTitle(tr("Model"));
    if (auto* box = qobject_cast<QGroupBox*>(pipeline_->parentWidget()))
        box->setTitle(tr("Solver"));
    model_->setItemText(0, tr("Paper (sensors 3, 4 relative to 1, 2)"));
    model_->setItemText(1, tr("Full (every sensor to one orthogonal frame)"));
    model_->setItemText(2, tr("Scalar (one sensor against |B| = F)"));
    model_->setToolTip(
        tr("Paper: estimates P and Q of sensors 3 and 4 only (24 parameters), treating sensors 1 "
           "and 2 as references, as Li & Zhang do.\nFull: calibrates sensor 1 against the total "
           "field (|B| = F) and aligns sensors 2-4 to it, so every sensor ends in one "
           "orthogonal frame."));
    label(model_, tr("Error model"));
    objective_->setItemText(0, tr("Automatic (best for model and data)"));
    objective_->setItemText(1, tr("Tensor components (uniform field)"));
    objective_->setItemText(4, tr("Total field |B| - F"));
    objective_->setToolTip(
        tr("What the solver drives to zero for every sample.\nComponents: every tensor entry "
           "(uniform field only; smooth, reaches machine precision).\nC_T - c: the tensor "
           "norm.\nI1 - c: the second invariant, the paper's alternative; it has spurious "
           "minima and often stalls.\n"
           "Total field: the scalar reference sensor against F."));
    label(objective_, tr("Objective"));
    ct_residual_->setItemText(0, tr("Tensor entries (same cost, faster)"));
    ct_residual_->setItemText(1, tr("Per-sample C_T (as in the paper; slower)"));
    ct_residual_->setToolTip(
        tr("How the C_T objective is posed to Levenberg-Marquardt (C_T or automatic "
           "objective only).\nTensor entries: 7 squared tensor entries per sample; the same "
           "cost 1/2 sum C_T^2 and the same minimum, with a full-rank Gauss-Newton model, "
           "about 10 times faster.\nPer sample C_T: the paper's literal residual, one C_T per "
           "sample, solved by an exact trust-region LM.\nWith the invariant constant c "
           "estimated (field not uniform) the residual is always per sample."));
    label(ct_residual_, tr("C_T residual"));
    uniform_->setText(tr("Uniform field (no gradient at the rotation site)"));
    uniform_->setToolTip(
        tr("Checked: the invariants are 0 at every attitude (rotation far from magnetic "
           "objects).\nUnchecked: the invariant constant c is estimated too, which is much "
           "harder to identify; the verdict will say so."));
    pipeline_->setItemText(0, tr("Recommended (most robust for the data)"));
    pipeline_->setItemText(1, tr("Linear (closed form)"));
    pipeline_->setItemText(2, tr("Levenberg-Marquardt from identity"));
    pipeline_->setItemText(3, tr("DA-LM (Dragonfly search, then LM)"));
    pipeline_->setToolTip(
        tr("Recommended picks the most robust pipeline for the data and reports what it "
           "picked.\nLinear: closed-form least squares (uniform field, components objective).\n"
           "LM: local search from the identity.\nDA-LM: a Dragonfly global search seeds LM, as "
           "in the paper (its Table 1 settings: with the per-sample C_T residual); slower."));
    label(pipeline_, tr("Pipeline"));
    population_->setToolTip(
        tr("Dragonflies per iteration (DA-LM only). More explores better "
           "and costs proportionally more time."));
    label(population_, tr("DA population"));
    iterations_->setToolTip(tr("Dragonfly iterations (DA-LM only) before LM refines the best."));
    label(iterations_, tr("DA iterations"));
    p_bound_->setToolTip(
        tr("Dragonfly search box for P: identity +- this value per entry. It "
           "must contain the truth (2 % scale error needs at least 0.02)."));
    label(p_bound_, tr("DA bound on P (+-)"));
    q_bound_->setSuffix(tr(" nT"));
    q_bound_->setToolTip(
        tr("Dragonfly search box for the offsets Q, in nT. The paper's "
           "offsets of 114 nT need more than 100 nT."));
    label(q_bound_, tr("DA bound on Q (+-)"));
    seed_->setToolTip(
        tr("Random seed of the Dragonfly search: the same seed and data give "
           "the same result."));
    label(seed_, tr("Seed"));
    lm_iterations_->setToolTip(tr("Maximum Levenberg-Marquardt iterations."));
    label(lm_iterations_, tr("LM iterations"));
    loss_->setItemText(0, tr("Huber (default)"));
    loss_->setItemText(1, tr("Cauchy"));
    loss_->setItemText(2, tr("None (least squares)"));
    loss_->setToolTip(
        tr("Robust loss of the final fit, scaled by a MAD estimate of the noise: samples far "
           "beyond the noise (spikes, a knock) are down-weighted and counted as outliers.\n"
           "Huber: down-weights gently. Cauchy: more strongly.\nNone: plain least squares, "
           "every sample weighs fully. The I1 objective is always least squares."));
    label(loss_, tr("Robust loss"));
    balance_->setItemText(0, tr("None (default)"));
    balance_->setItemText(1, tr("Equal attitude cells"));
    balance_->setToolTip(
        tr("Weigh each sample by 1 / (samples in its ~15 deg attitude cell), so a long dwell "
           "at one attitude (a warm-up) counts as much as one cell of the rotation.\nNone: "
           "every sample weighs the same. Cells applies to the components objective (default "
           "and linear pipelines), the scalar and the full model."));
    label(balance_, tr("Balance attitudes"));
    folds_->setSpecialValueText(tr("Off"));
    folds_->setToolTip(
        tr("Held-out validation: the attitudes are split into this many folds, each refit "
           "without one fold and checked on it, so the report can say whether the fit "
           "generalises (overfitting) and how far it is above the noise floor.\nOff: no "
           "validation (faster on very long logs)."));
    label(folds_, tr("Validation folds"));
    for (auto* b : findChildren<QPushButton*>(QString(), Qt::FindDirectChildrenOnly)) {
        b->setText(tr("Restore defaults"));
        b->setToolTip(tr("Set every solver setting back to its default."));
    }
    updateEnabled();  // the C_T and I1 items' names follow the uniform-field choice
}

}  // namespace tensorcal::ui
