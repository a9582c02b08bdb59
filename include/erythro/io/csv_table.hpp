#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace erythro {

// A table written as CSV. Column names carry their unit, e.g. "depth_nm", "energy_J",
// "x_um"; dimensionless columns say so by their name (e.g. "reduced_volume").
class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> columns);
  // Appends a row; throws erythro::Error if its size differs from the number of columns.
  void add_row(const std::vector<double>& values);
  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t num_rows() const { return rows_.size(); }
  const std::vector<double>& row(std::size_t i) const { return rows_[i]; }
  // Full-precision text (%.17g), header line first, '\n' line ends.
  std::string to_string() const;
  // Atomic write (write_file_atomic).
  void write(const std::filesystem::path& path) const;

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> rows_;
};

// Reads a CSV file with a header line into a table. Throws erythro::InputError naming the file,
// the line and the problem (ragged rows, non-numeric cells, empty file).
CsvTable read_csv(const std::filesystem::path& path);

}  // namespace erythro
