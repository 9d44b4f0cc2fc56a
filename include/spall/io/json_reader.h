#pragma once

#include <map>
#include <string>

namespace spall::io
{
  /**
   * A JSON file read back flat, as `spall study` needs it: every number, string and
   * boolean under its path of keys joined by '/' ("energy/balance error"; array items
   * by their index, "a/0"). Booleans read as 1 and 0, null as NaN (spall writes NaN as null).
   */
  struct FlatJson
  {
    std::map<std::string, double> numbers;
    std::map<std::string, std::string> strings;
  };

  /** Parses @p text; throws std::runtime_error naming @p origin and the offset on a syntax error. */
  FlatJson parse_json (const std::string &text, const std::string &origin);

  /** Reads and parses the file @p filename; throws std::runtime_error if it cannot. */
  FlatJson read_json (const std::string &filename);
} // namespace spall::io
