#include <deal.II/base/exceptions.h>

#include <spall/parallel/exchange.h>
#include <spall/parallel/index_exchange.h>

namespace spall::parallel
{
  void
  IndexExchange::build (const std::vector<std::vector<std::uint32_t>> &held_from)
  {
    const unsigned int n = n_ranks (), me = this_rank ();
    AssertDimension (held_from.size (), n);
    Assert (held_from[me].empty (), dealii::ExcMessage ("a rank holds no copy of its own entries"));
    std::vector<ByteBuffer> requests (n);
    for (unsigned int r = 0; r < n; ++r)
      for (const std::uint32_t i : held_from[r])
        requests[r].put (i);
    std::vector<ByteBuffer> asked = exchange_all_to_all (requests);
    neighbours.clear ();
    for (unsigned int r = 0; r < n; ++r)
      {
        Neighbour nb{static_cast<int> (r), {}, held_from[r]};
        while (!asked[r].exhausted ())
          nb.owned.push_back (asked[r].get<std::uint32_t> ());
        if (!nb.owned.empty () || !nb.held.empty ())
          neighbours.push_back (std::move (nb));
      }
  }

  std::size_t
  IndexExchange::n_held () const
  {
    std::size_t n = 0;
    for (const Neighbour &nb : neighbours)
      n += nb.held.size ();
    return n;
  }

  std::size_t
  IndexExchange::n_sent () const
  {
    std::size_t n = 0;
    for (const Neighbour &nb : neighbours)
      n += nb.owned.size ();
    return n;
  }
} // namespace spall::parallel
