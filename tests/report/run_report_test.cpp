#include "erythro/report/run_report.hpp"

#include <gtest/gtest.h>

#include "erythro/core/error.hpp"
#include "erythro/io/svg_to_png.hpp"
#include "erythro/report/report_assets.hpp"
#include "io/io_test_util.hpp"

namespace erythro {
namespace {

RunReport small_report() {
  RunReport r;
  r.title = "a run";
  r.figures.push_back({"f", {"force", "depth (nm)", "force (nN)"}, {{"erythro", {0, 100, 200}, {0, 1, 2.5}}}, {}, "", {}});
  ReportShapes& s = r.shapes;
  s.dim = 3;
  s.triangles = {0, 1, 2, 0, 2, 3, 0, 3, 1, 1, 3, 2};
  s.frames.push_back({"rest", {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1}, {}, {}});
  s.fields.push_back({"displacement", "um", {{0, 0, 0, 0}}});
  return r;
}

// The data block between the page's JSON <script> tags.
std::string data_block(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"erythro-report-data\">";
  const size_t a = html.find(open) + open.size();
  return html.substr(a, html.find("</script>", a) - a);
}

TEST(RunReport, PageHoldsTheDataTheScriptAndTheStyle) {
  const std::string html = report_html(small_report());
  const auto j = nlohmann::json::parse(data_block(html));
  EXPECT_EQ(j["title"], "a run");
  EXPECT_EQ(j["figures"][0]["series"][0]["y"][2], 2.5);
  EXPECT_EQ(j["shapes"]["frames"][0]["positions"].size(), 12u);
  EXPECT_NE(html.find(std::string(report_script().substr(0, 200))), std::string::npos);
  EXPECT_NE(html.find(std::string(report_style().substr(0, 80))), std::string::npos);
  EXPECT_GT(report_script().size(), 100000u);  // Chart.js and three.js are in it
  // Self-contained: nothing is fetched from the network.
  EXPECT_EQ(html.find("<script src="), std::string::npos);
  EXPECT_EQ(html.find("<link "), std::string::npos);
}

TEST(RunReport, TextThatLooksLikeAClosingTagCannotEndTheDataEarly) {
  RunReport r = small_report();
  r.title = "</script><script>alert(1)</script>";
  const std::string html = report_html(r);
  const auto j = nlohmann::json::parse(data_block(html));  // parses: the block was not cut short
  EXPECT_EQ(j["title"], r.title);
}

TEST(RunReport, NonFiniteNumbersBecomeNull) {
  RunReport r = small_report();
  r.figures[0].series[0].y[1] = std::nan("");
  const auto j = report_json(r);
  EXPECT_TRUE(j["figures"][0]["series"][0]["y"][1].is_null());
}

TEST(RunReport, FieldValuesKeepSixSignificantDigits) {
  RunReport r = small_report();
  r.shapes.fields[0].values[0] = {0.123456789, -2.5e-17 * 1.23456789, 0.0, std::nan("")};
  const auto j = report_json(r);
  const auto& v = j["shapes"]["fields"][0]["values"][0];
  EXPECT_DOUBLE_EQ(v[0].get<double>(), 0.123457);
  EXPECT_NEAR(v[1].get<double>(), -3.08642e-17, 1e-28);
  EXPECT_EQ(v[2].get<double>(), 0.0);
  EXPECT_TRUE(v[3].is_null());
}

TEST(RunReport, RefusesInconsistentData) {
  RunReport r = small_report();
  r.figures[0].series[0].y.pop_back();
  EXPECT_THROW(report_json(r), Error);
  r = small_report();
  r.shapes.triangles[4] = 7;  // a particle that does not exist
  EXPECT_THROW(report_json(r), Error);
  r = small_report();
  r.shapes.fields[0].values[0].pop_back();
  EXPECT_THROW(report_json(r), Error);
  r = small_report();
  r.shapes.frames.push_back({"second", {0, 0, 0}, {}, {}});  // another particle count, shared mesh
  EXPECT_THROW(report_json(r), Error);
  r = small_report();
  r.tables.push_back({"t", "", {"a", "b"}, {{1}}, -1});
  EXPECT_THROW(report_json(r), Error);
  r = small_report();
  r.figures[0].categories = {"a", "b"};  // a bar chart needs one value per category
  EXPECT_THROW(report_json(r), Error);
}

// One series per term, energies converted from pN*um to J (1 pN*um = 1e-18 J), colours in order.
TEST(RunReport, EnergyTermSeries) {
  const auto s = energy_term_series({"E_L", "E_B"}, {0, 10}, {{1.0, 2.0}, {3.0, 4.0}});
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[1].label, "E_B");
  EXPECT_EQ(s[1].x, (std::vector<double>{0, 10}));
  EXPECT_DOUBLE_EQ(s[1].y[1], 4e-18);
  EXPECT_EQ(s[0].color, std::string(series_colour(0)));
  EXPECT_NE(s[0].color, s[1].color);
  EXPECT_THROW(energy_term_series({"E_L"}, {0, 10}, {{1.0}}), Error);
}

TEST(RunReport, WriteFigureWritesSvgAndPngOfTheSameSize) {
  const auto dir = test::scratch_dir();
  ReportFigure f = write_figure(dir, small_report().figures[0]);
  ASSERT_EQ(f.files, (std::vector<std::string>{"f.svg", "f.png"}));
  EXPECT_EQ(test::read_raw(dir / "f.svg").rfind("<svg", 0), 0u);
  EXPECT_EQ(png_size(test::read_raw(dir / "f.png")), std::make_pair(1080, 720));  // 720 x 480 px at 1.5
  write_report_html(dir / "report.html", small_report());
  EXPECT_EQ(test::read_raw(dir / "report.html"), report_html(small_report()));
}

std::vector<ReportFigure> several_figures() {
  std::vector<ReportFigure> v;
  for (int k = 0; k < 5; ++k)
    v.push_back({"line" + std::to_string(k), {"force " + std::to_string(k), "depth (nm)", "force (nN)"},
                 {{"erythro", {0, 100, 200}, {0, 1.0 + k, 2.5 * k}}}, {}, "", {}});
  v.push_back({"bars", {"counts", "stage", "spicules"}, {{"erythro", {}, {12, 18, 30}}}, {"I", "II", "III"}, "", {}});
  return v;
}

// The same files as write_figure, figure by figure, for any number of threads; the order kept.
TEST(RunReport, WriteFiguresWritesWhatWriteFigureWritesOnAnyThreads) {
  const auto root = test::scratch_dir();
  const auto one_by_one = root / "serial";
  for (const ReportFigure& f : several_figures()) write_figure(one_by_one, f);
  for (int threads : {0, 1, 2, 3, 8}) {
    const auto dir = root / ("threads" + std::to_string(threads));
    const std::vector<ReportFigure> out = write_figures(dir, several_figures(), threads);
    ASSERT_EQ(out.size(), several_figures().size());
    for (std::size_t i = 0; i < out.size(); ++i) {
      const std::string name = several_figures()[i].name;
      EXPECT_EQ(out[i].name, name);
      EXPECT_EQ(out[i].files, (std::vector<std::string>{name + ".svg", name + ".png"}));
      for (const std::string& file : out[i].files)
        EXPECT_EQ(test::read_raw(dir / file), test::read_raw(one_by_one / file)) << file << ", threads " << threads;
    }
  }
  EXPECT_TRUE(write_figures(root / "none", {}).empty());
  EXPECT_THROW(write_figures(root / "refused", several_figures(), -1), Error);
  EXPECT_FALSE(std::filesystem::exists(root / "refused"));
}

// A figure that cannot be drawn (no size) throws on the calling thread, and no file is written.
TEST(RunReport, WriteFiguresThrowsBeforeWritingWhenAFigureCannotBeDrawn) {
  std::vector<ReportFigure> v = several_figures();
  v[3].spec.width = 0;
  v[3].spec.height = 0;
  const auto root = test::scratch_dir();
  EXPECT_THROW(write_figure(root / "alone", v[3]), Error);  // as one figure alone
  const auto dir = root / "out";
  EXPECT_THROW(write_figures(dir, v, 2), Error);
  EXPECT_FALSE(std::filesystem::exists(dir));
}

}  // namespace
}  // namespace erythro
