#include "erythro/scenario/run_directory.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "erythro/core/error.hpp"
#include "erythro/io/csv_table.hpp"
#include "erythro/mesh/generators.hpp"
#include "io/io_test_util.hpp"

namespace erythro {
namespace {

using test::contains;
using test::read_raw;
using test::scratch_dir;
using test::write_raw;

const std::string kSummary = "{\n  \"scenario\": \"test\",\n  \"value\": 1.5\n}\n";

CsvTable small_table() {
  CsvTable t({"x_um", "y_um"});
  t.add_row({1, 2});
  t.add_row({3, 4});
  return t;
}

ReportFigure small_figure() {
  return {"line", {"a line", "x (um)", "y (um)"}, {{"y", {0, 1, 2}, {0, 1, 4}, "#1f77b4"}}, {}, "A line.", {}};
}

TEST(RunDirectory, CreatesTheFolderAndItsSubdirectoriesAndRemovesAStaleSummary) {
  const auto root = scratch_dir() / "run";
  std::filesystem::create_directories(root);
  write_raw(root / "summary.json", "{\"stale\": true}\n");
  const RunDirectory dir(root, {"shapes", "beads"});
  EXPECT_FALSE(std::filesystem::exists(root / "summary.json"));
  EXPECT_TRUE(std::filesystem::is_directory(root / "shapes"));
  EXPECT_TRUE(std::filesystem::is_directory(root / "beads"));
  EXPECT_EQ(dir.file("curve.csv"), root / "curve.csv");
}

TEST(RunDirectory, WritesEveryFileThenTheReportAndTheSummaryLast) {
  const auto root = scratch_dir() / "run";
  RunDirectory dir(root, {"shapes"});
  dir.csv("curve.csv", small_table());
  EXPECT_EQ(read_raw(root / "curve.csv"), small_table().to_string());
  const ReportFigure& f = dir.figure(small_figure());
  EXPECT_EQ(f.files, (std::vector<std::string>{"line.svg", "line.png"}));
  ASSERT_EQ(dir.report().figures.size(), 1u);
  EXPECT_TRUE(contains(read_raw(root / "line.svg"), "a line"));
  EXPECT_GT(std::filesystem::file_size(root / "line.png"), 0u);
  const Membrane ring = make_ring(8, 1.0);
  dir.vtp("ring.vtp", 2, nullptr, ring.positions);
  dir.vtk_series("shapes.pvd", {{"shapes/a.vtp", 0, 0, 2, nullptr, ring.positions, {}},
                                {"shapes/b.vtp", 2.5, 1, 2, nullptr, 2 * ring.positions, {{"tag", 1, std::vector<double>(8, 1.0)}}}});
  for (const char* name : {"ring.vtp", "shapes/a.vtp", "shapes/b.vtp"}) EXPECT_TRUE(std::filesystem::exists(root / name)) << name;
  EXPECT_TRUE(contains(read_raw(root / "shapes/b.vtp"), "Name=\"tag\""));
  const std::string pvd = read_raw(root / "shapes.pvd");
  EXPECT_TRUE(contains(pvd, "timestep=\"0\" group=\"\" part=\"0\" file=\"shapes/a.vtp\"")) << pvd;
  EXPECT_TRUE(contains(pvd, "timestep=\"2.5\" group=\"\" part=\"1\" file=\"shapes/b.vtp\"")) << pvd;
  EXPECT_LT(pvd.find("shapes/a.vtp"), pvd.find("shapes/b.vtp"));
  dir.report().title = "a test run";
  EXPECT_FALSE(std::filesystem::exists(root / "report.html"));
  EXPECT_FALSE(std::filesystem::exists(root / "summary.json"));  // nothing vouches before finish
  dir.finish(kSummary);
  EXPECT_EQ(read_raw(root / "summary.json"), kSummary);
  const std::string html = read_raw(root / "report.html");
  EXPECT_TRUE(contains(html, "a test run"));
  EXPECT_TRUE(contains(html, "line.png"));
  EXPECT_EQ(dir.report().summary.value("value", 0.0), 1.5);  // the report shows the summary
}

// The files reach the disk together: none flushed on its own, one flush before summary.json and
// one after it (one filesystem), however many files the run writes.
TEST(RunDirectory, FlushesItsFilesAtOnceBeforeTheSummary) {
  const auto root = scratch_dir() / "run";
  const unsigned long long before = disk_flush_count();
  {
    RunDirectory dir(root, {"shapes"});
    for (int i = 0; i < 6; ++i) dir.csv("curve" + std::to_string(i) + ".csv", small_table());
    dir.figure(small_figure());
    EXPECT_EQ(disk_flush_count(), before);
    dir.finish(kSummary);
    EXPECT_EQ(disk_flush_count() - before, 2u);
  }
  EXPECT_EQ(read_raw(root / "summary.json"), kSummary);
  EXPECT_EQ(read_raw(root / "curve5.csv"), small_table().to_string());
}

// A step that throws leaves no summary.json (and a stale one is gone): in a scenario's own code,
// in a series the VTK writer refuses, or in the report.
TEST(RunDirectory, LeavesNoSummaryWhenAStepThrows) {
  const auto root = scratch_dir() / "run";
  const auto stale = [&] {
    std::filesystem::create_directories(root);
    write_raw(root / "summary.json", "{\"stale\": true}\n");
  };
  stale();
  const auto failing_step = [&] {
    RunDirectory dir(root);
    dir.csv("curve.csv", small_table());
    throw std::runtime_error("the scenario's step failed");  // before finish
  };
  EXPECT_THROW(failing_step(), std::runtime_error);
  EXPECT_TRUE(std::filesystem::exists(root / "curve.csv"));
  EXPECT_FALSE(std::filesystem::exists(root / "summary.json"));

  stale();
  const auto bad_series = [&] {
    RunDirectory dir(root);
    const Membrane ring = make_ring(8, 1.0);
    dir.vtk_series("shapes.pvd", {{"a.vtp", std::numeric_limits<double>::quiet_NaN(), 0, 2, nullptr, ring.positions, {}}});
    dir.finish(kSummary);
  };
  EXPECT_THROW(bad_series(), Error);
  EXPECT_FALSE(std::filesystem::exists(root / "summary.json"));

  stale();
  const auto bad_report = [&] {
    RunDirectory dir(root);
    ReportTable bad{"bad", "", {"a", "b"}, {}, -1};
    bad.rows.push_back({nlohmann::ordered_json(1)});  // a row of 1 cell for 2 columns
    dir.report().tables.push_back(bad);
    dir.finish(kSummary);
  };
  EXPECT_THROW(bad_report(), Error);
  EXPECT_FALSE(std::filesystem::exists(root / "report.html"));
  EXPECT_FALSE(std::filesystem::exists(root / "summary.json"));
}

}  // namespace
}  // namespace erythro
