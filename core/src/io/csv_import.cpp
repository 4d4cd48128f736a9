// SPDX-License-Identifier: GPL-3.0-or-later
// Another program's CSV as a tensorcal log. Column roles come from the header (or the
// options); every cell is checked, and a bad one is named by file and line.
#include "tensorcal/csv_import.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "tensorcal/log_io.h"

namespace tensorcal {
namespace {

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
    return s;
}

void splitCells(std::string_view line, char delimiter, std::vector<std::string_view>* cells) {
    cells->clear();
    std::size_t start = 0;
    for (;;) {
        const std::size_t end = line.find(delimiter, start);
        cells->push_back(
            trim(line.substr(start, end == std::string_view::npos ? line.npos : end - start)));
        if (end == std::string_view::npos) break;
        start = end + 1;
    }
}

// The unit a column's name ends with ("mag_x_uT", "Bx [nT]", "mx (G)"), and the name without it.
struct NamedColumn {
    std::string base;  // lower case, unit and separators removed
    std::string unit;  // as written, or empty
};

NamedColumn splitUnit(std::string_view name) {
    std::string s(name);
    while (!s.empty() && (s.back() == ')' || s.back() == ']' || s.back() == ' ')) s.pop_back();
    const std::size_t cut = s.find_last_of("_ ([");
    if (cut != std::string::npos && cut + 1 < s.size()) {
        const std::string unit = s.substr(cut + 1);
        if (nanoteslaPerUnit(unit) > 0.0) {
            std::string base = s.substr(0, cut);
            while (!base.empty() && (base.back() == '_' || base.back() == ' ' ||
                                     base.back() == '(' || base.back() == '['))
                base.pop_back();
            return {lower(base), unit};
        }
    }
    return {lower(s), {}};
}

// A field component's prefix: "mag_x" -> "mag", "mx" -> "m", "b1x" -> "b1"; empty when the
// name is not one (acc_x, gyr_x and ax are not).
std::optional<std::pair<std::string, int>> fieldComponent(const std::string& base) {
    if (base.empty()) return std::nullopt;
    const char last = base.back();
    const int axis = last == 'x' ? 0 : last == 'y' ? 1 : last == 'z' ? 2 : -1;
    if (axis < 0) return std::nullopt;
    std::string prefix = base.substr(0, base.size() - 1);
    while (!prefix.empty() &&
           (prefix.back() == '_' || prefix.back() == ' ' || prefix.back() == '.'))
        prefix.pop_back();
    const bool magnetic = prefix == "m" || prefix == "b" ||
                          prefix.find("mag") != std::string::npos ||
                          prefix.find("field") != std::string::npos ||
                          (prefix.size() == 2 && prefix[0] == 'b' && std::isdigit(prefix[1]));
    if (!magnetic) return std::nullopt;
    return std::make_pair(prefix, axis);
}

// Seconds per unit a time column's name says ("stamp_ms", "time (s)", "t_us", "seconds"); 0
// when it names no unit.
double timeUnitOfName(const std::string& l) {
    if (l == "seconds" || l == "sec") return 1.0;
    std::string s = l;
    while (!s.empty() && (s.back() == ')' || s.back() == ']' || s.back() == ' ')) s.pop_back();
    const std::size_t cut = s.find_last_of("_ ([");
    if (cut == std::string::npos || cut == 0) return 0.0;
    const std::string unit = s.substr(cut + 1);
    if (unit == "s") return 1.0;
    if (unit == "ms") return 1e-3;
    if (unit == "us" || unit == "\xC2\xB5s" || unit == "\xCE\xBCs") return 1e-6;
    return 0.0;
}

std::string timeUnitText(double scale_s) {
    return scale_s == 1.0 ? "s" : scale_s == 1e-3 ? "ms" : "us";
}

bool isTimeName(const std::string& l) {
    static const char* const names[] = {"t",        "t_s",       "time",     "time_s", "time (s)",
                                        "t_ms",     "timestamp", "seconds",  "sec",    "t [s]",
                                        "time [s]", "time_ms",   "time (ms)"};
    return std::find(std::begin(names), std::end(names), l) != std::end(names);
}

struct Plan {
    std::vector<std::array<int, 3>> field;  // column indices per sensor
    std::string unit;
    double scale = 1.0;   // nT per unit
    int scale_pow10 = 0;  // scale = 10^scale_pow10 (every unit taken is a power of ten)
    int time = -1;
    double time_scale_s = 1.0;
    std::array<int, 4> attitude = {-1, -1, -1, -1};
    int temperature = -1;
    int needed = 0;  // cells a row must have
};

Status usage(const std::string& name, const std::string& what) {
    return Status::error(StatusCode::BadInput, name + ": " + what);
}

std::string columnList(const std::vector<std::string>& header) {
    std::string out;
    for (std::size_t i = 0; i < header.size() && i < 40; ++i) out += (i ? ", " : "") + header[i];
    if (header.size() > 40) out += ", ...";
    return out;
}

Status findColumn(const std::vector<std::string>& header, const std::string& wanted,
                  const std::string& name, int* index) {
    const auto it = std::find(header.begin(), header.end(), wanted);
    if (it == header.end())
        return usage(
            name, "no column '" + wanted + "' in the header (columns: " + columnList(header) + ")");
    *index = static_cast<int>(it - header.begin());
    return Status::success();
}

Status autoField(const std::vector<std::string>& header, const std::string& name, Plan* plan) {
    // prefix -> (axis columns, unit); in header order of first appearance.
    std::vector<std::string> order;
    std::map<std::string, std::array<int, 3>> triples;
    for (std::size_t i = 0; i < header.size(); ++i) {
        const NamedColumn c = splitUnit(header[i]);
        const auto comp = fieldComponent(c.base);
        if (!comp) continue;
        auto [it, fresh] = triples.try_emplace(comp->first, std::array<int, 3>{-1, -1, -1});
        if (fresh) order.push_back(comp->first);
        it->second[comp->second] = static_cast<int>(i);
    }
    std::vector<std::string> complete;
    for (const std::string& p : order) {
        const auto& cols = triples[p];
        if (cols[0] >= 0 && cols[1] >= 0 && cols[2] >= 0) complete.push_back(p);
    }
    if (complete.size() != 1 && complete.size() != 4)
        return usage(name, "found " + std::to_string(complete.size()) +
                               " x,y,z field column triples (one or four are needed): name them "
                               "with --field X,Y,Z (columns: " +
                               columnList(header) + ")");
    for (const std::string& p : complete) plan->field.push_back(triples[p]);
    return Status::success();
}

// Every field column's unit suffix must say the same (uT and µT do), and a --unit must not
// contradict one: a file in mixed units is refused, never scaled as one.
Status fieldUnit(const std::vector<std::string>& header, const CsvImportOptions& o,
                 const std::string& name, Plan* plan) {
    std::string first, first_column;
    for (const auto& cols : plan->field)
        for (int c : cols) {
            const std::string unit = splitUnit(header[static_cast<std::size_t>(c)]).unit;
            const bool same = first_column.empty() || unit == first ||
                              (!unit.empty() && !first.empty() &&
                               nanoteslaPerUnit(unit) == nanoteslaPerUnit(first));
            if (!same)
                return usage(name, "the field columns are in different units ('" + first_column +
                                       "' in " + (first.empty() ? "no unit" : first) + ", '" +
                                       header[static_cast<std::size_t>(c)] + "' in " +
                                       (unit.empty() ? "no unit" : unit) +
                                       "): convert them to one unit first");
            if (first_column.empty()) {
                first = unit;
                first_column = header[static_cast<std::size_t>(c)];
            }
        }
    plan->unit = first;
    if (!o.field_unit.empty()) {
        if (!first.empty() && nanoteslaPerUnit(o.field_unit) != nanoteslaPerUnit(first))
            return usage(name, "--unit " + o.field_unit + " contradicts the column '" +
                                   first_column + "', which says " + first +
                                   ": leave --unit out, or name columns without a unit");
        plan->unit = o.field_unit;
    }
    return Status::success();
}

// --field naming one column twice (mx,mx,mx) would read one axis as three.
Status distinctFieldColumns(const Plan& plan, const std::vector<std::string>& header,
                            const std::string& name) {
    std::vector<int> seen;
    for (const auto& cols : plan.field)
        for (int c : cols) {
            if (std::find(seen.begin(), seen.end(), c) != seen.end())
                return usage(name, "--field names the column '" +
                                       header[static_cast<std::size_t>(c)] +
                                       "' more than once: give each axis its own column");
            seen.push_back(c);
        }
    return Status::success();
}

// The time column's unit: its name's suffix (stamp_ms) or the options', never two that differ.
Status timeUnit(const std::string& column, const CsvImportOptions& o, const std::string& name,
                Plan* plan) {
    const double named = timeUnitOfName(lower(column));
    if (o.time_scale_s > 0.0 && named > 0.0 && o.time_scale_s != named)
        return usage(name, "--time-unit " + timeUnitText(o.time_scale_s) +
                               " contradicts the time column '" + column + "', which says " +
                               timeUnitText(named) + ": leave --time-unit out");
    plan->time_scale_s = o.time_scale_s > 0.0 ? o.time_scale_s : named > 0.0 ? named : 1.0;
    return Status::success();
}

Status makePlan(const std::vector<std::string>& header, const CsvImportOptions& o,
                const std::string& name, Plan* plan) {
    if (!o.field_columns.empty()) {
        if (o.field_columns.size() != 1 && o.field_columns.size() != 4)
            return usage(name, "give one --field triple (one sensor) or four (the cross), not " +
                                   std::to_string(o.field_columns.size()));
        for (const auto& triple : o.field_columns) {
            std::array<int, 3> cols{};
            for (int a = 0; a < 3; ++a)
                if (Status s = findColumn(header, triple[a], name, &cols[a]); !s.ok()) return s;
            plan->field.push_back(cols);
        }
        if (Status s = distinctFieldColumns(*plan, header, name); !s.ok()) return s;
    } else if (Status s = autoField(header, name, plan); !s.ok()) {
        return s;
    }
    if (Status s = fieldUnit(header, o, name, plan); !s.ok()) return s;
    plan->scale = nanoteslaPerUnit(plan->unit);
    plan->scale_pow10 =
        plan->scale > 0.0 ? static_cast<int>(std::lround(std::log10(plan->scale))) : 0;
    if (plan->unit.empty())
        return usage(name,
                     "the field's unit is not in the column names: give --unit (nT, uT, mT, "
                     "T, G or mG)");
    if (!(plan->scale > 0.0))
        return usage(name, "unknown field unit '" + plan->unit + "' (nT, uT, mT, T, G or mG)");

    if (!o.time_column.empty()) {
        if (Status s = findColumn(header, o.time_column, name, &plan->time); !s.ok()) return s;
    } else {
        for (std::size_t i = 0; i < header.size() && plan->time < 0; ++i)
            if (isTimeName(lower(header[i]))) plan->time = static_cast<int>(i);
    }
    if (plan->time >= 0)
        if (Status s = timeUnit(header[static_cast<std::size_t>(plan->time)], o, name, plan);
            !s.ok())
            return s;
    if (o.rate_Hz != 0.0 && !(std::isfinite(o.rate_Hz) && o.rate_Hz > 0.0))
        return usage(name,
                     "the sample rate must be finite and > 0 Hz, got " + formatNumber(o.rate_Hz));
    // One clock: a time column and a rate, or a unit for a time column there is not, contradict.
    if (plan->time >= 0 && o.rate_Hz > 0.0)
        return usage(name, "the sample rate " + formatNumber(o.rate_Hz) +
                               " Hz and the time column '" +
                               header[static_cast<std::size_t>(plan->time)] +
                               "' are two clocks: leave the rate out (the column's times are "
                               "used) or name another --time");
    if (plan->time < 0 && o.time_scale_s > 0.0 && o.rate_Hz > 0.0)
        return usage(name, "a time unit is given but there is no time column (t = row / " +
                               formatNumber(o.rate_Hz) + " Hz): leave --time-unit out");
    if (plan->time < 0 && !(o.rate_Hz > 0.0))
        return usage(name,
                     "no time column (t, t_s, time, timestamp): give --time COLUMN or the "
                     "sample rate with --rate-Hz");
    if (!o.attitude_columns[0].empty())
        for (int k = 0; k < 4; ++k)
            if (Status s = findColumn(header, o.attitude_columns[k], name, &plan->attitude[k]);
                !s.ok())
                return s;
    if (!o.temperature_column.empty())
        if (Status s = findColumn(header, o.temperature_column, name, &plan->temperature); !s.ok())
            return s;
    int needed = std::max(plan->time, plan->temperature);
    for (const auto& cols : plan->field) needed = std::max({needed, cols[0], cols[1], cols[2]});
    for (int c : plan->attitude) needed = std::max(needed, c);
    plan->needed = needed + 1;
    return Status::success();
}

std::string describe(const Plan& plan, const std::vector<std::string>& header, double rate_Hz) {
    std::ostringstream out;
    out << "t <- "
        << (plan.time >= 0 ? header[plan.time] : "row / " + formatNumber(rate_Hz) + " Hz");
    static const char axes[] = {'x', 'y', 'z'};
    for (std::size_t i = 0; i < plan.field.size(); ++i)
        for (int a = 0; a < 3; ++a)
            out << "; b" << i + 1 << axes[a] << " <- " << header[plan.field[i][a]];
    out << " (" << plan.unit << ", x " << formatNumber(plan.scale) << " to nT)";
    if (plan.attitude[0] >= 0)
        out << "; q <- " << header[plan.attitude[0]] << "," << header[plan.attitude[1]] << ","
            << header[plan.attitude[2]] << "," << header[plan.attitude[3]];
    if (plan.temperature >= 0) out << "; temp_C <- " << header[plan.temperature];
    return out.str();
}

// A short decimal times a power of ten, to the nearest double of the exact product: 42.7047 uT
// is 42704.7 nT, where 42.7047 * 1000 would be 42704.700000000004 and bloat every row.
// False for forms it does not take (an exponent, more than 15 digits): multiply then.
bool scaledDecimal(std::string_view c, int pow10, double* out) {
    std::size_t i = 0;
    const bool negative = i < c.size() && c[i] == '-';
    if (i < c.size() && (c[i] == '-' || c[i] == '+')) ++i;
    std::int64_t mantissa = 0;
    int digits = 0, decimals = 0;
    bool point = false;
    for (; i < c.size(); ++i) {
        if (c[i] == '.' && !point) {
            point = true;
            continue;
        }
        if (c[i] < '0' || c[i] > '9' || ++digits > 15) return false;
        mantissa = mantissa * 10 + (c[i] - '0');
        decimals += point;
    }
    if (digits == 0) return false;
    static constexpr double kPow10[] = {1e0, 1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7, 1e8,
                                        1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16};
    const int shift = pow10 - decimals;
    if (shift > 16 || shift < -16) return false;
    const double m = static_cast<double>(mantissa);  // exact: at most 15 digits
    const double v = shift >= 0 ? m * kPow10[shift] : m / kPow10[-shift];  // one rounding
    *out = negative ? -v : v;
    return true;
}

// One data row into `s`; an empty string when it is good, else why not.
std::string parseRow(const std::vector<std::string_view>& cells, const Plan& plan, std::int64_t row,
                     double rate_Hz, Sample* s) {
    if (static_cast<int>(cells.size()) < plan.needed)
        return std::to_string(cells.size()) + " cells, " + std::to_string(plan.needed) + " needed";
    auto number = [&](int column, double* out) -> std::string {
        const std::string_view c = cells[static_cast<std::size_t>(column)];
        if (c.empty()) return "empty cell in column " + std::to_string(column + 1);
        const char* first = c.data();
        if (*first == '+') ++first;
        const auto r = std::from_chars(first, c.data() + c.size(), *out);
        if (r.ec != std::errc() || r.ptr != c.data() + c.size() || !std::isfinite(*out)) {
            std::string why = "'";  // built by append: GCC 12 warns (-Wrestrict) on "'" + str
            why.append(c.substr(0, 40)).append("' in column ");
            why.append(std::to_string(column + 1)).append(" is not a number");
            return why;
        }
        return {};
    };
    double v = 0.0;
    if (plan.time >= 0) {
        if (std::string e = number(plan.time, &v); !e.empty()) return e;
        s->t_s = v * plan.time_scale_s;
    } else {
        s->t_s = static_cast<double>(row) / rate_Hz;
    }
    for (std::size_t i = 0; i < plan.field.size(); ++i)
        for (int a = 0; a < 3; ++a) {
            if (std::string e = number(plan.field[i][a], &v); !e.empty()) return e;
            const std::string_view cell = cells[static_cast<std::size_t>(plan.field[i][a])];
            if (!scaledDecimal(cell, plan.scale_pow10, &v)) v *= plan.scale;
            if (std::abs(v) > kMaxLogValue)
                return "field " + formatNumber(v) + " nT is beyond the log's range";
            s->b_nT[i](a) = v;
        }
    if (plan.attitude[0] >= 0) {
        int empty = 0;
        for (int k = 0; k < 4; ++k)
            empty += cells[static_cast<std::size_t>(plan.attitude[k])].empty();
        if (empty == 4) {
            s->q = {kNotMeasured, kNotMeasured, kNotMeasured, kNotMeasured};
        } else {
            for (int k = 0; k < 4; ++k)
                if (std::string e = number(plan.attitude[k], &s->q[static_cast<std::size_t>(k)]);
                    !e.empty())
                    return e;
            const double norm = std::sqrt(s->q[0] * s->q[0] + s->q[1] * s->q[1] +
                                          s->q[2] * s->q[2] + s->q[3] * s->q[3]);
            if (std::abs(norm - 1.0) > kUnitQuaternionTolerance)
                return "the quaternion's norm is " + formatNumber(norm) + ", not 1";
        }
    }
    if (plan.temperature >= 0 && !cells[static_cast<std::size_t>(plan.temperature)].empty()) {
        if (std::string e = number(plan.temperature, &s->temp_C); !e.empty()) return e;
        if (!(s->temp_C >= kMinLogTemp_C && s->temp_C <= kMaxLogTemp_C))  // the reader's rule
            return "temperature " + formatNumber(s->temp_C) + " degC is outside -273.15..1000 degC";
    }
    return {};
}

std::string baseName(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

double nanoteslaPerUnit(std::string_view unit) {
    if (unit == "T") return 1e9;
    if (unit == "G") return 1e5;
    const std::string l = lower(unit);
    if (l == "nt") return 1.0;
    if (l == "ut" || unit == "\xC2\xB5T" || unit == "\xCE\xBCT") return 1e3;  // uT, µT (micro, mu)
    if (l == "mt") return 1e6;
    if (l == "mg" || l == "milligauss") return 100.0;
    if (l == "gauss") return 1e5;
    return 0.0;
}

CsvImportResult importCsvText(std::string_view text, const std::string& name,
                              const CsvImportOptions& o) {
    CsvImportResult r;
    std::int64_t line_no = 0;
    std::size_t pos = 0;
    // A UTF-8 byte-order mark (spreadsheet exports) is no part of the first column's name.
    if (text.substr(0, 3) == "\xEF\xBB\xBF") pos = 3;
    // LF, CRLF, or a lone CR (classic Mac OS exports) ends a line.
    auto nextLine = [&](std::string_view* line) {
        if (pos >= text.size()) return false;
        std::size_t end = text.find_first_of("\r\n", pos);
        if (end == std::string_view::npos) end = text.size();
        *line = text.substr(pos, end - pos);
        pos = end + (end + 1 < text.size() && text[end] == '\r' && text[end + 1] == '\n' ? 2 : 1);
        ++line_no;
        return true;
    };
    if (text.substr(pos, 16) == "# tensorcal-log ") {
        r.status = usage(name, "already a tensorcal log: open it directly");
        return r;
    }
    std::string_view line;
    bool have_header = false;
    while (nextLine(&line))
        if (!trim(line).empty() && trim(line).front() != '#') {
            have_header = true;
            break;
        }
    if (!have_header) {
        r.status = usage(name, "no header row (the file is empty or holds only comments)");
        return r;
    }
    const std::size_t commas = std::count(line.begin(), line.end(), ',');
    const std::size_t semis = std::count(line.begin(), line.end(), ';');
    const std::size_t tabs = std::count(line.begin(), line.end(), '\t');
    const char delimiter = tabs > commas && tabs > semis ? '\t' : semis > commas ? ';' : ',';
    const std::string where = name + ":" + std::to_string(line_no);
    // The log reader's column limit, counted before anything is split.
    if (const std::size_t columns = 1 + std::count(line.begin(), line.end(), delimiter);
        columns > kMaxColumns) {
        r.status = usage(where, std::to_string(columns) + " columns in the header; at most " +
                                    std::to_string(kMaxColumns) + " are read");
        return r;
    }
    std::vector<std::string_view> cells;
    splitCells(line, delimiter, &cells);
    std::vector<std::string> header(cells.begin(), cells.end());
    std::unordered_map<std::string_view, std::size_t> seen;  // one pass: linear in the width
    seen.reserve(header.size());
    for (std::size_t i = 0; i < header.size(); ++i)
        if (!header[i].empty() && !seen.emplace(header[i], i).second) {
            r.status = usage(where, "column '" + header[i] + "' appears twice");
            return r;
        }
    Plan plan;
    if (Status s = makePlan(header, o, where, &plan); !s.ok()) {
        r.status = s;
        return r;
    }
    r.mapping = describe(plan, header, o.rate_Hz);
    const int sensors = static_cast<int>(plan.field.size());
    r.log.geometry = sensors == 4 ? crossGeometry(o.baseline_m) : singleGeometry();
    r.log.has_attitude = plan.attitude[0] >= 0;
    r.log.has_temp = plan.temperature >= 0;
    r.log.samples.reserve(std::min<std::size_t>(text.size() / 16, 50'000'000));
    std::int64_t row = 0;
    while (nextLine(&line)) {
        const std::string_view t = trim(line);
        if (t.empty() || t.front() == '#') continue;
        splitCells(line, delimiter, &cells);
        Sample s;
        s.line = line_no;
        const std::string why = parseRow(cells, plan, row, o.rate_Hz, &s);
        ++row;  // a skipped row keeps its time slot: t = row / rate stays the device's clock
        if (!why.empty()) {
            const std::string at = name + ":" + std::to_string(line_no) + ": " + why;
            if (!o.skip_bad_rows) {
                r.status = Status::error(StatusCode::BadInput, at);
                r.log.samples.clear();
                return r;
            }
            if (r.skipped_rows++ == 0) r.first_skipped = at;
            continue;
        }
        r.log.samples.push_back(s);
    }
    r.rows = static_cast<std::int64_t>(r.log.samples.size());
    if (r.log.samples.empty()) {
        r.status = usage(name, "no data rows after the header");
        return r;
    }
    r.log.setMeta("source", "import of " + baseName(name));
    r.log.setMeta("import_mapping", r.mapping);
    r.log.setMeta("import_sha256", sha256(text));
    r.log.padExtraColumns();
    return r;
}

CsvImportResult importCsv(const std::string& path, const CsvImportOptions& options) {
    // A regular file or a pipe: a folder or a device (/dev/zero, a tty) is no CSV, and reading
    // one would never end.
    std::error_code ec;
    const auto type = std::filesystem::status(path, ec).type();
    if (!ec && type != std::filesystem::file_type::regular &&
        type != std::filesystem::file_type::fifo) {
        CsvImportResult r;
        r.status = Status::error(
            StatusCode::BadInput,
            path + (type == std::filesystem::file_type::directory
                        ? ": is a folder, not a CSV file"
                        : ": is a device, not a CSV file (a regular file or a pipe is read)"));
        return r;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        CsvImportResult r;
        r.status = Status::error(StatusCode::IoError, path + ": cannot open for reading");
        return r;
    }
    // Bounded like the log reader: an endless pipe stops one chunk past kMaxLogBytes.
    std::string text;
    std::vector<char> chunk(std::size_t(1) << 20);
    while (in.read(chunk.data(), static_cast<std::streamsize>(chunk.size())) || in.gcount() > 0) {
        text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
        if (text.size() > kMaxLogBytes) {
            CsvImportResult r;
            r.status = Status::error(StatusCode::BadInput,
                                     path + ": more than 2 GiB; an import reads at most 2 GiB");
            return r;
        }
    }
    if (in.bad()) {
        CsvImportResult r;
        r.status = Status::error(StatusCode::IoError, path + ": read error");
        return r;
    }
    return importCsvText(text, path, options);
}

}  // namespace tensorcal
