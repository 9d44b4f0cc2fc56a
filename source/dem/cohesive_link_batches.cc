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
// A link the batch cannot take, a normal turned by more than 120 degrees or a twist
// above twist_series_limit in one step, is flagged in pass 2 and done in pass 3 by
// the per-link code. Rolling resistance and the rate effect stay on that code too.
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
    /** Stored shear force and previous normal in; the new ones out. */
    VectorLanes shear_force, normal;
    // Computed: force on J, moments on I and J, normal force, largest opening, slip
    // work, and lane flags as doubles (1 or 0), so that the loop has one element width.
    VectorLanes force, moment_i, moment_j;
    double f_n[batch_size], new_max_opening[batch_size], slip[batch_size], breaks[batch_size],
      per_link[batch_size];
  };

  namespace
  {
    /** The law's constants, loop invariants of pass 2. */
    struct BatchLaw
    {
      bool nonlinear;
      CohesiveStrength strength;
      double dt;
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
    template <bool nonlinear, bool cohesion_follows_damage>
    SPALL_ALWAYS_INLINE void
    compute_lane (LinkBatch &b, const std::size_t k, const BatchLaw &law)
    {
      const double r_i = b.r_i[k], r_j = b.r_j[k];
      const LinkGeometry g = link_geometry (b.offset[k], r_i, r_j);
      // A weight of 1 (no coupling) leaves the surface bit for bit.
      const double surface = MicroMacro::interaction_surface (r_i, r_j) * b.surface_weight[k];
      double f_n, cohesion_factor = 1.;
      if (nonlinear)
        f_n = nonlinear_normal_force<cohesion_follows_damage> (b, k, g.distance, law.strength, surface,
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
      const Vec3 carried = twist_about (
        carry_in_rodrigues_form (b.shear_force[k], n_old, cross (n_old, g.normal), c), g.normal,
        cos_twist, sin_twist);
      const Vec3 dv = b.velocity_difference[k];
      Vec3 f_s = carried - (b.k_s[k] * law.dt) *
                             tangential_velocity (dv, w_i, w_j, r_i, r_j, g, law.dt);
      b.slip[k] = 0.;
      if (nonlinear)
        b.slip[k] = capped_shear (f_s, carried,
                                  f_n * law.strength.tan_friction +
                                    surface * (cohesion_factor * law.strength.cohesion),
                                  b.k_s[k]);

      const Vec3 f = f_n * g.normal + f_s;
      b.f_n[k] = f_n;
      b.shear_force.set (k, f_s);
      b.normal.set (k, g.normal);
      b.force.set (k, f);
      b.moment_i.set (k, cross (g.arm_i, f));
      b.moment_j.set (k, cross (g.arm_j, f));
    }

    template <bool nonlinear, bool cohesion_follows_damage>
    SPALL_ALWAYS_INLINE void
    compute_lanes (LinkBatch &b, const BatchLaw &law_in)
    {
      const BatchLaw law = law_in; // a copy the compiler knows the batch does not alias
      const std::size_t n = b.size;
      for (std::size_t k = 0; k < n; ++k)
        compute_lane<nonlinear, cohesion_follows_damage> (b, k, law);
    }

    // Pass 2 over the batch, one function per law (GCC clones no templates).
    SPALL_CPU_CLONES void
    compute_linear_batch (LinkBatch &b, const BatchLaw &law)
    {
      compute_lanes<false, false> (b, law);
    }

    SPALL_CPU_CLONES void
    compute_nonlinear_batch (LinkBatch &b, const BatchLaw &law)
    {
      compute_lanes<true, false> (b, law);
    }

    SPALL_CPU_CLONES void
    compute_nonlinear_batch_damaged_cohesion (LinkBatch &b, const BatchLaw &law)
    {
      compute_lanes<true, true> (b, law);
    }

    void
    compute_batch (LinkBatch &b, const BatchLaw &law)
    {
      if (!law.nonlinear)
        compute_linear_batch (b, law);
      else if (law.strength.cohesion_follows_damage)
        compute_nonlinear_batch_damaged_cohesion (b, law);
      else
        compute_nonlinear_batch (b, law);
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
    gather_batch (const CohesiveLinks &links, const ParticleStore &p, std::size_t l, LinkBatch &b)
    {
      b.size = 0;
      const double *weight = links.weight.empty () ? nullptr : links.weight.data ();
      for (; l < links.size () && b.size < batch_size; ++l)
        {
          if (l + prefetch_distance < links.size ())
            prefetch_de (p, links.second[l + prefetch_distance]);
          if (links.state[l] == LinkState::broken)
            continue;
          const std::size_t k = b.size++, i = links.first[l], j = links.second[l];
          b.link[k] = l;
          b.offset.set (k, p.position[j] - p.position[i]);
          b.velocity_difference.set (k, p.velocity[j] - p.velocity[i]);
          b.spin_i.set (k, p.angular_velocity[i]);
          b.spin_j.set (k, p.angular_velocity[j]);
          b.r_i[k] = p.radius[i];
          b.r_j[k] = p.radius[j];
          b.surface_weight[k] = weight ? weight[l] : 1.;
          b.d0[k] = links.initial_distance[l];
          b.k_n[k] = links.normal_stiffness[l];
          b.k_s[k] = links.shear_stiffness[l];
          b.max_opening[k] = links.max_opening[l];
          b.shear_force.set (k, links.shear_force[l]);
          b.normal.set (k, links.previous_normal[l]);
        }
      return l;
    }
  } // namespace

  void
  CohesiveLinks::add_forces_in_batches (ParticleStore &p, const double dt)
  {
    broken_now.clear ();
    const BatchLaw law{strength.has_value (), strength.value_or (CohesiveStrength{}), dt};
    LinkBatch b;
    for (std::size_t l = 0; l < size ();)
      {
        l = gather_batch (*this, p, l, b);
        compute_batch (b, law);
        apply_batch (p, b, dt);
      }
  }

  void
  CohesiveLinks::apply_batch (ParticleStore &p, const LinkBatch &b, const double dt)
  {
    const bool nonlinear = strength.has_value ();
    for (std::size_t k = 0; k < b.size; ++k)
      {
        const std::size_t link = b.link[k], i = first[link], j = second[link];
        if (nonlinear && b.breaks[k] != 0.)
          {
            break_link (p, link);
            continue;
          }
        if (b.per_link[k] != 0.)
          {
            if (nonlinear)
              update_nonlinear_link (p, link, dt, 0.);
            else
              update_linear_link (p, link, dt);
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
