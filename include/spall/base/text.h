#pragma once

#include <string>

namespace spall::base
{
  /** @p s without leading and trailing blanks (spaces, tabs, carriage returns). */
  inline std::string
  trim (const std::string &s)
  {
    const auto b = s.find_first_not_of (" \t\r");
    const auto e = s.find_last_not_of (" \t\r");
    return b == std::string::npos ? std::string () : s.substr (b, e - b + 1);
  }
} // namespace spall::base
