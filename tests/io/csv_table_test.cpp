#include "erythro/io/csv_table.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "erythro/core/error.hpp"
#include "io_test_util.hpp"

namespace erythro {
namespace {

namespace fs = std::filesystem;
using test::contains;

TEST(CsvTable, ToStringUsesFullPrecision) {
  CsvTable t({"x_um", "energy_J"});
  t.add_row({0.1, 1.0 / 3.0});
  t.add_row({-2.5, 1e21});
  EXPECT_EQ(t.to_string(), "x_um,energy_J\n0.10000000000000001,0.33333333333333331\n-2.5,1e+21\n");
}

TEST(CsvTable, NanIsWrittenAsNan) {
  CsvTable t({"a", "b"});
  t.add_row({std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::quiet_NaN()});
  EXPECT_EQ(t.to_string(), "a,b\nnan,nan\n");
}

TEST(CsvTable, AddRowRefusesWrongSize) {
  CsvTable t({"a", "b"});
  EXPECT_THROW(t.add_row({1.0}), Error);
  EXPECT_THROW(t.add_row({1.0, 2.0, 3.0}), Error);
  EXPECT_EQ(t.num_rows(), 0u);
}

TEST(CsvTable, RefusesBadColumnNames) {
  EXPECT_THROW(CsvTable({}), InputError);
  EXPECT_THROW(CsvTable({"a,b"}), InputError);
  EXPECT_THROW(CsvTable({""}), InputError);
}

TEST(CsvTable, WriteReadRoundTripIsExact) {
  const fs::path file = test::scratch_dir() / "sub" / "t.csv";
  CsvTable t({"depth_nm", "energy_J", "reduced_volume"});
  t.add_row({0.0, 1.0 / 3.0, std::nextafter(1.0, 2.0)});
  t.add_row({1e-300, -4.9406564584124654e-324, std::numeric_limits<double>::quiet_NaN()});
  t.write(file);
  const CsvTable r = read_csv(file);
  ASSERT_EQ(r.columns(), t.columns());
  ASSERT_EQ(r.num_rows(), 2u);
  EXPECT_EQ(r.row(0), t.row(0));  // bitwise-equal doubles
  EXPECT_EQ(r.row(1)[0], 1e-300);
  EXPECT_EQ(r.row(1)[1], -4.9406564584124654e-324);
  EXPECT_TRUE(std::isnan(r.row(1)[2]));
}

TEST(CsvTable, ReadAcceptsCrlfBlanksAndTrailingEmptyLine) {
  const fs::path file = test::scratch_dir() / "crlf.csv";
  test::write_raw(file, "a_um, b_J\r\n1, 2.5\r\n-3e2,nan\r\n\r\n");
  const CsvTable r = read_csv(file);
  ASSERT_EQ(r.columns(), (std::vector<std::string>{"a_um", "b_J"}));
  ASSERT_EQ(r.num_rows(), 2u);
  EXPECT_EQ(r.row(0), (std::vector<double>{1.0, 2.5}));
  EXPECT_EQ(r.row(1)[0], -300.0);
  EXPECT_TRUE(std::isnan(r.row(1)[1]));
}

TEST(CsvTable, ReadAcceptsHeaderOnly) {
  const fs::path file = test::scratch_dir() / "header.csv";
  test::write_raw(file, "x_um");
  const CsvTable r = read_csv(file);
  EXPECT_EQ(r.columns(), std::vector<std::string>{"x_um"});
  EXPECT_EQ(r.num_rows(), 0u);
}

TEST(CsvTable, ReadRefusesRaggedRow) {
  const fs::path file = test::scratch_dir() / "ragged.csv";
  test::write_raw(file, "a,b\n1,2\n3\n4,5\n");
  try {
    read_csv(file);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), file.string() + ":3");
    EXPECT_EQ(e.value(), "a row of 1 cell");
    EXPECT_TRUE(contains(e.allowed(), "2 comma-separated numbers")) << e.what();
  }
}

TEST(CsvTable, ReadRefusesNonNumericCell) {
  const fs::path file = test::scratch_dir() / "text.csv";
  test::write_raw(file, "x_um,y_um\n1,2\n3,4.0abc\n");
  try {
    read_csv(file);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), file.string() + ":3");
    EXPECT_EQ(e.value(), "\"4.0abc\"");
    EXPECT_TRUE(contains(e.allowed(), "column 2 (y_um)")) << e.what();
  }
}

TEST(CsvTable, ReadRefusesBlankLineInside) {
  const fs::path file = test::scratch_dir() / "blank.csv";
  test::write_raw(file, "a\n1\n\n2\n");
  try {
    read_csv(file);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), file.string() + ":3");
  }
}

TEST(CsvTable, ReadRefusesEmptyFile) {
  const fs::path file = test::scratch_dir() / "empty.csv";
  test::write_raw(file, "\n\n");
  try {
    read_csv(file);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), file.string() + ":1");
    EXPECT_TRUE(contains(e.what(), "empty file")) << e.what();
  }
}

TEST(CsvTable, ReadRefusesMissingHeader) {
  const fs::path file = test::scratch_dir() / "noheader.csv";
  test::write_raw(file, "1,2\n3,4\n");
  try {
    read_csv(file);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), file.string() + ":1");
    EXPECT_TRUE(contains(e.what(), "missing header")) << e.what();
  }
}

TEST(CsvTable, ReadRefusesMissingFile) {
  const fs::path file = test::scratch_dir() / "nope.csv";
  try {
    read_csv(file);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.value(), file.string());
    EXPECT_TRUE(contains(e.what(), "No such file")) << e.what();
  }
}

}  // namespace
}  // namespace erythro
