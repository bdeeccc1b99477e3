// Case files: the input of `nami run CASE.toml` (docs/case_files.md). A TOML file describes the
// environment, the structure (geometry as boxes and vertical cylinders, weight groups with KG, tanks,
// added masses, mooring, drift coefficients), the seas (regular-wave periods, sea states or a scatter
// diagram, spectral family, spreading, headings) and the outputs.
//
// Units are written in the keys as suffixes (core/units.hpp): `draft_m = 44.7`, `mass_t = 83730`,
// `rho_kg_per_m3 = 1000`, `headings_deg = [0, 90]`. A key that needs a unit and has none, an unknown key,
// a value out of range and an inconsistent geometry (overlapping primitives, weights that cannot float or
// disagree with the given draft) each throw InvalidArgument "<file>:<line>: <key> ...". Everything is
// checked when the file is read, before anything runs.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "nami/core/environment.hpp"
#include "nami/hydro/hydrostatics.hpp"
#include "nami/spectra/family.hpp"

namespace nami::workflow {

/// The schema version this nami reads (`[case] schema = 1`).
inline constexpr int case_schema_version = 1;

/// One sea state of a list.
struct CaseSeaState {
  std::string name;
  double hs = 0.0;      ///< [m]
  double period = 0.0;  ///< [s], meaning set by CaseSeas::period_definition
};

/// A drift coefficient table for one heading (from model tests or elsewhere).
struct CaseDrift {
  double heading = 0.0;                ///< relative heading [rad] (0 head seas)
  double loaded_width = 0.0;           ///< l [m] used to turn C into D = n rho g l C
  std::vector<double> omega;           ///< [rad/s], increasing
  std::vector<double> force_per_amplitude_squared;  ///< D [N/m^2]
  int line = 0;                        ///< where it is defined
};

/// The mooring in the direction the waves push the body (surge in head seas, sway in beam seas).
struct CaseMooring {
  double stiffness = 0.0;   ///< horizontal mooring stiffness [N/m]
  double damping = 0.0;     ///< linear damping at the slow-drift frequency [N s/m] (given, or from a damping ratio)
  double added_mass = 0.0;  ///< low-frequency horizontal added mass [kg]
};

/// A wave climate measured by a buoy ([seas.climate]): the output of `nami buoy batch`, binned into a joint
/// (Hs, period, relative heading) scatter over the case's headings (workflow/climate.hpp).
struct CaseClimate {
  std::filesystem::path file;   ///< the climate NetCDF, resolved against the case's folder
  spectra::PeriodDefinition period_definition = spectra::PeriodDefinition::zero_crossing;  ///< tz (tm02) or tp
  double hs_bin = 0.5;          ///< Hs class width [m]
  double period_bin = 1.0;      ///< period class width [s]
  double structure_heading = 0.0;  ///< the structure's bow azimuth, clockwise from true north [rad]
  int line = 0;                 ///< where [seas.climate] is
};

struct CaseSeas {
  std::vector<double> headings;        ///< relative headings [rad]: 0 head seas, pi/2 beam seas (from starboard), pi following
  std::vector<double> loaded_widths;   ///< l [m] per heading (given, or the body's width across the waves)
  std::vector<double> regular_periods; ///< regular-wave period grid [s] (may be empty)
  spectra::Family family = spectra::Family::issc;
  spectra::FamilyOptions family_options;
  spectra::PeriodDefinition period_definition = spectra::PeriodDefinition::mean;
  std::string spreading = "long-crested";  ///< a spectra::make_spreading name
  double spreading_parameter = 0.0;
  std::vector<CaseSeaState> sea_states;
  std::optional<std::filesystem::path> scatter_diagram_file;  ///< resolved against the case's folder
  std::optional<CaseClimate> climate;  ///< instead of a scatter diagram: a buoy climate ([seas.climate])
  double storm_duration = 3.0 * 3600.0;  ///< duration of each sea state for the expected maximum [s]
};

/// Where the hydrodynamics stage takes its tables from ([hydrodynamics], workflow/hydrodynamics_provider.hpp).
struct CaseHydrodynamics {
  /// The provider: "bem" (the 3-D panel solver, nami::bem), "strip" (the 2-D region-matching section applied
  /// through the loaded width, Nagasaki 1982), "import" (coefficients from a capytaine NetCDF file) or "wamit"
  /// (WAMIT output files .1, .3). A case
  /// written before providers existed gives method = "galerkin" or "classical": the strip with that matching;
  /// without [hydrodynamics] a case keeps the strip (the built-in case names "bem").
  std::string method = "strip";
  std::string matching = "galerkin";  ///< the strip's hydro::MatchingMethod name: galerkin | classical
  int modes = 0;                    ///< strip: edge functions (galerkin) or gap modes (classical); 0: automatic
  double tolerance = 1e-6;          ///< strip: relative tolerance of the automatic choice (0, 0.1]
  double panel_size = 0.0;          ///< bem: target panel edge [m]; 0: the body's largest extent / 20
  double edge_grading = 1.0;        ///< bem: panels graded toward sharp edges [-] in [0, 1] (bem::MeshOptions)
  std::string lid = "auto";         ///< bem: irregular-frequency lid, bem::LidMode name: auto | on | off
  double lid_depth = 0.0;           ///< bem: the lid's plane at z = -lid_depth [m] >= 0; 0: automatic (bem::SolverOptions)
  std::string self_term = "auto";   ///< bem: the panels' self term, bem::SelfTerm name: auto | flux | flat
  bool deep_water = false;          ///< bem: solve in infinite depth whatever environment.depth_m (stated in the outputs)
  std::filesystem::path file;       ///< import: the capytaine NetCDF; wamit: the files' prefix (PREFIX.1 ...);
                                    ///< resolved against the case's folder
  double wamit_ulen = 1.0;          ///< wamit: WAMIT's length scale ULEN of the files [m], > 0
  std::vector<double> reference_point{0.0, 0.0, 0.0};  ///< wamit: the files' rotation centre, mesh frame [m]
  bool strip_beside = true;         ///< bem and import: the strip's results too where it applies (hydrodynamics_strip.csv)
};

struct CaseOutputs {
  std::filesystem::path directory = "nami-results";  ///< resolved against the working directory
  bool csv = true, json = true, netcdf = true;
  bool plots = true;
};

struct Case {
  std::string name;
  std::string description;
  std::vector<std::string> notes;       ///< shown in the summary
  std::string source;                   ///< the file it was read from, or "built-in:semisub"
  std::filesystem::path base_directory; ///< relative file names in the case are relative to it
  Environment environment;
  hydro::LoadedBody structure;
  double weight_tolerance = 0.01;       ///< allowed |mass - displacement| / displacement at a given draft
  std::optional<CaseMooring> mooring;
  std::vector<CaseDrift> drift;
  CaseSeas seas;
  CaseHydrodynamics hydrodynamics;
  CaseOutputs outputs;
};

/// Reads and validates a case file. Throws IoError when it cannot be read, InvalidArgument for every
/// problem in it ("<file>:<line>: <key> ...").
Case read_case_file(const std::filesystem::path& path);

/// Parses and validates case text; `source_name` is used in messages, `base_directory` for relative paths.
Case parse_case(std::string_view text, const std::string& source_name,
                const std::filesystem::path& base_directory = {});

/// The built-in default case (examples/semisub.toml, embedded at build time): Nagasaki's (1982)
/// semi-submersible at full scale.
std::string_view builtin_case_text();
Case builtin_case();

}  // namespace nami::workflow
