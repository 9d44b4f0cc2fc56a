#pragma once

#include <cmath>
#include <cstdlib>
#include <sstream>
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

  /**
   * Reads @p text, blanks around it allowed, as a number into @p value; false if it is
   * not a finite one that a double holds (NaN, infinities, overflow and underflow, such
   * as 1e-400000, are refused).
   */
  inline bool
  read_number (const std::string &text, double &value)
  {
    std::size_t used = 0;
    try
      {
        value = std::stod (text, &used);
      }
    catch (...)
      {
        return false;
      }
    return used > 0 && trim (text.substr (used)).empty () && std::isfinite (value);
  }

  /**
   * @p x in the fewest significant digits that read back as the same double (at most
   * 17): 1e-06 and 0.05, not 9.9999999999999995e-07 and 0.050000000000000003.
   */
  inline std::string
  exact_text (const double x)
  {
    for (int digits = 1;; ++digits)
      {
        std::ostringstream s;
        s.precision (digits);
        s << x;
        if (digits >= 17 || !std::isfinite (x) || std::strtod (s.str ().c_str (), nullptr) == x)
          return s.str ();
      }
  }
} // namespace spall::base
