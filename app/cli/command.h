// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Subcommands register themselves: each cmd_*.cpp defines one static CommandRegistration.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace tensorcal::cli {

// Exit codes shared by every subcommand.
enum ExitCode { kOk = 0, kUsage = 1, kBadInput = 2, kNotIdentifiable = 3 };

using AddCommand = std::function<void(CLI::App& root, int& exit_code)>;

struct CommandEntry {
    int order;
    AddCommand add;
};

std::vector<CommandEntry>& commandRegistry();

struct CommandRegistration {
    CommandRegistration(int order, AddCommand add) {
        commandRegistry().push_back({order, std::move(add)});
    }
};

// True when stderr is a terminal (progress is printed only then).
bool stderrIsTerminal();

}  // namespace tensorcal::cli
