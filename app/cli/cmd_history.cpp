// SPDX-License-Identifier: GPL-3.0-or-later
// `tensorcal-cli history add|list|diff|trend|limits`: the instrument register (register.h),
// every calibration of an instrument in one SQLite database, and what changed between them.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "command.h"
#include "history.h"
#include "tensorcal/register.h"

namespace tensorcal::cli {
namespace {

using json = nlohmann::json;

struct HistoryArgs {
    std::string db, cal, instrument, serials, operator_name, site, acquired, param, limits_file;
    std::vector<std::int64_t> ids;
    bool json = false;
    int top = 10;
};

std::string num(double v, int digits = 6) {
    if (std::isnan(v)) return "-";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
}

std::optional<Register> openDb(const std::string& db) {
    RegisterOpenResult r = openRegister({db});
    if (!r.status.ok()) {
        std::cerr << "history: " << r.status.message << "\n";
        return std::nullopt;
    }
    return std::move(r.reg);
}

int runAdd(const HistoryArgs& a) {
    std::optional<Register> reg = openDb(a.db);
    if (!reg) return kBadInput;
    RegisterAddOptions o;
    o.fallback = {a.instrument, a.serials, a.operator_name, a.site, a.acquired};
    const RegisterAddResult r = reg->add(a.cal, o);
    if (!r.status.ok()) {
        std::cerr << "history: " << r.status.message << "\n";
        return kBadInput;
    }
    std::cout << "added " << a.cal << " as calibration " << r.id << " of "
              << r.entry.meta.instrument << " (" << r.entry.meta.acquired_utc << ", "
              << r.entry.outcome << ") to " << reg->path() << "\n";
    return kOk;
}

json checksJson(const std::vector<LimitCheck>& checks) {
    json out = json::array();
    for (const LimitCheck& c : checks)
        out.push_back({{"name", c.name}, {"value", c.value}, {"limit", c.limit}, {"pass", c.pass}});
    return out;
}

int failures(const std::vector<LimitCheck>& checks) {
    int n = 0;
    for (const LimitCheck& c : checks) n += c.pass ? 0 : 1;
    return n;
}

int runList(const HistoryArgs& a) {
    std::optional<Register> reg = openDb(a.db);
    if (!reg) return kBadInput;
    const RegisterEntriesResult all = reg->entries(a.instrument, true);
    if (!all.status.ok()) {
        std::cerr << "history: " << all.status.message << "\n";
        return kBadInput;
    }
    json out = json::array();
    if (!a.json)
        std::printf("%4s  %-20s  %-14s  %-16s  %-12s  %-24s  %s\n", "id", "acquired (UTC)",
                    "instrument", "outcome", "held-out", "file", "limits");
    for (const RegisterEntry& e : all.entries) {
        const RegisterLimitsResult lim = reg->limits(e.meta.instrument);
        const bool has_limits = lim.status.ok() && !lim.limits.absolute.empty();
        const std::vector<LimitCheck> checks =
            has_limits ? checkLimits(e, lim.limits.absolute) : std::vector<LimitCheck>{};
        const int failed = failures(checks);
        if (a.json) {
            json j = {{"id", e.id},
                      {"instrument", e.meta.instrument},
                      {"serials", e.meta.serials},
                      {"operator", e.meta.operator_name},
                      {"site", e.meta.site},
                      {"acquired_utc", e.meta.acquired_utc},
                      {"added_utc", e.added_utc},
                      {"file", e.file_name},
                      {"sha256", e.file_sha256},
                      {"outcome", e.outcome},
                      {"model", e.model},
                      {"held_out_rms", e.held_out_rms},
                      {"validation_quantity", e.validation_quantity},
                      {"validation_unit", e.validation_unit}};
            if (has_limits) {
                j["pass"] = failed == 0;
                j["checks"] = checksJson(checks);
            }
            out.push_back(j);
            continue;
        }
        const std::string held =
            std::isnan(e.held_out_rms) ? "-" : num(e.held_out_rms, 3) + " " + e.validation_unit;
        const std::string verdict = !has_limits   ? "-"
                                    : failed == 0 ? "pass"
                                                  : "FAIL (" + std::to_string(failed) + ")";
        std::printf("%4lld  %-20s  %-14s  %-16s  %-12s  %-24s  %s\n", static_cast<long long>(e.id),
                    e.meta.acquired_utc.c_str(), e.meta.instrument.c_str(), e.outcome.c_str(),
                    held.c_str(), e.file_name.c_str(), verdict.c_str());
    }
    if (a.json) std::cout << out.dump(2) << "\n";
    return kOk;
}

std::string resolveInstrument(const Register& reg, const std::string& given) {
    if (!given.empty()) return given;
    const std::vector<std::string> all = reg.instruments();
    return all.size() == 1 ? all[0] : std::string();
}

void printDiff(const RegisterDiff& d, int top) {
    std::cout << d.after.meta.instrument << ": calibration " << d.before.id << " ("
              << d.before.meta.acquired_utc << ") -> " << d.after.id << " ("
              << d.after.meta.acquired_utc << ")\n";
    std::printf("  %-22s %14s %14s %12s %9s\n", "parameter", "before", "after", "change", "z (sd)");
    int shown = 0;
    for (const ParameterChange& c : d.changes) {
        if (top > 0 && shown++ >= top) break;
        std::printf("  %-22s %14s %14s %12s %9s%s\n", c.name.c_str(), num(c.before, 8).c_str(),
                    num(c.after, 8).c_str(), num(c.change, 4).c_str(), num(c.z, 3).c_str(),
                    c.check && !c.check->pass ? "  FAIL" : "");
    }
    if (top > 0 && static_cast<int>(d.changes.size()) > top)
        std::cout << "  (" << d.changes.size() - top << " more; --top 0 shows all)\n";
    if (d.checks.empty()) return;
    const int failed = failures(d.checks);
    std::cout << "limits: " << (failed == 0 ? "pass" : "FAIL") << " (" << d.checks.size() - failed
              << " of " << d.checks.size() << " passed)\n";
    for (const LimitCheck& c : d.checks)
        if (!c.pass)
            std::cout << "  FAIL " << c.name << ": " << num(c.value, 4) << " > " << num(c.limit, 4)
                      << "\n";
}

int runDiff(const HistoryArgs& a) {
    std::optional<Register> reg = openDb(a.db);
    if (!reg) return kBadInput;
    if (!a.ids.empty() && a.ids.size() != 2) {
        std::cerr << "history diff: give two calibration ids (A B) or none\n";
        return kUsage;
    }
    const std::string instrument = resolveInstrument(*reg, a.instrument);
    if (a.ids.empty() && instrument.empty()) {
        std::cerr << "history diff: the register holds several instruments: give --instrument\n";
        return kUsage;
    }
    const RegisterDiff d =
        a.ids.empty() ? reg->diff(instrument) : reg->diff("", a.ids[0], a.ids[1]);
    if (!d.status.ok()) {
        std::cerr << "history: " << d.status.message << "\n";
        return kBadInput;
    }
    if (a.json) {
        json out = json::array();
        for (const ParameterChange& c : d.changes) {
            json j = {{"name", c.name},
                      {"before", c.before},
                      {"after", c.after},
                      {"change", c.change},
                      {"z", c.z}};
            if (c.check) {
                j["limit"] = c.check->limit;
                j["pass"] = c.check->pass;
            }
            out.push_back(j);
        }
        std::cout << out.dump(2) << "\n";
    } else {
        printDiff(d, a.top);
    }
    return d.pass() ? kOk : kNotIdentifiable;
}

int runTrend(const HistoryArgs& a) {
    std::optional<Register> reg = openDb(a.db);
    if (!reg) return kBadInput;
    const RegisterTrend t = reg->trend(a.instrument, a.param);
    if (!t.status.ok()) {
        std::cerr << "history: " << t.status.message << "\n";
        return kBadInput;
    }
    if (a.json) {
        json points = json::array();
        for (const TrendPoint& p : t.points)
            points.push_back(
                {{"id", p.id}, {"acquired_utc", p.acquired_utc}, {"value", p.value}, {"sd", p.sd}});
        std::cout << json{{"instrument", t.instrument},
                          {"name", t.name},
                          {"points", points},
                          {"slope_per_day", t.slope_per_day},
                          {"slope_sd_per_day", t.slope_sd_per_day}}
                         .dump(2)
                  << "\n";
        return kOk;
    }
    std::cout << t.instrument << " " << t.name << ":\n";
    for (const TrendPoint& p : t.points)
        std::printf("  %4lld  %-20s  %14s +- %s\n", static_cast<long long>(p.id),
                    p.acquired_utc.c_str(), num(p.value, 8).c_str(), num(p.sd, 3).c_str());
    std::cout << "  slope " << num(t.slope_per_day, 4);
    if (!std::isnan(t.slope_sd_per_day)) std::cout << " +- " << num(t.slope_sd_per_day, 2);
    std::cout << " per day" << (t.points.size() < 3 ? " (no sd under 3 points)" : "") << "\n";
    return kOk;
}

int runLimitsSet(const HistoryArgs& a) {
    std::optional<Register> reg = openDb(a.db);
    if (!reg) return kBadInput;
    std::ifstream in(a.limits_file, std::ios::binary);
    if (!in) {
        std::cerr << "history: cannot read " << a.limits_file << "\n";
        return kBadInput;
    }
    std::stringstream text;
    text << in.rdbuf();
    if (Status s = reg->setLimits(a.instrument, text.str(), a.limits_file); !s.ok()) {
        std::cerr << "history: " << s.message << "\n";
        return kBadInput;
    }
    std::cout << "limits of " << a.instrument << " set from " << a.limits_file << "\n";
    return kOk;
}

int runLimitsShow(const HistoryArgs& a) {
    std::optional<Register> reg = openDb(a.db);
    if (!reg) return kBadInput;
    const RegisterLimitsResult r = reg->limits(a.instrument);
    if (!r.status.ok()) {
        std::cerr << "history: " << r.status.message << "\n";
        return kBadInput;
    }
    std::cout << (r.text.empty() ? "no limits set for " + a.instrument : r.text) << "\n";
    return kOk;
}

void addDb(CLI::App* cmd, HistoryArgs& a) {
    cmd->add_option("--db", a.db,
                    "the register (default $XDG_DATA_HOME/tensorcal/register.sqlite, else "
                    "~/.local/share/tensorcal/register.sqlite)");
}

void addCommands(CLI::App* history, const std::shared_ptr<HistoryArgs>& args, int& exit_code) {
    HistoryArgs& a = *args;
    CLI::App* add = history->add_subcommand("add", "Add a calibration file to the register");
    add->add_option("CAL", a.cal, "calibration file (JSON)")->required();
    add->add_option("--instrument", a.instrument, "instrument, when the file's session has none");
    add->add_option("--serials", a.serials, "sensor serials, when the session has none");
    add->add_option("--operator", a.operator_name, "operator, when the session has none");
    add->add_option("--site", a.site, "site, when the session has none");
    add->add_option("--acquired", a.acquired,
                    "acquisition time (UTC, ISO 8601), when the session has none (default: the "
                    "calibration's creation time)");
    add->callback([args, &exit_code] { exit_code = runAdd(*args); });

    CLI::App* list = history->add_subcommand("list", "List the calibrations, oldest first");
    list->add_option("--instrument", a.instrument, "only this instrument");
    list->add_flag("--json", a.json, "JSON instead of a table");
    list->callback([args, &exit_code] { exit_code = runList(*args); });

    CLI::App* diff = history->add_subcommand(
        "diff", "What changed between two calibrations (default: the last two), in sd units");
    diff->add_option("--instrument", a.instrument, "instrument (needed when several)");
    diff->add_option("IDS", a.ids, "two calibration ids A B (history list)");
    diff->add_option("--top", a.top, "rows shown, largest |z| first (0 = all)")
        ->capture_default_str();
    diff->add_flag("--json", a.json,
                   "JSON: [{name, before, after, change, z}] sorted by |z| (with limit and pass "
                   "where a change limit names the parameter)");
    diff->callback([args, &exit_code] { exit_code = runDiff(*args); });

    CLI::App* trend = history->add_subcommand("trend", "One parameter over the calibrations");
    trend->add_option("--instrument", a.instrument, "instrument")->required();
    trend->add_option("--param", a.param, "parameter, e.g. Q3[0], P3[0][1], scale3[0]")->required();
    trend->add_flag("--json", a.json, "JSON instead of text");
    trend->callback([args, &exit_code] { exit_code = runTrend(*args); });

    CLI::App* limits = history->add_subcommand("limits", "Pass/fail limits of an instrument");
    limits->add_option("--instrument", a.instrument, "instrument")->required();
    limits->require_subcommand(1);
    CLI::App* set = limits->add_subcommand("set", "Set the limits from a JSON file");
    set->add_option("FILE", a.limits_file, "limits file (docs/formats.md)")->required();
    set->callback([args, &exit_code] { exit_code = runLimitsSet(*args); });
    CLI::App* show = limits->add_subcommand("show", "Print the limits set");
    show->callback([args, &exit_code] { exit_code = runLimitsShow(*args); });
    for (CLI::App* c : {history, add, list, diff, trend, limits, set, show}) addDb(c, a);
}

const CommandRegistration kHistory(70, [](CLI::App& root, int& exit_code) {
    auto args = std::make_shared<HistoryArgs>();
    CLI::App* history = root.add_subcommand(
        "history",
        "The instrument register: every calibration of an instrument, what changed "
        "since the last one and whether it drifts");
    history->require_subcommand(1);
    history->footer(
        "Examples:\n"
        "  tensorcal-cli history add cal.json --instrument GT-7\n"
        "  tensorcal-cli history list --instrument GT-7\n"
        "  tensorcal-cli history diff --instrument GT-7\n"
        "  tensorcal-cli history trend --instrument GT-7 --param 'Q3[0]'\n"
        "  tensorcal-cli history limits --instrument GT-7 set limits.json\n"
        "Exit codes: 0 ok, 1 usage, 2 bad input, 3 a limit failed (diff).");
    addCommands(history, args, exit_code);
});

}  // namespace

int registerCalibration(const std::string& cal_path, const Dataset& log, const std::string& db) {
    std::optional<Register> reg = openDb(db);
    if (!reg) return kBadInput;
    RegisterAddOptions o;
    auto meta = [&](const char* key) {
        const std::string* v = log.meta(key);
        return v ? *v : std::string();
    };
    o.fallback = {meta("instrument"), meta("array_serials"), meta("operator"), meta("site"),
                  meta("acquisition_start_utc")};
    const RegisterAddResult r = reg->add(cal_path, o);
    if (!r.status.ok()) {
        std::cerr << "calibrate: --register: " << r.status.message
                  << " (add it later with tensorcal-cli history add)\n";
        return kBadInput;
    }
    std::cout << "registered as calibration " << r.id << " of " << r.entry.meta.instrument << " in "
              << reg->path() << "\n";
    return kOk;
}

}  // namespace tensorcal::cli
