#include <spall/contact/shell_surface.h>
#include <spall/fem/shell_part.h>

namespace spall::contact
{
  ShellSurface::ShellSurface (fem::ShellPart &shell) : shell (shell) { index (); }

  time::Part &
  ShellSurface::part () const
  {
    return shell;
  }

  time::DofView
  ShellSurface::dofs () const
  {
    return shell.dofs ();
  }

  std::vector<ContactNode>
  ShellSurface::owned_nodes () const
  {
    std::vector<double> half = shell.owned_node_thickness ();
    for (double &h : half)
      h *= 0.5;
    return nodes_of_dofs (shell.owned_nodes (), shell.owned_components (), half);
  }

  const dealii::IndexSet &
  ShellSurface::owned_dofs () const
  {
    return shell.dof_handler_of ().locally_owned_dofs ();
  }

  const ContactSurface::Vector &
  ShellSurface::displacement () const
  {
    return shell.displacement_vector ();
  }

  const ContactSurface::Vector &
  ShellSurface::velocity () const
  {
    return shell.velocity_vector ();
  }

  const ContactSurface::Vector &
  ShellSurface::mass () const
  {
    return shell.mass_vector ();
  }

  void
  ShellSurface::begin_motion ()
  {
    shell.update_motion_ghosts ();
  }

  double
  ShellSurface::half_thickness (const Face &face) const
  {
    return 0.5 * shell.thickness_of_state (face.cell);
  }

  void
  ShellSurface::collect_faces (std::vector<Face> &faces) const
  {
    const auto &partitioner = *shell.displacement_vector ().get_partitioner ();
    for (const auto &cell : shell.dof_handler_of ().active_cell_iterators ())
      if (cell->is_locally_owned ())
        {
          // deal.II's vertices of a quadrilateral are lexicographic, as a facet's nodes;
          // the first three of the six dofs at each are its translations.
          Face face;
          face.facet.cell = cell->id ().template to_binary<2> ();
          face.facet.side = 2;
          face.cell = static_cast<unsigned int> (shell.state_of_cell (cell->active_cell_index ()));
          for (unsigned int k = 0; k < 4; ++k)
            {
              for (unsigned int c = 0; c < 3; ++c)
                {
                  face.facet.dofs[k][c] = cell->vertex_dof_index (k, c);
                  face.local[k][c] = partitioner.global_to_local (face.facet.dofs[k][c]);
                }
              const dealii::Point<3> x = cell->vertex (k);
              face.reference[k] = {x[0], x[1], x[2]};
            }
          faces.push_back (face);
        }
  }
} // namespace spall::contact
