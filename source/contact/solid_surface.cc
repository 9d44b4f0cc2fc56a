#include <deal.II/fe/mapping_q1.h>

#include <spall/contact/solid_surface.h>
#include <spall/fem/solid_part.h>

#include <cmath>

namespace spall::contact
{
  SolidSurface::SolidSurface (fem::SolidPart &solid) : solid (solid) { index (); }

  time::Part &
  SolidSurface::part () const
  {
    return solid;
  }

  time::DofView
  SolidSurface::dofs () const
  {
    return solid.dofs ();
  }

  std::vector<ContactNode>
  SolidSurface::owned_nodes () const
  {
    return nodes_of_dofs (solid.owned_dof_nodes (), solid.owned_components ());
  }

  const dealii::IndexSet &
  SolidSurface::owned_dofs () const
  {
    return solid.dof_handler_of ().locally_owned_dofs ();
  }

  const ContactSurface::Vector &
  SolidSurface::displacement () const
  {
    return solid.displacement_vector ();
  }

  const ContactSurface::Vector &
  SolidSurface::velocity () const
  {
    return solid.velocity_vector ();
  }

  const ContactSurface::Vector &
  SolidSurface::mass () const
  {
    return solid.mass_vector ();
  }

  void
  SolidSurface::begin_motion ()
  {
    solid.update_motion_ghosts ();
  }

  void
  SolidSurface::end_motion ()
  {
    solid.drop_motion_ghosts ();
  }

  void
  SolidSurface::collect_faces (std::vector<Face> &faces) const
  {
    const dealii::DoFHandler<3> &dofs = solid.dof_handler_of ();
    const dealii::FiniteElement<3> &fe = dofs.get_fe ();
    const unsigned int p = fe.degree;
    const auto &partitioner = *solid.displacement_vector ().get_partitioner ();
    const dealii::MappingQ1<3> mapping;
    std::vector<dealii::types::global_dof_index> cell_dofs (fe.n_dofs_per_cell ());
    for (const auto &cell : dofs.active_cell_iterators ())
      if (cell->is_locally_owned ())
        for (const unsigned int f : cell->face_indices ())
          {
            if (!solid.on_surface (cell, f))
              continue;
            // Face f lies at coordinate d = side of the unit cell; (a, b) run along the
            // other two axes in increasing order, so that e_a × e_b = ±e_d.
            const unsigned int d = f / 2, side = f % 2, d_a = d == 0 ? 1 : 0, d_b = d == 2 ? 1 : 2;
            Face face;
            face.facet.cell = cell->id ().template to_binary<3> ();
            face.facet.face = f;
            face.facet.side = p + 1;
            face.facet.orientation = (side == 1 ? 1. : -1.) * (d == 1 ? -1. : 1.);
            cell->get_dof_indices (cell_dofs);
            for (unsigned int k = 0; k < cell_dofs.size (); ++k)
              {
                const dealii::Point<3> &q = fe.unit_support_point (k);
                if (std::abs (q[d] - side) > 1e-12)
                  continue;
                const auto node = static_cast<unsigned int> (std::lround (q[d_a] * p) + (p + 1) * std::lround (q[d_b] * p));
                const unsigned int c = fe.system_to_component_index (k).first;
                face.facet.dofs[node][c] = cell_dofs[k];
                face.local[node][c] = partitioner.global_to_local (cell_dofs[k]);
                const dealii::Point<3> x = mapping.transform_unit_to_real_cell (cell, q);
                face.reference[node] = {x[0], x[1], x[2]};
              }
            faces.push_back (face);
          }
  }
} // namespace spall::contact
