#pragma once

#include <fstream>
#include <string>
#include <vector>

namespace spall::io
{
  /**
   * history.csv: one header line with the column names, then one line per recorded
   * time, numbers written with 17 significant digits so that the file can be used to
   * compare runs bit for bit. Lines are flushed so a killed run keeps its history.
   */
  class HistoryWriter
  {
  public:
    HistoryWriter (const std::string &filename, const std::vector<std::string> &columns);
    /** Appends a row; its size must match the columns. */
    void write_row (const std::vector<double> &values);

  private:
    std::string filename;
    std::ofstream out;
    std::size_t n_columns;
  };

  /** Reads a history.csv back: column names and rows (used by tests and `spall study`). */
  struct History
  {
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;
    /** The values of column @p name; throws if absent. */
    std::vector<double> column (const std::string &name) const;
  };
  History read_history (const std::string &filename);
} // namespace spall::io
