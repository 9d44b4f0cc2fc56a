#pragma once

#include <spall/base/exceptions.h>

#include <deal.II/base/utilities.h>

#include <array>
#include <string>

namespace spall::base
{
  /**
   * A list of vector components as a scene writes it: "x, z" gives {true, false, true},
   * "none" nothing. Anything else is refused, naming @p where (the file, subsection and
   * entry) and what is allowed.
   */
  inline std::array<bool, 3>
  parse_component_list (const std::string &text, const std::string &where)
  {
    std::array<bool, 3> listed{{false, false, false}};
    if (text == "none")
      return listed;
    for (const std::string &item : dealii::Utilities::split_string_list (text, ','))
      {
        check_input (item == "x" || item == "y" || item == "z",
                     where + ": '" + item + "' is not x, y or z (allowed: 'none' or a list of x, y, z)");
        listed[item[0] - 'x'] = true;
      }
    return listed;
  }
} // namespace spall::base
