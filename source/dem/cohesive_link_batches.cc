// The cohesive links of a step in batches ([perf]). The per-link code of
// cohesive_links.cc computes one link at a time, with branches and gathers that keep
// the arithmetic scalar; here the same arithmetic runs over a batch of links in three
// passes, so that the middle one, where the time goes, fills SIMD lanes:
//
//  1. gather: the two DEs' centre offset, velocity difference, spins and radii, and the
//     link's state, into arrays of the batch (broken links are left out);
//  2. compute, without branches (each branch of the law is a select), with every
//     operation in the order of the per-link code and no contraction into FMAs
//     (-ffp-contract=off in CMakeLists), so that the forces are the same bit for bit;
//  3. apply, in link order: store the new state, add the forces and moments to the DEs,
//     break links. The DEs thus receive their forces in the same order as before.
//
// With the strain-rate effect, pass 2 begins with the links' filtered strain rates (in
// lanes) and their dynamic increase factors (std::pow and std::cbrt, one lane at a
// time: a vector pow would not round as the scalar one does); the law then takes T and
// C0 of each lane times its factors, which are 1 without the effect. Rolling
// resistance is a template argument of pass 2, as the shear force's carry is.
//
// A link the batch cannot take, a normal turned by more than 120 degrees or a twist
// above twist_series_limit in one step, is flagged in pass 2 and done in pass 3 by
// the per-link code.
#include <spall/base/cpu_clones.h>
#include <spall/dem/cohesive_links.h>
#include <spall/dem/link_kinematics.h>
#include <spall/dem/micro_macro.h>
#include <spall/dem/shear_rotation.h>

#include <cmath>

namespace spall::dem
{
  /** Links per batch: the batch's arrays (18 kB) stay in the L1 cache. */
  constexpr std::size_t batch_size = 64;
  /** How many links ahead the gather asks for the second DE's data. */
  constexpr std::size_t prefetch_distance = 16;

  /** A 3-vector per link of the batch, one array per component. */
  struct VectorLanes
  {
    double x[batch_size], y[batch_size], z[batch_size];

    Vec3 operator[] (const std::size_t k) const { return {x[k], y[k], z[k]}; }
    void
    set (const std::size_t k, const Vec3 &v)
    {
      x[k] = v.x;
      y[k] = v.y;
      z[k] = v.z;
    }
  };

  /** A batch of links (declared in cohesive_links.h). */
  struct LinkBatch
  {
    std::size_t size = 0;
    std::size_t link[batch_size];
    // Gathered: x_J - x_I, v_J - v_I, the spins, the radii, the link's state.
    VectorLanes offset, velocity_difference, spin_i, spin_j;
    double r_i[batch_size], r_j[batch_size], surface_weight[batch_size];
    double d0[batch_size], k_n[batch_size], k_s[batch_size], max_opening[batch_size];
    /** Stored shear force, previous normal and rolling moment in; the new ones out. */
    VectorLanes shear_force, normal, rolling_moment;
    /**
     * The rate effect's filtered strain rate and its factors on T and C0 (1 and 1
     * without it), stored in, new out; whether the link was intact (1 or 0).
     */
    double filtered_rate[batch_size], tensile_factor[batch_size], shear_factor[batch_size],
      intact[batch_size];
    // Computed: force on J, moments on I and J, normal force, largest opening, slip
    // work, and lane flags as doubles (1 or 0), so that the loop has one element width.
    VectorLanes force, moment_i, moment_j;
    double f_n[batch_size], new_max_opening[batch_size], slip[batch_size], rolling_slip[batch_size],
      breaks[batch_size], per_link[batch_size];
  };

  namespace
  {
    /** The law's constants, loop invariants of pass 2. */
    struct BatchLaw
    {
      bool nonlinear;
      CohesiveStrength strength;
      double dt;
      /** The strain-rate effect, on where filter_weight (its filter's weight) > 0. */
      StrainRateEffect rate_effect;
      double filter_weight, high_rate_coefficient;
      /** Rolling resistance, on where has_rolling. */
      RollingResistance rolling;
      bool has_rolling;
    };

    /** Secant stiffness to the softening point of @p opening, or K_N at no opening. */
    SPALL_ALWAYS_INLINE double
    secant_stiffness (const double opening, const double k_n, const double surface, const CohesiveStrength &law)
    {
      // Every lane divides; those at no opening divide by 1 and discard the result.
      const double safe_opening = opening > 0. ? opening : 1.;
      const double secant = cohesive_envelope_force (safe_opening, k_n, surface, law) / safe_opening;
      return opening > 0. ? secant : k_n;
    }

    /**
     * Normal force of lane k by cohesive_normal_force() (cohesive_law.h), each branch a
     * select; sets the lane's max_opening and breaks flag. Returns in @p cohesion_factor
     * 1 - damage if the cohesion follows the damage, else 1.
     */
    template <bool cohesion_follows_damage>
    SPALL_ALWAYS_INLINE double
    nonlinear_normal_force (LinkBatch &b, const std::size_t k, const double distance, const CohesiveStrength &law,
                            const double surface, double &cohesion_factor)
    {
      const double delta = distance - b.d0[k], k_n = b.k_n[k], opening = b.max_opening[k];
      const double elastic_limit = surface * law.tensile_strength / k_n;
      b.breaks[k] = delta >= (1. + law.softening) * elastic_limit ? 1. : 0.;
      const bool loading = (delta > elastic_limit) & (delta >= opening);
      const double compressed = -k_n * delta, softening = -cohesive_envelope_force (delta, k_n, surface, law),
                   unloading = -secant_stiffness (opening, k_n, surface, law) * delta;
      const double new_opening = (delta > 0.) & loading ? delta : opening;
      // Into its own array: a store back into max_opening would become a conditional one.
      b.new_max_opening[k] = new_opening;
      cohesion_factor = 1.;
      if (cohesion_follows_damage)
        // 1 - damage, as the per-link code forms it (1 - (1 - x) is not x in floating point).
        cohesion_factor = 1. - (1. - secant_stiffness (new_opening, k_n, surface, law) / k_n);
      const double tension = loading ? softening : unloading;
      return delta <= 0. ? compressed : tension;
    }

    /** radial_return() (radial_return.h) as selects: caps @p f, returns the slip work. */
    SPALL_ALWAYS_INLINE double
    capped_shear (Vec3 &f, const Vec3 &carried, const double cap, const double k)
    {
      const double trial_norm = norm (f);
      const bool slides = trial_norm > cap;
      const Vec3 trial = f;
      // A scale of 1 leaves the trial force bit for bit (a select of two vectors would
      // stay a branch).
      const double scale = cap / trial_norm;
      f = (slides ? (cap > 0. ? scale : 0.) : 1.) * trial;
      const double work = 0.5 * dot (trial - f, carried + f) / k;
      return slides & (k > 0.) ? work : 0.;
    }

    /**
     * Pass 2 on lane k: the per-link code of CohesiveLinks without its branches, for
     * the linear or the nonlinear law (template arguments, since GCC does not unswitch
     * a loop this long).
     */
    template <bool nonlinear, bool cohesion_follows_damage, bool rolling>
    SPALL_ALWAYS_INLINE void
    compute_lane (LinkBatch &b, const std::size_t k, const BatchLaw &law)
    {
      const double r_i = b.r_i[k], r_j = b.r_j[k];
      const LinkGeometry g = link_geometry (b.offset[k], r_i, r_j);
      // A weight of 1 (no coupling) leaves the surface bit for bit.
      const double surface = MicroMacro::interaction_surface (r_i, r_j) * b.surface_weight[k];
      // The link's law (link_strength()): factors of 1 leave T and C0 bit for bit.
      CohesiveStrength strength = law.strength;
      strength.tensile_strength *= b.tensile_factor[k];
      strength.cohesion *= b.shear_factor[k];
      double f_n, cohesion_factor = 1.;
      if (nonlinear)
        f_n = nonlinear_normal_force<cohesion_follows_damage> (b, k, g.distance, strength, surface,
                                                               cohesion_factor);
      else
        f_n = -b.k_n[k] * (g.distance - b.d0[k]);

      const Vec3 w_i = b.spin_i[k], w_j = b.spin_j[k];
      const Vec3 n_old = b.normal[k];
      const double twist = 0.5 * dot (w_i + w_j, g.normal) * law.dt;
      const double c = dot (n_old, g.normal);
      b.per_link[k] = (c > rodrigues_cosine_limit) & (std::abs (twist) < twist_series_limit) ? 0. : 1.;
      double cos_twist, sin_twist;
      twist_series (twist, cos_twist, sin_twist);
      const Vec3 axis = cross (n_old, g.normal);
      const Vec3 carried =
        twist_about (carry_in_rodrigues_form (b.shear_force[k], n_old, axis, c), g.normal, cos_twist, sin_twist);
      const Vec3 dv = b.velocity_difference[k];
      Vec3 f_s = carried - (b.k_s[k] * law.dt) *
                             tangential_velocity (dv, w_i, w_j, r_i, r_j, g, law.dt);
      b.slip[k] = 0.;
      if (nonlinear)
        b.slip[k] = capped_shear (f_s, carried,
                                  f_n * strength.tan_friction + surface * (cohesion_factor * strength.cohesion),
                                  b.k_s[k]);
      if (rolling)
        {
          // advance_rolling_moment() (rolling_resistance.h), carried as the shear force is.
          const Vec3 moment_carried = twist_about (carry_in_rodrigues_form (b.rolling_moment[k], n_old, axis, c),
                                                   g.normal, cos_twist, sin_twist);
          const double k_r = law.rolling.stiffness (b.k_s[k], r_i, r_j);
          Vec3 moment = moment_carried - k_r * rolling_increment (w_i, w_j, g.normal, law.dt);
          b.rolling_slip[k] = capped_shear (moment, moment_carried, law.rolling.limit (f_n, r_i, r_j), k_r);
          b.rolling_moment.set (k, moment);
        }

      const Vec3 f = f_n * g.normal + f_s;
      b.f_n[k] = f_n;
      b.shear_force.set (k, f_s);
      b.normal.set (k, g.normal);
      b.force.set (k, f);
      b.moment_i.set (k, cross (g.arm_i, f));
      b.moment_j.set (k, cross (g.arm_j, f));
    }

    template <bool nonlinear, bool cohesion_follows_damage, bool rolling>
    SPALL_ALWAYS_INLINE void
    compute_lanes (LinkBatch &b, const BatchLaw &law_in)
    {
      const BatchLaw law = law_in; // a copy the compiler knows the batch does not alias
      const std::size_t n = b.size;
      for (std::size_t k = 0; k < n; ++k)
        compute_lane<nonlinear, cohesion_follows_damage, rolling> (b, k, law);
    }

    // Pass 2 over the batch, one function per law (GCC clones no templates).
#define SPALL_LINK_BATCH_KERNEL(name, nonlinear, cohesion_follows_damage, rolling)                      \
  SPALL_CPU_CLONES void name (LinkBatch &b, const BatchLaw &law)                                        \
  {                                                                                                     \
    compute_lanes<nonlinear, cohesion_follows_damage, rolling> (b, law);                                \
  }
    SPALL_LINK_BATCH_KERNEL (compute_linear_batch, false, false, false)
    SPALL_LINK_BATCH_KERNEL (compute_linear_batch_rolling, false, false, true)
    SPALL_LINK_BATCH_KERNEL (compute_nonlinear_batch, true, false, false)
    SPALL_LINK_BATCH_KERNEL (compute_nonlinear_batch_rolling, true, false, true)
    SPALL_LINK_BATCH_KERNEL (compute_nonlinear_batch_damaged_cohesion, true, true, false)
    SPALL_LINK_BATCH_KERNEL (compute_nonlinear_batch_damaged_cohesion_rolling, true, true, true)
#undef SPALL_LINK_BATCH_KERNEL

    /**
     * update_strength_factor() of CohesiveLinks on lane k, first part: the link's
     * strain rate over the step, (l^{n+1} - l^n) / (l^0 dt), into the filter.
     */
    SPALL_ALWAYS_INLINE void
    filter_lane_strain_rate (LinkBatch &b, const std::size_t k, const BatchLaw &law)
    {
      const LinkGeometry g = link_geometry (b.offset[k], b.r_i[k], b.r_j[k]);
      const double previous_length = norm (g.distance * g.normal - law.dt * b.velocity_difference[k]);
      const double rate = (g.distance - previous_length) / (b.d0[k] * law.dt);
      b.filtered_rate[k] += law.filter_weight * (rate - b.filtered_rate[k]);
    }

    /** The filtered strain rates of the batch, in lanes. */
    SPALL_CPU_CLONES void
    filter_strain_rates (LinkBatch &b, const BatchLaw &law_in)
    {
      const BatchLaw law = law_in;
      const std::size_t n = b.size;
      for (std::size_t k = 0; k < n; ++k)
        filter_lane_strain_rate (b, k, law);
    }

    /**
     * The second part, one lane at a time: the factors on T of the intact links at
     * their filtered rates (a damaged link keeps the factor it cracked with), and on C0.
     */
    void
    update_strength_factors (LinkBatch &b, const BatchLaw &law)
    {
      const StrainRateEffect &effect = law.rate_effect;
      for (std::size_t k = 0; k < b.size; ++k)
        {
          if (b.intact[k] != 0.)
            b.tensile_factor[k] = effect.tensile_factor (b.filtered_rate[k], law.high_rate_coefficient);
          b.shear_factor[k] = effect.shear_factor (b.tensile_factor[k]);
        }
    }

    void
    compute_batch (LinkBatch &b, const BatchLaw &law)
    {
      if (law.filter_weight > 0.)
        {
          filter_strain_rates (b, law);
          update_strength_factors (b, law);
        }
      const bool rolling = law.has_rolling;
      if (!law.nonlinear)
        (rolling ? compute_linear_batch_rolling : compute_linear_batch) (b, law);
      else if (law.strength.cohesion_follows_damage)
        (rolling ? compute_nonlinear_batch_damaged_cohesion_rolling : compute_nonlinear_batch_damaged_cohesion) (b,
                                                                                                              law);
      else
        (rolling ? compute_nonlinear_batch_rolling : compute_nonlinear_batch) (b, law);
    }

    /**
     * Asks the cache for the data of DE @p j, which the gather will read a few links
     * on. The first DEs of the links come in order, and the hardware fetches them
     * ahead; the second ones jump, and each would wait on memory without this.
     */
    inline void
    prefetch_de (const ParticleStore &p, const std::size_t j)
    {
      __builtin_prefetch (&p.position[j]);
      __builtin_prefetch (&p.velocity[j]);
      __builtin_prefetch (&p.angular_velocity[j]);
      __builtin_prefetch (&p.radius[j]);
      __builtin_prefetch (&p.force[j], 1);
      __builtin_prefetch (&p.moment[j], 1);
    }
  } // namespace

  namespace
  {
    /**
     * Pass 1: gathers into @p b the links that still bond from link @p l on, until the
     * batch is full; returns the link after the last one looked at.
     */
    std::size_t
    gather_batch (const CohesiveLinks &links, const ParticleStore &p, const BatchLaw &law, std::size_t l,
                  LinkBatch &b)
    {
      // The arrays' addresses in locals: the stores into the batch leave them in registers.
      const Vec3 *position = p.position.data (), *velocity = p.velocity.data (),
                 *spin = p.angular_velocity.data ();
      const double *radius = p.radius.data ();
      const std::uint32_t *first = links.first.data (), *second = links.second.data ();
      const LinkState *state = links.state.data ();
      const double *weight = links.weight.empty () ? nullptr : links.weight.data ();
      const bool rate_effect = law.filter_weight > 0.;
      const std::size_t n_links = links.size ();
      b.size = 0;
      for (; l < n_links && b.size < batch_size; ++l)
        {
          if (l + prefetch_distance < n_links)
            prefetch_de (p, second[l + prefetch_distance]);
          if (state[l] == LinkState::broken)
            continue;
          const std::size_t k = b.size++, i = first[l], j = second[l];
          b.link[k] = l;
          b.offset.set (k, position[j] - position[i]);
          b.velocity_difference.set (k, velocity[j] - velocity[i]);
          b.spin_i.set (k, spin[i]);
          b.spin_j.set (k, spin[j]);
          b.r_i[k] = radius[i];
          b.r_j[k] = radius[j];
          b.surface_weight[k] = weight ? weight[l] : 1.;
          b.d0[k] = links.initial_distance[l];
          b.k_n[k] = links.normal_stiffness[l];
          b.k_s[k] = links.shear_stiffness[l];
          b.max_opening[k] = links.max_opening[l];
          b.shear_force.set (k, links.shear_force[l]);
          b.normal.set (k, links.previous_normal[l]);
          b.tensile_factor[k] = rate_effect ? links.strength_factor[l] : 1.;
          b.shear_factor[k] = 1.;
          if (rate_effect)
            {
              b.filtered_rate[k] = links.filtered_strain_rate[l];
              b.intact[k] = state[l] == LinkState::intact ? 1. : 0.;
            }
          if (law.has_rolling)
            b.rolling_moment.set (k, links.rolling_moment[l]);
        }
      return l;
    }
  } // namespace

  void
  CohesiveLinks::add_forces_in_batches (ParticleStore &p, const double dt)
  {
    broken_now.clear ();
    // The rate effect scales the nonlinear law only (add_nonlinear_forces()).
    const bool rate = strength && rate_effect;
    const BatchLaw law{strength.has_value (),
                       strength.value_or (CohesiveStrength{}),
                       dt,
                       rate_effect.value_or (StrainRateEffect{}),
                       rate ? rate_effect->filter_weight (dt) : 0.,
                       rate ? rate_effect->high_rate_coefficient () : 0.,
                       rolling.value_or (RollingResistance{}),
                       rolling.has_value ()};
    LinkBatch b;
    for (std::size_t l = 0; l < size ();)
      {
        l = gather_batch (*this, p, law, l, b);
        compute_batch (b, law);
        apply_batch (p, b, dt, law.filter_weight);
      }
  }

  void
  CohesiveLinks::apply_batch (ParticleStore &p, const LinkBatch &b, const double dt, const double filter_weight)
  {
    const bool nonlinear = strength.has_value ();
    for (std::size_t k = 0; k < b.size; ++k)
      {
        const std::size_t link = b.link[k], i = first[link], j = second[link];
        if (b.per_link[k] != 0. && !(nonlinear && b.breaks[k] != 0.))
          {
            if (nonlinear)
              update_nonlinear_link (p, link, dt, filter_weight);
            else
              update_linear_link (p, link, dt);
            continue;
          }
        if (filter_weight > 0.)
          {
            // Before a break too: the energy of a broken link is that of its factor.
            filtered_strain_rate[link] = b.filtered_rate[k];
            strength_factor[link] = b.tensile_factor[k];
          }
        if (nonlinear && b.breaks[k] != 0.)
          {
            break_link (p, link);
            continue;
          }
        if (nonlinear)
          {
            max_opening[link] = b.new_max_opening[k];
            if (b.new_max_opening[k] > 0.)
              state[link] = LinkState::damaged;
            if (i < p.n_owned)
              slip_work += b.slip[k];
          }
        if (rolling)
          {
            // finish_link()'s order: the rolling moment, then the force and its moments.
            const Vec3 m_r = b.rolling_moment[k];
            rolling_moment[link] = m_r;
            if (i < p.n_owned)
              slip_work += b.rolling_slip[k];
            p.moment[j] += m_r;
            p.moment[i] -= m_r;
          }
        normal_force[link] = b.f_n[k];
        shear_force[link] = b.shear_force[k];
        previous_normal[link] = b.normal[k];
        const Vec3 f = b.force[k];
        p.force[j] += f;
        p.force[i] -= f;
        p.moment[i] -= b.moment_i[k];
        p.moment[j] += b.moment_j[k];
      }
  }
} // namespace spall::dem
