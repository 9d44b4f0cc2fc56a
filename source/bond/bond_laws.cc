#include <spall/bond/bond_laws.h>

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace spall::bond
{
  NormalBondLaw::NormalBondLaw (const NormalBondSettings &settings)
    : settings_ (settings)
  {
    // Written as !(x > 0) so that NaN is rejected too.
    if (!(settings_.young_modulus > 0.) || !std::isfinite (settings_.young_modulus))
      throw std::invalid_argument ("normal bond law: the concrete modulus E must be positive and finite");
    if (!(settings_.tensile_strength > 0.) || !std::isfinite (settings_.tensile_strength))
      throw std::invalid_argument ("normal bond law: the tensile strength T_N must be positive and finite");
    if (!(settings_.softening > 0.) || !std::isfinite (settings_.softening))
      throw std::invalid_argument ("normal bond law: the softening coefficient zeta must be positive and finite");
    if (!(settings_.compressive_strength > 0.))
      throw std::invalid_argument ("normal bond law: the compressive strength C_N must be positive "
                                   "(infinite to turn the limit off)");
  }

  double
  NormalBondLaw::stiffness (const double surface, const double h0) const
  {
    if (!(h0 > 0.))
      throw std::invalid_argument ("normal bond law: the initial distance h0 of the DE centre to the "
                                   "bar axis must be positive");
    return settings_.young_modulus * surface / h0;
  }

  double
  NormalBondLaw::envelope (const double x, const double k_n, const double surface) const
  {
    const double peak = surface * settings_.tensile_strength;
    return peak - (k_n / settings_.softening) * (x - peak / k_n);
  }

  double
  NormalBondLaw::force (const double opening, const double k_n, const double surface,
                        NormalBondState &state) const
  {
    const double x = opening - state.plastic_closure;
    if (x <= 0.)
      {
        const double limit = surface * settings_.compressive_strength, f = -k_n * x;
        if (f <= limit)
          return f;
        // Perfectly plastic: the closure beyond the cap becomes permanent.
        state.plastic_closure = opening + limit / k_n;
        return limit;
      }
    if (state.broken)
      return 0.;
    const double elastic_limit = surface * settings_.tensile_strength / k_n;
    if (x >= (1. + settings_.softening) * elastic_limit)
      {
        state.broken = true;
        return 0.;
      }
    if (x > elastic_limit && x >= state.max_opening)
      {
        state.max_opening = x;
        return -envelope (x, k_n, surface);
      }
    return -tension_stiffness (k_n, surface, state) * x;
  }

  double
  NormalBondLaw::update (const double opening, const double k_n, const double surface,
                         NormalBondState &state) const
  {
    const double f = force (opening, k_n, surface, state);
    state.work -= 0.5 * (state.force + f) * (opening - state.opening);
    state.opening = opening;
    state.force = f;
    return f;
  }

  double
  NormalBondLaw::tension_stiffness (const double k_n, const double surface,
                                    const NormalBondState &state) const
  {
    if (state.broken)
      return 0.;
    if (state.max_opening <= 0.)
      return k_n;
    return envelope (state.max_opening, k_n, surface) / state.max_opening;
  }

  double
  NormalBondLaw::damage (const double k_n, const double surface, const NormalBondState &state) const
  {
    return 1. - tension_stiffness (k_n, surface, state) / k_n;
  }

  double
  NormalBondLaw::elastic_energy (const double k_n, const NormalBondState &state) const
  {
    if (state.force >= 0.)
      return state.force * state.force / (2. * k_n);
    return -0.5 * state.force * (state.opening - state.plastic_closure);
  }

  double
  NormalBondLaw::dissipated_energy (const double k_n, const NormalBondState &state) const
  {
    return state.work - elastic_energy (k_n, state);
  }

  TangentialBondLaw::TangentialBondLaw (BondSlipCurve curve)
    : curve_ (std::move (curve))
  {}

  double
  TangentialBondLaw::update (const double slip, const double surface, TangentialBondState &state) const
  {
    const double max_slip = std::max (state.max_slip, std::abs (slip));
    const double bound = surface * curve_.stress (max_slip);
    const double trial = state.force - stiffness (surface) * (slip - state.slip);
    const double f = std::clamp (trial, -bound, bound);
    state.work -= 0.5 * (state.force + f) * (slip - state.slip);
    state.slip = slip;
    state.force = f;
    state.max_slip = max_slip;
    return f;
  }

  double
  TangentialBondLaw::elastic_energy (const double surface, const TangentialBondState &state) const
  {
    return state.force * state.force / (2. * stiffness (surface));
  }

  double
  TangentialBondLaw::dissipated_energy (const double surface, const TangentialBondState &state) const
  {
    return state.work - elastic_energy (surface, state);
  }
} // namespace spall::bond
