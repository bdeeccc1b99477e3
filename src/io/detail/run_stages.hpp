// The stages of `nami run` and the small formatting helpers they share (private to src/io).
#pragma once

#include <string>
#include <vector>

#include "nami/io/run.hpp"

namespace nami::io::detail {

StagePtr make_hydrostatics_stage();
StagePtr make_slow_drift_stage();
StagePtr make_hydrodynamics_stage();
StagePtr make_statistics_stage();
/// A stage that is part of the workflow but not in this version of nami: it always reports `reason`.
StagePtr make_pending_stage(std::string id, std::string title, std::string reason);

/// printf("%.*g") without the exponent's '+' and leading zeros ("2.36692e7").
std::string format_g(double value, int significant = 6);
/// A Markdown table from a header and rows of cells.
std::string markdown_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);
/// CSV text of a header and numeric rows, written with the shortest round-trip form of each double.
std::string csv_table(const std::vector<std::string>& header, const std::vector<std::vector<double>>& rows,
                      const std::string& comment = "");

}  // namespace nami::io::detail
