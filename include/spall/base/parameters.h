#pragma once

#include <deal.II/base/parameter_handler.h>

#include <spall/base/vec3.h>

#include <string>

namespace spall::base
{
  /**
   * Helpers so that every number in a scene file has a bounded pattern and a unit.
   * The documentation string is prefixed with the unit in brackets, which
   * `spall info --parameters` prints beside the range.
   */
  void declare_double (dealii::ParameterHandler &prm, const std::string &name,
                       double default_value, double min, double max,
                       const std::string &unit, const std::string &doc);

  void declare_integer (dealii::ParameterHandler &prm, const std::string &name,
                        long default_value, long min, long max, const std::string &doc);

  /** A comma-separated triple "x, y, z", each component within [min, max]. */
  void declare_vec3 (dealii::ParameterHandler &prm, const std::string &name,
                     const Vec3 &default_value, double min, double max,
                     const std::string &unit, const std::string &doc);

  void declare_bool (dealii::ParameterHandler &prm, const std::string &name,
                     bool default_value, const std::string &doc);

  /** One of a fixed set of words, e.g. "box|cylinder|gmsh". */
  void declare_choice (dealii::ParameterHandler &prm, const std::string &name,
                       const std::string &default_value, const std::string &choices,
                       const std::string &doc);

  void declare_string (dealii::ParameterHandler &prm, const std::string &name,
                       const std::string &default_value, const std::string &doc);

  Vec3 get_vec3 (const dealii::ParameterHandler &prm, const std::string &name);

  /** Formats a Vec3 as the scene files write it. */
  std::string to_string (const Vec3 &v);
} // namespace spall::base
