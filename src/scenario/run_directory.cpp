#include "erythro/scenario/run_directory.hpp"

#include "erythro/io/atomic_file.hpp"
#include "erythro/io/csv_table.hpp"

namespace erythro {

RunDirectory::RunDirectory(std::filesystem::path path, const std::vector<std::string>& subdirectories) : path_(std::move(path)) {
  std::filesystem::create_directories(path_);
  for (const std::string& s : subdirectories) std::filesystem::create_directories(path_ / s);
  std::filesystem::remove(path_ / "summary.json");  // a stale summary must not vouch for new files
}

void RunDirectory::csv(const std::string& name, const CsvTable& table) const { table.write(path_ / name); }

const ReportFigure& RunDirectory::figure(ReportFigure figure) {
  report_.figures.push_back(write_figure(path_, std::move(figure)));
  return report_.figures.back();
}

void RunDirectory::vtp(const std::string& name, int dim, const SurfaceTopology* surface, const Eigen::VectorXd& positions,
                       const std::vector<VtkField>& point_fields) const {
  write_vtp(path_ / name, dim, surface, positions, point_fields);
}

void RunDirectory::vtk_series(const std::string& pvd_name, const std::vector<VtkFrame>& frames) const {
  std::vector<PvdEntry> entries;
  entries.reserve(frames.size());
  for (const VtkFrame& f : frames) {
    write_vtp(path_ / f.file, f.dim, f.surface, f.positions, f.point_fields);
    entries.push_back({f.time, f.file, f.part});
  }
  write_pvd(path_ / pvd_name, entries);
}

void RunDirectory::finish(const std::string& summary_json) {
  report_.summary = nlohmann::ordered_json::parse(summary_json);
  write_report_html(path_ / "report.html", report_);
  flush_.write_last(path_ / "summary.json", summary_json);  // the files it vouches for on disk first
}

}  // namespace erythro
