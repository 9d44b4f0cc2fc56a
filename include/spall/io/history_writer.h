#pragma once

#include <cstdint>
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
    /**
     * Resumes @p filename after a restart: it must start with the header of @p columns;
     * it is cut to its first @p size bytes (the rows up to the checkpoint), and rows are
     * appended after them.
     */
    HistoryWriter (const std::string &filename, const std::vector<std::string> &columns, std::uint64_t size);
    /** Appends a row; its size must match the columns. */
    void write_row (const std::vector<double> &values);
    /** Bytes in the file so far (every row is flushed). */
    std::uint64_t size () const;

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
