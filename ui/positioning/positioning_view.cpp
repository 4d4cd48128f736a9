// SPDX-License-Identifier: GPL-3.0-or-later
#include "positioning/positioning_view.h"

#include <QPainter>
#include <QPainterPath>
#include <cmath>

#include "text/retranslate.h"

namespace tensorcal::ui {
namespace {

const QColor kBefore(214, 39, 40);  // uncorrected: red
const QColor kAfter(31, 119, 180);  // corrected: blue
const QColor kTruth(20, 20, 20);
const QColor kArray(90, 90, 90);
constexpr double kEllipse95 = 2.4477;  // sqrt(chi2_2(0.95)): 95 % of a 2-D projection

double niceStep(double span) {
    const double raw = span / 6.0;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p >= raw) return m * p;
    return 10.0 * p;
}

bool usable(const LocateResult& r) {
    return r.status.ok() && r.position_m.allFinite();
}

// Maps array coordinates (h, v) to the rect with equal scale on both axes, v upwards.
struct Mapper {
    double h0 = 0, v0 = 0, scale = 1;
    QRectF plot;
    QPointF operator()(double h, double v) const {
        return {plot.center().x() + (h - h0) * scale, plot.center().y() - (v - v0) * scale};
    }
    bool inside(double h, double v) const { return plot.contains((*this)(h, v)); }
};

}  // namespace

PositioningView::PositioningView(QWidget* parent) : QWidget(parent) {
    setObjectName("PositioningView");
    setAutoFillBackground(true);
    QPalette pal = palette();
    pal.setColor(QPalette::Window, Qt::white);
    setPalette(pal);
    // Every word of the picture is painted: a language change paints it again.
    onLanguageChange(this, [this] { update(); });
}

void PositioningView::setSummary(const PositioningSummary& summary, const ArrayGeometry& g) {
    summary_ = summary;
    geometry_ = g;
    update();
}

void PositioningView::clear() {
    summary_.reset();
    update();
}

void PositioningView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    renderTo(p, QRectF(rect()));
}

void PositioningView::renderTo(QPainter& p, const QRectF& rect) const {
    p.save();
    p.setRenderHint(QPainter::Antialiasing, true);
    p.fillRect(rect, Qt::white);
    if (!summary_) {
        p.setPen(Qt::darkGray);
        // Wrapped inside a margin: at 1024 px wide the sentence is wider than the view.
        p.drawText(rect.adjusted(24, 0, -24, 0), Qt::AlignCenter | Qt::TextWordWrap,
                   tr("No positioning result yet: locate the target in the session's data, or "
                      "simulate the paper's Table 2 target."));
        p.restore();
        return;
    }
    const PositioningSummary& s = *summary_;
    QStringList caption;
    auto metres = [](double v) { return QString::number(v, 'f', 3); };
    if (s.truth && std::isfinite(s.errorUncorrected_m()))
        caption << tr("distance error %1: %2 m")
                       .arg(s.has_correction ? tr("before") : tr("uncorrected"))
                       .arg(metres(s.errorUncorrected_m()));
    if (s.truth && s.has_correction && std::isfinite(s.errorCorrected_m()))
        caption << tr("after: %1 m").arg(metres(s.errorCorrected_m()));
    const LocateResult& shown = s.has_correction ? s.corrected : s.uncorrected;
    if (usable(shown))
        caption << tr("|m| = %1 A m^2 at %2 m")
                       .arg(shown.moment_Am2.norm(), 0, 'f', 2)
                       .arg(metres(shown.distance_m));
    const double line = QFontMetricsF(p.font()).height() * 1.3;
    p.setPen(Qt::black);
    p.drawText(QRectF(rect.left(), rect.top(), rect.width(), line), Qt::AlignCenter,
               caption.join(QStringLiteral("   |   ")));
    const QRectF body = rect.adjusted(0, line, 0, 0);
    const double gap = body.width() * 0.02;
    const double w = (body.width() - gap) / 2.0;
    renderProjection(p, QRectF(body.left(), body.top(), w, body.height()), 0, 1);
    renderProjection(p, QRectF(body.left() + w + gap, body.top(), w, body.height()), 0, 2);
    p.restore();
}

namespace {
// A tick value with a real minus sign (U+2212: as wide as a digit, never lost as a hyphen).
QString tickLabel(double v) {
    QString t = QString::number(std::abs(v) < 1e-12 ? 0.0 : v, 'g', 3);
    if (t.startsWith('-')) t.replace(0, 1, QChar(0x2212));
    return t;
}
}  // namespace

void PositioningView::renderProjection(QPainter& p, const QRectF& rect, int ah, int av) const {
    const PositioningSummary& s = *summary_;
    const QFontMetricsF fm(p.font());
    const double line = fm.height();
    const char* names = "xyz";
    const QString title = ah == 0 && av == 1 ? tr("Plan (x-y), seen from above")
                                             : tr("Elevation (x-z), seen from -y");
    p.setPen(Qt::black);
    p.drawText(QRectF(rect.left(), rect.top(), rect.width(), line * 1.4), Qt::AlignCenter, title);
    // Room on the left for the widest tick label the extent can give, minus sign included.
    double far_m = std::max(geometry_.baseline_m, 1.0);
    for (double d : {s.corrected.distance_m, s.uncorrected.distance_m})
        if (std::isfinite(d)) far_m = std::max(far_m, d);
    const double label_w = std::max(fm.horizontalAdvance(tickLabel(-0.125)),
                                    fm.horizontalAdvance(tickLabel(-4.0 * far_m)));
    const double left = std::max(line * 3.2, label_w + line * 0.8);
    const QRectF plot = rect.adjusted(left, line * 1.6, -line * 0.8, -line * 2.6);
    p.setPen(QPen(QColor(180, 180, 180), 1));
    p.drawRect(plot);

    // Extent: the array, the truth and the corrected estimate with its ellipse. The uncorrected
    // estimate joins when it is not absurdly far; otherwise it is an arrow at the border.
    double hmin = -geometry_.baseline_m, hmax = geometry_.baseline_m;
    double vmin = hmin, vmax = hmax;
    auto grow = [&](const Eigen::Vector3d& x, double pad) {
        hmin = std::min(hmin, x(ah) - pad);
        hmax = std::max(hmax, x(ah) + pad);
        vmin = std::min(vmin, x(av) - pad);
        vmax = std::max(vmax, x(av) + pad);
    };
    auto ellipseOf = [&](const LocateResult& r) {
        return projectedEllipse(r.position_cov_m2, ah, av);
    };
    const bool after = s.has_correction && usable(s.corrected);
    const bool before = usable(s.uncorrected);
    if (s.truth) grow(s.truth->position_m, 0.0);
    if (after) grow(s.corrected.position_m, kEllipse95 * ellipseOf(s.corrected).major_m);
    const double base = std::max(hmax - hmin, vmax - vmin);
    const double reach = std::max({std::abs(hmin), std::abs(hmax), std::abs(vmin), std::abs(vmax)});
    bool before_off = false;
    if (before) {
        const Eigen::Vector3d& x = s.uncorrected.position_m;
        before_off = (after || s.truth) && std::max(std::abs(x(ah)), std::abs(x(av))) > 3.0 * reach;
        if (!before_off) grow(x, kEllipse95 * std::min(ellipseOf(s.uncorrected).major_m, base));
    }
    Mapper m;
    m.plot = plot;
    m.h0 = 0.5 * (hmin + hmax);
    m.v0 = 0.5 * (vmin + vmax);
    const double span_h = (hmax - hmin) * 1.25, span_v = (vmax - vmin) * 1.25;
    m.scale = std::min(plot.width() / span_h, plot.height() / span_v);

    // Grid and tick labels.
    const double step = niceStep(std::max(plot.width(), plot.height()) / m.scale);
    p.setClipRect(plot);
    const double hl = m.h0 - plot.width() / (2 * m.scale), hr = m.h0 + plot.width() / (2 * m.scale);
    const double vb = m.v0 - plot.height() / (2 * m.scale),
                 vt = m.v0 + plot.height() / (2 * m.scale);
    p.setPen(QPen(QColor(232, 232, 232), 1));
    for (double h = std::ceil(hl / step) * step; h <= hr; h += step) p.drawLine(m(h, vb), m(h, vt));
    for (double v = std::ceil(vb / step) * step; v <= vt; v += step) p.drawLine(m(hl, v), m(hr, v));
    p.setClipping(false);
    p.setPen(Qt::black);
    for (double h = std::ceil(hl / step) * step; h <= hr; h += step) {
        const QPointF q = m(h, vb);
        p.drawText(QRectF(q.x() - 40, plot.bottom() + 2, 80, line), Qt::AlignHCenter, tickLabel(h));
    }
    for (double v = std::ceil(vb / step) * step; v <= vt; v += step) {
        const QPointF q = m(hl, v);
        p.drawText(QRectF(rect.left(), q.y() - line / 2, left - line * 0.3, line),
                   Qt::AlignRight | Qt::AlignVCenter, tickLabel(v));
    }
    p.drawText(QRectF(plot.left(), plot.bottom() + line, plot.width(), line), Qt::AlignCenter,
               tr("%1 (m)").arg(QChar(names[ah])));
    p.save();
    p.translate(rect.left() + line * 0.6, plot.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-60, -line / 2, 120, line), Qt::AlignCenter,
               tr("%1 (m)").arg(QChar(names[av])));
    p.restore();

    p.setClipRect(plot);
    // The array to scale: pairs joined, sensors numbered.
    p.setPen(QPen(kArray, 2));
    for (const GradientPair& g : geometry_.pairs) {
        const Eigen::Vector3d& a = geometry_.positions_m[static_cast<std::size_t>(g.plus)];
        const Eigen::Vector3d& b = geometry_.positions_m[static_cast<std::size_t>(g.minus)];
        p.drawLine(m(a(ah), a(av)), m(b(ah), b(av)));
    }
    p.setBrush(kArray);
    for (int i = 0; i < geometry_.sensorCount(); ++i) {
        const Eigen::Vector3d& x = geometry_.positions_m[static_cast<std::size_t>(i)];
        const QPointF q = m(x(ah), x(av));
        p.drawEllipse(q, 2.5, 2.5);
        if (!(av == 2 && (i == 1 || i == 3)))  // 2 and 4 sit on the centre in elevation
            p.drawText(q + QPointF(3, -3), QString::number(i + 1));
    }

    auto drawEstimate = [&](const LocateResult& r, const QColor& c, bool cross) {
        const QPointF q = m(r.position_m(ah), r.position_m(av));
        const Ellipse2D e = ellipseOf(r);
        if (std::isfinite(e.major_m) && e.major_m > 0.0) {
            p.save();
            p.translate(q);
            p.rotate(-e.angle_rad * 180.0 / M_PI);  // screen v points down
            QColor fill = c;
            fill.setAlpha(40);
            p.setBrush(fill);
            p.setPen(QPen(c, 1.2, Qt::DashLine));
            p.drawEllipse(QPointF(0, 0), kEllipse95 * e.major_m * m.scale,
                          kEllipse95 * e.minor_m * m.scale);
            p.restore();
        }
        p.setPen(QPen(c, 2));
        p.setBrush(Qt::NoBrush);
        if (cross) {
            p.drawLine(q + QPointF(-5, -5), q + QPointF(5, 5));
            p.drawLine(q + QPointF(-5, 5), q + QPointF(5, -5));
        } else {
            p.drawEllipse(q, 7.0, 7.0);
        }
    };
    if (s.truth) {
        const QPointF q = m(s.truth->position_m(ah), s.truth->position_m(av));
        QPainterPath star;
        star.moveTo(q + QPointF(0, -4));
        star.lineTo(q + QPointF(4, 0));
        star.lineTo(q + QPointF(0, 4));
        star.lineTo(q + QPointF(-4, 0));
        star.closeSubpath();
        p.setPen(QPen(kTruth, 1.5));
        p.setBrush(Qt::NoBrush);
        p.drawPath(star);
    }
    if (before && !before_off) drawEstimate(s.uncorrected, kBefore, true);
    if (after) drawEstimate(s.corrected, kAfter, false);
    p.setClipping(false);
    if (before && before_off) {  // arrow from the centre towards the far estimate
        const Eigen::Vector3d& x = s.uncorrected.position_m;
        const QPointF c = plot.center();
        QPointF d(x(ah), -x(av));
        d /= std::max(1e-12, std::hypot(d.x(), d.y()));
        const double len = 0.45 * std::min(plot.width(), plot.height());
        const QPointF tip = c + d * len;
        p.setPen(QPen(kBefore, 2));
        p.drawLine(c + d * (len * 0.6), tip);
        const QPointF n(-d.y(), d.x());
        p.drawLine(tip, tip - d * 8 + n * 5);
        p.drawLine(tip, tip - d * 8 - n * 5);
        p.drawText(
            QRectF(tip.x() - 80, tip.y() + (d.y() > 0 ? -line * 1.2 : 2), 160, line),
            Qt::AlignCenter,
            tr("uncorrected: (%1, %2) off scale").arg(x(ah), 0, 'f', 2).arg(x(av), 0, 'f', 2));
    }

    double y = plot.top() + 4;
    for (const auto& [label, colour] : legend()) {
        p.setPen(colour);
        p.drawText(QRectF(plot.left() + 6, y, plot.width() - 12, line), Qt::AlignLeft, label);
        y += line;
    }
}

std::vector<std::pair<QString, QColor>> PositioningView::legend() const {
    std::vector<std::pair<QString, QColor>> out;
    if (!summary_) return out;
    const PositioningSummary& s = *summary_;
    if (usable(s.uncorrected))
        out.emplace_back(s.has_correction ? tr("x  before correction") : tr("x  uncorrected"),
                         kBefore);
    if (s.has_correction && usable(s.corrected))
        out.emplace_back(tr("o  after correction"), kAfter);
    if (s.truth) out.emplace_back(tr("<> true position"), kTruth);
    out.emplace_back(tr("shaded: 95 % ellipse"), QColor(110, 110, 110));
    return out;
}

}  // namespace tensorcal::ui
