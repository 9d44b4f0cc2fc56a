#include <spall/io/history_writer.h>

#include <charconv>
#include <filesystem>
#include <iomanip>
#include <locale>
#include <stdexcept>

namespace spall::io
{
  namespace
  {
    std::vector<std::string>
    split (const std::string &line, const char separator)
    {
      std::vector<std::string> fields;
      std::size_t begin = 0;
      while (true)
        {
          const std::size_t end = line.find (separator, begin);
          fields.push_back (line.substr (begin, end - begin));
          if (end == std::string::npos)
            return fields;
          begin = end + 1;
        }
    }

    /** std::from_chars, unlike strtod, ignores the locale and parses exactly. */
    double
    parse_double (const std::string &field, const std::string &filename,
                  const std::size_t line_number)
    {
      double value = 0.;
      const char *first = field.data (), *last = field.data () + field.size ();
      const auto [end, error] = std::from_chars (first, last, value);
      if (error != std::errc () || end != last)
        throw std::runtime_error ("history '" + filename + "', line " +
                                  std::to_string (line_number) + ": cannot read '" + field +
                                  "' as a number");
      return value;
    }

    /** Tolerates files that went through a Windows editor. */
    void
    strip_carriage_return (std::string &line)
    {
      if (!line.empty () && line.back () == '\r')
        line.pop_back ();
    }
  } // namespace

  HistoryWriter::HistoryWriter (const std::string &filename,
                                const std::vector<std::string> &columns)
    : filename (filename)
    , out (filename, std::ios::out | std::ios::trunc)
    , n_columns (columns.size ())
  {
    if (!out)
      throw std::runtime_error ("cannot open history file '" + filename + "' for writing");
    for (const std::string &column : columns)
      if (column.find_first_of (",\n\r") != std::string::npos)
        throw std::runtime_error ("history file '" + filename + "': column name '" + column +
                                  "' contains a separator");
    out.imbue (std::locale::classic ());
    out << std::setprecision (17);
    for (std::size_t i = 0; i < columns.size (); ++i)
      out << (i == 0 ? "" : ",") << columns[i];
    out << '\n' << std::flush;
  }

  HistoryWriter::HistoryWriter (const std::string &filename, const std::vector<std::string> &columns,
                                const std::uint64_t size)
    : filename (filename), n_columns (columns.size ())
  {
    std::string header;
    for (std::size_t i = 0; i < columns.size (); ++i)
      header += (i == 0 ? "" : ",") + columns[i];
    std::string first_line;
    {
      std::ifstream in (filename);
      std::getline (in, first_line);
    }
    std::error_code error;
    const auto found = std::filesystem::file_size (filename, error);
    if (error || found < size || first_line != header)
      throw std::runtime_error ("history file '" + filename + "' does not hold the rows of the checkpoint "
                                "(missing, shorter, or with other columns): cannot resume it");
    std::filesystem::resize_file (filename, size);
    out.open (filename, std::ios::out | std::ios::app);
    if (!out)
      throw std::runtime_error ("cannot open history file '" + filename + "' for writing");
    out.imbue (std::locale::classic ());
    out << std::setprecision (17);
  }

  std::uint64_t
  HistoryWriter::size () const
  {
    return std::filesystem::file_size (filename);
  }

  void
  HistoryWriter::write_row (const std::vector<double> &values)
  {
    if (values.size () != n_columns)
      throw std::runtime_error ("history file '" + filename + "': row of " +
                                std::to_string (values.size ()) + " values for " +
                                std::to_string (n_columns) + " columns");
    for (std::size_t i = 0; i < values.size (); ++i)
      out << (i == 0 ? "" : ",") << values[i];
    // Flushed so that a killed run keeps every row written so far.
    out << '\n' << std::flush;
    if (!out)
      throw std::runtime_error ("cannot write to history file '" + filename + "'");
  }

  std::vector<double>
  History::column (const std::string &name) const
  {
    for (std::size_t c = 0; c < columns.size (); ++c)
      if (columns[c] == name)
        {
          std::vector<double> values;
          values.reserve (rows.size ());
          for (const std::vector<double> &row : rows)
            values.push_back (row[c]);
          return values;
        }
    std::string available;
    for (const std::string &column : columns)
      available += (available.empty () ? "" : ", ") + column;
    throw std::runtime_error ("history has no column '" + name + "' (available: " +
                              available + ")");
  }

  History
  read_history (const std::string &filename)
  {
    std::ifstream in (filename);
    if (!in)
      throw std::runtime_error ("cannot open history file '" + filename + "'");
    History history;
    std::string line;
    if (!std::getline (in, line))
      throw std::runtime_error ("history file '" + filename + "' is empty");
    strip_carriage_return (line);
    history.columns = split (line, ',');
    for (std::size_t line_number = 2; std::getline (in, line); ++line_number)
      {
        strip_carriage_return (line);
        if (line.empty ())
          continue;
        const std::vector<std::string> fields = split (line, ',');
        if (fields.size () != history.columns.size ())
          throw std::runtime_error ("history file '" + filename + "', line " +
                                    std::to_string (line_number) + ": " +
                                    std::to_string (fields.size ()) + " values for " +
                                    std::to_string (history.columns.size ()) + " columns");
        std::vector<double> &row = history.rows.emplace_back ();
        for (const std::string &field : fields)
          row.push_back (parse_double (field, filename, line_number));
      }
    return history;
  }
} // namespace spall::io
