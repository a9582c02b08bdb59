#pragma once
// The run directory every scenario writes (rest, shape, indent, stretch): created, a stale
// summary.json removed first (a stale summary must not vouch for new files), then the CSV tables,
// the figures (SVG + PNG), the VTK files and series, report.html, and summary.json last. Every
// file is written atomically, so a directory with a summary.json is complete; when a step throws,
// no summary.json is left. The files reach the disk together: they are written in a
// DeferredFlush (io/atomic_file.hpp), flushed at once before summary.json is written, so that
// even after a power loss a directory with a summary.json holds whole files.
//
//   RunDirectory dir(path, {"shapes"});
//   dir.csv("curve.csv", table);
//   dir.figure({"force_depth", spec, series, {}, caption, {}});
//   dir.vtk_series("shapes.pvd", frames);
//   dir.report().title = ...;
//   dir.finish(summary_json);
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "erythro/io/atomic_file.hpp"
#include "erythro/io/mesh_io.hpp"
#include "erythro/report/run_report.hpp"

namespace erythro {

class CsvTable;

// One file of a VTK time series (a .vtp) and its entry in the series' .pvd.
struct VtkFrame {
  std::string file;  // relative to the run directory, e.g. "shapes/depth_0100.0nm.vtp"
  double time = 0;   // the .pvd's timestep (iteration, depth in nm, stretch in um)
  int part = 0;      // frames sharing a time with different parts are shown together (cell, beads)
  int dim = 3;
  const SurfaceTopology* surface = nullptr;  // 3D: the triangles; 2D: null (a ring)
  Eigen::VectorXd positions;                 // um, dim * N
  std::vector<VtkField> point_fields;
};

class RunDirectory {
 public:
  // Creates path and its subdirectories (each created even when no file goes there) and removes
  // a stale summary.json.
  explicit RunDirectory(std::filesystem::path path, const std::vector<std::string>& subdirectories = {});

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path file(const std::string& name) const { return path_ / name; }

  // A CSV table, e.g. "curve.csv".
  void csv(const std::string& name, const CsvTable& table) const;
  // The figure's <name>.svg and <name>.png (write_figure), added to the report's figures.
  const ReportFigure& figure(ReportFigure figure);
  // One .vtp file (not part of a series), e.g. "adhered.vtp".
  void vtp(const std::string& name, int dim, const SurfaceTopology* surface, const Eigen::VectorXd& positions,
           const std::vector<VtkField>& point_fields = {}) const;
  // Every frame's .vtp, then the .pvd listing them in order (written even when empty).
  void vtk_series(const std::string& pvd_name, const std::vector<VtkFrame>& frames) const;

  // What report.html will show (title, subtitle, settings, tables, shapes; figures come from figure()).
  RunReport& report() { return report_; }

  // report.html with summary_json as its summary; every file written so far flushed to disk;
  // then summary.json, the last file written, flushed too.
  void finish(const std::string& summary_json);

 private:
  DeferredFlush flush_;  // first: the scope covers every file this directory's run writes on this thread
  std::filesystem::path path_;
  RunReport report_;
};

}  // namespace erythro
