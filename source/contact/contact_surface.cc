#include <deal.II/base/mpi.h>

#include <spall/contact/contact_surface.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>

#include <cmath>
#include <limits>
#include <map>

namespace spall::contact
{
  void
  ContactSurface::index ()
  {
    faces.clear ();
    reactions.clear ();
    collect_faces (faces);
    // The owner of each node's dofs (deal.II gives all of a node's to one rank).
    const dealii::IndexSet &owned = owned_dofs ();
    dealii::IndexSet lookup (owned.size ());
    for (const Face &face : faces)
      for (unsigned int k = 0; k < face.facet.n_nodes (); ++k)
        lookup.add_index (face.facet.dofs[k][0]);
    lookup.compress ();
    const std::vector<unsigned int> owners =
      dealii::Utilities::MPI::compute_index_owner (owned, lookup, displacement ().get_mpi_communicator ());
    double thickest_here = 0.;
    for (Face &face : faces)
      {
        for (unsigned int k = 0; k < face.facet.n_nodes (); ++k)
          face.facet.owner[k] = owners[lookup.index_within_set (face.facet.dofs[k][0])];
        thickest_here = std::max (thickest_here, half_thickness (face));
      }
    facet_count = parallel::sum (faces.size ());
    thickest = parallel::max (thickest_here);
    find_node_areas ();
  }

  std::vector<Facet>
  ContactSurface::facets_near (const std::vector<Box> &boxes)
  {
    begin_motion ();
    const Vector &u = displacement (), &v = velocity ();
    std::vector<parallel::ByteBuffer> outgoing (boxes.size ());
    for (Face &face : faces)
      {
        face.facet.half_thickness = half_thickness (face);
        Box box;
        for (unsigned int k = 0; k < face.facet.n_nodes (); ++k)
          {
            const auto &l = face.local[k];
            face.facet.x[k] = face.reference[k] + Vec3{u.local_element (l[0]), u.local_element (l[1]), u.local_element (l[2])};
            face.facet.v[k] = {v.local_element (l[0]), v.local_element (l[1]), v.local_element (l[2])};
            box.extend (face.facet.x[k]);
          }
        box.inflate (face.facet.half_thickness);
        for (std::size_t r = 0; r < boxes.size (); ++r)
          if (box.overlaps (boxes[r]))
            outgoing[r].put (face.facet);
      }
    end_motion ();
    std::vector<Facet> received;
    for (parallel::ByteBuffer &in : parallel::exchange_all_to_all (outgoing))
      while (!in.exhausted ())
        received.push_back (in.get<Facet> ());
    // In an order that does not depend on the ranks (sorted by index: a facet is large).
    std::vector<std::uint32_t> order (received.size ());
    for (std::uint32_t f = 0; f < order.size (); ++f)
      order[f] = f;
    std::sort (order.begin (), order.end (), [&] (const std::uint32_t a, const std::uint32_t b) { return received[a] < received[b]; });
    std::vector<Facet> near;
    near.reserve (order.size ());
    for (const std::uint32_t f : order)
      near.push_back (received[f]);
    return near;
  }

  void
  ContactSurface::add_reaction (const Facet &facet, const FacetPoint &at, const Vec3 &force)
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

  std::map<std::uint64_t, ContactSurface::Reaction>
  ContactSurface::merge_at_owners ()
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
  ContactSurface::send_reactions ()
  {
    const time::DofView d = dofs ();
    const dealii::IndexSet &owned = owned_dofs ();
    for (const auto &[first_dof, r] : merge_at_owners ())
      {
        const Vec3 f = r.force.value ();
        for (unsigned int c = 0; c < 3; ++c)
          d.force[owned.index_within_set (r.dofs[c])] += f[c];
      }
  }

  void
  ContactSurface::find_node_areas ()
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
    const Vector &m = mass ();
    const dealii::IndexSet &owned = owned_dofs ();
    double per_mass = 0., per_root_mass = 0., smallest = std::numeric_limits<double>::max ();
    for (const auto &[first_dof, r] : merge_at_owners ())
      {
        const double area = r.force.value ().x, node_mass = m.local_element (owned.index_within_set (first_dof));
        per_mass = std::max (per_mass, area / node_mass);
        per_root_mass = std::max (per_root_mass, area / std::sqrt (node_mass));
        smallest = std::min (smallest, node_mass);
      }
    area_per_mass = parallel::max (per_mass);
    area_per_root_mass = parallel::max (per_root_mass);
    lightest = parallel::min (smallest);
  }

  std::vector<ContactNode>
  nodes_of_dofs (const std::vector<Vec3> &node_of_dof, const std::vector<unsigned int> &component,
                 const std::vector<double> &half_thickness)
  {
    std::map<std::array<double, 3>, ContactNode> by_node;
    for (unsigned int i = 0; i < component.size (); ++i)
      if (component[i] < 3)
        {
          ContactNode &n = by_node[{{node_of_dof[i].x, node_of_dof[i].y, node_of_dof[i].z}}];
          n.position = node_of_dof[i];
          n.dofs[component[i]] = i;
          if (!half_thickness.empty ())
            n.half_thickness = half_thickness[i];
        }
    std::vector<ContactNode> nodes;
    nodes.reserve (by_node.size ());
    for (const auto &[x, node] : by_node)
      nodes.push_back (node);
    return nodes;
  }
} // namespace spall::contact
