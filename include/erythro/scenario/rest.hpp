#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "erythro/analysis/shape_metrics.hpp"
#include "erythro/analysis/thickness_profile.hpp"
#include "erythro/config/model_parameters.hpp"
#include "erythro/config/rest_start.hpp"
#include "erythro/io/mesh_io.hpp"
#include "erythro/minimize/minimizer.hpp"
#include "erythro/minimize/multilevel.hpp"
#include "erythro/mesh/membrane.hpp"
#include "erythro/report/run_report.hpp"

namespace erythro {

class RunDirectory;

// Progress of a resting-shape run, for terminals and logs.
struct RestProgress {
  int stage = 0;          // 0 = first mesh; then each coarse-to-fine level, refinement, continuation
  int n = 0;              // particles in this stage
  long iteration = 0;     // within the stage
  double energy = 0;      // pN*um
  double max_force = 0;   // pN
  double force_tolerance = 0;  // pN
};

// The default smallest coarse level, 100: the chains start on the 122-particle sphere (class II
// (2,2)), where every 3D preset reaches the branch its direct start reaches (T3.3, T4.1-3D, T6.1,
// T7.1-3D at 482 and 1922: energies within 1.5e-6), and each level above it then starts near its
// rest (docs/performance.md).
inline constexpr int kDefaultCoarseStartMinN = 100;

// The default smallest level solved by multilevel cycles, 7682: from there up the finest level's
// L-BFGS iterations grow with N (T3.3: 1042 at 7682, 3448 at 30722) and the cycles cut them (to
// 399 and 555; docs/performance.md, tenth part); below it every level converges in a few hundred
// iterations and keeps the path of the plain coarse-to-fine start, result for result.
inline constexpr int kDefaultMultilevelMinN = 7682;

struct RestOptions {
  std::string preset;               // name, for the record
  ModelParameters params;           // params.n = particles of the first stage
  int refine = 0;                   // adaptive refinements after the first stage (Sec. 3.2.4)
  // Coarse-to-fine start (3D sphere starts; no effect with start_shape): minimise first on the
  // coarser geodesic spheres of coarse_sphere_chain(params.n, coarse_start_min_n) (each halving
  // the subdivision while it keeps >= this many particles), each level's shape prolongated onto
  // the next level's own sphere (mesh/prolongate.hpp), so the final mesh and reference are those
  // of a direct start and only the path differs. 0 = off (the sphere of params.n directly).
  // Unset (auto): kDefaultCoarseStartMinN, except with spicule regions (echinocytes,
  // stomatocytes), whose spicule count and branch depend on the path: off for them.
  std::optional<int> coarse_start_min_n;
  // Multilevel cycles (minimize/multilevel.hpp) on the coarse-to-fine start's levels of at least
  // this many particles: the level's L-BFGS alternates with corrections solved on the coarser
  // levels already built. 0 = off. Only with the L-BFGS minimiser and a coarse-to-fine start.
  int multilevel_min_n = kDefaultMultilevelMinN;
  MultilevelOptions multilevel;
  // Continuation to another branch: when set, every stage minimises with these coefficients
  // instead, and the final shape is then re-minimised with `params` as one more stage on the same
  // mesh (e.g. T6.1's biconcave discocyte, reached from T3.3's; from the sphere T6.1 rests as a
  // cup). Must share dim, radius and reduction with params (the same reference); n follows params.
  std::optional<ModelParameters> start_params;
  std::string start_preset;         // its name, for the record
  // Start from this shape (with its reference) instead of the perturbed circle/sphere: e.g. a
  // resting shape written by an earlier run (load_membrane of its shape.vtp), or a mesh of one's
  // own. Its dimension must be params.dim; params.n then follows the shape (any particle count).
  // Not perturbed; refinement and continuation apply as usual.
  std::optional<Membrane> start_shape;
  std::string start_shape_source;   // where it came from, for the record (e.g. the file)
  MinimizerKind minimizer = MinimizerKind::Lbfgs;  // the command line's default: default_rest_minimizer(params)
  MinimizerOptions minimizer_options;
  // Symmetry breaking: the initial circle/sphere gets seeded radial noise of this amplitude (um),
  // so that the minimiser does not stop on the uniformly shrunk circle/sphere (a saddle).
  double perturbation_um = 1e-3;
  std::uint64_t seed = 1;
  // After convergence, a shape that is still a uniformly shrunk sphere/circle while R < 1 is a
  // saddle: perturb it again (amplitude max(perturbation, 1% of r)) and continue, up to this many
  // times. 0 disables the check.
  int saddle_retries = 3;
  long record_every = 100;          // iterations between energy.csv rows
  long snapshot_every = 2000;       // iterations between VTK snapshots (0 = stage ends only)
  std::function<void(const RestProgress&)> progress;  // optional, called every record_every
};

struct RestStage {
  int n = 0;
  MinimizerSummary summary;
  int saddle_escapes = 0;
};

struct EnergyRecord {
  int stage = 0;
  long iteration = 0;        // cumulative over stages
  double total = 0;          // pN*um
  std::vector<double> terms; // pN*um, per term
  double max_force = 0;      // pN
};

struct Snapshot {
  int stage = 0;
  long iteration = 0;  // cumulative
  std::shared_ptr<const SurfaceTopology> surface;  // 3D
  Eigen::VectorXd positions;
};

// One start tried by the branch control (scenario/rest_branches.hpp).
struct RestBranch {
  std::string start;            // "sphere", "preset:T3.3", a file path
  double energy_J = 0;          // total energy of the final mesh with the run's own coefficients
  bool converged = false;
  std::string termination;
  std::string branch, concavity;  // ShapeMetrics' (analysis/shape_metrics.hpp)
  double diameter_um = 0, thickness_min_um = 0;
  double wall_s = 0;
  bool matches_expected = false;  // converged and of the expected class (or none expected)
  bool kept = false;
};

// Which start a resting shape came from and why (run_rest_branches; absent after run_rest alone).
struct RestStartRecord {
  StartSpec used;               // the kept start
  std::string path;             // its label
  std::string origin;           // "preset default", "--start", "case file", "--start-preset", "--rest-mesh", or
                                // "branch control" when another start than the requested one was kept
  std::string requested;        // the start run first
  std::string requested_origin; // where that came from
  std::string expected_shape;   // "biconcave oblate-axisymmetric", or empty: none
  std::vector<RestBranch> branches;
  std::string kept_reason;
  std::string warning;          // empty unless the kept shape is not the expected class
};

struct RestResult {
  Membrane membrane;                    // final shape (and its reference)
  std::vector<RestStage> stages;
  std::vector<int> coarse_levels;       // particle counts of the coarse-to-fine levels, the run's own last
  std::vector<std::string> term_names;  // e.g. "stretch", ...
  std::vector<std::string> term_symbols;
  std::vector<EnergyRecord> energy_history;
  std::vector<Snapshot> snapshots;
  ShapeMetrics metrics;
  ProfileDeviation evans_fung, ponder;
  // Thickness against the distance from the axis (thickness.csv), at default_thickness_radii_um().
  ThicknessProfile thickness;
  bool converged = false;               // every stage converged
  std::string termination;              // of the last stage (or the first non-converged one)
  long iterations = 0, evaluations = 0;
  double wall_s = 0;
  int saddle_escapes = 0;
  std::optional<RestStartRecord> start; // set by run_rest_branches
};

// The rest minimiser used when none is asked for (the CLI's --minimizer, a case file's
// run.minimizer): 2D Newton, 3D L-BFGS, chosen by measurement (docs/performance.md, issue 17's
// fifth part). On the ring Newton converged from the circle sooner than L-BFGS for every 2D
// preset at N = 50-800 (the whole command 1.07x at T3.2 N = 50 to 10.6x at T4.1-2D N = 400; the
// minimisation alone 1.35-21x), to lower energies (L-BFGS stops on the flat valley of the rest at
// the force tolerance; at T4.1-2D N = 800 it did not converge); on the sphere L-BFGS with the
// coarse-to-fine start is faster (T3.3 N = 1922: 0.20 s against 0.30 s). A 3D cell with spicule
// regions (the stomatocyte and echinocyte stages) gets lbfgs-newton (issue 17's eighth part,
// docs/performance.md): L-BFGS from the sphere spends most of its iterations creeping along the
// spicules' soft modes (echinocyte II at N = 1922: the last 7 000 of 11 850 iterations lowered the
// energy by 5e-5 of it) and stops where the max force first dips below the tolerance; Newton from
// L-BFGS's state at 1e-4 finishes in 17-71 steps. At N = 1922, three echinocyte stages and three
// seeds: 1.08-3.29x sooner (median 1.90x), the same spicule counts, energies no higher (two seeds
// L-BFGS left at tip radii 0.5562 and 0.5517 um both end at 0.5562); at N = 7682 echinocyte I 51.5 -> 20.7 s, II 52.1 -> 13.8 s, III 19-24 ->
// 23-60 s (its hand-over came at a passing dip of the max force: 126 Newton steps); at 30722 from
// the discocyte echinocyte III 262 -> 91 s, the same 54 spicules.
MinimizerKind default_rest_minimizer(const ModelParameters& params);

// The smallest coarse level of the coarse-to-fine start run_rest uses for these options (0 =
// none): options.coarse_start_min_n, or when it is unset the automatic choice documented there.
int effective_coarse_start_min_n(const RestOptions& options);

// The smallest level run_rest solves by multilevel cycles for these options: 0 (none) unless the
// run starts from the 3D sphere with a coarse-to-fine start and the L-BFGS minimiser, else
// options.multilevel_min_n.
int effective_multilevel_min_n(const RestOptions& options);

// Sphere/circle -> resting shape: reduce the enclosed volume/area by R_V/R_A and minimise,
// refining `refine` times. Returns everything the outputs need; never writes files.
RestResult run_rest(const RestOptions& options);

// Writes summary.json, profile.csv, evans_fung.csv, ponder.csv, energy.csv, the figures profile and
// energy (.svg, .png), shape.vtp, snapshots/*.vtp, shapes.pvd and report.html into dir (created;
// a RunDirectory): every file atomically and summary.json last, so a directory with a
// summary.json is complete.
void write_rest_outputs(const RestResult& result, const RestOptions& options, const std::filesystem::path& dir);

// The rest's files (all but report.html and summary.json) into dir, and its report (title,
// figures, shapes, key results, settings): what write_rest_outputs writes before finishing. A
// scenario built on the rest (erythro shape) adds point arrays to shape.vtp (extra_shape_fields),
// its own files and rows, and finishes with its own summary.
void write_rest_files(RunDirectory& dir, const RestResult& result, const RestOptions& options,
                      const std::vector<VtkField>& extra_shape_fields = {});

// The summary as JSON (what summary.json holds).
std::string rest_summary_json(const RestResult& result, const RestOptions& options);

// The rest's figures, written as SVG + PNG into dir and added to its report: <prefix>profile
// (cross-section against Evans-Fung and Ponder) and <prefix>energy (energy per term against iteration).
void add_rest_figures(RunDirectory& dir, const RestResult& result, const std::string& preset, const std::string& prefix = "");

// The run's inputs (report.html's settings table).
nlohmann::ordered_json rest_settings_json(const RestOptions& options);

}  // namespace erythro
