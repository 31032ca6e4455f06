#pragma once
/// \file
/// \brief A CSV table (diagnostics.csv, probes, transects): a header line of column names, then
/// one row of numbers per output, at full precision (%.17g, so a value reads back bitwise); the
/// cells of a column marked absent are empty.
/// Rows are kept in memory and the file is rewritten atomically on flush().
#include <cstddef>
#include <string>
#include <vector>

namespace seiche::io {

class CsvWriter {
 public:
  CsvWriter(std::string path, std::vector<std::string> columns);

  /// For a restart: reads the existing table at `path` (which must have exactly these columns),
  /// keeps its first `keep_rows` rows and rewrites it atomically (a column with an empty cell stays
  /// absent). Throws IoError.
  static CsvWriter resume(std::string path, std::vector<std::string> columns,
                          std::size_t keep_rows);

  /// Marks a column absent: its cells are written empty whatever the rows hold (a quantity the case
  /// does not define; the reason belongs in run.log). An unknown name is std::invalid_argument.
  void mark_absent(const std::string& column);

  /// Appends a row; `values` must have one value per column (std::invalid_argument otherwise).
  void add_row(const std::vector<double>& values);
  /// Rows are kept and the file rewritten atomically on flush(); flush after each output.
  /// Throws IoError (naming the path).
  void flush();

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t row_count() const { return rows_.size(); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> rows_;
  std::vector<bool> absent_;  ///< per column
};

}  // namespace seiche::io
