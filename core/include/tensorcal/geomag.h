// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The main geomagnetic field from IGRF-14 (IAGA V-MOD, doi:10.5281/zenodo.14012302), for a
// scalar calibration's total field F (`tensorcal-cli calibrate --igrf`). The coefficients are
// compiled in (core/src/geomag/igrf14_coefficients.inc): no file is looked up at run time.
//
// Valid 1900.0 to 2030.0: linear in time between the five-year models, the 2025-30 secular
// variation after 2025.0, and nothing beyond 2030.0 (a date outside is refused, never
// extrapolated). IGRF is the core field only: crustal and local fields (a building's steel, a
// car) are not in it and can be hundreds of nT indoors.
#include <string>
#include <string_view>

#include "tensorcal/status.h"

namespace tensorcal {

// A place and a day: geodetic WGS84 latitude (-90..90) and longitude (degrees, east
// positive), height above the ellipsoid in metres (-1e5..1e6: 100 km below to 1000 km above),
// and the UTC calendar date (1900-01-01 to 2030-01-01).
struct IgrfQuery {
    double lat_deg = 0.0;
    double lon_deg = 0.0;
    double alt_m = 0.0;
    int year = 2025, month = 1, day = 1;
    int max_degree = 13;  // truncation 1..13 (13 = the whole model; 1 = its dipole)
    bool operator==(const IgrfQuery&) const = default;
};

// The field at the query, in the local geodetic frame: north (X), east (Y), down (Z) and the
// total intensity F = |B|, all in nT. `status` is BadInput (a GeomagDateOutOfRange,
// GeomagLatitudeOutOfRange or GeomagAltitudeOutOfRange message) when the query is outside the
// model; the numbers are then 0.
struct IgrfResult {
    Status status;
    double north_nT = 0.0, east_nT = 0.0, down_nT = 0.0, total_nT = 0.0;
    double decimal_year = 0.0;  // the date as the model's time (see decimalYear)
};
IgrfResult igrfField(const IgrfQuery& query);

// The same at a geocentric point: radius in km, colatitude and longitude in degrees, time in
// decimal years. Components in the geocentric spherical frame: B_r (up), B_theta (south),
// B_phi (east), nT. For the closed-form checks; the calibration uses igrfField.
struct IgrfSpherical {
    Status status;
    double r_nT = 0.0, theta_nT = 0.0, phi_nT = 0.0;
};
IgrfSpherical igrfFieldGeocentric(double radius_km, double colat_deg, double lon_deg,
                                  double decimal_year, int max_degree = 13);

// The Gauss coefficient g_n^m (h = false) or h_n^m (h = true) in nT at a decimal year in
// [1900, 2030]: the table's value at an epoch, linear between. NaN outside (or a bad n, m).
double igrfCoefficient(int n, int m, bool h, double decimal_year);

// A date as a decimal year: year + (day of the year - 1) / (days in that year), as the NOAA
// and BGS calculators count it (2026-07-02 is 2026.4986). False for a day that does not exist.
bool decimalYear(int year, int month, int day, double* out);

// "LAT,LON,ALT_M,YYYY-MM-DD" (the --igrf option): false with `why` naming the bad part for
// malformed text, a latitude outside -90..90, a longitude outside -180..360, a height outside
// the range above, a date that does not exist or lies outside 1900-01-01..2030-01-01.
bool parseIgrfQuery(std::string_view text, IgrfQuery* out, std::string* why);
// The query's date as "YYYY-MM-DD" (the calibration file's "igrf": {"date"}).
std::string igrfDateText(const IgrfQuery& query);
// The date part alone ("YYYY-MM-DD"), with the same checks: false (why) when malformed.
bool parseIgrfDate(std::string_view text, IgrfQuery* out, std::string* why);

}  // namespace tensorcal
