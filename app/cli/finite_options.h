// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Every floating-point option of a CLI11 app refuses nan and inf: CLI11 reads them as numbers,
// and a CLI::Range passes NaN (every comparison is false). Shared by tensorcal-cli and
// tensorcal-sim; the parse error names the option and exits 1 (a usage error).
#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

namespace tensorcal::cli {

inline CLI::Validator finiteNumber() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            const char* first = text.data() + (text.size() > 0 && text[0] == '+');
            double v = 0.0;
            const auto r = std::from_chars(first, text.data() + text.size(), v);
            if (r.ec == std::errc() && !std::isfinite(v))
                return "'" + text + "' is not a finite number";
            // "1e999" is out of range for a double (CLI11 would take it as inf); "1e-999"
            // underflows to 0, which the option's own rule judges.
            if (r.ec == std::errc::result_out_of_range &&
                !std::isfinite(std::strtod(first, nullptr)))
                return "'" + text + "' is beyond the range of a number";
            return {};
        },
        "", "FINITE");
}

// Adds finiteNumber() to every FLOAT option of `app` and of its subcommands, recursively.
inline void requireFiniteFloats(CLI::App& app) {
    for (CLI::Option* o : app.get_options())
        if (o->get_type_name().rfind("FLOAT", 0) == 0) o->check(finiteNumber());
    for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
        requireFiniteFloats(*sub);
}

}  // namespace tensorcal::cli
