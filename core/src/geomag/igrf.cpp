// SPDX-License-Identifier: GPL-3.0-or-later
// IGRF-14 synthesis: WGS84 geodetic to geocentric, Schmidt semi-normalised associated Legendre
// functions by recursion, the field as the gradient of the internal potential, rotated back to
// the geodetic north-east-down frame.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "geomag/igrf_table.h"
#include "tensorcal/geomag.h"

namespace tensorcal {
namespace {

using geomag::IgrfTable;
using geomag::kIgrfMaxDegree;

constexpr double kRefRadius_km = 6371.2;  // IGRF reference radius
constexpr double kWgs84A_km = 6378.137;
constexpr double kWgs84F = 1.0 / 298.257223563;
constexpr double kMinAlt_m = -1e5, kMaxAlt_m = 1e6;
constexpr double kDeg = std::numbers::pi / 180.0;

Status badInput(MessageCode code, std::vector<MessageArg> args) {
    return Status::error(StatusCode::BadInput, makeMessage(code, std::move(args)));
}

bool leap(int y) {
    return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
}

int daysIn(int y, int m) {
    static constexpr std::array<int, 12> kDays{31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    return m == 2 && leap(y) ? 29 : kDays[static_cast<std::size_t>(m - 1)];
}

// P[n][m] and dP[n][m] / d theta, Schmidt semi-normalised, at colatitude theta.
struct Legendre {
    double P[kIgrfMaxDegree + 1][kIgrfMaxDegree + 1] = {};
    double dP[kIgrfMaxDegree + 1][kIgrfMaxDegree + 1] = {};
};

Legendre legendre(double c, double s, int nmax) {
    Legendre L;
    L.P[0][0] = 1.0;
    if (nmax >= 1) {
        L.P[1][1] = s;
        L.dP[1][1] = c;
    }
    for (int n = 2; n <= nmax; ++n) {  // sectoral: P_n^n = sqrt((2n-1)/2n) sin P_(n-1)^(n-1)
        const double k = std::sqrt((2.0 * n - 1.0) / (2.0 * n));
        L.P[n][n] = k * s * L.P[n - 1][n - 1];
        L.dP[n][n] = k * (c * L.P[n - 1][n - 1] + s * L.dP[n - 1][n - 1]);
    }
    for (int m = 0; m <= nmax; ++m)
        for (int n = m + 1; n <= nmax; ++n) {
            const double a = 2.0 * n - 1.0;
            const double b = n - 1 >= m ? std::sqrt(double((n - 1) * (n - 1) - m * m)) : 0.0;
            const double d = std::sqrt(double(n * n - m * m));
            const double p2 = n >= m + 2 ? L.P[n - 2][m] : 0.0;
            const double dp2 = n >= m + 2 ? L.dP[n - 2][m] : 0.0;
            L.P[n][m] = (a * c * L.P[n - 1][m] - b * p2) / d;
            L.dP[n][m] = (a * (c * L.dP[n - 1][m] - s * L.P[n - 1][m]) - b * dp2) / d;
        }
    return L;
}

}  // namespace

double igrfCoefficient(int n, int m, bool h, double decimal_year) {
    std::vector<double> g, hh;
    if (n < 1 || n > kIgrfMaxDegree || m < 0 || m > n ||
        !geomag::igrfCoefficientsAt(decimal_year, &g, &hh))
        return std::nan("");
    return (h ? hh : g)[static_cast<std::size_t>(IgrfTable::index(n, m))];
}

IgrfSpherical igrfFieldGeocentric(double radius_km, double colat_deg, double lon_deg, double t,
                                  int max_degree) {
    IgrfSpherical out;
    std::vector<double> g, h;
    if (!std::isfinite(t) || !geomag::igrfCoefficientsAt(t, &g, &h)) {
        char text[32];
        std::snprintf(text, sizeof text, "%.4f", t);
        out.status = badInput(MessageCode::GeomagDateOutOfRange,
                              {MessageArg::str("date", text), MessageArg::str("first", "1900.0"),
                               MessageArg::str("last", "2030.0")});
        return out;
    }
    if (!(radius_km > 0.0) || !std::isfinite(colat_deg) || !std::isfinite(lon_deg) ||
        max_degree < 1 || max_degree > kIgrfMaxDegree) {
        out.status = Status::error(StatusCode::BadInput, "IGRF: bad geocentric point or degree");
        return out;
    }
    const double theta = colat_deg * kDeg, phi = lon_deg * kDeg;
    const double c = std::cos(theta);
    // At a pole P_n^m / sin(theta) has a finite limit; a sine of 1e-12 reaches it to 1e-24.
    const double s = std::max(std::abs(std::sin(theta)), 1e-12);
    const Legendre L = legendre(c, s, max_degree);
    const double ratio = kRefRadius_km / radius_km;
    double rn = ratio * ratio;  // (a/r)^(n+2), n = 0
    double br = 0.0, bt = 0.0, bp = 0.0;
    for (int n = 1; n <= max_degree; ++n) {
        rn *= ratio;
        for (int m = 0; m <= n; ++m) {
            const std::size_t k = static_cast<std::size_t>(IgrfTable::index(n, m));
            const double cm = std::cos(m * phi), sm = std::sin(m * phi);
            const double gh = g[k] * cm + h[k] * sm;
            br += (n + 1) * rn * gh * L.P[n][m];
            bt -= rn * gh * L.dP[n][m];
            bp += m * rn * (g[k] * sm - h[k] * cm) * L.P[n][m] / s;
        }
    }
    out.r_nT = br;
    out.theta_nT = bt;
    out.phi_nT = bp;
    return out;
}

bool decimalYear(int year, int month, int day, double* out) {
    if (month < 1 || month > 12 || day < 1 || day > daysIn(year, month)) return false;
    int doy = day;
    for (int m = 1; m < month; ++m) doy += daysIn(year, m);
    *out = year + (doy - 1.0) / (leap(year) ? 366.0 : 365.0);
    return true;
}

IgrfResult igrfField(const IgrfQuery& q) {
    IgrfResult res;
    if (!(q.lat_deg >= -90.0 && q.lat_deg <= 90.0)) {
        res.status = badInput(MessageCode::GeomagLatitudeOutOfRange,
                              {MessageArg::num("lat", q.lat_deg, "deg", 6)});
        return res;
    }
    if (!(q.alt_m >= kMinAlt_m && q.alt_m <= kMaxAlt_m)) {
        res.status = badInput(MessageCode::GeomagAltitudeOutOfRange,
                              {MessageArg::num("alt", q.alt_m, "m", 6)});
        return res;
    }
    if (!std::isfinite(q.lon_deg)) {
        res.status = Status::error(StatusCode::BadInput, "IGRF: the longitude is not a number");
        return res;
    }
    double t = 0.0;
    if (!decimalYear(q.year, q.month, q.day, &t) || t < 1900.0 || t > 2030.0) {
        res.status =
            badInput(MessageCode::GeomagDateOutOfRange, {MessageArg::str("date", igrfDateText(q)),
                                                         MessageArg::str("first", "1900-01-01"),
                                                         MessageArg::str("last", "2030-01-01")});
        return res;
    }
    // WGS84 geodetic (lat, height) to geocentric radius and latitude.
    const double e2 = kWgs84F * (2.0 - kWgs84F);
    const double lat = q.lat_deg * kDeg, h_km = q.alt_m * 1e-3;
    const double sl = std::sin(lat), cl = std::cos(lat);
    const double N = kWgs84A_km / std::sqrt(1.0 - e2 * sl * sl);
    const double rho = (N + h_km) * cl, z = (N * (1.0 - e2) + h_km) * sl;
    const double r = std::hypot(rho, z);
    const double lat_c = std::atan2(z, rho);
    const IgrfSpherical sph =
        igrfFieldGeocentric(r, 90.0 - lat_c / kDeg, q.lon_deg, t, q.max_degree);
    if (!sph.status.ok()) {
        res.status = sph.status;
        return res;
    }
    // Geocentric north and down, turned by (geodetic - geocentric latitude) into geodetic.
    const double xc = -sph.theta_nT, zc = -sph.r_nT;
    const double d = lat - lat_c, cd = std::cos(d), sd = std::sin(d);
    res.north_nT = xc * cd + zc * sd;
    res.east_nT = sph.phi_nT;
    res.down_nT = zc * cd - xc * sd;
    res.total_nT = std::sqrt(res.north_nT * res.north_nT + res.east_nT * res.east_nT +
                             res.down_nT * res.down_nT);
    res.decimal_year = t;
    return res;
}

std::string igrfDateText(const IgrfQuery& q) {
    char text[48];
    std::snprintf(text, sizeof text, "%04d-%02d-%02d", q.year, q.month, q.day);
    return text;
}

namespace {

bool parseNumber(std::string_view s, double* out) {
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
    while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    if (s.empty()) return false;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), *out);
    return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(*out);
}

bool parseInt(std::string_view s, int digits, int* out) {
    if (static_cast<int>(s.size()) != digits) return false;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), *out);
    return r.ec == std::errc() && r.ptr == s.data() + s.size() && *out >= 0;
}

}  // namespace

bool parseIgrfDate(std::string_view text, IgrfQuery* out, std::string* why) {
    while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
    while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
    int y = 0, m = 0, d = 0;
    double t = 0.0;
    const std::string shown(text);
    if (text.size() != 10 || text[4] != '-' || text[7] != '-' ||
        !parseInt(text.substr(0, 4), 4, &y) || !parseInt(text.substr(5, 2), 2, &m) ||
        !parseInt(text.substr(8, 2), 2, &d)) {
        *why = "date '" + shown + "' is not YYYY-MM-DD";
        return false;
    }
    if (!decimalYear(y, m, d, &t)) {
        *why = "date '" + shown + "' does not exist";
        return false;
    }
    if (t < 1900.0 || t > 2030.0) {
        *why = "date " + shown +
               " is outside IGRF-14 (1900-01-01 to 2030-01-01; the model is not extrapolated)";
        return false;
    }
    out->year = y;
    out->month = m;
    out->day = d;
    return true;
}

bool parseIgrfQuery(std::string_view text, IgrfQuery* out, std::string* why) {
    std::array<std::string_view, 4> part;
    std::size_t count = 0;
    while (count < 4) {
        const std::size_t comma = text.find(',');
        part[count++] = text.substr(0, comma);
        if (comma == std::string_view::npos) {
            text = {};
            break;
        }
        text.remove_prefix(comma + 1);
    }
    if (count != 4 || !text.empty()) {
        *why = "expected LAT,LON,ALT_M,YYYY-MM-DD (4 comma-separated fields)";
        return false;
    }
    IgrfQuery q;
    if (!parseNumber(part[0], &q.lat_deg) || q.lat_deg < -90.0 || q.lat_deg > 90.0) {
        *why = "latitude '" + std::string(part[0]) + "' is not a number in -90..90 degrees";
        return false;
    }
    if (!parseNumber(part[1], &q.lon_deg) || q.lon_deg < -180.0 || q.lon_deg > 360.0) {
        *why = "longitude '" + std::string(part[1]) + "' is not a number in -180..360 degrees";
        return false;
    }
    if (!parseNumber(part[2], &q.alt_m) || q.alt_m < kMinAlt_m || q.alt_m > kMaxAlt_m) {
        *why = "height '" + std::string(part[2]) +
               "' is not a number in -100000..1000000 m above the WGS84 ellipsoid";
        return false;
    }
    if (!parseIgrfDate(part[3], &q, why)) return false;
    *out = q;
    return true;
}

}  // namespace tensorcal
