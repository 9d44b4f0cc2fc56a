#pragma once

#include <spall/dem/cohesive_links.h>
#include <spall/dem/contact_links.h>
#include <spall/dem/particle_store.h>

#include <vector>

namespace spall::dem
{
  /**
   * Sends every owned DE i whose @p destination[i] is another rank to that rank, with
   * the records of its cohesive links and the states of its pairs in contact, and
   * receives the DEs that come here. Afterwards @p particles holds the owned DEs only,
   * sorted by global id; @p links holds its former links plus the received ones (call
   * CohesiveLinks::localize() once the ghosts are rebuilt); @p contact_states holds
   * every state this rank may need for the next contact list, sorted by key.
   * A destination outside the ranks (a DE outside the mesh) keeps the DE here.
   * Returns the number of DEs that left this rank. Collective.
   */
  std::size_t migrate (ParticleStore &particles, const std::vector<unsigned int> &destination,
                CohesiveLinks &links, const ContactLinks *contacts,
                std::vector<ContactLinks::State> &contact_states);
} // namespace spall::dem
