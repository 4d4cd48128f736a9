// SPDX-License-Identifier: GPL-3.0-or-later
// tensorcal-cli: everything the GUI computes, headless.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <new>

#include "command.h"
#include "finite_options.h"
#include "tensorcal/log_io.h"
#include "tensorcal/version.h"

namespace tensorcal::cli {
std::vector<CommandEntry>& commandRegistry() {
    static std::vector<CommandEntry> registry;
    return registry;
}
bool stderrIsTerminal() {
    return isatty(fileno(stderr)) != 0;
}
}  // namespace tensorcal::cli

namespace {

int runCli(int argc, char** argv) {
    using namespace tensorcal::cli;
    CLI::App app{
        "TensorCal: calibration of cross-shaped magnetic gradient tensor arrays.\n"
        "Run 'tensorcal-cli COMMAND --help' for a command's options and examples."};
    app.set_version_flag("--version", std::string("tensorcal-cli ") + tensorcal::versionString());
    app.require_subcommand(0, 1);
    int exit_code = kOk;
    auto& registry = commandRegistry();
    std::sort(registry.begin(), registry.end(),
              [](const CommandEntry& a, const CommandEntry& b) { return a.order < b.order; });
    for (const CommandEntry& entry : registry) entry.add(app, exit_code);
    requireFiniteFloats(app);  // nan and inf are no option's value (exit 1, the option named)
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? kOk : kUsage;
    }
    if (app.get_subcommands().empty()) {
        std::cout << app.help();
        return kUsage;
    }
    return exit_code;
}

}  // namespace

// The last resort: no exception leaves main (it would abort without a word, and a SIGINT
// would leave temporary files). Every known failure has its own message and exit code.
int main(int argc, char** argv) {
    tensorcal::installTemporaryCleanupOnSignals();
    try {
        return runCli(argc, argv);
    } catch (const std::bad_alloc&) {
        std::cerr << "tensorcal-cli: out of memory (the input is too large for this machine)\n";
    } catch (const std::exception& e) {
        std::cerr << "tensorcal-cli: internal error: " << e.what() << "\n";
    } catch (...) {
        std::cerr << "tensorcal-cli: internal error (unknown exception)\n";
    }
    return tensorcal::cli::kUsage;
}
