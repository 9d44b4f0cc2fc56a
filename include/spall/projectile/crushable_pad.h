#pragma once

#include <spall/base/scene_contents.h>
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

namespace spall::rigid
{
  class RigidBodies;
}

namespace spall::projectile
{
  using base::Vec3;

  /** The crushing law of a pad: elastic, perfectly plastic at its yield stress, then densifying. */
  struct PadMaterial
  {
    double young = 45e9, yield = 4.8e6, densification_strain = 0.8, densified_modulus = 45e9;

    /** The flow stress at the compressive strain @p strain: σ_y, rising at E_d past the densification strain. */
    double
    flow_stress (const double strain) const
    {
      return strain > densification_strain ? yield + densified_modulus * (strain - densification_strain) : yield;
    }
  };

  /** One `Pad` subsection: the pad on a rigid body's nose and where it bears on the DEs. */
  struct Pad
  {
    std::string name;
    std::size_t body = 0;
    double area = 0., thickness = 0., gap = 0.;
    PadMaterial material;
  };

  /**
   * Subsections `Pad [N]`: a crushable pad (the honeycomb of the CEA beam tests) between
   * a rigid body and the DEs it strikes (MODEL §5). The pad, of area A and thickness t,
   * sits on the body's nose, normal to its axis n (the body's z axis); once the body has
   * closed the `Gap`, its compression δ grows at (v_body − v_t)·n, v_t the footprint's
   * mean velocity, and it pushes with F = A σ(δ/t): elastic at E, perfectly plastic at
   * σ_y up to the densification strain, then stiffening at E_d; it unloads elastically
   * and carries no tension. F is shared equally by the footprint's DEs along n and taken,
   * reversed, by the body at its centre of mass: a body of kinetic energy E_k stops after
   * a crush of about E_k / (σ_y A).
   *
   * Its stiffness E A / t acts between the body and the footprint: critical step
   * 2 / sqrt(E A / t (1/M + 1/m_f)), m_f the footprint's mass (a held footprint: 0), in
   * the run's step. Ledger: the pad's elastic energy A t σ² / (2E), and the work the
   * two sides did on it less that, its crushing, as plastic work. Under MPI the
   * footprint's velocity and mass are exact sums, the pad's state the same on every rank.
   */
  class CrushablePad : public time::Interaction
  {
  public:
    static void declare_parameters (dealii::ParameterHandler &prm, const base::SceneContents &contents);
    CrushablePad (dealii::ParameterHandler &prm, const base::SceneContents &contents, const mesh::HostMesh &mesh,
                  time::PointPart &target, rigid::RigidBodies &bodies, const std::string &scene_file);

    std::string name () const override { return "pad"; }
    void describe (std::ostream &out) const override;
    double critical_time_step () const override;
    void prepare (const time::StepTime &step) override;
    void add_forces (const time::StepTime &step) override;
    void add_energies (time::EnergyLedger &ledger) const override;
    std::vector<std::string> history_columns () const override;
    void add_history_values (std::vector<double> &values) const override;
    void add_summary (io::JsonObject &summary) const override;
    void save_state (io::ArchiveWriter &out) const override;
    void load_state (io::ArchiveReader &in, const std::string &output_directory) override;

  private:
    /** A pad's state: the body's travel along n, the pad's compression and plastic part, force and work. */
    struct State
    {
      double travel = 0., compression = 0., plastic = 0., force = 0., work = 0.;
    };
    time::PointPart &target;
    rigid::RigidBodies &bodies;
    std::vector<Pad> pads;
    std::vector<Footprint> footprints;
    std::vector<State> states;
    std::size_t seen_layout = 0;
  };
} // namespace spall::projectile
