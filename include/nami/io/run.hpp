// `nami run CASE.toml`: a case is run as a list of stages, each writing its files into the results folder
// and its part of the one-page summary. The folder is built in a temporary sibling and moved into place
// when every stage has finished (io::AtomicDirectory): a run never leaves a half-written folder.
//
// Stages today: hydrostatics (always), slow drift (when the case gives drift coefficients and a mooring).
// The hydrodynamic stage (RAOs and drift coefficients from the region-matching solver) and the statistics
// stage (short- and long-term responses) are listed in default_stages() and report themselves as not yet
// available; when they land they replace those entries and read what they need from the Case.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "nami/hydro/hydrostatics.hpp"
#include "nami/io/case_file.hpp"

namespace nami::io {

/// A plot as data; the caller renders it (the CLI through gnuplot, Python through matplotlib).
struct FigureSeries {
  std::string title;
  std::vector<double> x, y;
};
struct FigurePanel {
  std::string title, x_label, y_label;
  std::vector<FigureSeries> series;
  bool log_y = false;
};
struct Figure {
  std::string file;  ///< PNG name in the results folder
  std::vector<FigurePanel> panels;
};

/// What a stage produced.
struct StageOutput {
  std::string id, title;
  std::string summary_markdown;    ///< its section of summary.md
  std::string json;                ///< its JSON object (text), results.json "stages"[id]
  std::vector<std::string> files;  ///< files it wrote, relative to the results folder
  std::vector<Figure> figures;     ///< plots to render into the folder
};

class Stage {
 public:
  virtual ~Stage() = default;
  [[nodiscard]] virtual std::string id() const = 0;
  [[nodiscard]] virtual std::string title() const = 0;
  /// Empty when the stage applies to the case; otherwise why it does not run.
  [[nodiscard]] virtual std::string skip_reason(const Case& c) const = 0;
  /// Computes and writes its files into `folder` (the staging folder).
  [[nodiscard]] virtual StageOutput run(const Case& c, const std::filesystem::path& folder) const = 0;
};
using StagePtr = std::unique_ptr<Stage>;

/// hydrostatics, hydrodynamics (not yet available), slow drift, statistics (not yet available).
std::vector<StagePtr> default_stages();

using FigureRenderer = std::function<void(const Figure& figure, const std::filesystem::path& png)>;

struct RunOptions {
  std::filesystem::path out;       ///< results folder (replaced if it exists); empty: the case's outputs.directory
  FigureRenderer render;           ///< empty: figures are not rendered (their data are in the CSV files)
};

struct RunReport {
  std::filesystem::path folder;
  std::vector<StageOutput> stages;
  std::vector<std::pair<std::string, std::string>> skipped;  ///< (title, reason)
  std::vector<std::string> files;                             ///< everything in the folder
  std::string summary_markdown;
};

/// Runs the stages on the case and commits the results folder: summary.md, results.json, each stage's
/// files and figures. Throws (and leaves nothing behind) if any stage fails.
RunReport run_case(const Case& c, const RunOptions& options, const std::vector<StagePtr>& stages);
RunReport run_case(const Case& c, const RunOptions& options);

/// One row of the hydrostatic table: the same numbers feed the text table, the CSV, the JSON and the summary.
struct HydrostaticRow {
  std::string key;          ///< "gm_transverse"
  std::string label;        ///< "GM transverse (corrected)"
  double value = 0.0;       ///< SI
  std::string unit;         ///< SI unit
  std::string description;  ///< how it is obtained
};
std::vector<HydrostaticRow> hydrostatic_rows(const hydro::HydrostaticReport& report);

/// The hydrostatic table as aligned text (masses in t), CSV (SI, shortest round-trip numbers), JSON (SI) and
/// a Markdown table (masses in t).
std::string hydrostatics_text(const hydro::HydrostaticReport& report, std::string_view title);
std::string hydrostatics_csv(const hydro::HydrostaticReport& report);
std::string hydrostatics_json(const hydro::HydrostaticReport& report, const hydro::LoadedBody& loaded);
std::string hydrostatics_markdown(const hydro::HydrostaticReport& report);

}  // namespace nami::io
