#pragma once

#include <spall/base/exact_sum.h>
#include <spall/base/scene_contents.h>
#include <spall/base/time_function.h>
#include <spall/base/vec3.h>
#include <spall/mesh/region.h>
#include <spall/projectile/footprint.h>
#include <spall/time/interaction.h>
#include <spall/time/point_part.h>

#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::projectile
{
  using base::Vec3;

  /** One `Riera load` subsection: the missile and where it strikes. */
  struct RieraMissile
  {
    std::string name;
    /** μ(x) [kg/m] and P_c(x) [N] at the crushed length x from the nose, piecewise linear. */
    base::TimeFunction mass_per_length, crushing_force;
    double length = 0., mass = 0., alpha = 1., initial_velocity = 0.;
    /** The unit direction of travel. */
    Vec3 direction;

    /** The uncrushed mass once @p x is crushed: M − ∫_0^x μ. */
    double uncrushed_mass (const double x) const { return mass - mass_per_length.integral (x); }
  };

  /**
   * Subsections `Riera load [N]`: a soft missile without a model of its own (MODEL §5,
   * Riera 1968). Its nose crushes against the target, its rear stays rigid: with x the
   * crushed length, w = v − v_t the speed of the uncrushed part relative to the target
   * (the mean velocity of the footprint along the direction of travel),
   *
   *   M_u(x) dv/dt = −P_c(x),   dx/dt = w,   F(t) = P_c(x) + α μ(x) w²,
   *
   * the force F shared equally by the footprint's DEs, against the direction of travel
   * turned onto them. Against a held target (v_t = 0) F(x) = P_c + α μ (v0² − 2 ∫_0^x
   * P_c/M_u); against a target that gives way, w and the crushing are smaller and the
   * missile slows down less. The load ends when the missile is crushed (x = L) or no
   * longer gains on the target (w ≤ 0).
   *
   * The missile's v and x are advanced in the leapfrog of the parts, v at the half steps
   * (v^{1/2} = v0 − dt/2 P_c/M at the start), x at the steps by the target's half-step
   * velocity. Ledger: the missile's kinetic energy ½ M_u v^{n−1/2} v^{n+1/2}, the
   * trapezoidal work of F on the target, and the rest, the crushing, as plastic work.
   * Under MPI the footprint's velocity is an exact sum over the ranks, the missile the
   * same on every rank.
   */
  class RieraLoad : public time::Interaction
  {
  public:
    static void declare_parameters (dealii::ParameterHandler &prm, const base::SceneContents &contents);
    RieraLoad (dealii::ParameterHandler &prm, const base::SceneContents &contents, const mesh::HostMesh &mesh,
               time::PointPart &target, const std::string &scene_file);

    std::string name () const override { return "riera"; }
    void describe (std::ostream &out) const override;
    void prepare (const time::StepTime &step) override;
    void add_forces (const time::StepTime &step) override;
    void add_energies (time::EnergyLedger &ledger) const override;
    std::vector<std::string> history_columns () const override;
    void add_history_values (std::vector<double> &values) const override;
    void add_summary (io::JsonObject &summary) const override;
    void save_state (io::ArchiveWriter &out) const override;
    void load_state (io::ArchiveReader &in, const std::string &output_directory) override;

    /** The force on the target at the last step, the crushed length and the missile's velocity (every rank). */
    double force (const std::size_t m) const { return states[m].force; }
    double crushed_length (const std::size_t m) const { return states[m].crushed; }
    double velocity (const std::size_t m) const { return states[m].velocity; }

  private:
    /** What a missile is at: its crushed length, its velocity (half step), the work on the target. */
    struct State
    {
      double crushed = 0., velocity = 0., force = 0., impulse = 0.;
      double kinetic = 0., initial_kinetic = 0., work = 0.;
      bool finished = false;
    };
    time::PointPart &target;
    std::vector<RieraMissile> missiles;
    std::vector<Footprint> footprints;
    std::vector<State> states;
    std::size_t seen_layout = 0;
  };
} // namespace spall::projectile
