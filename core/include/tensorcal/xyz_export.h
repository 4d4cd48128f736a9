// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Geosoft XYZ of a corrected log, for geophysics processing (Oasis montaj and friends):
// '/' comment lines (provenance, then the column names), then one line per sample with the
// time, every sensor's corrected field, the completed tensor's nine components and C_T,
// separated by spaces. "*" (Geosoft's dummy) marks a value that does not exist: a sensor not
// measured in that row, and the tensor of a row without every sensor.
#include <cstddef>
#include <string>
#include <vector>

#include "tensorcal/dataset.h"
#include "tensorcal/status.h"

namespace tensorcal {

// Column names: t_s, b<i><axis>_nT per sensor, then (layouts with a tensor) T<row><col>_nT_m
// and CT_nT_m.
std::vector<std::string> geosoftXyzColumns(const ArrayGeometry& geometry);

struct XyzWriteResult {
    Status status;
    std::size_t rows = 0;         // data lines written
    std::size_t tensor_rows = 0;  // of them, with a tensor (every sensor measured)
};

// `provenance`: lines for the comment header (each written as "/ line"), e.g. the
// calibration's path and SHA-256; the log's metadata follows them as "/ key=value".
std::string geosoftXyzText(const Dataset& corrected, const std::vector<std::string>& provenance,
                           XyzWriteResult* counts = nullptr);
// Written atomically (temporary file in the same folder, fsync, rename), in pieces.
XyzWriteResult writeGeosoftXyz(const std::string& path, const Dataset& corrected,
                               const std::vector<std::string>& provenance);

}  // namespace tensorcal
