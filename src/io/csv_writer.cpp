/// \file
/// \brief CsvWriter: rows kept in memory, the whole table rewritten atomically on flush().
#include "seiche/io/csv_writer.hpp"

#include <limits>
#include <sstream>
#include <stdexcept>

#include "number_text.hpp"
#include "seiche/io/atomic_file.hpp"

namespace seiche::io {
namespace {

std::string join(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t k = 0; k < cells.size(); ++k) line += (k ? "," : "") + cells[k];
  return line;
}

std::vector<std::string> split_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream stream(line);
  while (std::getline(stream, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

CsvWriter::CsvWriter(std::string path, std::vector<std::string> columns)
    : path_(std::move(path)), columns_(std::move(columns)), absent_(columns_.size(), false) {}

void CsvWriter::mark_absent(const std::string& column) {
  for (std::size_t k = 0; k < columns_.size(); ++k)
    if (columns_[k] == column) {
      absent_[k] = true;
      return;
    }
  throw std::invalid_argument("CsvWriter '" + path_ + "': no column '" + column + "'");
}

CsvWriter CsvWriter::resume(std::string path, std::vector<std::string> columns,
                            std::size_t keep_rows) {
  CsvWriter writer(path, std::move(columns));
  std::istringstream text(read_file(path));
  std::string line;
  int line_number = 1;
  if (!std::getline(text, line) || split_line(line) != writer.columns_)
    throw IoError("cannot resume '" + path + "': its header is not '" + join(writer.columns_) + "'");
  while (writer.rows_.size() < keep_rows && std::getline(text, line)) {
    ++line_number;
    std::vector<double> row;
    for (const std::string& cell : split_line(line)) {
      if (cell.empty() && row.size() < writer.absent_.size()) {  // an absent column (mark_absent)
        writer.absent_[row.size()] = true;
        row.push_back(std::numeric_limits<double>::quiet_NaN());
        continue;
      }
      const auto value = detail::parse_double(cell);
      if (!value)
        throw IoError("cannot resume '" + path + "': line " + std::to_string(line_number) +
                      ": '" + cell + "' is not a number");
      row.push_back(*value);
    }
    if (row.size() != writer.columns_.size())
      throw IoError("cannot resume '" + path + "': line " + std::to_string(line_number) + " has " +
                    std::to_string(row.size()) + " values, expected " +
                    std::to_string(writer.columns_.size()));
    writer.rows_.push_back(std::move(row));
  }
  if (writer.rows_.size() < keep_rows)
    throw IoError("cannot resume '" + path + "': it has " + std::to_string(writer.rows_.size()) +
                  " rows, the checkpoint needs " + std::to_string(keep_rows));
  writer.flush();
  return writer;
}

void CsvWriter::add_row(const std::vector<double>& values) {
  if (values.size() != columns_.size())
    throw std::invalid_argument("CsvWriter '" + path_ + "': a row of " +
                                std::to_string(values.size()) + " values for " +
                                std::to_string(columns_.size()) + " columns");
  rows_.push_back(values);
}

void CsvWriter::flush() {
  std::string text = join(columns_) + "\n";
  for (const std::vector<double>& row : rows_) {
    for (std::size_t k = 0; k < row.size(); ++k) {
      if (k) text += ',';
      if (!absent_[k]) text += detail::exact_text(row[k]);
    }
    text += '\n';
  }
  write_file_atomically(path_, text);
}

}  // namespace seiche::io
