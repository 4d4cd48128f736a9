// SPDX-License-Identifier: GPL-3.0-or-later
// `tensorcal-cli info`: what this build contains (version, libraries).
#include <Eigen/Core>
#include <iostream>

#include "command.h"
#include "tensorcal/version.h"

namespace tensorcal::cli {
namespace {
const CommandRegistration kInfo(90, [](CLI::App& root, int& exit_code) {
    CLI::App* cmd = root.add_subcommand("info", "Print the version and the libraries built in.");
    cmd->callback([&exit_code] {
        std::cout << "tensorcal-cli " << versionString() << "\n"
                  << "Eigen " << EIGEN_WORLD_VERSION << "." << EIGEN_MAJOR_VERSION << "."
                  << EIGEN_MINOR_VERSION << "\n";
        exit_code = kOk;
    });
});
}  // namespace
}  // namespace tensorcal::cli
