#pragma once

#include <deal.II/base/parameter_handler.h>

#include <spall/base/scene_contents.h>

#include <string>

namespace spall::scene
{
  /**
   * Cross-entry checks of a parsed scene that catch values in the wrong unit, which
   * every single range admits: a Young's modulus in MPa (30000, a wave speed of
   * 3.5 m/s with 2400 kg/m^3), a density in g/cm^3 (2.4, 110 km/s), strengths in MPa
   * (T / E of 1e-10). Each material must give a wave speed sqrt(E / rho) in
   * [100, 20000] m/s (foams to the stiffest ceramics; concrete 3000-4500, steel 5900),
   * and the cohesive strengths must lie within [1e-6, 0.1] of E. Throws
   * base::InputError naming the file, the entries and the allowed range, unless the
   * scene sets 'Check physical ranges = false' in subsection 'Simulation'. Declared with
   * the Simulation entries; call once the file is parsed.
   */
  void check_physical_ranges (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                              const std::string &scene_file);

  /** Declares 'Check physical ranges' in subsection 'Simulation'. */
  void declare_physical_range_check (dealii::ParameterHandler &prm);
} // namespace spall::scene
