#include <deal.II/base/parameter_handler.h>

#include <spall/base/declare_instances.h>
#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/io/archive.h>
#include <spall/io/json_writer.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>
#include <spall/projectile/crushable_pad.h>
#include <spall/rigid/rigid_bodies.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>

namespace spall::projectile
{
  namespace
  {
    struct PadSettings
    {
      static void
      declare_parameters (dealii::ParameterHandler &prm)
      {
        base::declare_string (prm, "Body", "Rigid body", "The rigid body whose nose carries the pad (its subsection).");
        base::declare_string (prm, "Footprint", "all",
                              "The DEs the pad bears on: those in this region (" + mesh::Region::syntax () + ").");
        base::declare_double (prm, "Area", 0.01, 0., 1e3, "m^2", "The pad's bearing area A.");
        base::declare_double (prm, "Thickness", 0.05, 0., 1e2, "m", "Its thickness t along the body's axis.");
        base::declare_double (prm, "Gap", 0., 0., 1e2, "m",
                              "How far the body travels along its axis before the pad bears on the DEs.");
        base::declare_double (prm, "Young's modulus", 45e9, 1e3, 1e13, "Pa",
                              "E of the pad in compression (the CEA beam's honeycomb: 45e9).");
        base::declare_double (prm, "Yield stress", 4.8e6, 1., 1e10, "Pa", "Its crushing stress sigma_y (4.8e6).");
        base::declare_double (prm, "Densification strain", 0.8, 0.01, 1., "-",
                              "The compressive strain past which the crushed pad stiffens.");
        base::declare_double (prm, "Densified modulus", 45e9, 0., 1e13, "Pa",
                              "The slope of its flow stress past the densification strain.");
      }
    };
  } // namespace

  void
  CrushablePad::declare_parameters (dealii::ParameterHandler &prm, const base::SceneContents &contents)
  {
    base::declare_instances<PadSettings> (prm, contents, "", "Pad");
  }

  CrushablePad::CrushablePad (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                              const mesh::HostMesh &mesh, time::PointPart &target, rigid::RigidBodies &bodies,
                              const std::string &scene_file)
    : target (target), bodies (bodies), seen_layout (target.layout ())
  {
    base::for_each_instance (prm, contents, "", "Pad", scene_file, [&] (const std::string &name, const std::string &where) {
      Pad pad;
      pad.name = name;
      pad.body = bodies.find (prm.get ("Body"));
      base::check_input (pad.body < bodies.size (), where + ", entry 'Body': '" + prm.get ("Body") +
                                                      "' is not a rigid body of the scene (a 'Rigid body [N]' subsection)");
      footprints.emplace_back (mesh::Region::parse (prm.get ("Footprint"), where + ", entry 'Footprint'", mesh));
      pad.area = prm.get_double ("Area");
      pad.thickness = prm.get_double ("Thickness");
      base::check_input (pad.area > 0. && pad.thickness > 0.,
                         where + ", entries 'Area' and 'Thickness': a pad needs both > 0");
      pad.gap = prm.get_double ("Gap");
      pad.material = {prm.get_double ("Young's modulus"), prm.get_double ("Yield stress"),
                      prm.get_double ("Densification strain"), prm.get_double ("Densified modulus")};
      base::check_input (pad.material.yield < pad.material.young,
                         where + ", entry 'Yield stress': it must be below the Young's modulus (a strain below 1)");
      pads.push_back (pad);
    });
    states.resize (pads.size ());
    for (std::size_t k = 0; k < pads.size (); ++k)
      {
        footprints[k].find (target);
        base::check_input (footprints[k].size () > 0., scene_file + ", subsection '" + pads[k].name +
                                                         "', entry 'Footprint': no DE of the target lies in it");
      }
    target.receive_point_forces ();
    bodies.receive_point_forces ();
  }

  void
  CrushablePad::describe (std::ostream &out) const
  {
    for (std::size_t k = 0; k < pads.size (); ++k)
      {
        const Pad &pad = pads[k];
        out << pad.name << ": a pad of " << pad.area << " m^2 and " << pad.thickness << " m on "
            << bodies.body (pad.body).name << " bearing on " << footprints[k].size () << " DEs; it crushes at sigma_y A = "
            << pad.material.yield * pad.area << " N (a kinetic energy E_k stops after about E_k / that), stiffness E A / t = "
            << pad.material.young * pad.area / pad.thickness << " N/m\n";
      }
  }

  double
  CrushablePad::critical_time_step () const
  {
    double dt = std::numeric_limits<double>::max ();
    for (std::size_t k = 0; k < pads.size (); ++k)
      {
        const Pad &pad = pads[k];
        const double stiffness = std::max (pad.material.young, pad.material.densified_modulus) * pad.area / pad.thickness;
        // Each DE carries 1/n of the pad's spring: its frequency is that of n times the lightest.
        const double lightest = footprints[k].lightest_free_mass ();
        const double inverse = 1. / bodies.body (pad.body).mass +
                               (lightest < std::numeric_limits<double>::max () ? 1. / (footprints[k].size () * lightest) : 0.);
        dt = std::min (dt, 2. / std::sqrt (stiffness * inverse));
      }
    return dt;
  }

  void
  CrushablePad::prepare (const time::StepTime &)
  {
    if (target.layout () == seen_layout)
      return;
    seen_layout = target.layout ();
    for (Footprint &footprint : footprints)
      footprint.find (target);
  }

  void
  CrushablePad::add_forces (const time::StepTime &step)
  {
    const time::PointView p = target.points (), body_view = bodies.points ();
    const double dt = step.increment ();
    for (std::size_t k = 0; k < pads.size (); ++k)
      {
        const Pad &pad = pads[k];
        State &s = states[k];
        const Vec3 axis = bars::rotate (bodies.orientation (pad.body), Vec3{0., 0., 1.});
        const double closing = dot (bodies.velocity (pad.body), axis) - footprints[k].mean_velocity (p, axis);
        s.travel += dt * closing;
        // The pad's strain, its elastic part against the flow stress, no tension.
        s.compression = std::max (0., s.travel - pad.gap);
        const double strain = s.compression / pad.thickness, flow = pad.material.flow_stress (strain);
        double stress = pad.material.young * (strain - s.plastic);
        if (stress > flow)
          {
            s.plastic = strain - flow / pad.material.young;
            stress = flow;
          }
        const double last = s.force;
        s.force = std::max (0., stress) * pad.area;
        s.work += 0.5 * (last + s.force) * dt * closing;
        footprints[k].push (p, s.force * axis);
        // Every rank holds the body: one of them books its reaction.
        if (parallel::this_rank () == 0)
          body_view.shared_force[pad.body].add (-s.force * axis);
      }
  }

  void
  CrushablePad::add_energies (time::EnergyLedger &ledger) const
  {
    if (parallel::this_rank () != 0)
      return;
    for (std::size_t k = 0; k < pads.size (); ++k)
      {
        const Pad &pad = pads[k];
        const double elastic = states[k].force * states[k].force * pad.thickness / (2. * pad.material.young * pad.area);
        ledger.elastic += elastic;
        // What the two sides put into the pad and it does not hold went into its crushing.
        ledger.dissipate (time::Dissipation::plasticity, states[k].work - elastic);
      }
  }

  std::vector<std::string>
  CrushablePad::history_columns () const
  {
    std::vector<std::string> names;
    for (const Pad &pad : pads)
      for (const char *c : {" force", " compression", " crush"})
        names.push_back (pad.name + c);
    return names;
  }

  void
  CrushablePad::add_history_values (std::vector<double> &values) const
  {
    for (std::size_t k = 0; k < pads.size (); ++k)
      values.insert (values.end (), {states[k].force, states[k].compression, states[k].plastic * pads[k].thickness});
  }

  void
  CrushablePad::add_summary (io::JsonObject &summary) const
  {
    io::JsonObject &o = summary.child ("pads");
    for (std::size_t k = 0; k < pads.size (); ++k)
      {
        io::JsonObject &s = o.child (pads[k].name);
        s.set ("body", bodies.body (pads[k].body).name);
        s.set ("crush", states[k].plastic * pads[k].thickness);
        s.set ("force at the end", states[k].force);
        s.set ("footprint DEs", footprints[k].size ());
      }
  }

  void
  CrushablePad::save_state (io::ArchiveWriter &out) const
  {
    out.section ("pads");
    out.put (states);
  }

  void
  CrushablePad::load_state (io::ArchiveReader &in, const std::string &)
  {
    in.section ("pads");
    in.get (states);
    seen_layout = target.layout ();
    for (Footprint &footprint : footprints)
      footprint.find (target);
  }
} // namespace spall::projectile
