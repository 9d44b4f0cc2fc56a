#include <spall/dem/de_migration.h>
#include <spall/parallel/exchange.h>

#include <algorithm>

namespace spall::dem
{
  namespace
  {
    /** A section of a message: a count, then that many records. */
    template <typename Record>
    void
    put_section (parallel::ByteBuffer &buffer, const std::vector<Record> &records)
    {
      buffer.put (static_cast<std::uint64_t> (records.size ()));
      for (const Record &r : records)
        buffer.put (r);
    }

    template <typename Record>
    void
    get_section (parallel::ByteBuffer &buffer, std::vector<Record> &records)
    {
      const auto n = buffer.get<std::uint64_t> ();
      for (std::uint64_t k = 0; k < n; ++k)
        records.push_back (buffer.get<Record> ());
    }

    /**
     * Calls send(rank) once for each distinct rank that a pair (i, j) must go to: the
     * destinations of its owned ends that leave this rank.
     */
    template <typename Send>
    void
    for_each_leaving_end (const std::size_t i, const std::size_t j, const std::size_t n_owned,
                          const std::vector<unsigned int> &leaves_to, Send &&send)
    {
      const unsigned int none = static_cast<unsigned int> (-1);
      const unsigned int a = i < n_owned ? leaves_to[i] : none, b = j < n_owned ? leaves_to[j] : none;
      if (a != none)
        send (a);
      if (b != none && b != a)
        send (b);
    }
  } // namespace

  std::size_t
  migrate (ParticleStore &p, const std::vector<unsigned int> &destination, CohesiveLinks &links,
           const ContactLinks *contacts, std::vector<ContactLinks::State> &contact_states)
  {
    const unsigned int n_ranks = parallel::n_ranks (), me = parallel::this_rank ();
    const unsigned int none = static_cast<unsigned int> (-1);
    std::vector<unsigned int> leaves_to (p.n_owned, none);
    for (std::size_t i = 0; i < p.n_owned; ++i)
      if (destination[i] < n_ranks && destination[i] != me)
        leaves_to[i] = destination[i];

    std::vector<std::vector<ParticleStore::Record>> des (n_ranks);
    std::vector<ParticleStore::Record> staying;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      (leaves_to[i] == none ? staying : des[leaves_to[i]]).push_back (p.record (i));
    const std::size_t n_leaving = p.n_owned - staying.size ();
    std::vector<std::vector<CohesiveLinks::Record>> link_records (n_ranks);
    for (std::size_t l = 0; l < links.size (); ++l)
      for_each_leaving_end (links.first[l], links.second[l], p.n_owned, leaves_to,
                            [&] (const unsigned int r) { link_records[r].push_back (links.record (l)); });
    std::vector<std::vector<ContactLinks::State>> states (n_ranks);
    contact_states.clear ();
    if (contacts)
      {
        contact_states = contacts->active_states ();
        contacts->for_each_active ([&] (const std::size_t i, const std::size_t j, const ContactLinks::State &s) {
          for_each_leaving_end (i, j, p.n_owned, leaves_to,
                                [&] (const unsigned int r) { states[r].push_back (s); });
        });
      }

    std::vector<parallel::ByteBuffer> outgoing (n_ranks);
    for (unsigned int r = 0; r < n_ranks; ++r)
      {
        put_section (outgoing[r], des[r]);
        put_section (outgoing[r], link_records[r]);
        put_section (outgoing[r], states[r]);
      }
    auto incoming = parallel::exchange_all_to_all (outgoing);
    std::vector<CohesiveLinks::Record> new_links;
    for (auto &in : incoming)
      {
        if (in.exhausted ())
          continue;
        get_section (in, staying);
        get_section (in, new_links);
        get_section (in, contact_states);
      }
    p.assign_owned (std::move (staying));
    links.append (new_links);
    std::sort (contact_states.begin (), contact_states.end (),
               [] (const auto &a, const auto &b) { return a.key < b.key; });
    contact_states.erase (std::unique (contact_states.begin (), contact_states.end (),
                                       [] (const auto &a, const auto &b) { return a.key == b.key; }),
                          contact_states.end ());
    return n_leaving;
  }
} // namespace spall::dem
