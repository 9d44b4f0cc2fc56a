#include <deal.II/base/mpi.h>
#include <deal.II/fe/mapping_q1.h>

#include <spall/contact/solid_surface.h>
#include <spall/fem/solid_part.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>

#include <cmath>
#include <limits>

namespace spall::contact
{
  SolidSurface::SolidSurface (fem::SolidPart &solid) : solid (solid) { index (); }

  void
  SolidSurface::index ()
  {
    faces.clear ();
    reactions.clear ();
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

    // The owner of each node's dofs (deal.II gives all three of a node to one rank).
    dealii::IndexSet lookup (dofs.n_dofs ());
    for (const Face &face : faces)
      for (unsigned int k = 0; k < face.facet.n_nodes (); ++k)
        lookup.add_index (face.facet.dofs[k][0]);
    lookup.compress ();
    const std::vector<unsigned int> owners =
      dealii::Utilities::MPI::compute_index_owner (dofs.locally_owned_dofs (), lookup, dofs.get_communicator ());
    for (Face &face : faces)
      for (unsigned int k = 0; k < face.facet.n_nodes (); ++k)
        face.facet.owner[k] = owners[lookup.index_within_set (face.facet.dofs[k][0])];
    facet_count = parallel::sum (faces.size ());
    find_node_areas ();
  }

  std::vector<Facet>
  SolidSurface::facets_near (const std::vector<Box> &boxes)
  {
    solid.update_motion_ghosts ();
    const fem::Vector &u = solid.displacement_vector (), &v = solid.velocity_vector ();
    std::vector<parallel::ByteBuffer> outgoing (boxes.size ());
    for (Face &face : faces)
      {
        Box box;
        for (unsigned int k = 0; k < face.facet.n_nodes (); ++k)
          {
            const auto &l = face.local[k];
            face.facet.x[k] = face.reference[k] + Vec3{u.local_element (l[0]), u.local_element (l[1]), u.local_element (l[2])};
            face.facet.v[k] = {v.local_element (l[0]), v.local_element (l[1]), v.local_element (l[2])};
            box.extend (face.facet.x[k]);
          }
        for (std::size_t r = 0; r < boxes.size (); ++r)
          if (box.overlaps (boxes[r]))
            outgoing[r].put (face.facet);
      }
    solid.drop_motion_ghosts ();
    std::vector<Facet> near;
    for (parallel::ByteBuffer &in : parallel::exchange_all_to_all (outgoing))
      while (!in.exhausted ())
        near.push_back (in.get<Facet> ());
    // In an order that does not depend on the ranks.
    std::sort (near.begin (), near.end ());
    return near;
  }

  void
  SolidSurface::add_reaction (const Facet &facet, const FacetPoint &at, const Vec3 &force)
  {
    for (unsigned int k = 0; k < facet.n_nodes (); ++k)
      if (at.shape[k] != 0.)
        {
          Reaction &r = reactions[facet.dofs[k][0]];
          r.dofs = facet.dofs[k];
          r.owner = facet.owner[k];
          r.force.add (at.shape[k] * force);
        }
  }

  std::map<std::uint64_t, SolidSurface::Reaction>
  SolidSurface::merge_at_owners ()
  {
    std::vector<parallel::ByteBuffer> outgoing (parallel::n_ranks ());
    for (const auto &[first_dof, r] : reactions)
      {
        outgoing[r.owner].put (r.dofs);
        outgoing[r.owner].put (r.force);
      }
    reactions.clear ();
    // The shares of each node from every rank, summed exactly.
    std::map<std::uint64_t, Reaction> merged;
    for (parallel::ByteBuffer &in : parallel::exchange_all_to_all (outgoing))
      while (!in.exhausted ())
        {
          const auto node_dofs = in.get<std::array<std::uint64_t, 3>> ();
          Reaction &r = merged[node_dofs[0]];
          r.dofs = node_dofs;
          r.force += in.get<base::ExactVec3> ();
        }
    return merged;
  }

  void
  SolidSurface::send_reactions ()
  {
    const time::DofView d = solid.dofs ();
    const dealii::IndexSet &owned = solid.dof_handler_of ().locally_owned_dofs ();
    for (const auto &[first_dof, r] : merge_at_owners ())
      {
        const Vec3 f = r.force.value ();
        for (unsigned int c = 0; c < 3; ++c)
          d.force[owned.index_within_set (r.dofs[c])] += f[c];
      }
  }

  void
  SolidSurface::find_node_areas ()
  {
    // ∫ N_k dA over each facet (Gauss points of the facet's degree), gathered at the
    // nodes' owners: the area each node answers for.
    const unsigned int n_gauss = faces.empty () ? 2 : faces.front ().facet.side;
    const double gauss_2[] = {0.21132486540518711775, 0.78867513459481288225}, weight_2[] = {0.5, 0.5};
    const double gauss_3[] = {0.11270166537925831148, 0.5, 0.88729833462074168852},
                 weight_3[] = {5. / 18., 8. / 18., 5. / 18.};
    const double *g = n_gauss == 2 ? gauss_2 : gauss_3, *w = n_gauss == 2 ? weight_2 : weight_3;
    std::array<double, Facet::max_nodes> n, d_a, d_b;
    for (const Face &face : faces)
      {
        Facet reference = face.facet;
        reference.x = face.reference;
        for (unsigned int i = 0; i < n_gauss; ++i)
          for (unsigned int j = 0; j < n_gauss; ++j)
            {
              facet_shapes (reference, g[i], g[j], n, &d_a, &d_b);
              Vec3 x_a, x_b;
              for (unsigned int k = 0; k < reference.n_nodes (); ++k)
                {
                  x_a += d_a[k] * reference.x[k];
                  x_b += d_b[k] * reference.x[k];
                }
              FacetPoint at;
              at.shape = n;
              add_reaction (reference, at, Vec3{w[i] * w[j] * norm (cross (x_a, x_b)), 0., 0.});
            }
      }
    const fem::Vector &mass = solid.mass_vector ();
    const dealii::IndexSet &owned = solid.dof_handler_of ().locally_owned_dofs ();
    double per_mass = 0., per_root_mass = 0., smallest = std::numeric_limits<double>::max ();
    for (const auto &[first_dof, r] : merge_at_owners ())
      {
        const double area = r.force.value ().x, m = mass.local_element (owned.index_within_set (first_dof));
        per_mass = std::max (per_mass, area / m);
        per_root_mass = std::max (per_root_mass, area / std::sqrt (m));
        smallest = std::min (smallest, m);
      }
    area_per_mass = parallel::max (per_mass);
    area_per_root_mass = parallel::max (per_root_mass);
    lightest = parallel::min (smallest);
  }
} // namespace spall::contact
