#include "erythro/io/csv_table.hpp"

#include <fmt/format.h>

#include "erythro/core/error.hpp"
#include "erythro/io/atomic_file.hpp"
#include "read_text_file.hpp"
#include "text_parsing.hpp"

namespace erythro {
namespace {

using io_detail::quote;

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += ", ";
    out += names[i];
  }
  return out;
}

// Splits a line at commas, trimming blanks around each cell.
std::vector<std::string_view> split_cells(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      cells.push_back(io_detail::trim(line.substr(start)));
      break;
    }
    cells.push_back(io_detail::trim(line.substr(start, comma - start)));
    start = comma + 1;
  }
  return cells;
}

}  // namespace

CsvTable::CsvTable(std::vector<std::string> columns) : columns_(std::move(columns)) {
  if (columns_.empty()) throw InputError("CSV columns", "(none)", "at least one column");
  for (const std::string& name : columns_) {
    if (name.empty() || name.find_first_of(",\"\r\n") != std::string::npos ||
        io_detail::trim(name) != name)
      throw InputError("CSV column name", quote(name),
                       "a non-empty name without commas, quotes, line breaks or surrounding blanks");
  }
}

void CsvTable::add_row(const std::vector<double>& values) {
  if (values.size() != columns_.size())
    throw Error(fmt::format("CSV row {} has {} values but the table has {} columns ({})",
                            rows_.size() + 1, values.size(), columns_.size(), joined(columns_)));
  rows_.push_back(values);
}

std::string CsvTable::to_string() const {
  fmt::memory_buffer out;
  for (std::size_t j = 0; j < columns_.size(); ++j) {
    if (j > 0) out.push_back(',');
    out.append(std::string_view(columns_[j]));
  }
  out.push_back('\n');
  for (const std::vector<double>& r : rows_) {
    for (std::size_t j = 0; j < r.size(); ++j) {
      if (j > 0) out.push_back(',');
      io_detail::append_double(out, r[j]);
    }
    out.push_back('\n');
  }
  return fmt::to_string(out);
}

void CsvTable::write(const std::filesystem::path& path) const { write_file_atomic(path, to_string()); }

CsvTable read_csv(const std::filesystem::path& path) {
  const std::string text = io_detail::read_text_file(path, "CSV file");
  std::vector<std::string_view> lines = io_detail::split_lines(text);
  // Trailing empty lines (a final line end, an editor's extra newline) carry nothing.
  while (!lines.empty() && io_detail::trim(lines.back()).empty()) lines.pop_back();
  const auto where = [&](std::size_t index) { return fmt::format("{}:{}", path.string(), index + 1); };

  if (lines.empty())
    throw InputError(where(0), "(empty file)", "a header line of column names followed by numeric rows");

  std::string_view header = lines[0];
  if (header.size() >= 3 && header.substr(0, 3) == "\xEF\xBB\xBF") header.remove_prefix(3);  // UTF-8 BOM
  std::vector<std::string_view> names = split_cells(header);
  bool all_numeric = true;
  for (std::string_view& name : names) {
    if (name.size() >= 2 && name.front() == '"' && name.back() == '"')
      name = io_detail::trim(name.substr(1, name.size() - 2));
    if (name.empty() || name.find('"') != std::string_view::npos)
      throw InputError(where(0), quote(header),
                       "a header line of non-empty column names separated by commas");
    all_numeric = all_numeric && io_detail::parse_double(name).has_value();
  }
  if (all_numeric)
    throw InputError(where(0), quote(header),
                     "a header line of column names (the first line is numeric: missing header)");

  std::vector<std::string> columns(names.begin(), names.end());
  CsvTable table(columns);
  std::vector<double> row(columns.size());
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string_view> cells = split_cells(lines[i]);
    if (cells.size() != columns.size()) {
      const bool blank = cells.size() == 1 && cells[0].empty();
      throw InputError(where(i), blank ? std::string("(blank line)") : fmt::format("a row of {} cell{}", cells.size(), cells.size() == 1 ? "" : "s"),
                       fmt::format("{} comma-separated numbers, one per column ({})", columns.size(),
                                   joined(columns)));
    }
    for (std::size_t j = 0; j < cells.size(); ++j) {
      const std::optional<double> v = io_detail::parse_double(cells[j]);
      if (!v)
        throw InputError(where(i), quote(cells[j]),
                         fmt::format("a number in column {} ({})", j + 1, columns[j]));
      row[j] = *v;
    }
    table.add_row(row);
  }
  return table;
}

}  // namespace erythro
