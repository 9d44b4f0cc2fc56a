#pragma once

#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::scene
{
  /**
   * The candidate closest to @p wrong by edit distance (case-insensitive), if it is
   * close enough to be a misspelling (at most 1 edit for short names, a third of the
   * name's length for longer ones); empty otherwise.
   */
  std::string closest_name (const std::string &wrong, const std::vector<std::string> &candidates);

  /**
   * The names declared in @p prm directly in subsection @p path ("" for the top level,
   * "DEM/Cohesive law"): its entries, or its subsections when @p subsections.
   */
  std::vector<std::string> declared_names (const dealii::ParameterHandler &prm, const std::string &path,
                                           bool subsections);

  /** The subsection path ("DEM/Packing") open at line @p line (from 1) of a .prm text. */
  std::string subsection_at_line (const std::string &text, unsigned int line);

  /**
   * For deal.II's parse error @p message on @p text: " Did you mean 'NAME'?" when the
   * error is an unknown entry or subsection close to a declared one, else "".
   */
  std::string suggestion_for (const dealii::ParameterHandler &prm, const std::string &text,
                              const std::string &message);
} // namespace spall::scene
