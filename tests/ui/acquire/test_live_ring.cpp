// SPDX-License-Identifier: GPL-3.0-or-later
// The live ring's decimation (block min/max pyramid) against a brute-force scan of what was
// pushed: the same points, in the same order, for windows that wrap the ring, with NaN
// gaps, ties and spikes; and the work stays bounded by the columns, not the window.
#include <QtTest>
#include <cmath>
#include <set>
#include <vector>

#include "session/ring_buffer.h"

using namespace tensorcal;
using namespace tensorcal::ui;

namespace {

constexpr int kChannel = channel::component(0, 0);  // sensor 1, x: float(b_nT[0].x())

// Sample i: integer values (so ties happen), a spike every 997 samples, and sensor 1 not
// measured in runs of 40 every 1500 samples (NaN, skipped by the plot).
Sample sampleAt(std::size_t i) {
    Sample s;
    s.t_s = 0.001 * static_cast<double>(i);
    if (i % 1500 < 40) return s;
    double x = std::round(50.0 * std::sin(0.01 * static_cast<double>(i)));
    if (i % 997 == 0) x += 1000.0;
    s.b_nT[0] = Eigen::Vector3d(x, 1.0, 2.0);
    return s;
}

struct Pushed {
    std::vector<double> t;
    std::vector<float> v;  // NaN = not measured
};

void pushRange(LiveRing& ring, Pushed& all, std::size_t from, std::size_t to) {
    std::vector<Sample> batch;
    for (std::size_t i = from; i < to; ++i) {
        batch.push_back(sampleAt(i));
        all.t.push_back(batch.back().t_s);
        all.v.push_back(static_cast<float>(batch.back().b_nT[0].x()));
        if (batch.size() == 33 || i + 1 == to) {  // batches like a 33 ms frame at 1 kHz
            ring.push(batch, crossGeometry(), ArrayCorrection{});
            batch.clear();
        }
    }
}

// The reference: the last `capacity` samples pushed, scanned sample by sample.
QVector<QPointF> bruteForce(const Pushed& all, std::size_t capacity, double t0, double t1,
                            int max_points) {
    const std::size_t first = all.t.size() > capacity ? all.t.size() - capacity : 0;
    std::size_t lo = first, hi = first;
    while (lo < all.t.size() && all.t[lo] < t0) ++lo;
    while (hi < all.t.size() && all.t[hi] < t1) ++hi;
    if (lo > first) --lo;
    hi = std::min(hi + 1, all.t.size());
    QVector<QPointF> out;
    if (hi <= lo) return out;
    const std::size_t n = hi - lo, buckets = static_cast<std::size_t>(max_points);
    if (n <= 2 * buckets) {
        for (std::size_t i = lo; i < hi; ++i)
            if (!std::isnan(all.v[i])) out.append(QPointF(all.t[i], all.v[i]));
        return out;
    }
    for (std::size_t b = 0; b < buckets; ++b) {
        const std::size_t a = lo + n * b / buckets, e = lo + n * (b + 1) / buckets;
        std::size_t imin = e, imax = e;
        for (std::size_t i = a; i < e; ++i) {
            if (std::isnan(all.v[i])) continue;
            if (imin == e || all.v[i] < all.v[imin]) imin = i;
            if (imax == e || all.v[i] > all.v[imax]) imax = i;
        }
        if (imin == e) continue;
        std::set<std::size_t> keep = {imin, imax};            // ordered, without duplicates
        if (b == 0 && !std::isnan(all.v[a])) keep.insert(a);  // the curve reaches both edges
        if (b + 1 == buckets && !std::isnan(all.v[e - 1])) keep.insert(e - 1);
        for (std::size_t i : keep) out.append(QPointF(all.t[i], all.v[i]));
    }
    return out;
}

bool samePoints(const QVector<QPointF>& a, const QVector<QPointF>& b, QString* why) {
    if (a.size() != b.size()) {
        *why = QStringLiteral("%1 points, expected %2").arg(a.size()).arg(b.size());
        return false;
    }
    for (qsizetype i = 0; i < a.size(); ++i)
        if (a[i] != b[i]) {
            *why = QStringLiteral("point %1: (%2, %3), expected (%4, %5)")
                       .arg(i)
                       .arg(a[i].x())
                       .arg(a[i].y())
                       .arg(b[i].x())
                       .arg(b[i].y());
            return false;
        }
    return true;
}

}  // namespace

class TestLiveRing : public QObject {
    Q_OBJECT
  private slots:
    void decimationMatchesBruteForce() {
        // A capacity that is not a multiple of any block size, wrapped several times.
        constexpr std::size_t kCapacity = 50'000 + 123;
        LiveRing ring(kCapacity);
        Pushed all;
        qsizetype compared = 0;
        for (std::size_t pushed : {20'000u, 71'000u, 187'654u}) {
            pushRange(ring, all, all.t.size(), pushed);
            const double last = all.t.back();
            struct Case {
                double t0, t1;
                int points;
            };
            const Case cases[] = {
                {last - 10.0, last, 1280},       // a 10 s window, ~8 samples per column
                {last - 30.0, last, 1280},       // 30 s
                {last - 45.0, last, 997},        // most of the ring, odd column count
                {-1.0, last + 1.0, 640},         // everything in the ring
                {last - 40.0, last - 3.3, 100},  // not at the live edge, ~370 per column
                {last - 0.5, last, 1280},        // few samples: every point, no decimation
                {last - 44.0, last - 43.9, 7},   // 100 samples in 7 columns
            };
            for (const Case& c : cases) {
                QVector<QPointF> got;
                ring.visible(kChannel, c.t0, c.t1, c.points, got);
                const QVector<QPointF> want = bruteForce(all, kCapacity, c.t0, c.t1, c.points);
                QString why;
                QVERIFY2(samePoints(got, want, &why),
                         qPrintable(QStringLiteral("pushed %1, [%2, %3] in %4: %5")
                                        .arg(pushed)
                                        .arg(c.t0)
                                        .arg(c.t1)
                                        .arg(c.points)
                                        .arg(why)));
                compared += got.size();
            }
        }
        QVERIFY(compared > 15'000);  // not vacuous: most windows have points
    }

    void spikesSurviveDecimation() {
        LiveRing ring(300'000);
        Pushed all;
        pushRange(ring, all, 0, 300'000);
        QVector<QPointF> got;
        ring.visible(kChannel, 0.0, 300.0, 640, got);
        QVERIFY(got.size() <= 2 * 640 + 2);
        // The curve ends at the newest sample, not at an extreme of the last column.
        QCOMPARE(got.back(), QPointF(all.t.back(), all.v.back()));
        // Every spike (value >= 950) of the window is drawn, at its own time.
        int spikes = 0;
        for (std::size_t i = 0; i < all.v.size(); ++i) {
            if (!(all.v[i] >= 950.0f)) continue;
            ++spikes;
            const QPointF p(all.t[i], all.v[i]);
            QVERIFY2(got.contains(p), qPrintable(QStringLiteral("spike at %1").arg(all.t[i])));
        }
        QCOMPARE(spikes, 296);  // 301 multiples of 997 below 300'000, 5 of them in NaN runs
    }

    void workIsBoundedByColumnsNotWindow() {
        // 600 s at 1 kHz: a 10 s and a 600 s window cost about the same, far below a scan.
        LiveRing ring(600'000);
        Pushed all;
        pushRange(ring, all, 0, 600'000);
        QVector<QPointF> out;
        const std::size_t ten = ring.visible(kChannel, 590.0, 600.0, 1280, out);
        const std::size_t whole = ring.visible(kChannel, 0.0, 600.0, 1280, out);
        // Per column at most 15 raw values + 15 blocks per level on each side, plus the
        // 4096-blocks inside: (6 * 15) * 1280 + 600'000 / 4096 reads at worst.
        QVERIFY2(whole <= 90 * 1280 + 600'000 / 4096,
                 qPrintable(QStringLiteral("%1 reads").arg(whole)));
        QVERIFY2(whole < 600'000 / 4, qPrintable(QStringLiteral("%1 reads").arg(whole)));
        QVERIFY2(ten <= 90 * 1280, qPrintable(QStringLiteral("%1 reads").arg(ten)));
    }

    void clearStartsAfresh() {
        LiveRing ring(1000);
        Pushed all;
        pushRange(ring, all, 0, 2500);
        ring.clear(3000);
        QCOMPARE(ring.size(), std::size_t(0));
        QCOMPARE(ring.capacity(), std::size_t(3000));
        Pushed again;
        pushRange(ring, again, 0, 2900);
        QVector<QPointF> got;
        ring.visible(kChannel, 0.0, 3.0, 50, got);
        QString why;
        QVERIFY2(samePoints(got, bruteForce(again, 3000, 0.0, 3.0, 50), &why), qPrintable(why));
    }
};

QTEST_MAIN(TestLiveRing)
#include "test_live_ring.moc"
