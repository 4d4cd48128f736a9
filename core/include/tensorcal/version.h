// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace tensorcal {
// Semantic version of the product, set by CMake's project(VERSION).
const char* versionString();
}  // namespace tensorcal
