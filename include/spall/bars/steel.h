#pragma once

#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::bars
{
  /**
   * Reinforcing steel (MODEL §3, subsection `Bars/Steel [N]`): elasto-plastic with
   * linear isotropic hardening, and rupture at a tensile strain. In a fibre of a beam
   * section the stress is uniaxial, so von Mises reduces to |sigma| <= sigma_y + H alpha.
   */
  struct Steel
  {
    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (const dealii::ParameterHandler &prm, const std::string &where);

    double shear_modulus () const { return youngs_modulus / (2. * (1. + poisson_ratio)); }

    std::string name;
    double youngs_modulus = 210e9, poisson_ratio = 0.3, density = 7850.;
    double yield_stress = 500e6;
    /** Slope H of the stress against the plastic strain (0: perfectly plastic). */
    double hardening_modulus = 0.;
    /** Total tensile strain at which a fibre breaks for good (infinite: never). */
    double rupture_strain = 1e300;
  };

  /** What a fibre remembers: its plastic strain, the accumulated one, rupture. */
  struct FibreState
  {
    double plastic_strain = 0., accumulated_plastic_strain = 0.;
    bool broken = false;
  };

  /**
   * The stress of a fibre at total strain @p strain, by the radial return of 1D
   * plasticity from @p state, which is updated (the caller keeps the old state when the
   * step is only a trial). A fibre strained beyond the rupture strain in tension breaks
   * and carries no stress from then on.
   */
  inline double
  fibre_stress (const double strain, FibreState &state, const Steel &steel)
  {
    if (state.broken || strain > steel.rupture_strain)
      {
        state.broken = true;
        return 0.;
      }
    const double trial = steel.youngs_modulus * (strain - state.plastic_strain);
    const double excess =
      (trial < 0. ? -trial : trial) - (steel.yield_stress + steel.hardening_modulus * state.accumulated_plastic_strain);
    if (excess <= 0.)
      return trial;
    const double increment = excess / (steel.youngs_modulus + steel.hardening_modulus);
    const double sign = trial < 0. ? -1. : 1.;
    state.plastic_strain += sign * increment;
    state.accumulated_plastic_strain += increment;
    return trial - sign * steel.youngs_modulus * increment;
  }
} // namespace spall::bars
